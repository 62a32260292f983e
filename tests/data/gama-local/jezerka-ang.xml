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
   <directions>0</directions>
   <angles>34</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>55</equations>
   <unknowns>14</unknowns>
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
   <point> <id>52</id> <x>3446.1757958141015479</x> <y>1556.8095393410758334</y> </point>
   <point> <id>53</id> <X>3306.6945571720966655</X> <Y>1289.4691068915906271</Y> </point>
   <point> <id>55</id> <x>3321.3278970716964977</x> <y>1141.6781505166670740</y> </point>
   <point> <id>56</id> <x>3446.8590719624089616</x> <y>1163.9487762384596863</y> </point>
   <point> <id>57</id> <x>3674.5751006878995213</x> <y>1351.1209123008204642</y> </point>
   <point> <id>59</id> <x>3443.6887591444146892</x> <y>1037.2732425224469353</y> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>14</dim> <band>13</band>
<flt>2.1075319e+00</flt> <flt>-1.5800437e+00</flt> <flt>1.3837429e+00</flt>
<flt>-4.0498162e-01</flt> <flt>2.4374381e-01</flt> <flt>3.2084923e-01</flt>
<flt>9.5871248e-02</flt> <flt>-2.9473192e-01</flt> <flt>3.5374028e-01</flt>
<flt>-5.9641999e-01</flt> <flt>1.3097661e+00</flt> <flt>-1.5149657e+00</flt>
<flt>-4.7457018e-02</flt> <flt>-7.2110811e-01</flt> <flt>3.5793368e+00</flt>
<flt>-1.3357997e+00</flt> <flt>1.5738655e+00</flt> <flt>2.0213552e-01</flt>
<flt>2.6607864e-01</flt> <flt>5.7217624e-01</flt> <flt>9.5130022e-01</flt>
<flt>2.8024053e-01</flt> <flt>1.4704386e+00</flt> <flt>-8.1329910e-01</flt>
<flt>2.7473069e+00</flt> <flt>9.2188979e-01</flt> <flt>1.5577165e+00</flt>
<flt>2.1468412e+00</flt> <flt>-2.5380213e-01</flt> <flt>3.5273594e-01</flt>
<flt>4.6431969e-01</flt> <flt>1.3676354e-01</flt> <flt>-1.8899306e-01</flt>
<flt>3.9414791e-01</flt> <flt>-4.8364028e-01</flt> <flt>8.5248264e-01</flt>
<flt>-1.2006588e+00</flt> <flt>-1.0106441e-02</flt> <flt>-6.0799530e-01</flt>
<flt>1.4007543e+00</flt> <flt>2.3417038e-01</flt> <flt>3.0824735e-01</flt>
<flt>3.9180542e-01</flt> <flt>5.7924449e-01</flt> <flt>2.6166517e-01</flt>
<flt>8.0387888e-01</flt> <flt>-1.8058272e-01</flt> <flt>1.2263089e+00</flt>
<flt>5.1952100e-01</flt> <flt>8.4126861e-01</flt> <flt>3.7160249e-01</flt>
<flt>4.8915445e-01</flt> <flt>3.2371281e-01</flt> <flt>2.1195148e-01</flt>
<flt>3.6445340e-01</flt> <flt>2.4503068e-01</flt> <flt>2.1799318e-01</flt>
<flt>1.4711967e-01</flt> <flt>3.5626536e-01</flt> <flt>1.6431392e-01</flt>
<flt>6.4389255e-01</flt> <flt>4.2611544e-01</flt> <flt>2.7899977e-01</flt>
<flt>4.7974383e-01</flt> <flt>3.2254317e-01</flt> <flt>2.8695269e-01</flt>
<flt>1.9365920e-01</flt> <flt>4.6896560e-01</flt> <flt>2.1629264e-01</flt>
<flt>5.8781065e-01</flt> <flt>2.8711853e-01</flt> <flt>4.5130975e-01</flt>
<flt>3.8805159e-01</flt> <flt>1.8435316e-01</flt> <flt>4.6216404e-01</flt>
<flt>5.5918583e-01</flt> <flt>3.8713259e-01</flt> <flt>5.8966084e-01</flt>
<flt>1.9416139e-01</flt> <flt>6.6074846e-01</flt> <flt>-1.1391576e-01</flt>
<flt>8.6365674e-01</flt> <flt>3.7982761e-01</flt> <flt>6.4430602e-01</flt>
<flt>7.7010308e-01</flt> <flt>2.6902013e-01</flt> <flt>3.2928187e-01</flt>
<flt>1.6929516e-01</flt> <flt>7.3750914e-01</flt> <flt>8.3714392e-02</flt>
<flt>1.0389217e+00</flt> <flt>-2.7307129e-01</flt> <flt>1.2882037e+00</flt>
<flt>5.8083831e-01</flt> <flt>8.6707277e-01</flt> <flt>1.3898176e+00</flt>
<flt>-3.6497958e-01</flt> <flt>1.1644935e-01</flt> <flt>-3.5862792e-01</flt>
<flt>3.7458699e+00</flt> <flt>7.2681547e-01</flt> <flt>1.3783099e+00</flt>
<flt>1.0966568e+00</flt> <flt>3.9073003e-01</flt> <flt>1.3079633e+00</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
<ind>11</ind>
<ind>12</ind>
<ind>13</ind>
<ind>14</ind>
<ind>3</ind>
<ind>4</ind>
<ind>5</ind>
<ind>6</ind>
<ind>9</ind>
<ind>10</ind>
<ind>7</ind>
<ind>8</ind>
</original-index>

