<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Fix spatial polygon traverse

Wolf H (1979): Ausgleichungsrechnung II. Dümmlers, pp. 90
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
   <coordinates-summary-adjusted>    <count-xyz>2</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>2</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>0</directions>
   <angles>2</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>2</z-angles>
   <s-dists>4</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>8</equations>
   <unknowns>6</unknowns>
   <degrees-of-freedom>2</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>1.3164730e-02</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>8.1131774e-02</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.008</ratio>
   <lower>0.159</lower>
   <upper>1.921</upper>
   <failed/>

   <confidence-scale>4.3026527e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>A</id> <x>-2000.000000</x> <y>1000.000000</y> <z>0.000000</z> </point>
   <point> <id>B</id> <x>2000.000000</x> <y>-1000.000000</y> <z>0.000000</z> </point>
</fixed>

<approximate>
   <point> <id>S1</id> <x>0.000000</x> <y>1000.000000</y> <z>1000.000000</z> </point>
   <point> <id>S2</id> <x>0.000000</x> <y>-1000.000000</y> <z>1000.000000</z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>S1</id> <x>0.0000993289680037</x> <y>999.9999562798293482</y> <z>999.9994663259328718</z> </point>
   <point> <id>S2</id> <x>0.0000067621543698</x> <y>-999.9999948608598288</y> <z>999.9996061855241578</z> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>6</dim> <band>5</band>
<flt>6.7271486e-02</flt> <flt>5.9468699e-03</flt> <flt>-5.0463368e-02</flt>
<flt>4.1887623e-02</flt> <flt>-1.3495164e-02</flt> <flt>1.9628948e-02</flt>
<flt>4.7772484e-02</flt> <flt>-4.4610146e-03</flt> <flt>-8.2803518e-03</flt>
<flt>1.6344261e-02</flt> <flt>-7.5372364e-03</flt> <flt>2.4084797e-01</flt>
<flt>-3.1421790e-02</flt> <flt>1.0123330e-02</flt> <flt>-1.4724557e-02</flt>
<flt>5.4554649e-02</flt> <flt>-3.8925396e-03</flt> <flt>2.1905960e-02</flt>
<flt>4.2297875e-02</flt> <flt>-1.2798825e-02</flt> <flt>1.8765437e-01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
<ind>5</ind>
<ind>3</ind>
<ind>4</ind>
<ind>6</ind>
</original-index>

</coordinates>

<observations>

<angle> <from>S1</from> <left>S2</left> <right>A</right>
   <obs>100.0000000000000000</obs><adj>99.9999984451630581</adj> <stdev>0.0762409857506533</stdev>
   <qrr>0.117</qrr> <f>6.028</f> <std-residual>0.560</std-residual>
   <err-obs>-0.133</err-obs> <err-adj>-0.117</err-adj>
   </angle>
<angle> <from>S2</from> <left>B</left> <right>S1</right>
   <obs>300.0000000000000000</obs><adj>300.0000027829092915</adj> <stdev>0.0787091692520634</stdev>
   <qrr>0.059</qrr> <f>2.986</f> <std-residual>1.414</std-residual>
   </angle>
<slope-distance> <from>A</from> <to>S1</to>
   <obs>2236.0679799999998068</obs> <adj>2236.0678276760213521</adj> <stdev>0.2482258835045313</stdev>
   <qrr>2.973</qrr> <f>12.883</f> <std-residual>1.089</std-residual>
   <err-obs>-0.632</err-obs> <err-adj>-0.480</err-adj>
   </slope-distance>
<slope-distance> <from>S1</from> <to>S2</to>
   <obs>2000.0000000000000000</obs> <adj>1999.9999511406890633</adj> <stdev>0.2395450641022563</stdev>
   <qrr>1.155</qrr> <f>6.030</f> <std-residual>0.560</std-residual>
   <err-obs>-0.418</err-obs> <err-adj>-0.369</err-adj>
   </slope-distance>
<slope-distance> <from>B</from> <to>S2</to>
   <obs>2236.0679799999998068</obs> <adj>2236.0677953323474867</adj> <stdev>0.2522891687424343</stdev>
   <qrr>2.664</qrr> <f>11.457</f> <std-residual>1.394</std-residual>
   <err-obs>-0.855</err-obs> <err-adj>-0.670</err-adj>
   </slope-distance>
<slope-distance> <from>A</from> <to>S2</to>
   <obs>3000.0000000000000000</obs> <adj>2999.9998698105173389</adj> <stdev>0.2539362741442417</stdev>
   <qrr>12.407</qrr> <f>33.575</f> <std-residual>0.456</std-residual>
   <err-obs>-0.233</err-obs> <err-adj>-0.103</err-adj>
   </slope-distance>
<zenith-angle> <from>A</from> <to>S1</to>
   <obs>70.4832999999999856</obs><adj>70.4832913245075616</adj> <stdev>0.1413534949909472</stdev>
   <qrr>0.964</qrr> <f>12.886</f> <std-residual>1.089</std-residual>
   <err-obs>-0.360</err-obs> <err-adj>-0.273</err-adj>
   </zenith-angle>
<zenith-angle> <from>B</from> <to>S2</to>
   <obs>70.4832999999999856</obs><adj>70.4832864122181917</adj> <stdev>0.1203057054593546</stdev>
   <qrr>1.801</qrr> <f>25.858</f> <std-residual>1.248</std-residual>
   <err-obs>-0.302</err-obs> <err-adj>-0.166</err-adj>
   </zenith-angle>

</observations>

</gama-local-adjustment>
