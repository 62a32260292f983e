<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Jezerka
</description>

<network-general-parameters
   gama-local-version="2.05.04"
   gama-local-algorithm="envelope"
   gama-local-compiler="GNU C/C++ 6.3"
   axes-xy="sw"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>7</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>1</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>1</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>21</distances>
   <directions>42</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>63</equations>
   <unknowns>22</unknowns>
   <degrees-of-freedom>42</degrees-of-freedom>
   <defect>1</defect>
   <sum-of-squares>4.6685086e+00</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>3.1000000e-01</apriori>
   <aposteriori>3.3339911e-01</aposteriori>
   <used>aposteriori</used>

   <probability>0.900</probability>
   <ratio>1.075</ratio>
   <lower>0.819</lower>
   <upper>1.176</upper>
   <passed/>

   <confidence-scale>1.6819524e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>54</id> <x>3138.764800</x> <y>1068.416800</y> </point>
</fixed>

<approximate>
   <point> <id>51</id> <x>3725.072542</x> <y>1514.142240</y> </point>
   <point> <id>52</id> <x>3446.175796</x> <y>1556.809542</y> </point>
   <point> <id>53</id> <X>3306.694400</X> <Y>1289.468900</Y> </point>
   <point> <id>55</id> <x>3321.327897</x> <y>1141.678152</y> </point>
   <point> <id>56</id> <x>3446.859073</x> <y>1163.948778</y> </point>
   <point> <id>57</id> <x>3674.575101</x> <y>1351.120914</y> </point>
   <point> <id>59</id> <x>3443.688759</x> <y>1037.273245</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>51</id> <x>3725.0725416878017313</x> <y>1514.1422377506976318</y> </point>
   <point> <id>52</id> <x>3446.1757958141015479</x> <y>1556.8095393410756060</y> </point>
   <point> <id>53</id> <X>3306.6945571720966655</X> <Y>1289.4691068915906271</Y> </point>
   <point> <id>55</id> <x>3321.3278970716964977</x> <y>1141.6781505166670740</y> </point>
   <point> <id>56</id> <x>3446.8590719624089616</x> <y>1163.9487762384594589</y> </point>
   <point> <id>57</id> <x>3674.5751006878995213</x> <y>1351.1209123008202369</y> </point>
   <point> <id>59</id> <x>3443.6887591444146892</x> <y>1037.2732425224469353</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>51</id> <approx>241.368958</approx> <adj>241.368958</adj> </orientation>
   <orientation> <id>52</id> <approx>269.356002</approx> <adj>269.356001</adj> </orientation>
   <orientation> <id>53</id> <approx>258.608323</approx> <adj>258.608323</adj> </orientation>
   <orientation> <id>54</id> <approx>41.368854</approx> <adj>41.368854</adj> </orientation>
   <orientation> <id>55</id> <approx>47.419859</approx> <adj>47.419859</adj> </orientation>
   <orientation> <id>56</id> <approx>219.114084</approx> <adj>219.114084</adj> </orientation>
   <orientation> <id>57</id> <approx>230.893138</approx> <adj>230.893137</adj> </orientation>
   <orientation> <id>59</id> <approx>66.046818</approx> <adj>66.046818</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>22</dim> <band>21</band>
