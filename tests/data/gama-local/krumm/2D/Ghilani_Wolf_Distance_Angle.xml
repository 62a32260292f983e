<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Fix horizontal network

Charles D. Ghilani and Paul R. Wolf (2012): Elementary Surveying. An
Introduction to Geomatics. 13th Edition, Ch. 16.9.5, p 422 &amp; 450-456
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
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>9</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>1</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>12</distances>
   <directions>0</directions>
   <angles>14</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>1</azimuths>
</observations-summary>

<project-equations>
   <equations>27</equations>
   <unknowns>18</unknowns>
   <degrees-of-freedom>9</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>4.3806539e+00</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>6.9766706e-01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.698</ratio>
   <lower>0.548</lower>
   <upper>1.454</upper>
   <passed/>

   <confidence-scale>2.2621572e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>A</id> <x>415.273000</x> <y>929.868000</y> </point>
</fixed>

<approximate>
   <point> <id>B</id> <x>507.938038</x> <y>764.645134</y> </point>
   <point> <id>C</id> <x>618.954719</x> <y>815.349900</y> </point>
   <point> <id>D</id> <x>723.866648</x> <y>753.285499</y> </point>
   <point> <id>E</id> <x>826.133122</x> <y>856.440884</y> </point>
   <point> <id>F</id> <x>794.661095</x> <y>1021.653999</y> </point>
   <point> <id>G</id> <x>578.745523</x> <y>1103.827214</y> </point>
   <point> <id>H</id> <x>652.226280</x> <y>980.244960</y> </point>
   <point> <id>J</id> <x>600.599133</x> <y>899.269606</y> </point>
   <point> <id>K</id> <x>713.370307</x> <y>877.417877</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>B</id> <x>507.9380382464346440</x> <y>764.6451343237935134</y> </point>
   <point> <id>C</id> <x>618.9547192568005585</x> <y>815.3499001450087462</y> </point>
   <point> <id>D</id> <x>723.8666484419163680</x> <y>753.2855002668075031</y> </point>
   <point> <id>E</id> <x>826.1331221773489233</x> <y>856.4408843690921458</y> </point>
   <point> <id>F</id> <x>794.6610955804388823</x> <y>1021.6539994037420911</y> </point>
   <point> <id>G</id> <x>578.7455234558318580</x> <y>1103.8272138540914966</y> </point>
   <point> <id>H</id> <x>652.2262803425130642</x> <y>980.2449606521807937</y> </point>
   <point> <id>J</id> <x>600.5991333045219562</x> <y>899.2696061091785396</y> </point>
   <point> <id>K</id> <x>713.3703073313570258</x> <y>877.4178776516306471</y> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>18</dim> <band>17</band>
