<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Baumann (1995), Ch. 23_3_4

Baumann Eberhard (1995): Vermessungskunde, Lehr- und Übungsbuch für Ingenieure. Band 2: Punktbestimmung nach Höhe und Lage. Fünfte, bearbeitete und erweiterte Auflage Bonn. Ch. 23.3.4, pp. 224
</description>

<network-general-parameters
   gama-local-version="2.18.5"
   gama-local-algorithm="gso"
   gama-local-compiler="GNU C/C++ 11.2"
   axes-xy="en"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>1</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>3</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>3</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>3</z-angles>
   <s-dists>3</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>9</equations>
   <unknowns>4</unknowns>
   <degrees-of-freedom>5</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>2.5971969e+03</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>2.0000000e+01</apriori>
   <aposteriori>2.2791213e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>1.140</ratio>
   <lower>0.408</lower>
   <upper>1.602</upper>
   <passed/>

   <confidence-scale>2.5705817e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>1</id> <x>1000.000000</x> <y>1201.171000</y> <z>108.680000</z> </point>
   <point> <id>2</id> <x>1371.217000</x> <y>1072.895000</y> <z>111.974000</z> </point>
   <point> <id>3</id> <x>1016.437000</x> <y>952.352000</y> <z>117.312000</z> </point>
</fixed>

<approximate>
   <point> <id>N</id> <x>1181.766000</x> <y>1071.674000</y> <z>94.258000</z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>N</id> <x>1181.7645205437304412</x> <y>1071.6795225921866859</y> <z>94.2598289266585283</z> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>N</id> <approx>160.591650</approx> <adj>160.591259</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>4</dim> <band>3</band>
<flt>1.2085648e+01</flt> <flt>-2.5163028e-01</flt> <flt>4.1450714e-01</flt>
<flt>4.8081503e-01</flt> <flt>1.5669703e+01</flt> <flt>-2.0388292e-01</flt>
<flt>7.7953290e+00</flt> <flt>2.7710840e+01</flt> <flt>-8.0800379e-02</flt>
<flt>1.7705486e+02</flt> </cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>2</ind>
<ind>3</ind>
<ind>4</ind>
<ind>1</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>N</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9985708742723318</adj> <stdev>16.1878060264142789</stdev>
   <qrr>0.496</qrr> <f>28.973</f> <std-residual>0.891</std-residual>
   <err-obs>-28.841</err-obs> <err-adj>-14.549</err-adj>
   </direction>
<direction> <from>N</from> <to>2</to>
   <obs>160.1837999999999909</obs> <adj>160.1828263757863056</adj> <stdev>20.1583295695320999</stdev>
   <qrr>0.218</qrr> <f>11.552</f> <std-residual>0.916</std-residual>
   <err-obs>-44.724</err-obs> <err-adj>-34.987</err-adj>
   </direction>
<direction> <from>N</from> <to>3</to>
   <obs>320.7884000000000242</obs> <adj>320.7908027499413492</adj> <stdev>16.5618637586006976</stdev>
   <qrr>0.472</qrr> <f>27.332</f> <std-residual>1.535</std-residual>
   <err-obs>50.912</err-obs> <err-adj>26.885</err-adj>
   </direction>
<slope-distance> <from>N</from> <to>1</to>
   <obs>223.6446038794163371</obs> <adj>223.6388270580840185</adj> <stdev>3.6176269012144262</stdev>
   <qrr>0.037</qrr> <f>36.508</f> <std-residual>1.312</std-residual>
   <err-obs>-9.678</err-obs> <err-adj>-3.902</err-adj>
   </slope-distance>
<slope-distance> <from>N</from> <to>2</to>
   <obs>190.2831382783750200</obs> <adj>190.2827138230007620</adj> <stdev>3.5073562455583271</stdev>
   <qrr>0.039</qrr> <f>38.444</f> <std-residual>0.095</std-residual>
   <err-obs>-0.683</err-obs> <err-adj>-0.259</err-adj>
   </slope-distance>
<slope-distance> <from>N</from> <to>3</to>
   <obs>205.1907479068721898</obs> <adj>205.1917377858541158</adj> <stdev>3.6917487204706987</stdev>
   <qrr>0.036</qrr> <f>35.208</f> <std-residual>0.228</std-residual>
   <err-obs>1.706</err-obs> <err-adj>0.716</err-adj>
   </slope-distance>
<zenith-angle> <from>N</from> <to>1</to>
   <obs>95.8935460879534673</obs><adj>95.8922431336455361</adj> <stdev>14.9758816000322366</stdev>
   <qrr>1.131</qrr> <f>47.433</f> <std-residual>0.538</std-residual>
   <err-obs>-18.005</err-obs> <err-adj>-4.975</err-adj>
   </zenith-angle>
<zenith-angle> <from>N</from> <to>3</to>
   <obs>92.8353004442134448</obs><adj>92.8327937189998664</adj> <stdev>16.3096396491259945</stdev>
   <qrr>1.050</qrr> <f>42.751</f> <std-residual>1.073</std-residual>
   <err-obs>-37.288</err-obs> <err-adj>-12.221</err-adj>
   </zenith-angle>
<zenith-angle> <from>N</from> <to>2</to>
   <obs>94.0616553025200801</obs><adj>94.0648605902051855</adj> <stdev>17.5443328445738800</stdev>
   <qrr>0.970</qrr> <f>38.417</f> <std-residual>1.428</std-residual>
   <err-obs>51.635</err-obs> <err-adj>19.582</err-adj>
   </zenith-angle>

</observations>

</gama-local-adjustment>