<flt>2.1075319e+00</flt> <flt>-1.5800437e+00</flt> <flt>1.3837429e+00</flt>
<flt>-4.0498162e-01</flt> <flt>2.4374381e-01</flt> <flt>3.2084923e-01</flt>
<flt>9.5871248e-02</flt> <flt>-2.9473192e-01</flt> <flt>3.5374028e-01</flt>
<flt>-5.9641999e-01</flt> <flt>1.3097661e+00</flt> <flt>-1.5149657e+00</flt>
<flt>-4.7457018e-02</flt> <flt>-7.2110811e-01</flt> <flt>-2.6025237e+00</flt>
<flt>-2.0991746e+00</flt> <flt>-1.4493031e+00</flt> <flt>-1.3453154e+00</flt>
<flt>-1.7674392e+00</flt> <flt>-1.9329125e+00</flt> <flt>-2.5171932e+00</flt>
<flt>-1.9077815e+00</flt> <flt>3.5793368e+00</flt> <flt>-1.3357997e+00</flt>
<flt>1.5738655e+00</flt> <flt>2.0213552e-01</flt> <flt>2.6607864e-01</flt>
<flt>5.7217624e-01</flt> <flt>9.5130022e-01</flt> <flt>2.8024053e-01</flt>
<flt>1.4704386e+00</flt> <flt>-8.1329910e-01</flt> <flt>2.7473069e+00</flt>
<flt>9.2188979e-01</flt> <flt>1.5577165e+00</flt> <flt>3.8098169e+00</flt>
<flt>3.3754230e+00</flt> <flt>2.3089340e+00</flt> <flt>2.4050986e+00</flt>
<flt>2.8476455e+00</flt> <flt>3.0662922e+00</flt> <flt>3.3642904e+00</flt>
<flt>3.1548581e+00</flt> <flt>2.1468412e+00</flt> <flt>-2.5380213e-01</flt>
<flt>3.5273594e-01</flt> <flt>4.6431969e-01</flt> <flt>1.3676354e-01</flt>
<flt>-1.8899306e-01</flt> <flt>3.9414791e-01</flt> <flt>-4.8364028e-01</flt>
<flt>8.5248264e-01</flt> <flt>-1.2006588e+00</flt> <flt>-1.0106441e-02</flt>
<flt>-6.0799530e-01</flt> <flt>-1.9964389e+00</flt> <flt>-3.0138389e+00</flt>
<flt>-1.8881585e+00</flt> <flt>-1.0516589e+00</flt> <flt>-1.7096637e+00</flt>
<flt>-1.9706893e+00</flt> <flt>-1.8303183e+00</flt> <flt>-1.8716679e+00</flt>
<flt>1.4007543e+00</flt> <flt>2.3417038e-01</flt> <flt>3.0824735e-01</flt>
<flt>3.9180542e-01</flt> <flt>5.7924449e-01</flt> <flt>2.6166517e-01</flt>
<flt>8.0387888e-01</flt> <flt>-1.8058272e-01</flt> <flt>1.2263089e+00</flt>
<flt>5.1952100e-01</flt> <flt>8.4126861e-01</flt> <flt>1.1757056e+00</flt>
<flt>1.0709406e+00</flt> <flt>1.0196322e+00</flt> <flt>1.1668327e+00</flt>
<flt>1.2047886e+00</flt> <flt>1.2400721e+00</flt> <flt>1.2422844e+00</flt>
<flt>1.3099314e+00</flt> <flt>3.7160249e-01</flt> <flt>4.8915445e-01</flt>
<flt>3.2371281e-01</flt> <flt>2.1195148e-01</flt> <flt>3.6445340e-01</flt>
<flt>2.4503068e-01</flt> <flt>2.1799318e-01</flt> <flt>1.4711967e-01</flt>
<flt>3.5626536e-01</flt> <flt>1.6431392e-01</flt> <flt>2.6076944e-02</flt>
<flt>-6.6001369e-02</flt> <flt>-2.9163344e-01</flt> <flt>1.5856980e-01</flt>
<flt>1.7935621e-03</flt> <flt>-2.8483564e-02</flt> <flt>-1.3542094e-03</flt>
<flt>9.2434861e-02</flt> <flt>6.4389255e-01</flt> <flt>4.2611544e-01</flt>
<flt>2.7899977e-01</flt> <flt>4.7974383e-01</flt> <flt>3.2254317e-01</flt>
<flt>2.8695269e-01</flt> <flt>1.9365920e-01</flt> <flt>4.6896560e-01</flt>
<flt>2.1629264e-01</flt> <flt>3.4326070e-02</flt> <flt>-8.6880105e-02</flt>
<flt>-3.8388815e-01</flt> <flt>2.0873144e-01</flt> <flt>2.3609338e-03</flt>
<flt>-3.7493996e-02</flt> <flt>-1.7825972e-03</flt> <flt>1.2167551e-01</flt>
<flt>5.8781065e-01</flt> <flt>2.8711853e-01</flt> <flt>4.5130975e-01</flt>
<flt>3.8805159e-01</flt> <flt>1.8435316e-01</flt> <flt>4.6216404e-01</flt>
<flt>5.5918583e-01</flt> <flt>3.8713259e-01</flt> <flt>4.8735047e-01</flt>
<flt>4.8214272e-01</flt> <flt>3.9409045e-01</flt> <flt>3.7036989e-01</flt>
<flt>5.6072128e-01</flt> <flt>4.8097937e-01</flt> <flt>4.4274457e-01</flt>
<flt>5.5439306e-01</flt> <flt>5.8966084e-01</flt> <flt>1.9416139e-01</flt>
<flt>6.6074846e-01</flt> <flt>-1.1391576e-01</flt> <flt>8.6365674e-01</flt>
<flt>3.7982761e-01</flt> <flt>6.4430602e-01</flt> <flt>7.9305726e-01</flt>
<flt>7.6407245e-01</flt> <flt>6.0440539e-01</flt> <flt>9.3930511e-01</flt>
<flt>6.8899984e-01</flt> <flt>8.0709014e-01</flt> <flt>7.6066581e-01</flt>
<flt>8.5853335e-01</flt> <flt>7.7010308e-01</flt> <flt>2.6902013e-01</flt>
<flt>3.2928187e-01</flt> <flt>1.6929516e-01</flt> <flt>7.3750914e-01</flt>
<flt>8.3714392e-02</flt> <flt>1.9825805e-01</flt> <flt>1.7980975e-01</flt>
<flt>9.1456843e-02</flt> <flt>7.1412030e-02</flt> <flt>1.5771952e-01</flt>
<flt>2.4571081e-01</flt> <flt>3.1498587e-02</flt> <flt>3.0150749e-01</flt>
<flt>1.0389217e+00</flt> <flt>-2.7307129e-01</flt> <flt>1.2882037e+00</flt>
<flt>5.8083831e-01</flt> <flt>8.6707277e-01</flt> <flt>1.4089378e+00</flt>
<flt>1.4185880e+00</flt> <flt>1.1116873e+00</flt> <flt>1.3145337e+00</flt>
<flt>1.3512224e+00</flt> <flt>1.6298015e+00</flt> <flt>1.3479493e+00</flt>
<flt>1.4881180e+00</flt> <flt>1.3898176e+00</flt> <flt>-3.6497958e-01</flt>
<flt>1.1644935e-01</flt> <flt>-3.5862792e-01</flt> <flt>-1.2013551e+00</flt>
<flt>-1.1232313e+00</flt> <flt>-7.7935152e-01</flt> <flt>-7.0892831e-01</flt>
<flt>-9.1901367e-01</flt> <flt>-1.0423118e+00</flt> <flt>-8.3938757e-01</flt>
<flt>-1.0068014e+00</flt> <flt>3.7458699e+00</flt> <flt>7.2681547e-01</flt>
<flt>1.3783099e+00</flt> <flt>3.0517939e+00</flt> <flt>2.7778758e+00</flt>
<flt>1.9917592e+00</flt> <flt>2.2851769e+00</flt> <flt>2.6261956e+00</flt>
<flt>2.6098443e+00</flt> <flt>3.7177135e+00</flt> <flt>2.6800372e+00</flt>
<flt>1.0966568e+00</flt> <flt>3.9073003e-01</flt> <flt>9.8363661e-01</flt>
<flt>1.0096247e+00</flt> <flt>6.7640798e-01</flt> <flt>5.7450814e-01</flt>
<flt>8.7885840e-01</flt> <flt>1.1425478e+00</flt> <flt>7.4349103e-01</flt>
<flt>1.4160501e+00</flt> <flt>1.3079633e+00</flt> <flt>1.4837466e+00</flt>
<flt>1.4880245e+00</flt> <flt>1.1614031e+00</flt> <flt>1.4575241e+00</flt>
<flt>1.5238928e+00</flt> <flt>1.4199804e+00</flt> <flt>1.5049509e+00</flt>
<flt>1.7493806e+00</flt> <flt>6.9586092e+00</flt> <flt>4.2861060e+00</flt>
<flt>2.7604910e+00</flt> <flt>2.5027502e+00</flt> <flt>3.3881704e+00</flt>
<flt>3.7355280e+00</flt> <flt>4.5339443e+00</flt> <flt>3.8245951e+00</flt>
<flt>7.6732351e+00</flt> <flt>3.4238942e+00</flt> <flt>2.3539832e+00</flt>
<flt>3.5259562e+00</flt> <flt>4.0013205e+00</flt> <flt>3.7413841e+00</flt>
<flt>4.0180583e+00</flt> <flt>5.8628681e+00</flt> <flt>1.7508821e+00</flt>
<flt>2.7009673e+00</flt> <flt>3.0586144e+00</flt> <flt>2.5827651e+00</flt>
<flt>2.7586921e+00</flt> <flt>3.9816054e+00</flt> <flt>2.1597205e+00</flt>
<flt>2.3343409e+00</flt> <flt>2.5064691e+00</flt> <flt>2.4343891e+00</flt>
<flt>4.7077471e+00</flt> <flt>3.3185670e+00</flt> <flt>3.3040203e+00</flt>
<flt>3.3658410e+00</flt> <flt>5.8231910e+00</flt> <flt>3.4073835e+00</flt>
<flt>3.8143451e+00</flt> <flt>8.5091422e+00</flt> <flt>3.4607356e+00</flt>
<flt>6.7256326e+00</flt> </cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>2</ind>
<ind>3</ind>
<ind>12</ind>
<ind>13</ind>
<ind>15</ind>
<ind>16</ind>
<ind>4</ind>
<ind>5</ind>
<ind>6</ind>
<ind>7</ind>
<ind>10</ind>
<ind>11</ind>
<ind>8</ind>
<ind>9</ind>
<ind>1</ind>
<ind>14</ind>
<ind>17</ind>
<ind>18</ind>
<ind>19</ind>
<ind>20</ind>
<ind>21</ind>
<ind>22</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>51</from> <to>54</to>
   <obs>0.0121000000000000</obs> <adj>0.0121333299838581</adj> <stdev>1.5497218670780537</stdev>
   <qrr>78.394</qrr> <f>53.518</f> <std-residual>0.113</std-residual>
   <err-obs>0.425</err-obs> <err-adj>0.092</err-adj>
   </direction>