<flt>4.5948576e+00</flt> <flt>8.1926850e+00</flt> <flt>3.5979994e+00</flt>
<flt>6.3462728e+00</flt> <flt>4.0688795e+00</flt> <flt>4.3963245e+00</flt>
<flt>2.7125189e+00</flt> <flt>3.0542087e+00</flt> <flt>1.6884626e+00</flt>
<flt>2.9121281e+00</flt> <flt>1.2876768e+00</flt> <flt>2.2111101e+00</flt>
<flt>2.2664169e+00</flt> <flt>3.6998242e+00</flt> <flt>2.3155811e+00</flt>
<flt>4.9054979e+00</flt> <flt>2.7373903e+00</flt> <flt>3.5290740e+00</flt>
<flt>1.4607655e+01</flt> <flt>6.4152753e+00</flt> <flt>1.1315481e+01</flt>
<flt>7.2548598e+00</flt> <flt>7.8387002e+00</flt> <flt>4.8364532e+00</flt>
<flt>5.4456922e+00</flt> <flt>3.0105494e+00</flt> <flt>5.1923607e+00</flt>
<flt>2.2959438e+00</flt> <flt>3.9424363e+00</flt> <flt>4.0410486e+00</flt>
<flt>6.5968316e+00</flt> <flt>4.1287084e+00</flt> <flt>8.7465620e+00</flt>
<flt>4.8807992e+00</flt> <flt>6.2923822e+00</flt> <flt>2.1085309e+01</flt>
<flt>1.4306331e+00</flt> <flt>1.9194747e+01</flt> <flt>-1.3404590e+00</flt>
<flt>1.4199449e+01</flt> <flt>-5.0403721e+00</flt> <flt>7.3739588e+00</flt>
<flt>-4.2055007e+00</flt> <flt>2.8333504e+00</flt> <flt>2.7397796e-02</flt>
<flt>9.3221456e+00</flt> <flt>-3.8178880e-01</flt> <flt>1.3975404e+01</flt>
<flt>1.7756538e+00</flt> <flt>1.3541626e+01</flt> <flt>-1.5383665e+00</flt>
<flt>2.4282951e+01</flt> <flt>-3.2605144e+00</flt> <flt>2.6812816e+01</flt>
<flt>8.7519971e-02</flt> <flt>2.8009434e+01</flt> <flt>5.9581656e+00</flt>
<flt>2.4333444e+01</flt> <flt>8.2640552e+00</flt> <flt>1.1909876e+01</flt>
<flt>5.2041796e+00</flt> <flt>1.9624412e+01</flt> <flt>1.6993118e+00</flt>
<flt>1.9951714e+01</flt> <flt>1.1803043e+00</flt> <flt>2.2888966e+01</flt>
<flt>4.1260163e+01</flt> <flt>-9.8852446e+00</flt> <flt>2.4111020e+01</flt>
<flt>-2.2020505e+01</flt> <flt>6.1757292e+00</flt> <flt>-1.8284968e+01</flt>
<flt>-1.7519214e+00</flt> <flt>-4.5863324e+00</flt> <flt>8.4603164e+00</flt>
<flt>-7.5829487e+00</flt> <flt>1.3925538e+01</flt> <flt>-2.7214015e+00</flt>
<flt>1.9514967e+01</flt> <flt>-1.1358994e+01</flt> <flt>4.6964371e+01</flt>
<flt>1.3929454e-01</flt> <flt>5.3275127e+01</flt> <flt>1.4244830e+01</flt>
<flt>4.4617235e+01</flt> <flt>1.8006281e+01</flt> <flt>1.8883504e+01</flt>
<flt>9.2013445e+00</flt> <flt>3.0316136e+01</flt> <flt>3.0241738e+00</flt>
<flt>2.5130382e+01</flt> <flt>5.3024258e-01</flt> <flt>4.0074841e+01</flt>
<flt>2.7872350e+01</flt> <flt>-7.7268489e+00</flt> <flt>1.7470678e+01</flt>
<flt>-6.4594886e+00</flt> <flt>7.5681347e+00</flt> <flt>-1.8766232e+00</flt>
<flt>1.3213114e+01</flt> <flt>-2.0046929e+00</flt> <flt>1.4780613e+01</flt>
<flt>5.8745321e-01</flt> <flt>2.1721542e+01</flt> <flt>-2.2340741e+00</flt>
<flt>8.5170616e+01</flt> <flt>2.2508510e+01</flt> <flt>7.0250230e+01</flt>
<flt>2.9628806e+01</flt> <flt>2.6459786e+01</flt> <flt>1.2376006e+01</flt>
<flt>4.2015544e+01</flt> <flt>2.9736297e+00</flt> <flt>2.9360203e+01</flt>
<flt>-5.4203470e+00</flt> <flt>5.9437577e+01</flt> <flt>3.3733714e+01</flt>
<flt>2.1754718e+01</flt> <flt>2.4406036e+01</flt> <flt>3.9075005e+00</flt>
<flt>1.8739109e+01</flt> <flt>8.4778169e+00</flt> <flt>1.3923856e+01</flt>
<flt>5.5936762e+00</flt> <flt>1.5124321e+01</flt> <flt>1.3446865e+01</flt>
<flt>7.3751803e+01</flt> <flt>2.8243808e+01</flt> <flt>2.8344030e+01</flt>
<flt>1.0234894e+01</flt> <flt>3.9225689e+01</flt> <flt>2.7266805e+00</flt>
<flt>2.7066772e+01</flt> <flt>-4.3298709e+00</flt> <flt>5.0939177e+01</flt>
<flt>3.3367048e+01</flt> <flt>6.1619042e+00</flt> <flt>2.0126707e+01</flt>
<flt>1.2774039e+01</flt> <flt>1.1908962e+01</flt> <flt>7.0369053e+00</flt>
<flt>9.6952901e+00</flt> <flt>1.8588566e+01</flt> <flt>2.0330112e+01</flt>
<flt>1.8810320e+00</flt> <flt>1.9930114e+01</flt> <flt>1.5662908e+00</flt>
<flt>1.5385981e+01</flt> <flt>-1.2917376e+00</flt> <flt>2.2451110e+01</flt>
<flt>2.4299207e+01</flt> <flt>6.3400332e+00</flt> <flt>1.9548471e+01</flt>
<flt>5.5390281e+00</flt> <flt>1.7174567e+01</flt> <flt>8.0136010e+00</flt>
<flt>3.7107966e+01</flt> <flt>3.9556352e+00</flt> <flt>2.6283851e+01</flt>
<flt>-3.8837547e-01</flt> <flt>3.7474726e+01</flt> <flt>2.4727181e+01</flt>
<flt>5.5518683e-01</flt> <flt>1.8004262e+01</flt> <flt>3.0946960e+00</flt>
<flt>3.3104819e+01</flt> <flt>2.6222514e+00</flt> <flt>2.6637542e+01</flt>
<flt>3.1147156e+01</flt> <flt>1.2228016e+00</flt> <flt>5.3720443e+01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
<ind>3</ind>
<ind>4</ind>
<ind>5</ind>
<ind>6</ind>
<ind>7</ind>
<ind>8</ind>
<ind>9</ind>
<ind>10</ind>
<ind>11</ind>
<ind>12</ind>
<ind>13</ind>
<ind>14</ind>
<ind>17</ind>
<ind>18</ind>
<ind>15</ind>
<ind>16</ind>
</original-index>

