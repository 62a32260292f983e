<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Local 3D Network

Department of Special Geodesy
Faculty of Civil Engineering
Czech Technical University in Prague
</description>

<network-general-parameters
   gama-local-version="2.13"
   gama-local-algorithm="envelope"
   gama-local-compiler="GNU C/C++ 11.2"
   axes-xy="sw"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>7</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>2</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>12</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>12</z-angles>
   <s-dists>10</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>34</equations>
   <unknowns>23</unknowns>
   <degrees-of-freedom>15</degrees-of-freedom>
   <defect>4</defect>
   <sum-of-squares>2.0644823e+02</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>4.0000000e+00</apriori>
   <aposteriori>3.7098808e+00</aposteriori>
   <used>apriori</used>

   <probability>0.950</probability>
   <!-- no test for apriori standard deviation -->
   <ratio>1.000</ratio>
   <lower>0.000</lower>
   <upper>0.000</upper>
   <failed/>

   <confidence-scale>1.9599640e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
</fixed>

<approximate>
   <point> <id>1</id> <x>31.064803</x> <y>14.921880</y> <z>0.325239</z> </point>
   <point> <id>2</id> <x>4.402370</x> <y>15.100413</y> <z>1.133997</z> </point>
   <point> <id>3</id> <x>-6.486024</x> <y>-41.973994</y> <z>10.717146</z> </point>
   <point> <id>4</id> <x>14.924482</x> <y>-41.977241</y> <z>10.708475</z> </point>
   <point> <id>5</id> <x>16.192059</x> <y>13.298122</y> <z>-0.969850</z> </point>
   <point> <id>141</id> <X>-1.792000</X> <Y>-2.047000</Y> <Z>0.113000</Z> </point>
   <point> <id>142</id> <X>10.264000</X> <Y>-2.621000</Y> <Z>-0.086000</Z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>1</id> <x>31.0637256471691359</x> <y>14.9217612196893903</y> <z>0.3252471431971072</z> </point>
   <point> <id>2</id> <x>4.4013514624329710</x> <y>15.1002090916189502</y> <z>1.1339690132223410</z> </point>
   <point> <id>3</id> <x>-6.4870640512011040</x> <y>-41.9729265247291821</y> <z>10.7170186268746939</z> </point>
   <point> <id>4</id> <x>14.9238129413723950</x> <y>-41.9769411712908536</y> <z>10.7086191966797220</z> </point>
   <point> <id>5</id> <x>16.1938553288504750</x> <y>13.3004845000697571</y> <z>-0.9699724888528040</z> </point>
   <point> <id>141</id> <X>-1.7929146146036488</X> <Y>-2.0469564541487646</Y> <Z>0.1131461978391350</Z> </point>
   <point> <id>142</id> <X>10.2649146146036472</X> <Y>-2.6210435458512356</Y> <Z>-0.0861461978391350</Z> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>141</id> <approx>44.969867</approx> <adj>44.969872</adj> </orientation>
   <orientation> <id>142</id> <approx>77.305967</approx> <adj>77.306018</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>23</dim> <band>22</band>