<direction> <from>51</from> <to>55</to>
   <obs>6.0669999999999993</obs> <adj>6.0669055743714937</adj> <stdev>1.5019371396036958</stdev>
   <qrr>79.706</qrr> <f>54.951</f> <std-residual>0.317</std-residual>
   <err-obs>-1.185</err-obs> <err-adj>-0.240</err-adj>
   </direction>
<direction> <from>51</from> <to>56</to>
   <obs>15.8912999999999975</obs> <adj>15.8914716102116245</adj> <stdev>1.5614382087463590</stdev>
   <qrr>78.066</qrr> <f>53.166</f> <std-residual>0.583</std-residual>
   <err-obs>2.198</err-obs> <err-adj>0.482</err-adj>
   </direction>
<direction> <from>51</from> <to>59</to>
   <obs>24.6937999999999995</obs> <adj>24.6939594675303660</adj> <stdev>1.6082867105450656</stdev>
   <qrr>76.730</qrr> <f>51.761</f> <std-residual>0.546</std-residual>
   <err-obs>2.078</err-obs> <err-adj>0.484</err-adj>
   </direction>
<direction> <from>51</from> <to>57</to>
   <obs>39.5077999999999960</obs> <adj>39.5078469882043990</adj> <stdev>2.3792542746583960</stdev>
   <qrr>49.072</qrr> <f>28.636</f> <std-residual>0.201</std-residual>
   <err-obs>0.958</err-obs> <err-adj>0.488</err-adj>
   </direction>