</coordinates>

<observations>

<angle> <from>51</from> <left>54</left> <right>55</right>
   <obs>6.0548999999999991</obs><adj>6.0547722443876424</adj> <stdev>0.7029734515847642</stdev>
   <qrr>195.554</qrr> <f>85.091</f> <std-residual>0.274</std-residual>
   </angle>
<angle> <from>51</from> <left>55</left> <right>56</right>
   <obs>9.8242999999999991</obs><adj>9.8245660358401121</adj> <stdev>0.9512392957627218</stdev>
   <qrr>191.860</qrr> <f>79.825</f> <std-residual>0.576</std-residual>
   </angle>
<angle> <from>51</from> <left>56</left> <right>59</right>
   <obs>8.8025000000000002</obs><adj>8.8024878573187539</adj> <stdev>0.9841764475710748</stdev>
   <qrr>191.286</qrr> <f>79.127</f> <std-residual>0.026</std-residual>
   </angle>
<angle> <from>51</from> <left>59</left> <right>57</right>
   <obs>14.8140000000000001</obs><adj>14.8138875206740313</adj> <stdev>2.9369962675079790</stdev>
   <qrr>122.397</qrr> <f>37.709</f> <std-residual>0.305</std-residual>
   </angle>
<angle> <from>51</from> <left>57</left> <right>52</right>
   <obs>309.4590999999999781</obs><adj>309.4587360414938644</adj> <stdev>2.6456218953575132</stdev>
   <qrr>137.031</qrr> <f>43.889</f> <std-residual>0.933</std-residual>
   </angle>
<angle> <from>52</from> <left>53</left> <right>55</right>
   <obs>12.0165000000000006</obs><adj>12.0159914099107219</adj> <stdev>1.2348598041078152</stdev>
   <qrr>186.282</qrr> <f>73.810</f> <std-residual>1.118</std-residual>
   </angle>
<angle> <from>52</from> <left>55</left> <right>59</right>
   <obs>18.2930999999999990</obs><adj>18.2933581933206888</adj> <stdev>1.3683821563541276</stdev>
   <qrr>183.154</qrr> <f>70.978</f> <std-residual>0.572</std-residual>
   </angle>
<angle> <from>52</from> <left>59</left> <right>56</right>
   <obs>0.4154999999999999</obs><adj>0.4154724274972380</adj> <stdev>1.1794155989921493</stdev>
   <qrr>187.486</qrr> <f>74.986</f> <std-residual>0.060</std-residual>
   </angle>