<flt>3.0903021e-01</flt> <flt>1.9064037e-01</flt> <flt>3.9186729e-03</flt>
<flt>5.6659630e-03</flt> <flt>6.7657452e-02</flt> <flt>4.1785199e-03</flt>
<flt>-1.0415168e-02</flt> <flt>5.8882767e-03</flt> <flt>-2.0627628e-04</flt>
<flt>-9.3734561e-03</flt> <flt>-1.8908486e-04</flt> <flt>-1.0773635e-04</flt>
<flt>5.6533306e-02</flt> <flt>6.9795982e-02</flt> <flt>-4.4167058e-03</flt>
<flt>-1.7895491e-02</flt> <flt>8.5202485e-04</flt> <flt>3.1739628e-04</flt>
<flt>1.7895491e-02</flt> <flt>-8.5202485e-04</flt> <flt>-3.1739628e-04</flt>
<flt>1.1142986e-01</flt> <flt>-4.3301825e-01</flt> <flt>1.7422996e-01</flt>
<flt>2.8562463e-03</flt> <flt>-1.0717852e-02</flt> <flt>2.9479408e-02</flt>
<flt>1.8129340e-03</flt> <flt>2.3257047e-02</flt> <flt>-3.2116805e-03</flt>
<flt>-3.9433613e-04</flt> <flt>2.1955867e-02</flt> <flt>1.1451429e-02</flt>
<flt>-1.2593645e-03</flt> <flt>1.8437399e-02</flt> <flt>4.6679048e-02</flt>
<flt>-2.4590200e-03</flt> <flt>-7.2546519e-03</flt> <flt>3.4540230e-04</flt>
<flt>1.2289401e-04</flt> <flt>7.2546519e-03</flt> <flt>-3.4540230e-04</flt>
<flt>-1.2289401e-04</flt> <flt>5.0027421e-01</flt> <flt>2.2226535e-01</flt>
<flt>1.9073787e-02</flt> <flt>-3.2692488e-05</flt> <flt>4.5687561e-04</flt>
<flt>2.3397146e-05</flt> <flt>1.3287700e-04</flt> <flt>1.4001008e-04</flt>
<flt>-4.6669899e-05</flt> <flt>4.2042152e-05</flt> <flt>2.3077451e-04</flt>
<flt>-3.6434971e-05</flt> <flt>3.6194375e-04</flt> <flt>6.0885552e-04</flt>
<flt>1.8862567e-05</flt> <flt>-8.7176545e-05</flt> <flt>4.1505754e-06</flt>
<flt>-1.6741888e-04</flt> <flt>8.7176545e-05</flt> <flt>-4.1505754e-06</flt>
<flt>1.6741888e-04</flt> <flt>4.3915427e-03</flt> <flt>-1.6358176e-03</flt>
<flt>1.4950029e-02</flt> <flt>4.7230604e-03</flt> <flt>2.8072572e-04</flt>
<flt>-1.5079093e-02</flt> <flt>5.0157359e-03</flt> <flt>-2.4823520e-04</flt>
<flt>-1.5006516e-02</flt> <flt>-4.6768036e-03</flt> <flt>2.5659796e-04</flt>
<flt>6.4201455e-03</flt> <flt>-4.7635277e-03</flt> <flt>4.3562968e-05</flt>
<flt>-8.9019245e-04</flt> <flt>4.2383084e-05</flt> <flt>1.2211702e-05</flt>
<flt>8.9019245e-04</flt> <flt>-4.2383084e-05</flt> <flt>-1.2211702e-05</flt>
<flt>-2.2632106e-01</flt> <flt>-2.5596273e-01</flt> <flt>1.7180971e-01</flt>
<flt>1.0413724e-02</flt> <flt>-1.2214008e-02</flt> <flt>-1.6520797e-02</flt>
<flt>5.5595160e-03</flt> <flt>2.7829149e-03</flt> <flt>-1.8526116e-02</flt>
<flt>5.1819513e-03</flt> <flt>9.2427148e-02</flt> <flt>1.2176301e-01</flt>
<flt>-7.5641101e-03</flt> <flt>-3.5585148e-02</flt> <flt>1.6942498e-03</flt>
<flt>5.6173813e-04</flt> <flt>3.5585148e-02</flt> <flt>-1.6942498e-03</flt>
<flt>-5.6173813e-04</flt> <flt>2.2213395e-01</flt> <flt>-3.8169825e-01</flt>
<flt>7.3985826e-03</flt> <flt>-7.9765712e-04</flt> <flt>-1.1847040e-03</flt>
<flt>3.8622113e-04</flt> <flt>2.2821911e-04</flt> <flt>-1.3031205e-03</flt>
<flt>3.6019671e-04</flt> <flt>5.7795305e-03</flt> <flt>7.6042716e-03</flt>
<flt>-4.7721647e-04</flt> <flt>-2.2617836e-03</flt> <flt>1.0768611e-04</flt>
<flt>4.9573104e-05</flt> <flt>2.2617836e-03</flt> <flt>-1.0768611e-04</flt>
<flt>-4.9573104e-05</flt> <flt>1.3028437e-02</flt> <flt>-2.2684861e-02</flt>
<flt>8.9153911e-02</flt> <flt>8.1949275e-02</flt> <flt>-2.4106281e-02</flt>
<flt>2.7238367e-02</flt> <flt>2.0001096e-02</flt> <flt>-3.2035883e-03</flt>
<flt>-1.6450001e-02</flt> <flt>6.2791587e-03</flt> <flt>1.6814217e-04</flt>
<flt>5.5463412e-03</flt> <flt>-2.6406767e-04</flt> <flt>-1.1331964e-04</flt>
<flt>-5.5463412e-03</flt> <flt>2.6406767e-04</flt> <flt>1.1331964e-04</flt>
<flt>5.1870427e-01</flt> <flt>4.6161563e-01</flt> <flt>3.9227369e-01</flt>
<flt>-9.4975835e-02</flt> <flt>-2.1127321e-02</flt> <flt>3.1817933e-02</flt>
<flt>-8.7982102e-03</flt> <flt>-9.0516103e-03</flt> <flt>-1.7455322e-02</flt>
<flt>1.0114581e-03</flt> <flt>1.2573102e-02</flt> <flt>-5.9861982e-04</flt>
<flt>-1.4363137e-04</flt> <flt>-1.2573102e-02</flt> <flt>5.9861982e-04</flt>
<flt>1.4363137e-04</flt> <flt>3.2736345e-02</flt> <flt>-3.5979319e-01</flt>
<flt>6.1631231e-02</flt> <flt>3.3608026e-03</flt> <flt>-8.8354519e-03</flt>
<flt>2.3017414e-03</flt> <flt>3.8675843e-03</flt> <flt>4.7217122e-03</flt>
<flt>-3.1984886e-04</flt> <flt>-3.5793748e-03</flt> <flt>1.7041814e-04</flt>
<flt>7.7289910e-05</flt> <flt>3.5793748e-03</flt> <flt>-1.7041814e-04</flt>
<flt>-7.7289910e-05</flt> <flt>-3.6931052e-02</flt> <flt>5.3859371e-02</flt>
<flt>8.8190126e-02</flt> <flt>-8.1432232e-02</flt> <flt>2.3815652e-02</flt>
<flt>-5.5101517e-03</flt> <flt>1.8775858e-02</flt> <flt>-6.7605799e-04</flt>
<flt>-3.3840354e-03</flt> <flt>1.6111781e-04</flt> <flt>3.2866906e-05</flt>
<flt>3.3840354e-03</flt> <flt>-1.6111781e-04</flt> <flt>-3.2866906e-05</flt>
<flt>4.1863600e-01</flt> <flt>5.6003893e-01</flt> <flt>3.9367570e-01</flt>
<flt>-9.5697922e-02</flt> <flt>-1.5342765e-02</flt> <flt>-8.3833336e-03</flt>
<flt>8.2242459e-04</flt> <flt>1.2786786e-02</flt> <flt>-6.0879358e-04</flt>
<flt>-2.8267449e-04</flt> <flt>-1.2786786e-02</flt> <flt>6.0879358e-04</flt>
<flt>2.8267449e-04</flt> <flt>3.3248635e-01</flt> <flt>-2.7833952e-02</flt>
<flt>6.1761049e-02</flt> <flt>3.8255031e-03</flt> <flt>3.7598170e-03</flt>
<flt>-2.6248679e-04</flt> <flt>-3.4075638e-03</flt> <flt>1.6223802e-04</flt>
<flt>2.8520140e-05</flt> <flt>3.4075638e-03</flt> <flt>-1.6223802e-04</flt>
<flt>-2.8520140e-05</flt> <flt>-5.2775776e-02</flt> <flt>3.6615146e-02</flt>
<flt>1.1507504e-01</flt> <flt>1.4799999e-01</flt> <flt>-9.1609069e-03</flt>
<flt>-2.8074119e-02</flt> <flt>1.3366411e-03</flt> <flt>4.1969691e-04</flt>
<flt>2.8074119e-02</flt> <flt>-1.3366411e-03</flt> <flt>-4.1969691e-04</flt>
<flt>7.6119642e-02</flt> <flt>-4.3469260e-01</flt> <flt>2.4201648e-01</flt>
<flt>-1.3956026e-02</flt> <flt>-3.6381953e-02</flt> <flt>1.7321865e-03</flt>
<flt>5.0636365e-04</flt> <flt>3.6381953e-02</flt> <flt>-1.7321865e-03</flt>
<flt>-5.0636365e-04</flt> <flt>5.5516165e-01</flt> <flt>-1.6247355e-01</flt>
<flt>8.4292406e-03</flt> <flt>2.2804699e-03</flt> <flt>-1.0857579e-04</flt>
<flt>-2.1379809e-04</flt> <flt>-2.2804699e-03</flt> <flt>1.0857579e-04</flt>
<flt>2.1379809e-04</flt> <flt>-2.5304384e-02</flt> <flt>1.7690436e-02</flt>
<flt>1.2615108e-02</flt> <flt>-6.0061976e-04</flt> <flt>-1.9161324e-04</flt>
<flt>-1.2615108e-02</flt> <flt>6.0061976e-04</flt> <flt>1.9161324e-04</flt>
<flt>-2.1763968e-02</flt> <flt>5.9256298e-02</flt> <flt>2.8596196e-05</flt>
<flt>9.1229265e-06</flt> <flt>6.0061976e-04</flt> <flt>-2.8596196e-05</flt>
<flt>-9.1229265e-06</flt> <flt>1.0362075e-03</flt> <flt>-2.8212604e-03</flt>
<flt>5.7214702e-04</flt> <flt>1.9161324e-04</flt> <flt>-9.1229265e-06</flt>
<flt>-5.7214702e-04</flt> <flt>-2.6438937e-06</flt> <flt>-1.2585308e-03</flt>
<flt>1.2615108e-02</flt> <flt>-6.0061976e-04</flt> <flt>-1.9161324e-04</flt>
<flt>2.1763968e-02</flt> <flt>-5.9256298e-02</flt> <flt>2.8596196e-05</flt>
<flt>9.1229265e-06</flt> <flt>-1.0362075e-03</flt> <flt>2.8212604e-03</flt>
<flt>5.7214702e-04</flt> <flt>2.6438937e-06</flt> <flt>1.2585308e-03</flt>
<flt>9.6438958e+00</flt> <flt>5.3652682e+00</flt> <flt>1.1023811e+01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>14</ind>
<ind>15</ind>
<ind>21</ind>
<ind>6</ind>
<ind>7</ind>
<ind>17</ind>
<ind>8</ind>
<ind>9</ind>
<ind>18</ind>
<ind>10</ind>
<ind>11</ind>
<ind>19</ind>
<ind>4</ind>
<ind>5</ind>
<ind>22</ind>
<ind>2</ind>
<ind>3</ind>
<ind>16</ind>
<ind>12</ind>
<ind>13</ind>
<ind>20</ind>
<ind>1</ind>
<ind>23</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>141</from> <to>5</to>
   <obs>0.0000000000000000</obs> <adj>0.0000072149327541</adj> <stdev>3.9992540968178787</stdev>
   <qrr>0.000</qrr> <f>0.019</f>
   </direction>