<direction> <from>51</from> <to>52</to>
   <obs>348.9669000000000096</obs> <adj>348.9665830296982563</adj> <stdev>2.1837958089641387</stdev>
   <qrr>57.096</qrr> <f>34.499</f> <std-residual>1.258</std-residual>
   <err-obs>-5.552</err-obs> <err-adj>-2.382</err-adj>
   </direction>
<direction> <from>52</from> <to>53</to>
   <obs>0.0297000000000000</obs> <adj>0.0298993719572575</adj> <stdev>1.9451246855634916</stdev>
   <qrr>65.962</qrr> <f>41.658</f> <std-residual>0.736</std-residual>
   <err-obs>3.023</err-obs> <err-adj>1.029</err-adj>
   </direction>
<direction> <from>52</from> <to>55</to>
   <obs>12.0461999999999989</obs> <adj>12.0458907818680068</adj> <stdev>1.6729094896881043</stdev>
   <qrr>74.822</qrr> <f>49.823</f> <std-residual>1.072</std-residual>
   <err-obs>-4.133</err-obs> <err-adj>-1.041</err-adj>
   </direction>
<direction> <from>52</from> <to>59</to>
   <obs>30.3392999999999979</obs> <adj>30.3392489751886849</adj> <stdev>1.6477339329676892</stdev>
   <qrr>75.574</qrr> <f>50.578</f> <std-residual>0.176</std-residual>
   <err-obs>-0.675</err-obs> <err-adj>-0.165</err-adj>
   </direction>
<direction> <from>52</from> <to>56</to>
   <obs>30.7547999999999959</obs> <adj>30.7547214026859024</adj> <stdev>1.7066606090503487</stdev>
   <qrr>73.796</qrr> <f>48.810</f> <std-residual>0.274</std-residual>
   <err-obs>-1.065</err-obs> <err-adj>-0.279</err-adj>
   </direction>
<direction> <from>52</from> <to>51</to>
   <obs>120.9792999999999950</obs> <adj>120.9795394683001319</adj> <stdev>2.4323209979320959</stdev>
   <qrr>46.775</qrr> <f>27.045</f> <std-residual>1.050</std-residual>
   <err-obs>5.120</err-obs> <err-adj>2.725</err-adj>
   </direction>
<direction> <from>53</from> <to>54</to>
   <obs>0.0322000000000000</obs> <adj>0.0324195141722030</adj> <stdev>2.4213360239496771</stdev>
   <qrr>47.255</qrr> <f>27.374</f> <std-residual>0.958</std-residual>
   <err-obs>4.645</err-obs> <err-adj>2.450</err-adj>
   </direction>
<direction> <from>53</from> <to>55</to>
   <obs>47.6746999999999943</obs> <adj>47.6746111328492290</adj> <stdev>2.3395347505608148</stdev>
   <qrr>50.759</qrr> <f>29.828</f> <std-residual>0.374</std-residual>
   <err-obs>-1.751</err-obs> <err-adj>-0.862</err-adj>
   </direction>
