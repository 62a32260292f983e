<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Traverse as a fix network

Ghilani (2010): Adjustment Computations. Spatial Data Analysis. 5th Edition. Ex. 16.1, pp. 300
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
   <distances>2</distances>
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
   <equations>5</equations>
   <unknowns>2</unknowns>
   <degrees-of-freedom>3</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>9.9231594e+00</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>1.8187138e+00</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>1.819</ratio>
   <lower>0.268</lower>
   <upper>1.765</upper>
   <failed/>

   <confidence-scale>3.1824491e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>Q</id> <x>1000.000000</x> <y>800.000000</y> </point>
   <point> <id>R</id> <x>1000.000000</x> <y>1000.000000</y> </point>
   <point> <id>S</id> <x>1223.000000</x> <y>1186.500000</y> </point>
   <point> <id>T</id> <x>1400.000000</x> <y>1186.500000</y> </point>
</fixed>

<approximate>
   <point> <id>U</id> <x>1173.088649</x> <y>1099.987191</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>U</id> <x>1173.0886371146602869</x> <y>1099.9872344917994269</y> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>2</dim> <band>1</band>
<flt>1.7587669e+03</flt> <flt>-1.9912022e+03</flt> <flt>2.7705927e+03</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
</original-index>

</coordinates>

<observations>

<distance> <from>R</from> <to>U</to>
   <obs>200.0000000000000000</obs> <adj>199.8927796583126621</adj> <stdev>61.1296236219076476</stdev>
   <qrr>1370.270</qrr> <f>32.777</f> <std-residual>1.593</std-residual>
   <err-obs>-195.619</err-obs> <err-adj>-88.399</err-adj>
   </distance>
<distance> <from>U</from> <to>S</to>
   <obs>100.0000000000000000</obs> <adj>99.8779392105579262</adj> <stdev>65.1284223706208678</stdev>
   <qrr>5117.633</qrr> <f>55.237</f> <std-residual>0.938</std-residual>
   <err-obs>-152.647</err-obs> <err-adj>-30.586</err-adj>
   </distance>
<angle> <from>R</from> <left>Q</left> <right>U</right>
   <obs>266.6666666666665719</obs><adj>266.6516450289166187</adj> <stdev>89.6583101680659951</stdev>
   <qrr>6143.130</qrr> <f>46.759</f> <std-residual>1.054</std-residual>
   <err-obs>-209.643</err-obs> <err-adj>-59.426</err-adj>
   </angle>
<angle> <from>U</from> <left>R</left> <right>S</right>
   <obs>166.6666666666666572</obs><adj>166.6613715314625495</adj> <stdev>135.9948116106224063</stdev>
   <qrr>2982.047</qrr> <f>19.243</f> <std-residual>0.533</std-residual>
   <err-obs>-152.235</err-obs> <err-adj>-99.284</err-adj>
   </angle>
<angle> <from>S</from> <left>U</left> <right>T</right>
   <obs>266.6851851851851052</obs><adj>266.6869834396207466</adj> <stdev>108.1038746953635439</stdev>
   <qrr>5040.305</qrr> <f>35.805</f> <std-residual>0.139</std-residual>
   <err-obs>30.588</err-obs> <err-adj>12.605</err-adj>
   </angle>

</observations>

</gama-local-adjustment>