</coordinates>

<observations>

<distance> <from>A</from> <to>B</to>
   <obs>189.4360000000000070</obs> <adj>189.4344336583795325</adj> <stdev>4.3820671507704052</stdev>
   <qrr>9.549</qrr> <f>10.271</f> <std-residual>0.727</std-residual>
   <err-obs>-8.038</err-obs> <err-adj>-6.472</err-adj>
   </distance>
<distance> <from>B</from> <to>C</to>
   <obs>122.0499999999999972</obs> <adj>122.0478461077524059</adj> <stdev>4.5246095184411095</stdev>
   <qrr>6.940</qrr> <f>7.352</f> <std-residual>1.172</std-residual>
   <err-obs>-15.207</err-obs> <err-adj>-13.053</err-adj>
   </distance>
<distance> <from>C</from> <to>D</to>
   <obs>121.9009999999999962</obs> <adj>121.8954577397535530</adj> <stdev>4.3515930548058508</stdev>
   <qrr>10.095</qrr> <f>10.895</f> <std-residual>2.500</std-residual>
   <err-obs>-26.900</err-obs> <err-adj>-21.358</err-adj>
   </distance>
<distance> <from>D</from> <to>E</to>
   <obs>145.2560000000000002</obs> <adj>145.2565486288649197</adj> <stdev>4.3587696218503762</stdev>
   <qrr>9.967</qrr> <f>10.748</f> <std-residual>0.249</std-residual>
   <err-obs>2.697</err-obs> <err-adj>2.149</err-adj>
   </distance>
<distance> <from>E</from> <to>F</to>
   <obs>168.1800000000000068</obs> <adj>168.1840118369433696</adj> <stdev>4.2388120661001905</stdev>
   <qrr>12.086</qrr> <f>13.204</f> <std-residual>1.654</std-residual>
   <err-obs>16.265</err-obs> <err-adj>12.253</err-adj>
   </distance>
