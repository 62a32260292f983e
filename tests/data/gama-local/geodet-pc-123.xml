<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Frantisek Charamza: GEODET/PC, Prirucka uzivatele, Zdiby 1990
-------------------------------------------------------------------

Program GETU01 pro vypocet souradnic bodu ze smeru a delek v rovine
priklad: str. 123 (prevzato z GEOLIB/PC, Zdiby 1989, str. 156-159)
</description>

<network-general-parameters
   gama-local-version="2.10"
   gama-local-algorithm="gso"
   gama-local-compiler="GNU C/C++ 8.3"
   axes-xy="sw"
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
   <sum-of-squares>2.9603654e+03</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>1.9236571e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>1.924</ratio>
   <lower>0.522</lower>
   <upper>1.480</upper>
   <failed/>

   <confidence-scale>2.3060041e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>201</id> <x>78594.910000</x> <y>9498.260000</y> </point>
   <point> <id>202</id> <x>75913.250000</x> <y>10367.590000</y> </point>
   <point> <id>203</id> <x>75306.800000</x> <y>9300.430000</y> </point>
   <point> <id>204</id> <x>75723.680000</x> <y>7115.090000</y> </point>
   <point> <id>205</id> <x>78907.880000</x> <y>7206.650000</y> </point>
   <point> <id>206</id> <x>76701.570000</x> <y>6633.270000</y> </point>
</fixed>

<approximate>
   <point> <id>207</id> <x>76607.859256</x> <y>8401.863746</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>207</id> <x>76607.8592538876109757</x> <y>8401.8637461951566365</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>201</id> <approx>180.040264</approx> <adj>180.040264</adj> </orientation>
   <orientation> <id>203</id> <approx>67.104976</approx> <adj>67.104976</adj> </orientation>
   <orientation> <id>204</id> <approx>1.823765</approx> <adj>1.823765</adj> </orientation>
   <orientation> <id>207</id> <approx>32.098928</approx> <adj>32.098928</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>6</dim> <band>5</band>
<flt>6.9646504e+03</flt> <flt>-1.2928735e+03</flt> <flt>4.2046241e+02</flt>
<flt>3.8840357e+02</flt> <flt>-6.5978711e+02</flt> <flt>9.4831685e+02</flt>
<flt>4.1243106e+03</flt> <flt>-3.9605851e+02</flt> <flt>3.5684178e+02</flt>
<flt>3.4672177e+02</flt> <flt>-2.0567768e+02</flt> <flt>5.4481299e+02</flt>
<flt>-1.1669033e+01</flt> <flt>-5.8190632e+01</flt> <flt>5.9677231e+01</flt>
<flt>5.6242260e+02</flt> <flt>-1.2031846e+01</flt> <flt>4.9612662e+01</flt>
<flt>4.4549542e+02</flt> <flt>-9.1548592e+01</flt> <flt>4.9939602e+02</flt>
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

<direction> <from>201</from> <to>202</to>
   <obs>0.0000000000000000</obs> <adj>0.0025654996590328</adj> <stdev>23.3412293084693587</stdev>
   <qrr>2.528</qrr> <f>39.331</f> <std-residual>0.839</std-residual>
   <err-obs>40.598</err-obs> <err-adj>14.943</err-adj>
   </direction>
<direction> <from>201</from> <to>207</to>
   <obs>52.0596000000000032</obs> <adj>52.0582073488083950</adj> <stdev>26.4399172090979206</stdev>
   <qrr>2.111</qrr> <f>31.277</f> <std-residual>0.498</std-residual>
   <err-obs>-26.390</err-obs> <err-adj>-12.464</err-adj>
   </direction>
<direction> <from>201</from> <to>205</to>
   <obs>128.6019000000000005</obs> <adj>128.6007271515325669</adj> <stdev>23.3412293084693587</stdev>
   <qrr>2.528</qrr> <f>39.331</f> <std-residual>0.383</std-residual>
   <err-obs>-18.560</err-obs> <err-adj>-6.831</err-adj>
   </direction>
