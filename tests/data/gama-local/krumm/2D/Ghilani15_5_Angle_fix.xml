<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Ghilani (2010), Ex. 15.5

Ghilani Charles D. (2010): Adjustment Computations. Spatial Data
Analysis. Fifth Edition, John Wiley &amp; Sons, Inc., ISBN
978-0-470-46491-5, Ex. 15.5, pp. 277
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
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>1</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>4</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>0</directions>
   <angles>3</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>3</equations>
   <unknowns>2</unknowns>
   <degrees-of-freedom>1</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>3.6360623e-01</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>6.0299770e-01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.603</ratio>
   <lower>0.031</lower>
   <upper>2.241</upper>
   <passed/>

   <confidence-scale>1.2706205e+01</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>P</id> <x>1303.599000</x> <y>1458.615000</y> </point>
   <point> <id>Q</id> <x>1636.436000</x> <y>1310.468000</y> </point>
   <point> <id>R</id> <x>1503.395000</x> <y>888.362000</y> </point>
   <point> <id>S</id> <x>1506.262000</x> <y>785.061000</y> </point>
</fixed>

<approximate>
   <point> <id>U</id> <x>999.998893</x> <y>1000.025296</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>U</id> <x>999.9989005996715150</x> <y>1000.0253003033402592</y> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>2</dim> <band>1</band>
<flt>4.2293878e+02</flt> <flt>7.2739474e+02</flt> <flt>1.8214591e+03</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
</original-index>

</coordinates>

<observations>

<angle> <from>U</from> <left>P</left> <right>Q</right>
   <obs>33.8805555555556026</obs><adj>33.8799467822135014</adj> <stdev>7.0379121770834603</stdev>
   <qrr>101.925</qrr> <f>24.368</f> <std-residual>1.000</std-residual>
   <err-obs>-14.224</err-obs> <err-adj>-8.136</err-adj>
   </angle>
<angle> <from>U</from> <left>Q</left> <right>R</right>
   <obs>42.7873456790122972</obs><adj>42.7879325730094777</adj> <stdev>9.4999496296332335</stdev>
   <qrr>94.730</qrr> <f>14.926</f> <std-residual>1.000</std-residual>
   <err-obs>21.246</err-obs> <err-adj>15.377</err-adj>
   </angle>
<angle> <from>U</from> <left>R</left> <right>S</right>
   <obs>11.6657407407406986</obs><adj>11.6663480456426836</adj> <stdev>9.3707830495010107</stdev>
   <qrr>101.434</qrr> <f>16.082</f> <std-residual>1.000</std-residual>
   <err-obs>20.532</err-obs> <err-adj>14.459</err-adj>
   </angle>

</observations>

</gama-local-adjustment>