<distance> <from>F</from> <to>G</to>
   <obs>231.0209999999999866</obs> <adj>231.0237465261947136</adj> <stdev>4.2296962988626143</stdev>
   <qrr>12.245</qrr> <f>13.391</f> <std-residual>1.125</std-residual>
   <err-obs>10.991</err-obs> <err-adj>8.244</err-adj>
   </distance>
<distance> <from>G</from> <to>A</to>
   <obs>238.7139999999999986</obs> <adj>238.7154666328744383</adj> <stdev>4.5048636159729289</stdev>
   <qrr>7.307</qrr> <f>7.757</f> <std-residual>0.778</std-residual>
   <err-obs>9.836</err-obs> <err-adj>8.369</err-adj>
   </distance>
<distance> <from>G</from> <to>H</to>
   <obs>143.7800000000000011</obs> <adj>143.7775884451421859</adj> <stdev>3.9551317194982381</stdev>
   <qrr>16.862</qrr> <f>19.013</f> <std-residual>0.842</std-residual>
   <err-obs>-7.008</err-obs> <err-adj>-4.596</err-adj>
   </distance>
<distance> <from>H</from> <to>K</to>
   <obs>119.6310000000000002</obs> <adj>119.6327757548678932</adj> <stdev>4.1457522508801707</stdev>
   <qrr>13.689</qrr> <f>15.110</f> <std-residual>0.688</std-residual>
   <err-obs>6.356</err-obs> <err-adj>4.581</err-adj>
   </distance>
<distance> <from>K</from> <to>E</to>
   <obs>114.6949999999999932</obs> <adj>114.6973698877490619</adj> <stdev>4.0172881644703269</stdev>
   <qrr>15.843</qrr> <f>17.740</f> <std-residual>0.853</std-residual>
   <err-obs>7.330</err-obs> <err-adj>4.960</err-adj>
   </distance>
<distance> <from>H</from> <to>J</to>
   <obs>96.0360000000000014</obs> <adj>96.0331731988861748</adj> <stdev>4.2156674704648118</stdev>
   <qrr>12.488</qrr> <f>13.678</f> <std-residual>1.147</std-residual>
   <err-obs>-11.092</err-obs> <err-adj>-8.265</err-adj>
   </distance>
<distance> <from>J</from> <to>C</to>
   <obs>85.9080000000000013</obs> <adj>85.9036936619386324</adj> <stdev>4.1085129190403471</stdev>
   <qrr>14.320</qrr> <f>15.872</f> <std-residual>1.631</std-residual>
   <err-obs>-14.735</err-obs> <err-adj>-10.429</err-adj>
   </distance>
<angle> <from>A</from> <left>G</left> <right>B</right>
   <obs>119.4382716049382651</obs><adj>119.4380330384505982</adj> <stdev>15.4132653930607795</stdev>
   <qrr>266.471</qrr> <f>19.573</f> <std-residual>0.209</std-residual>
   <err-obs>-6.755</err-obs> <err-adj>-4.370</err-adj>
   </angle>
<angle> <from>B</from> <left>A</left> <right>C</right>
   <obs>105.2666666666666657</obs><adj>105.2646456943890172</adj> <stdev>19.7055321883596122</stdev>
   <qrr>506.238</qrr> <f>21.783</f> <std-residual>1.287</std-residual>
   <err-obs>-52.058</err-obs> <err-adj>-31.848</err-adj>
   </angle>
<angle> <from>C</from> <left>B</left> <right>D</right>
   <obs>261.2858024691357741</obs><adj>261.2840060844102368</adj> <stdev>24.4721325613362914</stdev>
   <qrr>557.530</qrr> <f>17.044</f> <std-residual>1.090</std-residual>
   <err-obs>-57.608</err-obs> <err-adj>-39.644</err-adj>
   </angle>
<angle> <from>D</from> <left>C</left> <right>E</right>
   <obs>115.7160493827160082</obs><adj>115.7156838882539063</adj> <stdev>21.8503686617339667</stdev>
   <qrr>555.555</qrr> <f>20.099</f> <std-residual>0.222</std-residual>
   <err-obs>-10.108</err-obs> <err-adj>-6.453</err-adj>
   </angle>