<direction> <from>53</from> <to>56</to>
   <obs>94.8967999999999989</obs> <adj>94.8970911711082863</adj> <stdev>2.3812302138055310</stdev>
   <qrr>48.988</qrr> <f>28.577</f> <std-residual>1.248</std-residual>
   <err-obs>5.944</err-obs> <err-adj>3.032</err-adj>
   </direction>
<direction> <from>53</from> <to>52</to>
   <obs>210.7779999999999632</obs> <adj>210.7775781818702399</adj> <stdev>2.5596861204409822</stdev>
   <qrr>41.055</qrr> <f>23.225</f> <std-residual>1.975</std-residual>
   <err-obs>-10.274</err-obs> <err-adj>-6.056</err-adj>
   </direction>
<direction> <from>54</from> <to>51</to>
   <obs>0.0122000000000000</obs> <adj>0.0122369571566060</adj> <stdev>1.6349971693613816</stdev>
   <qrr>75.951</qrr> <f>50.960</f> <std-residual>0.127</std-residual>
   <err-obs>0.487</err-obs> <err-adj>0.117</err-adj>
   </direction>
<direction> <from>54</from> <to>53</to>
   <obs>17.2723999999999975</obs> <adj>17.2718878928300370</adj> <stdev>1.9953960580738257</stdev>
   <qrr>64.180</qrr> <f>40.150</f> <std-residual>1.917</std-residual>
   <err-obs>-7.979</err-obs> <err-adj>-2.858</err-adj>
   </direction>
<direction> <from>54</from> <to>59</to>
   <obs>352.1512000000000171</obs> <adj>352.1514675236269341</adj> <stdev>1.9208569667539401</stdev>
   <qrr>66.806</qrr> <f>42.386</f> <std-residual>0.982</std-residual>
   <err-obs>4.004</err-obs> <err-adj>1.329</err-adj>
   </direction>
<direction> <from>54</from> <to>56</to>
   <obs>377.7722999999999729</obs> <adj>377.7725860506494087</adj> <stdev>1.5719996521453856</stdev>
   <qrr>77.768</qrr> <f>52.849</f> <std-residual>0.973</std-residual>
   <err-obs>3.678</err-obs> <err-adj>0.818</err-adj>
   </direction>
<direction> <from>54</from> <to>55</to>
   <obs>382.9259999999999309</obs> <adj>382.9258808498128701</adj> <stdev>1.8238499691228078</stdev>
   <qrr>70.074</qrr> <f>45.295</f> <std-residual>0.427</std-residual>
   <err-obs>-1.700</err-obs> <err-adj>-0.509</err-adj>
   </direction>
<direction> <from>54</from> <to>57</to>
   <obs>389.5388999999999555</obs> <adj>389.5389407259240784</adj> <stdev>1.7149876615884676</stdev>
   <qrr>73.540</qrr> <f>48.561</f> <std-residual>0.142</std-residual>
   <err-obs>0.554</err-obs> <err-adj>0.147</err-adj>
   </direction>
<direction> <from>55</from> <to>51</to>
   <obs>0.0160000000000000</obs> <adj>0.0160046403582984</adj> <stdev>1.6321952231518064</stdev>
   <qrr>76.033</qrr> <f>51.044</f> <std-residual>0.016</std-residual>
   <err-obs>0.061</err-obs> <err-adj>0.015</err-adj>
   </direction>
<direction> <from>55</from> <to>52</to>
   <obs>33.9820999999999955</obs> <adj>33.9820334092529421</adj> <stdev>1.7617104498019696</stdev>
   <qrr>72.078</qrr> <f>47.159</f> <std-residual>0.235</std-residual>
   <err-obs>-0.924</err-obs> <err-adj>-0.258</err-adj>
   </direction>
<direction> <from>55</from> <to>53</to>
   <obs>58.8629999999999924</obs> <adj>58.8630749503212414</adj> <stdev>2.3780004714280647</stdev>
   <qrr>49.126</qrr> <f>28.674</f> <std-residual>0.321</std-residual>
   <err-obs>1.526</err-obs> <err-adj>0.776</err-adj>
   </direction>
<direction> <from>55</from> <to>54</to>
   <obs>176.8751000000000033</obs> <adj>176.8748762886269219</adj> <stdev>2.4525457706299401</stdev>
   <qrr>45.887</qrr> <f>26.438</f> <std-residual>0.991</std-residual>
   <err-obs>-4.875</err-obs> <err-adj>-2.638</err-adj>
   </direction>
