<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Fix direction network

Grossmann W (1969): Grundzüge der Ausgleichungsrechnung. 3. Extended
Edition, Springer 1969, pp. 170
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
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>6</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>14</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>14</equations>
   <unknowns>6</unknowns>
   <degrees-of-freedom>8</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>1.1841464e+04</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>2.5000000e+01</apriori>
   <aposteriori>3.8473146e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>1.539</ratio>
   <lower>0.522</lower>
   <upper>1.480</upper>
   <failed/>

   <confidence-scale>2.3060041e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>A</id> <x>9498.260000</x> <y>78594.910000</y> </point>
   <point> <id>B</id> <x>10367.590000</x> <y>75913.250000</y> </point>
   <point> <id>C</id> <x>9300.430000</x> <y>75306.800000</y> </point>
   <point> <id>D</id> <x>7115.090000</x> <y>75723.680000</y> </point>
   <point> <id>E</id> <x>7206.650000</x> <y>78907.880000</y> </point>
   <point> <id>F</id> <x>6633.270000</x> <y>76701.570000</y> </point>
</fixed>

<approximate>
   <point> <id>P</id> <x>8401.880000</x> <y>76607.850000</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>P</id> <x>8401.8637464754829125</x> <y>76607.8592534153576707</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>A</id> <approx>319.960909</approx> <adj>319.959736</adj> </orientation>
   <orientation> <id>C</id> <approx>32.893807</approx> <adj>32.895024</adj> </orientation>
   <orientation> <id>D</id> <approx>98.176466</approx> <adj>98.176235</adj> </orientation>
   <orientation> <id>P</id> <approx>67.901440</approx> <adj>67.901072</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>6</dim> <band>5</band>
<flt>4.1242900e+03</flt> <flt>1.2929208e+03</flt> <flt>-3.9605958e+02</flt>
<flt>3.5684204e+02</flt> <flt>3.4671982e+02</flt> <flt>-2.0567831e+02</flt>
<flt>6.9646461e+03</flt> <flt>-4.2046183e+02</flt> <flt>-3.8839770e+02</flt>
<flt>6.5978921e+02</flt> <flt>-9.4831691e+02</flt> <flt>5.4481299e+02</flt>
<flt>-1.1669713e+01</flt> <flt>-5.8190244e+01</flt> <flt>5.9676715e+01</flt>
<flt>5.6242292e+02</flt> <flt>-1.2031841e+01</flt> <flt>4.9612509e+01</flt>
<flt>4.4549525e+02</flt> <flt>-9.1548559e+01</flt> <flt>4.9939609e+02</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>2</ind>
<ind>3</ind>
<ind>1</ind>
<ind>4</ind>
<ind>5</ind>
<ind>6</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>A</from> <to>B</to>
   <obs>0.0000000000000000</obs> <adj>0.0025655041066304</adj> <stdev>23.3412293445311043</stdev>
   <qrr>0.632</qrr> <f>39.331</f> <std-residual>0.839</std-residual>
   <err-obs>40.598</err-obs> <err-adj>14.943</err-adj>
   </direction>
<direction> <from>A</from> <to>P</to>
   <obs>52.0596000000000032</obs> <adj>52.0582073399132241</adj> <stdev>26.4399126855906701</stdev>
   <qrr>0.528</qrr> <f>31.277</f> <std-residual>0.498</std-residual>
   <err-obs>-26.390</err-obs> <err-adj>-12.464</err-adj>
   </direction>
<direction> <from>A</from> <to>E</to>
   <obs>128.6019000000000005</obs> <adj>128.6007271559801381</adj> <stdev>23.3412293445311043</stdev>
   <qrr>0.632</qrr> <f>39.331</f> <std-residual>0.383</std-residual>
   <err-obs>-18.560</err-obs> <err-adj>-6.831</err-adj>
   </direction>
