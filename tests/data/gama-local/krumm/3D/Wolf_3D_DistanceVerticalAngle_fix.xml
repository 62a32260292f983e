<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Fix 3D-network observed by distances and vertical angles

Wolf H (1979): Ausgleichungsrechnung II. Dümmlers, pp. 87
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
   <coordinates-summary-fixed>       <count-xyz>4</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>0</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>4</z-angles>
   <s-dists>4</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>8</equations>
   <unknowns>3</unknowns>
   <degrees-of-freedom>5</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>1.0814613e-04</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e-02</apriori>
   <aposteriori>4.6507232e-03</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.465</ratio>
   <lower>0.408</lower>
   <upper>1.602</upper>
   <passed/>

   <confidence-scale>2.5705817e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>1</id> <x>1200.000000</x> <y>900.000000</y> <z>900.000000</z> </point>
   <point> <id>2</id> <x>900.000000</x> <y>600.000000</y> <z>900.000000</z> </point>
   <point> <id>3</id> <x>600.000000</x> <y>900.000000</y> <z>900.000000</z> </point>
   <point> <id>4</id> <x>900.000000</x> <y>1200.000000</y> <z>900.000000</z> </point>
</fixed>

<approximate>
   <point> <id>P</id> <x>900.016370</x> <y>899.983630</y> <z>1300.006206</z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>P</id> <x>900.0163706422817995</x> <y>899.9836297646540970</y> <z>1300.0062050088313299</z> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>3</dim> <band>2</band>
<flt>2.9516446e+01</flt> <flt>2.8863726e-08</flt> <flt>-7.6541862e-04</flt>
<flt>2.9516446e+01</flt> <flt>-7.6541461e-04</flt> <flt>8.4015657e+00</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
<ind>3</ind>
</original-index>

</coordinates>

<observations>

<slope-distance> <from>1</from> <to>P</to>
   <obs>499.9900000000000091</obs> <adj>499.9951421725822343</adj> <stdev>4.0003719011188368</stdev>
   <qrr>260122.608</qrr> <f>13.984</f> <std-residual>2.168</std-residual>
   <err-obs>19.768</err-obs> <err-adj>14.626</err-adj>
   </slope-distance>
<slope-distance> <from>2</from> <to>P</to>
   <obs>500.0000000000000000</obs> <adj>499.9951424167461482</adj> <stdev>4.0003719009853747</stdev>
   <qrr>260122.608</qrr> <f>13.984</f> <std-residual>2.048</std-residual>
   <err-obs>-18.674</err-obs> <err-adj>-13.817</err-adj>
   </slope-distance>
<slope-distance> <from>3</from> <to>P</to>
   <obs>500.0099999999999909</obs> <adj>500.0147867482709216</adj> <stdev>4.0003209370920985</stdev>
   <qrr>260141.460</qrr> <f>13.985</f> <std-residual>2.018</std-residual>
   <err-obs>18.401</err-obs> <err-adj>13.614</err-adj>
   </slope-distance>
<slope-distance> <from>4</from> <to>P</to>
   <obs>500.0199999999999818</obs> <adj>500.0147865041165574</adj> <stdev>4.0003209372255686</stdev>
   <qrr>260141.460</qrr> <f>13.985</f> <std-residual>2.198</std-residual>
   <err-obs>-20.041</err-obs> <err-adj>-14.828</err-adj>
   </slope-distance>
<zenith-angle> <from>1</from> <to>P</to>
   <obs>40.9667280000000034</obs><adj>40.9644114368299128</adj> <stdev>5.9605375916232219</stdev>
   <qrr>160471299.940</qrr> <f>89.934</f> <std-residual>0.393</std-residual>
   <err-obs>-23.403</err-obs> <err-adj>-0.237</err-adj>
   </zenith-angle>
<zenith-angle> <from>2</from> <to>P</to>
   <obs>40.9666979999999938</obs><adj>40.9644114782837718</adj> <stdev>5.9605375911551794</stdev>
   <qrr>160471299.941</qrr> <f>89.934</f> <std-residual>0.388</std-residual>
   <err-obs>-23.099</err-obs> <err-adj>-0.234</err-adj>
   </zenith-angle>
<zenith-angle> <from>3</from> <to>P</to>
   <obs>40.9666669999999939</obs><adj>40.9677464221962069</adj> <stdev>5.9603588667099858</stdev>
   <qrr>160471398.444</qrr> <f>89.934</f> <std-residual>0.183</std-residual>
   <err-obs>10.905</err-obs> <err-adj>0.110</err-adj>
   </zenith-angle>
<zenith-angle> <from>4</from> <to>P</to>
   <obs>40.9666359999999941</obs><adj>40.9677463807501212</adj> <stdev>5.9603588671780434</stdev>
   <qrr>160471398.444</qrr> <f>89.934</f> <std-residual>0.188</std-residual>
   <err-obs>11.217</err-obs> <err-adj>0.114</err-adj>
   </zenith-angle>

</observations>

</gama-local-adjustment>