<direction> <from>55</from> <to>59</to>
   <obs>307.6103999999999701</obs> <adj>307.6105803532253162</adj> <stdev>2.4339233668615621</stdev>
   <qrr>46.705</qrr> <f>26.997</f> <std-residual>0.792</std-residual>
   <err-obs>3.862</err-obs> <err-adj>2.058</err-adj>
   </direction>
<direction> <from>55</from> <to>56</to>
   <obs>363.7580999999999563</obs> <adj>363.7581768398945314</adj> <stdev>2.3422749366722684</stdev>
   <qrr>50.643</qrr> <f>29.746</f> <std-residual>0.324</std-residual>
   <err-obs>1.517</err-obs> <err-adj>0.749</err-adj>
   </direction>
<direction> <from>55</from> <to>57</to>
   <obs>386.6512999999999920</obs> <adj>386.6512535183206865</adj> <stdev>1.9347787330335979</stdev>
   <qrr>66.323</qrr> <f>41.968</f> <std-residual>0.171</std-residual>
   <err-obs>-0.701</err-obs> <err-adj>-0.236</err-adj>
   </direction>
<direction> <from>56</from> <to>54</to>
   <obs>0.0276000000000000</obs> <adj>0.0273562749171541</adj> <stdev>1.8242593942893461</stdev>
   <qrr>70.061</qrr> <f>45.283</f> <std-residual>0.873</std-residual>
   <err-obs>-3.479</err-obs> <err-adj>-1.042</err-adj>
   </direction>
<direction> <from>56</from> <to>59</to>
   <obs>79.2925999999999789</obs> <adj>79.2929780485238496</adj> <stdev>2.5805481435324937</stdev>
   <qrr>40.091</qrr> <f>22.599</f> <std-residual>1.791</std-residual>
   <err-obs>9.430</err-obs> <err-adj>5.649</err-adj>
   </direction>
<direction> <from>56</from> <to>51</to>
   <obs>238.1463999999999999</obs> <adj>238.1463454616521176</adj> <stdev>2.0969522196941597</stdev>
   <qrr>60.441</qrr> <f>37.104</f> <std-residual>0.210</std-residual>
   <err-obs>-0.902</err-obs> <err-adj>-0.357</err-adj>
   </direction>
<direction> <from>56</from> <to>52</to>
   <obs>280.9963999999999942</obs> <adj>280.9966388155245340</adj> <stdev>2.0566008044868864</stdev>
   <qrr>61.949</qrr> <f>38.314</f> <std-residual>0.910</std-residual>
   <err-obs>3.855</err-obs> <err-adj>1.467</err-adj>
   </direction>
<direction> <from>56</from> <to>53</to>
   <obs>334.3915000000000077</obs> <adj>334.3913297740339772</adj> <stdev>2.2927101505884111</stdev>
   <qrr>52.710</qrr> <f>31.232</f> <std-residual>0.703</std-residual>
   <err-obs>-3.229</err-obs> <err-adj>-1.527</err-adj>
   </direction>
<direction> <from>56</from> <to>55</to>
   <obs>392.0640999999999963</obs> <adj>392.0639516253483521</adj> <stdev>2.3056835412200090</stdev>
   <qrr>52.173</qrr> <f>30.843</f> <std-residual>0.616</std-residual>
   <err-obs>-2.844</err-obs> <err-adj>-1.360</err-adj>
   </direction>
<direction> <from>57</from> <to>54</to>
   <obs>0.0148000000000000</obs> <adj>0.0146575856548253</adj> <stdev>2.1628541569457087</stdev>
   <qrr>57.915</qrr> <f>35.127</f> <std-residual>0.561</std-residual>
   <err-obs>-2.459</err-obs> <err-adj>-1.035</err-adj>
   </direction>
<direction> <from>57</from> <to>55</to>
   <obs>3.1777999999999995</obs> <adj>3.1779749392373033</adj> <stdev>2.2665825094255103</stdev>
   <qrr>53.782</qrr> <f>32.016</f> <std-residual>0.715</std-residual>
   <err-obs>3.253</err-obs> <err-adj>1.503</err-adj>
   </direction>
<direction> <from>57</from> <to>51</to>
   <obs>249.9836999999999989</obs> <adj>249.9836674751078647</adj> <stdev>2.7737066559634851</stdev>
   <qrr>30.786</qrr> <f>16.805</f> <std-residual>0.176</std-residual>
   <err-obs>-1.056</err-obs> <err-adj>-0.731</err-adj>
   </direction>
<direction> <from>59</from> <to>51</to>
   <obs>0.0161000000000000</obs> <adj>0.0160991905516887</adj> <stdev>1.9871937734313825</stdev>
   <qrr>64.474</qrr> <f>40.396</f> <std-residual>0.003</std-residual>
   <err-obs>-0.013</err-obs> <err-adj>-0.004</err-adj>
   </direction>