<direction> <from>141</from> <to>2</to>
   <obs>32.9613999999999976</obs> <adj>32.9614410329991259</adj> <stdev>3.9258435075218912</stdev>
   <qrr>0.037</qrr> <f>1.854</f> <std-residual>0.535</std-residual>
   </direction>
<direction> <from>141</from> <to>3</to>
   <obs>247.5798999999999808</obs> <adj>247.5795086041406989</adj> <stdev>3.5382761216016090</stdev>
   <qrr>0.218</qrr> <f>11.543</f> <std-residual>2.098</std-residual>
   <err-obs>-17.992</err-obs> <err-adj>-14.078</err-adj>
   </direction>
<direction> <from>141</from> <to>4</to>
   <obs>280.2703999999999951</obs> <adj>280.2708735736322296</adj> <stdev>3.4394056021047308</stdev>
   <qrr>0.261</qrr> <f>14.015</f> <std-residual>2.319</std-residual>
   <err-obs>18.169</err-obs> <err-adj>13.433</err-adj>
   </direction>
<direction> <from>141</from> <to>142</to>
   <obs>352.0014000000000465</obs> <adj>352.0013949381219618</adj> <stdev>3.1054622529197000</stdev>
   <qrr>0.397</qrr> <f>22.363</f> <std-residual>0.020</std-residual>
   <err-obs>-0.127</err-obs> <err-adj>-0.077</err-adj>
   </direction>