<angle> <from>E</from> <left>D</left> <right>F</right>
   <obs>138.2888888888888630</obs><adj>138.2918618180731301</adj> <stdev>18.2745251844560528</stdev>
   <qrr>508.827</qrr> <f>24.225</f> <std-residual>1.889</std-residual>
   <err-obs>69.817</err-obs> <err-adj>40.088</err-adj>
   </angle>
<angle> <from>F</from> <left>E</left> <right>G</right>
   <obs>135.1320987654321186</obs><adj>135.1345496916144953</adj> <stdev>15.7091571760031439</stdev>
   <qrr>352.719</qrr> <f>23.206</f> <std-residual>1.871</std-residual>
   <err-obs>59.739</err-obs> <err-adj>35.230</err-adj>
   </angle>
<angle> <from>G</from> <left>F</left> <right>A</right>
   <obs>124.8703703703703667</obs><adj>124.8712197848085879</adj> <stdev>13.6346967362161688</stdev>
   <qrr>274.306</qrr> <f>23.711</f> <std-residual>0.735</std-residual>
   <err-obs>20.321</err-obs> <err-adj>11.827</err-adj>
   </angle>
<angle> <from>G</from> <left>F</left> <right>H</right>
   <obs>42.6993827160493780</obs><adj>42.6987475735713033</adj> <stdev>14.1463541952621252</stdev>
   <qrr>522.499</qrr> <f>33.640</f> <std-residual>0.398</std-residual>
   <err-obs>-11.349</err-obs> <err-adj>-4.998</err-adj>
   </angle>
<angle> <from>H</from> <left>G</left> <right>J</right>
   <obs>270.2839506172839492</obs><adj>270.2838827678135090</adj> <stdev>19.3659842490937599</stdev>
   <qrr>1260.041</qrr> <f>38.400</f> <std-residual>0.027</std-residual>
   <err-obs>-1.093</err-obs> <err-adj>-0.415</err-adj>
   </angle>
<angle> <from>J</from> <left>H</left> <right>C</right>
   <obs>150.1574074074073621</obs><adj>150.1576794612207379</adj> <stdev>33.9644078736013029</stdev>
   <qrr>716.402</qrr> <f>12.371</f> <std-residual>0.146</std-residual>
   <err-obs>11.721</err-obs> <err-adj>9.000</err-adj>
   </angle>
<angle> <from>H</from> <left>J</left> <right>G</right>
   <obs>129.7172839506173148</obs><adj>129.7161172321864626</adj> <stdev>19.3659842490937599</stdev>
   <qrr>1260.041</qrr> <f>38.400</f> <std-residual>0.471</std-residual>
   <err-obs>-18.802</err-obs> <err-adj>-7.135</err-adj>
   </angle>
<angle> <from>H</from> <left>J</left> <right>K</right>
   <obs>329.7154320987654046</obs><adj>329.7142491130459803</adj> <stdev>22.4552308617314758</stdev>
   <qrr>1107.397</qrr> <f>30.478</f> <std-residual>0.510</std-residual>
   <err-obs>-22.896</err-obs> <err-adj>-11.067</err-adj>
   </angle>
<angle> <from>K</from> <left>H</left> <right>E</right>
   <obs>145.8611111111111143</obs><adj>145.8612272676095643</adj> <stdev>24.8189999433337221</stdev>
   <qrr>682.440</qrr> <f>19.398</f> <std-residual>0.064</std-residual>
   <err-obs>3.316</err-obs> <err-adj>2.154</err-adj>
   </angle>
<angle> <from>E</from> <left>K</left> <right>F</right>
   <obs>76.3074074074073820</obs><adj>76.3073435863450982</adj> <stdev>17.8501857308715444</stdev>
   <qrr>786.567</qrr> <f>32.604</f> <std-residual>0.033</std-residual>
   <err-obs>-1.169</err-obs> <err-adj>-0.531</err-adj>
   </angle>
<azimuth> <from>A</from> <to>B</to>
   <obs>167.4601851851851961</obs> <adj>167.4601851851851961</adj> <stdev>0.0021532933860882</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </azimuth>

</observations>

</gama-local-adjustment>
