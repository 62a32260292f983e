<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Benning (2011), Ex. 8-3

Benning (2011): Statistik in Geodäsie, Geoinformation und Bauwesen,
Wichmann. Ex. 8-3, pp. 258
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
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>2</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>2</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>5</distances>
   <directions>7</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>12</equations>
   <unknowns>7</unknowns>
   <degrees-of-freedom>5</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>1.0463387e+02</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>4.5745791e+00</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.457</ratio>
   <lower>0.408</lower>
   <upper>1.602</upper>
   <passed/>

   <confidence-scale>2.5705817e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>1</id> <x>0.000000</x> <y>1000.000000</y> </point>
   <point> <id>2</id> <x>1000.000000</x> <y>1000.000000</y> </point>
</fixed>

<approximate>
   <point> <id>3</id> <x>-0.010086</x> <y>-0.023140</y> </point>
   <point> <id>4</id> <x>999.990410</x> <y>0.016327</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>3</id> <x>-0.0100854849526196</x> <y>-0.0231396910068683</y> </point>
   <point> <id>4</id> <x>999.9904101275710673</x> <y>0.0163265659036928</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>1</id> <approx>350.000286</approx> <adj>350.000286</adj> </orientation>
   <orientation> <id>2</id> <approx>299.998903</approx> <adj>299.998903</adj> </orientation>
   <orientation> <id>3</id> <approx>99.999429</approx> <adj>99.999429</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>7</dim> <band>6</band>
<flt>3.1667252e+01</flt> <flt>1.2051953e+01</flt> <flt>2.5009985e+01</flt>
<flt>-1.0116832e+01</flt> <flt>-1.5670476e+01</flt> <flt>-1.4919057e+01</flt>
<flt>-1.6062974e+01</flt> <flt>1.6689096e+01</flt> <flt>9.8962334e+00</flt>
<flt>-2.5966532e+00</flt> <flt>-5.8245471e+00</flt> <flt>-7.7243117e+00</flt>
<flt>-9.6995256e+00</flt> <flt>3.2505264e+01</flt> <flt>-1.1094816e+01</flt>
<flt>-1.4900019e+01</flt> <flt>-1.5902302e+01</flt> <flt>-1.3465170e+01</flt>
<flt>1.5630562e+01</flt> <flt>7.4737550e+00</flt> <flt>5.5549877e+00</flt>
<flt>7.3636649e+00</flt> <flt>1.9012296e+01</flt> <flt>8.1638706e+00</flt>
<flt>8.4279678e+00</flt> <flt>1.9129064e+01</flt> <flt>8.3863117e+00</flt>
<flt>1.6738589e+01</flt> </cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>2</ind>
<ind>3</ind>
<ind>4</ind>
<ind>5</ind>
<ind>1</ind>
<ind>6</ind>
<ind>7</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>1</from> <to>3</to>
   <obs>50.0009999999999906</obs> <adj>50.0009282427243704</adj> <stdev>3.4487928706063640</stdev>
   <qrr>0.432</qrr> <f>24.610</f> <std-residual>0.239</std-residual>
   <err-obs>-1.662</err-obs> <err-adj>-0.945</err-adj>
   </direction>
<direction> <from>1</from> <to>4</to>
   <obs>0.0000000000000000</obs> <adj>0.0000717572756219</adj> <stdev>3.4487928706063640</stdev>
   <qrr>0.432</qrr> <f>24.610</f> <std-residual>0.239</std-residual>
   <err-obs>1.662</err-obs> <err-adj>0.945</err-adj>
   </direction>
<direction> <from>2</from> <to>3</to>
   <obs>49.9979999999999976</obs> <adj>49.9984869792052962</adj> <stdev>3.4721164039544812</stdev>
   <qrr>0.424</qrr> <f>24.100</f> <std-residual>1.635</std-residual>
   <err-obs>11.488</err-obs> <err-adj>6.618</err-adj>
   </direction>
<direction> <from>2</from> <to>4</to>
   <obs>0.0000000000000000</obs> <adj>399.9995130207947227</adj> <stdev>3.4721164039544812</stdev>
   <qrr>0.424</qrr> <f>24.100</f> <std-residual>1.635</std-residual>
   <err-obs>-11.488</err-obs> <err-adj>-6.618</err-adj>
   </direction>
<direction> <from>3</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>0.0000707047324344</adj> <stdev>3.0200467093889816</stdev>
   <qrr>0.564</qrr> <f>33.982</f> <std-residual>0.206</std-residual>
   <err-obs>1.253</err-obs> <err-adj>0.546</err-adj>
   </direction>
<direction> <from>3</from> <to>2</to>
   <obs>49.9990000000000023</obs> <adj>49.9990131362943373</adj> <stdev>2.7711825314844991</stdev>
   <qrr>0.633</qrr> <f>39.422</f> <std-residual>0.036</std-residual>
   <err-obs>0.208</err-obs> <err-adj>0.076</err-adj>
   </direction>
<direction> <from>3</from> <to>4</to>
   <obs>99.9969999999999999</obs> <adj>99.9969161589732352</adj> <stdev>3.1963094694434901</stdev>
   <qrr>0.512</qrr> <f>30.129</f> <std-residual>0.256</std-residual>
   <err-obs>-1.638</err-obs> <err-adj>-0.800</err-adj>
   </direction>
<distance> <from>1</from> <to>3</to>
   <obs>1000.0199999999999818</obs> <adj>1000.0231397418641563</adj> <stdev>4.0851992558813857</stdev>
   <qrr>0.203</qrr> <f>10.698</f> <std-residual>1.525</std-residual>
   <err-obs>15.504</err-obs> <err-adj>12.364</err-adj>
   </distance>
<distance> <from>1</from> <to>4</to>
   <obs>1414.2000000000000455</obs> <adj>1414.1952366918287680</adj> <stdev>3.6018264663397410</stdev>
   <qrr>0.380</qrr> <f>21.264</f> <std-residual>1.689</std-residual>
   <err-obs>-12.533</err-obs> <err-adj>-7.769</err-adj>
   </distance>
<distance> <from>2</from> <to>3</to>
   <obs>1414.2400000000000091</obs> <adj>1414.2370561504465059</adj> <stdev>3.4822583322971186</stdev>
   <qrr>0.421</qrr> <f>23.878</f> <std-residual>0.992</std-residual>
   <err-obs>-7.000</err-obs> <err-adj>-4.056</err-adj>
   </distance>
<distance> <from>2</from> <to>4</to>
   <obs>999.9800000000000182</obs> <adj>999.9836734800799150</adj> <stdev>3.9535774613695613</stdev>
   <qrr>0.253</qrr> <f>13.575</f> <std-residual>1.596</std-residual>
   <err-obs>14.516</err-obs> <err-adj>10.842</err-adj>
   </distance>
<distance> <from>3</from> <to>4</to>
   <obs>1000.0000000000000000</obs> <adj>1000.0004963913161191</adj> <stdev>3.7619746518821886</stdev>
   <qrr>0.324</qrr> <f>17.763</f> <std-residual>0.191</std-residual>
   <err-obs>1.533</err-obs> <err-adj>1.037</err-adj>
   </distance>

</observations>

</gama-local-adjustment>