<direction> <from>141</from> <to>1</to>
   <obs>385.3790999999999940</obs> <adj>385.3789746361732114</adj> <stdev>3.4520752020987868</stdev>
   <qrr>0.255</qrr> <f>13.698</f> <std-residual>0.620</std-residual>
   <err-obs>-4.912</err-obs> <err-adj>-3.659</err-adj>
   </direction>
<slope-distance> <from>141</from> <to>2</to>
   <obs>18.2605000000000004</obs> <adj>18.2602381606092337</adj> <stdev>0.4222842626862948</stdev>
   <qrr>0.051</qrr> <f>57.772</f> <std-residual>0.289</std-residual>
   <err-obs>-0.319</err-obs> <err-adj>-0.057</err-adj>
   </slope-distance>
<slope-distance> <from>141</from> <to>3</to>
   <obs>41.5769999999999982</obs> <adj>41.5759574206253362</adj> <stdev>0.6563298273389014</stdev>
   <qrr>0.036</qrr> <f>34.367</f> <std-residual>1.382</std-residual>
   <err-obs>-1.832</err-obs> <err-adj>-0.789</err-adj>
   </slope-distance>
<slope-distance> <from>141</from> <to>4</to>
   <obs>44.5660000000000025</obs> <adj>44.5658693133454804</adj> <stdev>0.6671305315000413</stdev>
   <qrr>0.035</qrr> <f>33.287</f> <std-residual>0.175</std-residual>
   <err-obs>-0.235</err-obs> <err-adj>-0.105</err-adj>
   </slope-distance>