<angle> <from>52</from> <left>56</left> <right>51</right>
   <obs>90.2244999999999919</obs><adj>90.2248180656142011</adj> <stdev>3.0385383333429892</stdev>
   <qrr>116.938</qrr> <f>35.556</f> <std-residual>0.882</std-residual>
   </angle>
<angle> <from>53</from> <left>54</left> <right>55</right>
   <obs>47.6424999999999912</obs><adj>47.6421916186770673</adj> <stdev>2.5091176854591302</stdev>
   <qrr>143.361</qrr> <f>46.784</f> <std-residual>0.773</std-residual>
   </angle>
<angle> <from>53</from> <left>55</left> <right>56</right>
   <obs>47.2220999999999975</obs><adj>47.2224800382590146</adj> <stdev>2.9204053408152970</stdev>
   <qrr>123.271</qrr> <f>38.061</f> <std-residual>1.027</std-residual>
   </angle>
<angle> <from>53</from> <left>56</left> <right>52</right>
   <obs>115.8811999999999927</obs><adj>115.8804870107619678</adj> <stdev>3.1720104415787485</stdev>
   <qrr>109.481</qrr> <f>32.725</f> <std-residual>2.044</std-residual>
   </angle>
<angle> <from>54</from> <left>51</left> <right>53</right>
   <obs>17.2601999999999975</obs><adj>17.2596509356734344</adj> <stdev>1.8463845544540032</stdev>
   <qrr>169.330</qrr> <f>60.840</f> <std-residual>1.266</std-residual>
   </angle>
<angle> <from>54</from> <left>53</left> <right>59</right>
   <obs>334.8788000000000125</obs><adj>334.8795796307968544</adj> <stdev>2.2189176160982620</stdev>
   <qrr>155.705</qrr> <f>52.939</f> <std-residual>1.874</std-residual>
   </angle>
<angle> <from>54</from> <left>59</left> <right>56</right>
   <obs>25.6210999999999949</obs><adj>25.6211185270224675</adj> <stdev>1.3206637886179236</stdev>
   <qrr>184.309</qrr> <f>71.990</f> <std-residual>0.041</std-residual>
   </angle>
<angle> <from>54</from> <left>56</left> <right>55</right>
   <obs>5.1536999999999997</obs><adj>5.1532947991634792</adj> <stdev>1.8016926710499306</stdev>
   <qrr>170.797</qrr> <f>61.788</f> <std-residual>0.930</std-residual>
   </angle>
<angle> <from>54</from> <left>55</left> <right>57</right>
   <obs>6.6129000000000007</obs><adj>6.6130598761112172</adj> <stdev>1.6163662082582739</stdev>
   <qrr>176.496</qrr> <f>65.718</f> <std-residual>0.361</std-residual>
   </angle>
<angle> <from>55</from> <left>51</left> <right>52</right>
   <obs>33.9660999999999973</obs><adj>33.9660287688946525</adj> <stdev>1.6241628687219669</stdev>
   <qrr>176.268</qrr> <f>65.553</f> <std-residual>0.161</std-residual>
   </angle>
<angle> <from>55</from> <left>52</left> <right>53</right>
   <obs>24.8809000000000005</obs><adj>24.8810415410682637</adj> <stdev>2.5348513489149438</stdev>
   <qrr>142.194</qrr> <f>46.238</f> <std-residual>0.356</std-residual>
   </angle>
<angle> <from>55</from> <left>53</left> <right>54</right>
   <obs>118.0121000000000038</obs><adj>118.0118013383057303</adj> <stdev>3.0804474652146658</stdev>
   <qrr>114.631</qrr> <f>34.667</f> <std-residual>0.837</std-residual>
   </angle>
<angle> <from>55</from> <left>54</left> <right>59</right>
   <obs>130.7352999999999668</obs><adj>130.7357040645983659</adj> <stdev>3.2028653242528935</stdev>
   <qrr>107.711</qrr> <f>32.070</f> <std-residual>1.168</std-residual>
   </angle>
