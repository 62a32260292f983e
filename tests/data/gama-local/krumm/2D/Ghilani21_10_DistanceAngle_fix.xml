<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Fix Distance-Angle network

Ghilani Charles D. (2010): Adjustment Computations. Spatial Data
Analysis. Fifth Edition, John Wiley &amp; Sons, Inc., ISBN
978-0-470-46491-5, Ex. 21.10, pp. 459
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
   <distances>6</distances>
   <directions>0</directions>
   <angles>8</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>14</equations>
   <unknowns>4</unknowns>
   <degrees-of-freedom>10</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>8.6300418e+02</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>9.2898018e+00</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>9.290</ratio>
   <lower>0.570</lower>
   <upper>1.431</upper>
   <failed/>

   <confidence-scale>2.2281388e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>A</id> <x>5600.544000</x> <y>4966.236000</y> </point>
   <point> <id>B</id> <x>6061.624000</x> <y>8043.173000</y> </point>
</fixed>

<approximate>
   <point> <id>C</id> <x>9787.823000</x> <y>8038.529000</y> </point>
   <point> <id>D</id> <x>9260.886000</x> <y>4843.911000</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>C</id> <x>9787.8249908641973889</x> <y>8038.5353528936693692</y> </point>
   <point> <id>D</id> <x>9260.8604284499542700</x> <y>4843.9341084736779521</y> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>4</dim> <band>3</band>
<flt>9.0694926e+03</flt> <flt>6.1904286e+03</flt> <flt>-7.1383169e+02</flt>
<flt>4.3431342e+03</flt> <flt>2.8150523e+04</flt> <flt>-7.2612571e+03</flt>
<flt>2.1632281e+04</flt> <flt>9.5287727e+03</flt> <flt>-6.3214139e+03</flt>
<flt>2.2851365e+04</flt> </cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
<ind>3</ind>
<ind>4</ind>
</original-index>

</coordinates>

<observations>

<distance> <from>A</from> <to>B</to>
   <obs>3111.2910000000001673</obs> <adj>3111.2917041590617373</adj> <stdev>0.0000000000000000</stdev>
   <qrr>100.000</qrr> <f>100.000</f> <std-residual>0.008</std-residual>
   <err-obs>0.704</err-obs> <err-adj>0.000</err-adj>
   </distance>
<distance> <from>B</from> <to>C</to>
   <obs>3726.2199999999997999</obs> <adj>3726.2038768762540712</adj> <stdev>95.3150178501050789</stdev>
   <qrr>38.729</qrr> <f>14.499</f> <std-residual>0.279</std-residual>
   <err-obs>-59.948</err-obs> <err-adj>-43.825</err-adj>
   </distance>
<distance> <from>C</from> <to>D</to>
   <obs>3237.7829999999999018</obs> <adj>3237.7721908736689329</adj> <stdev>84.6623204561259968</stdev>
   <qrr>16.945</qrr> <f>8.865</f> <std-residual>0.283</std-residual>
   <err-obs>-63.791</err-obs> <err-adj>-52.982</err-adj>
   </distance>
<distance> <from>D</from> <to>A</to>
   <obs>3662.3719999999998436</obs> <adj>3662.3590906077010914</adj> <stdev>95.5070457790468481</stdev>
   <qrr>38.304</qrr> <f>14.326</f> <std-residual>0.225</std-residual>
   <err-obs>-48.531</err-obs> <err-adj>-35.622</err-adj>
   </distance>
<distance> <from>A</from> <to>C</to>
   <obs>5193.4709999999995489</obs> <adj>5193.4906768211267263</adj> <stdev>99.2059434542131413</stdev>
   <qrr>141.959</qrr> <f>33.256</f> <std-residual>0.178</std-residual>
   <err-obs>35.484</err-obs> <err-adj>15.807</err-adj>
   </distance>
<distance> <from>B</from> <to>D</to>
   <obs>4524.4709999999995489</obs> <adj>4524.4052880099907270</adj> <stdev>99.3411046014627033</stdev>
   <qrr>81.648</qrr> <f>23.617</f> <std-residual>0.783</std-residual>
   <err-obs>-157.745</err-obs> <err-adj>-92.034</err-adj>
   </distance>
<angle> <from>A</from> <left>B</left> <right>C</right>
   <obs>50.2327160493827094</obs><adj>50.2325698394538591</adj> <stdev>20.2826004006119440</stdev>
   <qrr>37.243</qrr> <f>66.315</f> <std-residual>0.026</std-residual>
   <err-obs>-1.649</err-obs> <err-adj>-0.187</err-adj>
   </angle>
<angle> <from>A</from> <left>C</left> <right>D</right>
   <obs>42.4240740740740705</obs><adj>42.4244630708338661</adj> <stdev>15.9042381067648400</stdev>
   <qrr>39.079</qrr> <f>73.586</f> <std-residual>0.067</std-residual>
   <err-obs>4.182</err-obs> <err-adj>0.292</err-adj>
   </angle>
<angle> <from>B</from> <left>C</left> <right>D</right>
   <obs>49.9206790123456656</obs><adj>49.9207905539496153</adj> <stdev>16.8776617842466727</stdev>
   <qrr>38.709</qrr> <f>71.969</f> <std-residual>0.019</std-residual>
   <err-obs>1.211</err-obs> <err-adj>0.095</err-adj>
   </angle>
<angle> <from>B</from> <left>D</left> <right>A</right>
   <obs>59.4700617283950592</obs><adj>59.4692846227917684</adj> <stdev>21.1114163117177505</stdev>
   <qrr>36.845</qrr> <f>64.938</f> <std-residual>0.138</std-residual>
   <err-obs>-8.860</err-obs> <err-adj>-1.089</err-adj>
   </angle>
<angle> <from>C</from> <left>D</left> <right>A</right>
   <obs>49.2959876543209887</obs><adj>49.2942571538957637</adj> <stdev>19.1500083702526389</stdev>
   <qrr>37.760</qrr> <f>68.196</f> <std-residual>0.303</std-residual>
   <err-obs>-19.252</err-obs> <err-adj>-1.947</err-adj>
   </angle>
<angle> <from>C</from> <left>A</left> <right>B</right>
   <obs>40.3783950617283907</obs><adj>40.3773549838047217</adj> <stdev>11.3635301567644174</stdev>
   <qrr>40.513</qrr> <f>81.127</f> <std-residual>0.176</std-residual>
   <err-obs>-10.785</err-obs> <err-adj>-0.384</err-adj>
   </angle>
<angle> <from>D</from> <left>A</left> <right>B</right>
   <obs>47.8922839506172835</obs><adj>47.8736824669204282</adj> <stdev>11.0289910163021574</stdev>
   <qrr>40.600</qrr> <f>81.683</f> <std-residual>3.143</std-residual>
   <err-obs>-192.473</err-obs> <err-adj>-6.458</err-adj>
   </angle>
<angle> <from>D</from> <left>B</left> <right>C</right>
   <obs>60.4074074074074119</obs><adj>60.4075973083498781</adj> <stdev>20.8948914072741623</stdev>
   <qrr>36.951</qrr> <f>65.298</f> <std-residual>0.034</std-residual>
   <err-obs>2.159</err-obs> <err-adj>0.260</err-adj>
   </angle>

</observations>

</gama-local-adjustment>