<direction> <from>C</from> <to>B</to>
   <obs>0.0000000000000000</obs> <adj>399.9962704318627971</adj> <stdev>23.7154574213458105</stdev>
   <qrr>0.620</qrr> <f>38.358</f> <std-residual>1.231</std-residual>
   <err-obs>-60.151</err-obs> <err-adj>-22.856</err-adj>
   </direction>
<direction> <from>C</from> <to>D</to>
   <obs>244.8923000000000059</obs> <adj>244.8951392721968432</adj> <stdev>23.7154574213458105</stdev>
   <qrr>0.620</qrr> <f>38.358</f> <std-residual>0.937</std-residual>
   <err-obs>45.792</err-obs> <err-adj>17.400</err-adj>
   </direction>
<direction> <from>C</from> <to>P</to>
   <obs>294.4157000000000153</obs> <adj>294.4165902959404093</adj> <stdev>27.7400201222047400</stdev>
   <qrr>0.480</qrr> <f>27.898</f> <std-residual>0.334</std-residual>
   <err-obs>18.543</err-obs> <err-adj>9.640</err-adj>
   </direction>
<direction> <from>D</from> <to>E</to>
   <obs>0.0000000000000000</obs> <adj>0.0062974387740871</adj> <stdev>21.1067582848839841</stdev>
   <qrr>0.699</qrr> <f>45.139</f> <std-residual>1.958</std-residual>
   <err-obs>90.089</err-obs> <err-adj>27.114</err-adj>
   </direction>
<direction> <from>D</from> <to>P</to>
   <obs>59.8492999999999924</obs> <adj>59.8494827339475677</adj> <stdev>32.3896785226403168</stdev>
   <qrr>0.291</qrr> <f>15.812</f> <std-residual>0.088</std-residual>
   <err-obs>6.274</err-obs> <err-adj>4.447</err-adj>
   </direction>
<direction> <from>D</from> <to>C</to>
   <obs>110.1814999999999856</obs> <adj>110.1763501939786494</adj> <stdev>21.1067582848839841</stdev>
   <qrr>0.699</qrr> <f>45.139</f> <std-residual>1.601</std-residual>
   <err-obs>-73.671</err-obs> <err-adj>-22.173</err-adj>
   </direction>
<direction> <from>D</from> <to>F</to>
   <obs>369.0329999999999586</obs> <adj>369.0316696332996571</adj> <stdev>21.1067582848839841</stdev>
   <qrr>0.699</qrr> <f>45.139</f> <std-residual>0.414</std-residual>
   <err-obs>-19.032</err-obs> <err-adj>-5.728</err-adj>
   </direction>
<direction> <from>P</from> <to>A</to>
   <obs>0.0000000000000000</obs> <adj>399.9995435103126624</adj> <stdev>24.5785228573737236</stdev>
   <qrr>0.592</qrr> <f>36.115</f> <std-residual>0.154</std-residual>
   <err-obs>-7.713</err-obs> <err-adj>-3.148</err-adj>
   </direction>
<direction> <from>P</from> <to>B</to>
   <obs>89.5218999999999880</obs> <adj>89.5248239667547523</adj> <stdev>23.2261157442400261</stdev>
   <qrr>0.636</qrr> <f>39.630</f> <std-residual>0.953</std-residual>
   <err-obs>46.007</err-obs> <err-adj>16.767</err-adj>
   </direction>
<direction> <from>P</from> <to>C</to>
   <obs>129.4255999999999744</obs> <adj>129.4226385030280539</adj> <stdev>28.6876004917628116</stdev>
   <qrr>0.444</qrr> <f>25.435</f> <std-residual>1.155</std-residual>
   <err-obs>-66.700</err-obs> <err-adj>-37.085</err-adj>
   </direction>
<direction> <from>P</from> <to>E</to>
   <obs>337.3908000000000129</obs> <adj>337.3912940199044783</adj> <stdev>29.0849894668868139</stdev>
   <qrr>0.428</qrr> <f>24.402</f> <std-residual>0.196</std-residual>
   <err-obs>11.529</err-obs> <err-adj>6.589</err-adj>
   </direction>

</observations>

</gama-local-adjustment>