<angle> <from>55</from> <left>59</left> <right>56</right>
   <obs>56.1477000000000004</obs><adj>56.1475964866692792</adj> <stdev>3.0184560251718064</stdev>
   <qrr>118.033</qrr> <f>35.982</f> <std-residual>0.286</std-residual>
   </angle>
<angle> <from>55</from> <left>56</left> <right>57</right>
   <obs>22.8931999999999967</obs><adj>22.8930766784260022</adj> <stdev>2.2426237938411768</stdev>
   <qrr>154.754</qrr> <f>52.436</f> <std-residual>0.297</std-residual>
   </angle>
<angle> <from>56</from> <left>54</left> <right>59</right>
   <obs>79.2650000000000006</obs><adj>79.2656217736066679</adj> <stdev>2.6663699979396860</stdev>
   <qrr>136.039</qrr> <f>43.449</f> <std-residual>1.599</std-residual>
   </angle>
<angle> <from>56</from> <left>59</left> <right>51</right>
   <obs>158.8537999999999784</obs><adj>158.8533674131282680</adj> <stdev>2.5962117654412893</stdev>
   <qrr>139.361</qrr> <f>44.937</f> <std-residual>1.099</std-residual>
   </angle>
<angle> <from>56</from> <left>51</left> <right>52</right>
   <obs>42.8500000000000014</obs><adj>42.8502933538724378</adj> <stdev>2.4045571077548771</stdev>
   <qrr>147.983</qrr> <f>49.002</f> <std-residual>0.723</std-residual>
   </angle>
<angle> <from>56</from> <left>52</left> <right>53</right>
   <obs>53.3950999999999993</obs><adj>53.3946909585093863</adj> <stdev>2.8632093678602724</stdev>
   <qrr>126.247</qrr> <f>39.274</f> <std-residual>1.092</std-residual>
   </angle>
<angle> <from>56</from> <left>53</left> <right>55</right>
   <obs>57.6726000000000028</obs><adj>57.6726218513143891</adj> <stdev>2.8831623454101925</stdev>
   <qrr>125.216</qrr> <f>38.851</f> <std-residual>0.059</std-residual>
   </angle>
<angle> <from>57</from> <left>54</left> <right>55</right>
   <obs>3.1629999999999998</obs><adj>3.1633173535824879</adj> <stdev>0.9064895811939186</stdev>
   <qrr>192.607</qrr> <f>80.774</f> <std-residual>0.686</std-residual>
   </angle>
<angle> <from>57</from> <left>55</left> <right>51</right>
   <obs>246.8058999999999799</obs><adj>246.8056925358705200</adj> <stdev>3.4590242932873041</stdev>
   <qrr>92.359</qrr> <f>26.637</f> <std-residual>0.647</std-residual>
   </angle>
<angle> <from>59</from> <left>51</left> <right>56</right>
   <obs>32.3441999999999936</obs><adj>32.3441447295529727</adj> <stdev>2.3980517485703370</stdev>
   <qrr>148.265</qrr> <f>49.140</f> <std-residual>0.136</std-residual>
   </angle>
<angle> <from>59</from> <left>56</left> <right>52</right>
   <obs>1.2879000000000000</obs><adj>1.2881883395035163</adj> <stdev>1.8051243299943465</stdev>
   <qrr>170.685</qrr> <f>61.715</f> <std-residual>0.662</std-residual>
   </angle>
<angle> <from>59</from> <left>52</left> <right>55</right>
   <obs>55.3355000000000032</obs><adj>55.3351887506516960</adj> <stdev>2.7444533023094402</stdev>
   <qrr>132.239</qrr> <f>41.793</f> <std-residual>0.812</std-residual>
   </angle>
<angle> <from>59</from> <left>55</left> <right>54</right>
   <obs>38.4898999999999987</obs><adj>38.4898826092157051</adj> <stdev>2.5735836714359399</stdev>
   <qrr>140.414</qrr> <f>45.417</f> <std-residual>0.044</std-residual>
   </angle>