<slope-distance> <from>141</from> <to>142</to>
   <obs>12.0730000000000004</obs> <adj>12.0731329446763436</adj> <stdev>0.2249155142288924</stdev>
   <qrr>0.059</qrr> <f>77.508</f> <std-residual>0.136</std-residual>
   <err-obs>0.140</err-obs> <err-adj>0.007</err-adj>
   </slope-distance>
<slope-distance> <from>141</from> <to>1</to>
   <obs>36.9804999999999993</obs> <adj>36.9802809017637202</adj> <stdev>0.6920530967290132</stdev>
   <qrr>0.033</qrr> <f>30.795</f> <std-residual>0.304</std-residual>
   <err-obs>-0.420</err-obs> <err-adj>-0.201</err-adj>
   </slope-distance>
<zenith-angle> <from>141</from> <to>5</to>
   <obs>102.9144999999999897</obs><adj>102.9142071927901014</adj> <stdev>2.4845069479197872</stdev>
   <qrr>0.614</qrr> <f>37.887</f> <std-residual>0.934</std-residual>
   <err-obs>-4.767</err-obs> <err-adj>-1.839</err-adj>
   </zenith-angle>
<zenith-angle> <from>141</from> <to>2</to>
   <obs>96.4395999999999987</obs><adj>96.4391758329161490</adj> <stdev>2.9766153256687020</stdev>
   <qrr>0.446</qrr> <f>25.585</f> <std-residual>1.587</std-residual>
   <err-obs>-9.505</err-obs> <err-adj>-5.264</err-adj>
   </zenith-angle>