<direction> <from>59</from> <to>56</to>
   <obs>32.3603000000000023</obs> <adj>32.3602439201046437</adj> <stdev>2.3437721455446581</stdev>
   <qrr>50.580</qrr> <f>29.701</f> <std-residual>0.237</std-residual>
   <err-obs>-1.109</err-obs> <err-adj>-0.548</err-adj>
   </direction>
<direction> <from>59</from> <to>52</to>
   <obs>33.6481999999999957</obs> <adj>33.6484322596081853</adj> <stdev>1.8896439678837516</stdev>
   <qrr>67.876</qrr> <f>43.322</f> <std-residual>0.846</std-residual>
   <err-obs>3.422</err-obs> <err-adj>1.099</err-adj>
   </direction>
<direction> <from>59</from> <to>55</to>
   <obs>88.9836999999999989</obs> <adj>88.9836210102598812</adj> <stdev>2.1937056337281544</stdev>
   <qrr>56.706</qrr> <f>34.202</f> <std-residual>0.315</std-residual>
   <err-obs>-1.393</err-obs> <err-adj>-0.603</err-adj>
   </direction>
<direction> <from>59</from> <to>54</to>
   <obs>127.4736000000000047</obs> <adj>127.4735036194755935</adj> <stdev>2.2073587205631999</stdev>
   <qrr>56.165</qrr> <f>33.792</f> <std-residual>0.386</std-residual>
   <err-obs>-1.716</err-obs> <err-adj>-0.752</err-adj>
   </direction>
<distance> <from>51</from> <to>52</to>
   <obs>282.1399999999999864</obs> <adj>282.1416195529183142</adj> <stdev>1.2339417014384821</stdev>
   <qrr>27.925</qrr> <f>42.633</f> <std-residual>0.919</std-residual>
   <err-obs>2.414</err-obs> <err-adj>0.794</err-adj>
   </distance>
<distance> <from>51</from> <to>54</to>
   <obs>736.4969999999999573</obs> <adj>736.4970697980414798</adj> <stdev>1.0602474072078214</stdev>
   <qrr>31.510</qrr> <f>50.708</f> <std-residual>0.037</std-residual>
   <err-obs>0.092</err-obs> <err-adj>0.022</err-adj>
   </distance>
<distance> <from>51</from> <to>55</to>
   <obs>549.3089999999999691</obs> <adj>549.3079594683337064</adj> <stdev>0.9106399499507701</stdev>
   <qrr>34.163</qrr> <f>57.664</f> <std-residual>0.534</std-residual>
   <err-obs>-1.268</err-obs> <err-adj>-0.227</err-adj>
   </distance>
<distance> <from>51</from> <to>56</to>
   <obs>447.2559999999999718</obs> <adj>447.2562970183486755</adj> <stdev>0.9481444685203869</stdev>
   <qrr>33.536</qrr> <f>55.920</f> <std-residual>0.154</std-residual>
   <err-obs>0.369</err-obs> <err-adj>0.072</err-adj>
   </distance>
<distance> <from>51</from> <to>57</to>
   <obs>170.6630000000000109</obs> <adj>170.6632476515473229</adj> <stdev>1.4013621553458762</stdev>
   <qrr>23.956</qrr> <f>34.850</f> <std-residual>0.152</std-residual>
   <err-obs>0.430</err-obs> <err-adj>0.183</err-adj>
   </distance>
<distance> <from>51</from> <to>59</to>
   <obs>553.6970000000000027</obs> <adj>553.6974550134985975</adj> <stdev>0.9744041677159619</stdev>
   <qrr>33.082</qrr> <f>54.699</f> <std-residual>0.237</std-residual>
   <err-obs>0.573</err-obs> <err-adj>0.117</err-adj>
   </distance>
<distance> <from>52</from> <to>53</to>
   <obs>301.5400000000000205</obs> <adj>301.5392557452241249</adj> <stdev>1.0633071497751756</stdev>
   <qrr>31.452</qrr> <f>50.566</f> <std-residual>0.398</std-residual>
   <err-obs>-0.985</err-obs> <err-adj>-0.241</err-adj>
   </distance>
<distance> <from>52</from> <to>55</to>
   <obs>433.4990000000000236</obs> <adj>433.4986364542292563</adj> <stdev>0.9346473609357902</stdev>
   <qrr>33.764</qrr> <f>56.547</f> <std-residual>0.188</std-residual>
   <err-obs>-0.448</err-obs> <err-adj>-0.085</err-adj>
   </distance>