<distance> <from>51</from> <to>52</to>
   <obs>282.1399999999999864</obs> <adj>282.1416195529183142</adj> <stdev>1.2339417014327236</stdev>
   <qrr>27.925</qrr> <f>42.633</f> <std-residual>0.919</std-residual>
   <err-obs>2.414</err-obs> <err-adj>0.794</err-adj>
   </distance>
<distance> <from>51</from> <to>54</to>
   <obs>736.4969999999999573</obs> <adj>736.4970697980413661</adj> <stdev>1.0602474072028749</stdev>
   <qrr>31.510</qrr> <f>50.708</f> <std-residual>0.037</std-residual>
   <err-obs>0.092</err-obs> <err-adj>0.022</err-adj>
   </distance>
<distance> <from>51</from> <to>55</to>
   <obs>549.3089999999999691</obs> <adj>549.3079594683335927</adj> <stdev>0.9106399499465214</stdev>
   <qrr>34.163</qrr> <f>57.664</f> <std-residual>0.534</std-residual>
   <err-obs>-1.268</err-obs> <err-adj>-0.227</err-adj>
   </distance>
<distance> <from>51</from> <to>56</to>
   <obs>447.2559999999999718</obs> <adj>447.2562970183486186</adj> <stdev>0.9481444685159626</stdev>
   <qrr>33.536</qrr> <f>55.920</f> <std-residual>0.154</std-residual>
   <err-obs>0.369</err-obs> <err-adj>0.072</err-adj>
   </distance>
<distance> <from>51</from> <to>57</to>
   <obs>170.6630000000000109</obs> <adj>170.6632476515472376</adj> <stdev>1.4013621553393378</stdev>
   <qrr>23.956</qrr> <f>34.850</f> <std-residual>0.152</std-residual>
   <err-obs>0.430</err-obs> <err-adj>0.183</err-adj>
   </distance>
<distance> <from>51</from> <to>59</to>
   <obs>553.6970000000000027</obs> <adj>553.6974550134985975</adj> <stdev>0.9744041677114155</stdev>
   <qrr>33.082</qrr> <f>54.699</f> <std-residual>0.237</std-residual>
   <err-obs>0.573</err-obs> <err-adj>0.117</err-adj>
   </distance>
<distance> <from>52</from> <to>53</to>
   <obs>301.5400000000000205</obs> <adj>301.5392557452242386</adj> <stdev>1.0633071497702140</stdev>
   <qrr>31.452</qrr> <f>50.566</f> <std-residual>0.398</std-residual>
   <err-obs>-0.985</err-obs> <err-adj>-0.241</err-adj>
   </distance>
<distance> <from>52</from> <to>55</to>
   <obs>433.4990000000000236</obs> <adj>433.4986364542293131</adj> <stdev>0.9346473609314295</stdev>
   <qrr>33.764</qrr> <f>56.547</f> <std-residual>0.188</std-residual>
   <err-obs>-0.448</err-obs> <err-adj>-0.085</err-adj>
   </distance>
<distance> <from>52</from> <to>56</to>
   <obs>392.8620000000000232</obs> <adj>392.8613572901573434</adj> <stdev>0.9116452574692094</stdev>
   <qrr>34.146</qrr> <f>57.617</f> <std-residual>0.330</std-residual>
   <err-obs>-0.783</err-obs> <err-adj>-0.141</err-adj>
   </distance>
<distance> <from>52</from> <to>59</to>
   <obs>519.5399999999999636</obs> <adj>519.5422495460890104</adj> <stdev>1.0140954355875491</stdev>
   <qrr>32.371</qrr> <f>52.854</f> <std-residual>1.186</std-residual>
   <err-obs>2.892</err-obs> <err-adj>0.643</err-adj>
   </distance>