<zenith-angle> <from>141</from> <to>3</to>
   <obs>83.5816999999999837</obs><adj>83.5817330174740789</adj> <stdev>2.9318471722918473</stdev>
   <qrr>0.463</qrr> <f>26.704</f> <std-residual>0.121</std-residual>
   <err-obs>0.713</err-obs> <err-adj>0.383</err-adj>
   </zenith-angle>
<zenith-angle> <from>141</from> <to>4</to>
   <obs>84.7181999999999960</obs><adj>84.7181123710488180</adj> <stdev>2.7459117734484297</stdev>
   <qrr>0.529</qrr> <f>31.352</f> <std-residual>0.301</std-residual>
   <err-obs>-1.657</err-obs> <err-adj>-0.781</err-adj>
   </zenith-angle>
<zenith-angle> <from>141</from> <to>142</to>
   <obs>101.0508999999999986</obs><adj>101.0509224743171188</adj> <stdev>2.5162390869778797</stdev>
   <qrr>0.604</qrr> <f>37.094</f> <std-residual>0.072</std-residual>
   <err-obs>0.372</err-obs> <err-adj>0.147</err-adj>
   </zenith-angle>
<zenith-angle> <from>141</from> <to>1</to>
   <obs>99.6348999999999876</obs><adj>99.6348637892859443</adj> <stdev>2.4312694353879998</stdev>
   <qrr>0.631</qrr> <f>39.218</f> <std-residual>0.114</std-residual>
   <err-obs>-0.574</err-obs> <err-adj>-0.212</err-adj>
   </zenith-angle>
<direction> <from>142</from> <to>5</to>
   <obs>0.0000000000000000</obs> <adj>0.0000001475716467</adj> <stdev>3.9999996879794089</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<direction> <from>142</from> <to>2</to>
   <obs>43.0364999999999895</obs> <adj>43.0364444124502725</adj> <stdev>3.9231354937677461</stdev>
   <qrr>0.038</qrr> <f>1.922</f> <std-residual>0.712</std-residual>
   </direction>
<direction> <from>142</from> <to>141</to>
   <obs>119.6653000000000020</obs> <adj>119.6652495158745779</adj> <stdev>3.3202124837066820</stdev>
   <qrr>0.311</qrr> <f>16.995</f> <std-residual>0.226</std-residual>
   <err-obs>-1.623</err-obs> <err-adj>-1.118</err-adj>
   </direction>
<direction> <from>142</from> <to>3</to>
   <obs>197.0721000000000060</obs> <adj>197.0725276181007359</adj> <stdev>3.4690698322550615</stdev>
   <qrr>0.248</qrr> <f>13.273</f> <std-residual>2.147</std-residual>
   <err-obs>17.253</err-obs> <err-adj>12.977</err-adj>
   </direction>
<direction> <from>142</from> <to>4</to>
   <obs>230.1956999999999596</obs> <adj>230.1952917238991745</adj> <stdev>3.5423311929327967</stdev>
   <qrr>0.216</qrr> <f>11.442</f> <std-residual>2.197</std-residual>
   <err-obs>-18.924</err-obs> <err-adj>-14.841</err-adj>
   </direction>
<direction> <from>142</from> <to>1</to>
   <obs>367.3005999999999176</obs> <adj>367.3006865821034808</adj> <stdev>3.7170806736958735</stdev>
   <qrr>0.136</qrr> <f>7.073</f> <std-residual>0.586</std-residual>
   <err-obs>6.345</err-obs> <err-adj>5.479</err-adj>
   </direction>
<slope-distance> <from>142</from> <to>2</to>
   <obs>18.7064999999999984</obs> <adj>18.7059574854098329</adj> <stdev>0.4242123239472841</stdev>
   <qrr>0.051</qrr> <f>57.579</f> <std-residual>0.599</std-residual>
   <err-obs>-0.662</err-obs> <err-adj>-0.119</err-adj>
   </slope-distance>