<distance> <from>52</from> <to>56</to>
   <obs>392.8620000000000232</obs> <adj>392.8613572901573434</adj> <stdev>0.9116452574734630</stdev>
   <qrr>34.146</qrr> <f>57.617</f> <std-residual>0.330</std-residual>
   <err-obs>-0.783</err-obs> <err-adj>-0.141</err-adj>
   </distance>
<distance> <from>52</from> <to>59</to>
   <obs>519.5399999999999636</obs> <adj>519.5422495460888968</adj> <stdev>1.0140954355922807</stdev>
   <qrr>32.371</qrr> <f>52.854</f> <std-residual>1.186</std-residual>
   <err-obs>2.892</err-obs> <err-adj>0.643</err-adj>
   </distance>
<distance> <from>53</from> <to>54</to>
   <obs>277.6030000000000086</obs> <adj>277.6049814502133586</adj> <stdev>1.0077177376125577</stdev>
   <qrr>32.487</qrr> <f>53.150</f> <std-residual>1.043</std-residual>
   <err-obs>2.539</err-obs> <err-adj>0.557</err-adj>
   </distance>
<distance> <from>53</from> <to>55</to>
   <obs>148.5149999999999864</obs> <adj>148.5136405277323490</adj> <stdev>0.8030696410960236</stdev>
   <qrr>35.821</qrr> <f>62.665</f> <std-residual>0.681</std-residual>
   <err-obs>-1.580</err-obs> <err-adj>-0.220</err-adj>
   </distance>
<distance> <from>53</from> <to>56</to>
   <obs>188.1510000000000105</obs> <adj>188.1527162004496461</adj> <stdev>0.8110017483871784</stdev>
   <qrr>35.706</qrr> <f>62.296</f> <std-residual>0.861</std-residual>
   <err-obs>2.001</err-obs> <err-adj>0.284</err-adj>
   </distance>
<distance> <from>54</from> <to>55</to>
   <obs>196.7119999999999891</obs> <adj>196.7142849208865698</adj> <stdev>0.8868725807654674</stdev>
   <qrr>34.547</qrr> <f>58.769</f> <std-residual>1.166</std-residual>
   <err-obs>2.753</err-obs> <err-adj>0.468</err-adj>
   </distance>
<distance> <from>54</from> <to>56</to>
   <obs>322.5640000000000214</obs> <adj>322.5654025156332523</adj> <stdev>0.9725640268644290</stdev>
   <qrr>33.114</qrr> <f>54.785</f> <std-residual>0.731</std-residual>
   <err-obs>1.763</err-obs> <err-adj>0.360</err-adj>
   </distance>
<distance> <from>54</from> <to>57</to>
   <obs>605.8160000000000309</obs> <adj>605.8170461740511428</adj> <stdev>1.2655446701057402</stdev>
   <qrr>27.215</qrr> <f>41.164</f> <std-residual>0.602</std-residual>
   <err-obs>1.600</err-obs> <err-adj>0.554</err-adj>
   </distance>
<distance> <from>54</from> <to>59</to>
   <obs>306.5199999999999818</obs> <adj>306.5102641554805700</adj> <stdev>1.0098750020495877</stdev>
   <qrr>32.448</qrr> <f>53.050</f> <std-residual>5.126</std-residual>
   <err-obs>-12.489</err-obs> <err-adj>-2.753</err-adj>
   </distance>
<distance> <from>55</from> <to>56</to>
   <obs>127.4899999999999949</obs> <adj>127.4913982960527647</adj> <stdev>0.6646821174338092</stdev>
   <qrr>37.649</qrr> <f>69.098</f> <std-residual>0.684</std-residual>
   <err-obs>1.546</err-obs> <err-adj>0.148</err-adj>
   </distance>
<distance> <from>55</from> <to>57</to>
   <obs>410.6709999999999923</obs> <adj>410.6700102593817974</adj> <stdev>1.2226942189983872</stdev>
   <qrr>28.174</qrr> <f>43.156</f> <std-residual>0.559</std-residual>
   <err-obs>-1.462</err-obs> <err-adj>-0.472</err-adj>
   </distance>
<distance> <from>55</from> <to>59</to>
   <obs>160.8489999999999895</obs> <adj>160.8495115953427614</adj> <stdev>0.8198646363539911</stdev>
   <qrr>35.576</qrr> <f>61.884</f> <std-residual>0.257</std-residual>
   <err-obs>0.599</err-obs> <err-adj>0.087</err-adj>
   </distance>
<distance> <from>56</from> <to>59</to>
   <obs>126.7150000000000034</obs> <adj>126.7151992682826176</adj> <stdev>0.7825348949955679</stdev>
   <qrr>36.114</qrr> <f>63.619</f> <std-residual>0.099</std-residual>
   <err-obs>0.230</err-obs> <err-adj>0.030</err-adj>
   </distance>

</observations>

</gama-local-adjustment>