<distance> <from>53</from> <to>54</to>
   <obs>277.6030000000000086</obs> <adj>277.6049814502134154</adj> <stdev>1.0077177376078557</stdev>
   <qrr>32.487</qrr> <f>53.150</f> <std-residual>1.043</std-residual>
   <err-obs>2.539</err-obs> <err-adj>0.557</err-adj>
   </distance>
<distance> <from>53</from> <to>55</to>
   <obs>148.5149999999999864</obs> <adj>148.5136405277323206</adj> <stdev>0.8030696410922763</stdev>
   <qrr>35.821</qrr> <f>62.665</f> <std-residual>0.681</std-residual>
   <err-obs>-1.580</err-obs> <err-adj>-0.220</err-adj>
   </distance>
<distance> <from>53</from> <to>56</to>
   <obs>188.1510000000000105</obs> <adj>188.1527162004495324</adj> <stdev>0.8110017483833939</stdev>
   <qrr>35.706</qrr> <f>62.296</f> <std-residual>0.861</std-residual>
   <err-obs>2.001</err-obs> <err-adj>0.284</err-adj>
   </distance>
<distance> <from>54</from> <to>55</to>
   <obs>196.7119999999999891</obs> <adj>196.7142849208865698</adj> <stdev>0.8868725807613290</stdev>
   <qrr>34.547</qrr> <f>58.769</f> <std-residual>1.166</std-residual>
   <err-obs>2.753</err-obs> <err-adj>0.468</err-adj>
   </distance>
<distance> <from>54</from> <to>56</to>
   <obs>322.5640000000000214</obs> <adj>322.5654025156332523</adj> <stdev>0.9725640268598906</stdev>
   <qrr>33.114</qrr> <f>54.785</f> <std-residual>0.731</std-residual>
   <err-obs>1.763</err-obs> <err-adj>0.360</err-adj>
   </distance>
<distance> <from>54</from> <to>57</to>
   <obs>605.8160000000000309</obs> <adj>605.8170461740511428</adj> <stdev>1.2655446700998354</stdev>
   <qrr>27.215</qrr> <f>41.164</f> <std-residual>0.602</std-residual>
   <err-obs>1.600</err-obs> <err-adj>0.554</err-adj>
   </distance>
<distance> <from>54</from> <to>59</to>
   <obs>306.5199999999999818</obs> <adj>306.5102641554805132</adj> <stdev>1.0098750020448750</stdev>
   <qrr>32.448</qrr> <f>53.050</f> <std-residual>5.126</std-residual>
   <err-obs>-12.489</err-obs> <err-adj>-2.753</err-adj>
   </distance>
<distance> <from>55</from> <to>56</to>
   <obs>127.4899999999999949</obs> <adj>127.4913982960527505</adj> <stdev>0.6646821174307083</stdev>
   <qrr>37.649</qrr> <f>69.098</f> <std-residual>0.684</std-residual>
   <err-obs>1.546</err-obs> <err-adj>0.148</err-adj>
   </distance>
<distance> <from>55</from> <to>57</to>
   <obs>410.6709999999999923</obs> <adj>410.6700102593818542</adj> <stdev>1.2226942189926826</stdev>
   <qrr>28.174</qrr> <f>43.156</f> <std-residual>0.559</std-residual>
   <err-obs>-1.462</err-obs> <err-adj>-0.472</err-adj>
   </distance>
<distance> <from>55</from> <to>59</to>
   <obs>160.8489999999999895</obs> <adj>160.8495115953427614</adj> <stdev>0.8198646363501655</stdev>
   <qrr>35.576</qrr> <f>61.884</f> <std-residual>0.257</std-residual>
   <err-obs>0.599</err-obs> <err-adj>0.087</err-adj>
   </distance>
<distance> <from>56</from> <to>59</to>
   <obs>126.7150000000000034</obs> <adj>126.7151992682827029</adj> <stdev>0.7825348949919166</stdev>
   <qrr>36.114</qrr> <f>63.619</f> <std-residual>0.099</std-residual>
   <err-obs>0.230</err-obs> <err-adj>0.030</err-adj>
   </distance>

</observations>

</gama-local-adjustment>