<slope-distance> <from>142</from> <to>141</to>
   <obs>12.0724999999999998</obs> <adj>12.0731329446763436</adj> <stdev>0.2249155142288924</stdev>
   <qrr>0.059</qrr> <f>77.508</f> <std-residual>0.650</std-residual>
   <err-obs>0.667</err-obs> <err-adj>0.034</err-adj>
   </slope-distance>
<slope-distance> <from>142</from> <to>3</to>
   <obs>44.1124999999999972</obs> <adj>44.1124455050658568</adj> <stdev>0.6643885079840200</stdev>
   <qrr>0.035</qrr> <f>33.561</f> <std-residual>0.073</std-residual>
   <err-obs>-0.098</err-obs> <err-adj>-0.043</err-adj>
   </slope-distance>
<slope-distance> <from>142</from> <to>4</to>
   <obs>41.0733000000000033</obs> <adj>41.0745537884831720</adj> <stdev>0.6559921505685310</stdev>
   <qrr>0.036</qrr> <f>34.401</f> <std-residual>1.661</std-residual>
   <err-obs>2.201</err-obs> <err-adj>0.947</err-adj>
   </slope-distance>
<slope-distance> <from>142</from> <to>1</to>
   <obs>27.2118000000000002</obs> <adj>27.2123093903389304</adj> <stdev>0.6487065695662736</stdev>
   <qrr>0.036</qrr> <f>35.129</f> <std-residual>0.669</std-residual>
   <err-obs>0.880</err-obs> <err-adj>0.370</err-adj>
   </slope-distance>
<zenith-angle> <from>142</from> <to>5</to>
   <obs>103.3085999999999842</obs><adj>103.3088105219078017</adj> <stdev>3.3045454099470275</stdev>
   <qrr>0.317</qrr> <f>17.386</f> <std-residual>0.934</std-residual>
   <err-obs>6.631</err-obs> <err-adj>4.525</err-adj>
   </zenith-angle>
<zenith-angle> <from>142</from> <to>2</to>
   <obs>95.8441999999999865</obs><adj>95.8446323925938088</adj> <stdev>2.9155782891690789</stdev>
   <qrr>0.469</qrr> <f>27.111</f> <std-residual>1.579</std-residual>
   <err-obs>9.225</err-obs> <err-adj>4.901</err-adj>
   </zenith-angle>
<zenith-angle> <from>142</from> <to>141</to>
   <obs>98.9495000000000005</obs><adj>98.9490775256828812</adj> <stdev>2.5162390869778797</stdev>
   <qrr>0.604</qrr> <f>37.094</f> <std-residual>1.359</std-residual>
   <err-obs>-6.991</err-obs> <err-adj>-2.767</err-adj>
   </zenith-angle>
<zenith-angle> <from>142</from> <to>3</to>
   <obs>84.2489999999999952</obs><adj>84.2489331310223974</adj> <stdev>2.7712500481762685</stdev>
   <qrr>0.520</qrr> <f>30.719</f> <std-residual>0.232</std-residual>
   <err-obs>-1.286</err-obs> <err-adj>-0.617</err-adj>
   </zenith-angle>
<zenith-angle> <from>142</from> <to>4</to>
   <obs>83.0700999999999965</obs><adj>83.0702132362024201</adj> <stdev>2.9634873598724130</stdev>
   <qrr>0.451</qrr> <f>25.913</f> <std-residual>0.421</std-residual>
   <err-obs>2.510</err-obs> <err-adj>1.378</err-adj>
   </zenith-angle>
<zenith-angle> <from>142</from> <to>1</to>
   <obs>99.0374999999999943</obs><adj>99.0375270905272771</adj> <stdev>3.2459325595820685</stdev>
   <qrr>0.341</qrr> <f>18.852</f> <std-residual>0.116</std-residual>
   <err-obs>0.793</err-obs> <err-adj>0.522</err-adj>
   </zenith-angle>

</observations>

</gama-local-adjustment>