<direction> <from>203</from> <to>202</to>
   <obs>0.0000000000000000</obs> <adj>399.9962704301959775</adj> <stdev>23.7154507002201562</stdev>
   <qrr>2.480</qrr> <f>38.358</f> <std-residual>1.231</std-residual>
   <err-obs>-60.151</err-obs> <err-adj>-22.856</err-adj>
   </direction>
<direction> <from>203</from> <to>204</to>
   <obs>244.8923000000000059</obs> <adj>244.8951392705299952</adj> <stdev>23.7154507002201562</stdev>
   <qrr>2.480</qrr> <f>38.358</f> <std-residual>0.937</std-residual>
   <err-obs>45.792</err-obs> <err-adj>17.400</err-adj>
   </direction>
<direction> <from>203</from> <to>207</to>
   <obs>294.4157000000000153</obs> <adj>294.4165902992740484</adj> <stdev>27.7400015710173911</stdev>
   <qrr>1.921</qrr> <f>27.898</f> <std-residual>0.334</std-residual>
   <err-obs>18.543</err-obs> <err-adj>9.640</err-adj>
   </direction>
<direction> <from>204</from> <to>205</to>
   <obs>0.0000000000000000</obs> <adj>0.0062974452564008</adj> <stdev>21.1067623713663863</stdev>
   <qrr>2.796</qrr> <f>45.139</f> <std-residual>1.958</std-residual>
   <err-obs>90.089</err-obs> <err-adj>27.114</err-adj>
   </direction>
<direction> <from>204</from> <to>207</to>
   <obs>59.8492999999999924</obs> <adj>59.8494827145005033</adj> <stdev>32.3897100823002972</stdev>
   <qrr>1.165</qrr> <f>15.812</f> <std-residual>0.088</std-residual>
   <err-obs>6.274</err-obs> <err-adj>4.447</err-adj>
   </direction>
<direction> <from>204</from> <to>203</to>
   <obs>110.1814999999999856</obs> <adj>110.1763502004610302</adj> <stdev>21.1067623713663863</stdev>
   <qrr>2.796</qrr> <f>45.139</f> <std-residual>1.601</std-residual>
   <err-obs>-73.671</err-obs> <err-adj>-22.173</err-adj>
   </direction>
<direction> <from>204</from> <to>206</to>
   <obs>369.0329999999999586</obs> <adj>369.0316696397820238</adj> <stdev>21.1067623713663863</stdev>
   <qrr>2.796</qrr> <f>45.139</f> <std-residual>0.414</std-residual>
   <err-obs>-19.032</err-obs> <err-adj>-5.728</err-adj>
   </direction>
<direction> <from>207</from> <to>201</to>
   <obs>0.0000000000000000</obs> <adj>399.9995435160384432</adj> <stdev>24.5784731772288758</stdev>
   <qrr>2.367</qrr> <f>36.115</f> <std-residual>0.154</std-residual>
   <err-obs>-7.713</err-obs> <err-adj>-3.148</err-adj>
   </direction>
<direction> <from>207</from> <to>202</to>
   <obs>89.5218999999999880</obs> <adj>89.5248239689901908</adj> <stdev>23.2260716568014587</stdev>
   <qrr>2.542</qrr> <f>39.630</f> <std-residual>0.953</std-residual>
   <err-obs>46.007</err-obs> <err-adj>16.767</err-adj>
   </direction>
<direction> <from>207</from> <to>203</to>
   <obs>129.4255999999999744</obs> <adj>129.4226385004115514</adj> <stdev>28.6875461389717579</stdev>
   <qrr>1.776</qrr> <f>25.435</f> <std-residual>1.155</std-residual>
   <err-obs>-66.700</err-obs> <err-adj>-37.085</err-adj>
   </direction>
<direction> <from>207</from> <to>205</to>
   <obs>337.3908000000000129</obs> <adj>337.3912940145597759</adj> <stdev>29.0850754561424267</stdev>
   <qrr>1.714</qrr> <f>24.402</f> <std-residual>0.196</std-residual>
   <err-obs>11.529</err-obs> <err-adj>6.589</err-adj>
   </direction>

</observations>

</gama-local-adjustment>
