<?xml version="1.0" ?>

<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
test_3d_gon
</description>

<network-general-parameters
   gama-local-version="1.13a"
   gama-local-algorithm="gso"
   gama-local-compiler="GNU g++"
   epoch="0.0000000"
   axes-xy="ne"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>21</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>12</count-xyz> <count-xy>1</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>133</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>57</z-angles>
   <s-dists>59</s-dists>
   <vectors>0</vectors>
</observations-summary>

<project-equations>
   <equations>249</equations>
   <unknowns>96</unknowns>
   <degrees-of-freedom>153</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>6.3017202e+06</sum-of-squares>
   <disconnected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>2.0294756e+02</aposteriori>
   <used>apriori</used>

   <probability>0.950</probability>
   <!-- no test for apriori standard deviation -->
   <ratio>1.000</ratio>
   <lower>0.000</lower>
   <upper>0.000</upper>
   <passed/>

   <confidence-scale>1.9599640e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>504</id> <x>60752.890000</x> <y>588145.850000</y> </point>
   <point> <id>04-1053</id> <x>62405.350000</x> <y>586852.050000</y> <z>209.400000</z> </point>
   <point> <id>04-1054</id> <x>61544.550000</x> <y>585391.140000</y> <z>184.500000</z> </point>
   <point> <id>04-1057</id> <x>60225.470000</x> <y>585567.010000</y> <z>272.530000</z> </point>
   <point> <id>04-1057/1</id> <x>60221.490000</x> <y>585536.610000</y> <z>269.830000</z> </point>
   <point> <id>04-1061</id> <x>56907.540000</x> <y>586738.790000</y> <z>122.200000</z> </point>
   <point> <id>04-1062</id> <x>56496.310000</x> <y>591667.350000</y> <z>149.200000</z> </point>
   <point> <id>04-1121</id> <x>60095.040000</x> <y>583805.480000</y> <z>210.110000</z> </point>
   <point> <id>04-1123</id> <x>59455.190000</x> <y>581147.730000</y> <z>131.580000</z> </point>
   <point> <id>04-1125</id> <x>59132.070000</x> <y>586366.720000</y> <z>108.810000</z> </point>
   <point> <id>04-1137</id> <x>57618.600000</x> <y>583035.660000</y> <z>119.180000</z> </point>
   <point> <id>04-1138</id> <x>57508.330000</x> <y>584950.360000</y> <z>128.590000</z> </point>
   <point> <id>04-1223</id> <x>59591.620000</x> <y>589888.250000</y> <z>197.060000</z> </point>
</fixed>

<approximate>
   <point> <id>1001</id> <x>59094.561935</x> <y>584780.297889</y> <z>107.550965</z> </point>
   <point> <id>1002</id> <x>59765.127751</x> <y>586002.393859</y> <z>131.287520</z> </point>
   <point> <id>1003</id> <x>59967.641360</x> <y>585804.086320</y> <z>163.258028</z> </point>
   <point> <id>1004</id> <x>59368.875184</x> <y>586027.697637</y> <z>114.664187</z> </point>
   <point> <id>1005</id> <x>59528.461187</x> <y>585828.000016</y> <z>121.746820</z> </point>
   <point> <id>1006</id> <x>59511.806281</x> <y>585628.005171</y> <z>120.391010</z> </point>
   <point> <id>1007</id> <x>59493.472360</x> <y>585498.892463</y> <z>119.093328</z> </point>
   <point> <id>1008</id> <x>59472.886324</x> <y>585264.603315</y> <z>118.430859</z> </point>
   <point> <id>1009</id> <x>59521.305528</x> <y>585052.313225</y> <z>122.323837</z> </point>
   <point> <id>1010</id> <x>59515.651238</x> <y>584883.129815</y> <z>123.374275</z> </point>
   <point> <id>1011</id> <x>59331.474838</x> <y>584768.460207</y> <z>113.592645</z> </point>
   <point> <id>1012</id> <x>59575.406918</x> <y>584762.405720</y> <z>121.983276</z> </point>
   <point> <id>1013</id> <x>59532.493620</x> <y>584641.117944</y> <z>124.639800</z> </point>
   <point> <id>1014</id> <x>59512.352286</x> <y>584425.157944</y> <z>124.913395</z> </point>
   <point> <id>1015</id> <x>59321.934402</x> <y>584421.361288</y> <z>114.262943</z> </point>
   <point> <id>1016</id> <x>60158.211401</x> <y>585517.319228</y> <z>261.118389</z> </point>
   <point> <id>1017</id> <x>59689.057826</x> <y>585593.480337</y> <z>132.700388</z> </point>
   <point> <id>1018</id> <x>59854.430167</x> <y>585583.486384</y> <z>153.255658</z> </point>
   <point> <id>1019</id> <x>59856.977007</x> <y>585378.658620</y> <z>152.990568</z> </point>
   <point> <id>1020</id> <x>59615.735109</x> <y>585087.393032</y> <z>127.413853</z> </point>
   <point> <id>1021</id> <x>59956.667166</x> <y>584965.110823</y> <z>164.278970</z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>1001</id> <x>59094.5618265459415852</x> <y>584780.2982371457619593</y> <z>107.5509216430361903</z> </point>
   <point> <id>1002</id> <x>59765.1277343791152816</x> <y>586002.3938648387556896</y> <z>131.2875318169130310</z> </point>
   <point> <id>1003</id> <x>59967.6413470354891615</x> <y>585804.0863268016837537</y> <z>163.2580405102736165</z> </point>
   <point> <id>1004</id> <x>59368.8751505587424617</x> <y>586027.6976083324989304</y> <z>114.6641173627395176</z> </point>
   <point> <id>1005</id> <x>59528.4611624985700473</x> <y>585827.9999644333729520</y> <z>121.7467579915451665</z> </point>
   <point> <id>1006</id> <x>59511.8062774326317594</x> <y>585628.0051346609834582</y> <z>120.3908920487152301</z> </point>
   <point> <id>1007</id> <x>59493.4723725630028639</x> <y>585498.8924743029056117</y> <z>119.0932020964477829</z> </point>
   <point> <id>1008</id> <x>59472.8863508584545343</x> <y>585264.6033129452262074</y> <z>118.4307321829102051</z> </point>
   <point> <id>1009</id> <x>59521.3055382034872309</x> <y>585052.3132541123777628</y> <z>122.3237101882963174</z> </point>
   <point> <id>1010</id> <x>59515.6512139057449531</x> <y>584883.1298436633078381</y> <z>123.3741454240895195</z> </point>
   <point> <id>1011</id> <x>59331.4747222680525738</x> <y>584768.4605138276237994</y> <z>113.5926080205875621</z> </point>
   <point> <id>1012</id> <x>59575.4065879901900189</x> <y>584762.4065073133679107</y> <z>121.9832828256184598</z> </point>
   <point> <id>1013</id> <x>59532.4933485928413575</x> <y>584641.1187066877027974</y> <z>124.6398078854831510</z> </point>
   <point> <id>1014</id> <x>59512.3520568333624396</x> <y>584425.1586662915069610</y> <z>124.9134375781394510</z> </point>
   <point> <id>1015</id> <x>59321.9342146870694705</x> <y>584421.3619579973164946</y> <z>114.2629953768098119</z> </point>
   <point> <id>1016</id> <x>60158.2114324916037731</x> <y>585517.3192000068956986</y> <z>261.1184280544607645</z> </point>
   <point> <id>1017</id> <x>59689.0578192677567131</x> <y>585593.4802829476539046</y> <z>132.7002747192809977</z> </point>
   <point> <id>1018</id> <x>59854.4301566116482718</x> <y>585583.4862626048270613</y> <z>153.2554499430417536</z> </point>
   <point> <id>1019</id> <x>59856.9769863727269694</x> <y>585378.6585120293311775</y> <z>152.9903615814137083</z> </point>
   <point> <id>1020</id> <x>59615.7350900289820856</x> <y>585087.3929245389299467</y> <z>127.4136627205651280</z> </point>
   <point> <id>1021</id> <x>59956.6671857394539984</x> <y>584965.1108095677336678</y> <z>164.2786436371260663</z> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>1001</id> <approx>153.506296</approx> <adj>153.506295</adj> </orientation>
   <orientation> <id>04-1125</id> <approx>129.378254</approx> <adj>129.378254</adj> </orientation>
   <orientation> <id>04-1125</id> <approx>52.960862</approx> <adj>52.960862</adj> </orientation>
   <orientation> <id>1004</id> <approx>138.806216</approx> <adj>138.806215</adj> </orientation>
   <orientation> <id>1004</id> <approx>138.776720</approx> <adj>138.776719</adj> </orientation>
   <orientation> <id>1005</id> <approx>69.059543</approx> <adj>69.059544</adj> </orientation>
   <orientation> <id>1006</id> <approx>93.618568</approx> <adj>93.618571</adj> </orientation>
   <orientation> <id>1007</id> <approx>91.012936</approx> <adj>91.012939</adj> </orientation>
   <orientation> <id>1008</id> <approx>73.385335</approx> <adj>73.385336</adj> </orientation>
   <orientation> <id>1009</id> <approx>99.077144</approx> <adj>99.077138</adj> </orientation>
   <orientation> <id>1009</id> <approx>127.305635</approx> <adj>127.305630</adj> </orientation>
   <orientation> <id>1010</id> <approx>76.926239</approx> <adj>76.926207</adj> </orientation>
   <orientation> <id>1011</id> <approx>35.453070</approx> <adj>35.453038</adj> </orientation>
   <orientation> <id>1011</id> <approx>196.821073</approx> <adj>196.821079</adj> </orientation>
   <orientation> <id>1012</id> <approx>198.426712</approx> <adj>198.426756</adj> </orientation>
   <orientation> <id>1013</id> <approx>78.348448</approx> <adj>78.348464</adj> </orientation>
   <orientation> <id>1014</id> <approx>79.515635</approx> <adj>79.515646</adj> </orientation>
   <orientation> <id>1015</id> <approx>76.647232</approx> <adj>76.647241</adj> </orientation>
   <orientation> <id>1001</id> <approx>335.946092</approx> <adj>335.946096</adj> </orientation>
   <orientation> <id>04-1057/1</id> <approx>34.502134</approx> <adj>34.502134</adj> </orientation>
   <orientation> <id>04-1057/1</id> <approx>136.263910</approx> <adj>136.263910</adj> </orientation>
   <orientation> <id>1016</id> <approx>18.834527</approx> <adj>18.834526</adj> </orientation>
   <orientation> <id>04-1125</id> <approx>52.960388</approx> <adj>52.960388</adj> </orientation>
   <orientation> <id>1002</id> <approx>166.748950</approx> <adj>166.748950</adj> </orientation>
   <orientation> <id>1003</id> <approx>162.273093</approx> <adj>162.273093</adj> </orientation>
   <orientation> <id>1006</id> <approx>174.332165</approx> <adj>174.332164</adj> </orientation>
   <orientation> <id>1017</id> <approx>187.751344</approx> <adj>187.751334</adj> </orientation>
   <orientation> <id>1018</id> <approx>78.521772</approx> <adj>78.521767</adj> </orientation>
   <orientation> <id>1019</id> <approx>100.800948</approx> <adj>100.800947</adj> </orientation>
   <orientation> <id>1020</id> <approx>55.948221</approx> <adj>55.948223</adj> </orientation>
   <orientation> <id>1021</id> <approx>178.084000</approx> <adj>178.084002</adj> </orientation>
   <orientation> <id>1003</id> <approx>150.708090</approx> <adj>150.708090</adj> </orientation>
   <orientation> <id>1003</id> <approx>162.273093</approx> <adj>162.273093</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>96</dim> <band>95</band>
<flt>1.0244469e+02</flt> <flt>3.8403029e+00</flt> <flt>2.0939059e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.3408459e+01</flt> <flt>4.6868873e+00</flt> <flt>-3.0596979e-02</flt>
<flt>2.8054068e+01</flt> <flt>7.2299839e+00</flt> <flt>4.3546725e-02</flt>
<flt>4.0648992e+01</flt> <flt>6.7955414e+00</flt> <flt>4.8426410e-02</flt>
<flt>4.9096772e+01</flt> <flt>8.4802344e+00</flt> <flt>7.2072219e-02</flt>
<flt>6.7612336e+01</flt> <flt>8.4225990e+00</flt> <flt>7.4071500e-02</flt>
<flt>8.0984109e+01</flt> <flt>1.0289430e+01</flt> <flt>8.5038682e-02</flt>
<flt>8.9793768e+01</flt> <flt>1.0689045e+01</flt> <flt>8.1951697e-02</flt>
<flt>9.6565856e+01</flt> <flt>7.0112328e+00</flt> <flt>1.5189129e-01</flt>
<flt>9.4589883e+01</flt> <flt>1.1911467e+01</flt> <flt>9.8187840e-02</flt>
<flt>9.7639588e+01</flt> <flt>1.0871053e+01</flt> <flt>1.0228430e-01</flt>
<flt>1.0270797e+02</flt> <flt>1.0060110e+01</flt> <flt>1.1593131e-01</flt>
<flt>1.0408161e+02</flt> <flt>6.3078476e+00</flt> <flt>1.7281790e-01</flt>
<flt>4.1289832e-01</flt> <flt>1.7947620e-01</flt> <flt>5.6271240e-02</flt>
<flt>3.9281929e+01</flt> <flt>6.7548174e+00</flt> <flt>-1.1065576e-02</flt>
<flt>3.7889432e+01</flt> <flt>7.0809404e+00</flt> <flt>-1.3564657e-01</flt>
<flt>3.7754953e+01</flt> <flt>6.5911966e+00</flt> <flt>-1.3352933e-01</flt>
<flt>3.6476885e+01</flt> <flt>6.1070889e+00</flt> <flt>-9.1648654e-02</flt>
<flt>3.4983383e+01</flt> <flt>4.3854995e+00</flt> <flt>-5.8297494e-02</flt>
<flt>9.4936024e+00</flt> <flt>0.0000000e+00</flt> <flt>4.2107904e+00</flt>
<flt>1.2994826e+01</flt> <flt>6.1170921e+00</flt> <flt>2.5860291e+01</flt>
<flt>2.8198585e+01</flt> <flt>3.2007728e+01</flt> <flt>3.3685360e+01</flt>
<flt>2.7677384e+01</flt> <flt>2.6404474e+01</flt> <flt>2.2451072e+01</flt>
<flt>1.1742417e+01</flt> <flt>1.3754999e+01</flt> <flt>1.6663330e+01</flt>
<flt>1.2930044e+01</flt> <flt>1.3488767e+01</flt> <flt>1.0361939e+01</flt>
<flt>2.4803114e+00</flt> <flt>-8.2235660e-02</flt> <flt>-1.2335349e-01</flt>
<flt>-1.4591055e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-3.5149176e-01</flt> <flt>-6.7108410e-02</flt>
<flt>3.1080791e+00</flt> <flt>-5.7389073e-01</flt> <flt>1.1234943e+00</flt>
<flt>-4.5023286e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.1339131e+01</flt> <flt>1.6290274e-01</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.8198253e+00</flt>
<flt>4.8645507e+00</flt> <flt>8.5816849e-02</flt> <flt>1.8322930e+00</flt>
<flt>1.0096298e+01</flt> <flt>7.8540031e-02</flt> <flt>2.7078067e+00</flt>
<flt>1.5057731e+01</flt> <flt>1.1914148e-01</flt> <flt>4.0761032e+00</flt>
<flt>2.3214349e+01</flt> <flt>1.8760386e-01</flt> <flt>4.8245845e+00</flt>
<flt>3.1579198e+01</flt> <flt>1.9834475e-01</flt> <flt>4.3075817e+00</flt>
<flt>3.7094621e+01</flt> <flt>1.4612034e-01</flt> <flt>4.0795568e+00</flt>
<flt>4.2736403e+01</flt> <flt>1.2106055e-01</flt> <flt>3.6226661e+00</flt>
<flt>4.7229290e+01</flt> <flt>1.6477972e-01</flt> <flt>2.8762035e+00</flt>
<flt>4.5363454e+01</flt> <flt>1.5028652e-01</flt> <flt>3.2366253e+00</flt>
<flt>4.7037344e+01</flt> <flt>1.2184287e-01</flt> <flt>4.1045610e+00</flt>
<flt>4.8790026e+01</flt> <flt>1.2313483e-01</flt> <flt>4.0534507e+00</flt>
<flt>4.8590389e+01</flt> <flt>1.2312044e-01</flt> <flt>3.1264234e-01</flt>
<flt>1.3589752e-01</flt> <flt>4.2608001e-02</flt> <flt>2.6777464e+00</flt>
<flt>1.2656601e+01</flt> <flt>1.5539139e-01</flt> <flt>2.7596220e+00</flt>
<flt>1.1070692e+01</flt> <flt>1.8539893e-01</flt> <flt>2.9313671e+00</flt>
<flt>9.1931403e+00</flt> <flt>2.0499846e-01</flt> <flt>3.8143103e+00</flt>
<flt>6.6681184e+00</flt> <flt>3.1566802e-01</flt> <flt>3.6473401e+00</flt>
<flt>4.0072155e+00</flt> <flt>3.5893314e-01</flt> <flt>9.9354366e-01</flt>
<flt>0.0000000e+00</flt> <flt>1.3170057e+00</flt> <flt>3.9740758e+00</flt>
<flt>2.2753257e+00</flt> <flt>2.9559590e+00</flt> <flt>1.9433582e+00</flt>
<flt>2.0298810e+00</flt> <flt>1.4998752e-01</flt> <flt>3.4742820e-01</flt>
<flt>7.4644657e-01</flt> <flt>-5.1782235e+00</flt> <flt>-7.0424589e+00</flt>
<flt>-7.6158284e+00</flt> <flt>-1.9380856e+00</flt> <flt>9.2544492e-01</flt>
<flt>3.9181223e+00</flt> <flt>2.8817038e+00</flt> <flt>1.1721138e+00</flt>
<flt>-6.2267992e-02</flt> <flt>-9.3401987e-02</flt> <flt>-1.1048196e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-5.1511280e+00</flt> <flt>-7.1964617e+00</flt> <flt>-8.9386779e-01</flt>
<flt>1.6074665e+00</flt> <flt>3.7396281e-02</flt> <flt>-1.1855376e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.7090451e+01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-3.7918443e-02</flt> <flt>1.0417618e-01</flt> <flt>1.3135483e+01</flt>
<flt>1.9843996e-02</flt> <flt>6.3867084e-02</flt> <flt>2.0671833e+01</flt>
<flt>2.4075754e-02</flt> <flt>1.5784645e-01</flt> <flt>2.5312213e+01</flt>
<flt>4.1773141e-02</flt> <flt>2.4831970e-01</flt> <flt>2.7411414e+01</flt>
<flt>4.8029944e-02</flt> <flt>2.5293893e-01</flt> <flt>3.4235738e+01</flt>
<flt>6.7036421e-02</flt> <flt>1.6914159e-01</flt> <flt>3.8137904e+01</flt>
<flt>6.6279532e-02</flt> <flt>1.2495654e-01</flt> <flt>4.0495036e+01</flt>
<flt>1.4509761e-01</flt> <flt>1.7413643e-01</flt> <flt>4.3149523e+01</flt>
<flt>7.8620318e-02</flt> <flt>1.7924938e-01</flt> <flt>4.1915080e+01</flt>
<flt>8.4334432e-02</flt> <flt>1.4993033e-01</flt> <flt>4.2220819e+01</flt>
<flt>1.1035870e-01</flt> <flt>1.4742590e-01</flt> <flt>4.3087842e+01</flt>
<flt>1.9735302e-01</flt> <flt>1.3949329e-01</flt> <flt>4.3762896e+01</flt>
<flt>5.5877622e-03</flt> <flt>2.4288554e-03</flt> <flt>7.6151995e-04</flt>
<flt>-2.8394097e-02</flt> <flt>2.2628357e-01</flt> <flt>2.5040685e+01</flt>
<flt>-1.1424008e-01</flt> <flt>2.8798063e-01</flt> <flt>2.4802403e+01</flt>
<flt>-1.1024259e-01</flt> <flt>3.6929039e-01</flt> <flt>2.4459578e+01</flt>
<flt>-1.2839240e-01</flt> <flt>4.8723418e-01</flt> <flt>2.3285435e+01</flt>
<flt>-1.0130735e-01</flt> <flt>6.2231122e-01</flt> <flt>2.2206360e+01</flt>
<flt>2.1335599e-02</flt> <flt>0.0000000e+00</flt> <flt>8.7960531e-03</flt>
<flt>3.0837172e-02</flt> <flt>2.2833938e-02</flt> <flt>1.1786713e-02</flt>
<flt>1.5616649e-02</flt> <flt>3.0977953e-02</flt> <flt>1.2005289e-03</flt>
<flt>3.6342181e-03</flt> <flt>4.6317793e-03</flt> <flt>1.8873393e-03</flt>
<flt>1.2779314e-02</flt> <flt>1.0441187e-02</flt> <flt>6.3225373e-02</flt>
<flt>5.4389645e-02</flt> <flt>4.2722230e-02</flt> <flt>2.0532120e-02</flt>
<flt>9.1577702e-03</flt> <flt>-1.1128970e-03</flt> <flt>-1.6693455e-03</flt>
<flt>-1.9746107e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.8389537e-02</flt> <flt>2.0909879e-01</flt>
<flt>5.7558269e-02</flt> <flt>8.0369105e-03</flt> <flt>1.0219904e-02</flt>
<flt>1.2601195e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.3933607e+01</flt> <flt>1.3951516e+01</flt> <flt>-6.6928712e-01</flt>
<flt>1.1718696e+01</flt> <flt>1.5251214e+01</flt> <flt>-7.2412438e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>4.7880691e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>4.7880691e+00</flt> <flt>4.6920935e+00</flt>
<flt>5.4610223e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>3.7470436e+00</flt> <flt>5.4610223e+00</flt>
<flt>2.9112377e+01</flt> <flt>4.4132269e-01</flt> <flt>1.6843738e+01</flt>
<flt>2.7146069e+01</flt> <flt>5.4549019e-01</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>8.0389419e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>8.0389419e+00</flt> <flt>8.7044036e+00</flt> <flt>9.2475883e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>7.2830634e+00</flt> <flt>9.2475883e+00</flt> <flt>2.7355139e+01</flt>
<flt>-8.8994615e-01</flt> <flt>6.3011845e-01</flt> <flt>2.3554962e+01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>9.7663085e-03</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>9.7663085e-03</flt> <flt>-1.0145357e-02</flt>
<flt>6.3856328e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>3.6947521e-02</flt> <flt>6.3856328e-02</flt>
<flt>1.8020257e+01</flt> <flt>2.1043265e+01</flt> <flt>-1.0074582e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>5.8684952e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>5.8684952e+00</flt> <flt>9.5168631e+00</flt>
<flt>7.7529123e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>9.9751580e+00</flt> <flt>7.7529123e+00</flt>
<flt>3.5825684e+01</flt> <flt>7.2283259e-01</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>8.8909410e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>8.8909410e+00</flt> <flt>1.3870718e+01</flt> <flt>1.2064759e+01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.4806263e+01</flt> <flt>1.2064759e+01</flt> <flt>2.8939088e+01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.0095155e-02</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.0095155e-02</flt> <flt>-2.4433121e-02</flt>
<flt>7.4833376e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.5962728e-02</flt> <flt>7.4833376e-02</flt>
<flt>1.1932091e+01</flt> <flt>2.9378621e+00</flt> <flt>-3.6878235e-02</flt>
<flt>1.2555030e+01</flt> <flt>3.4722426e+00</flt> <flt>-3.3597083e-02</flt>
<flt>1.2468851e+01</flt> <flt>2.6368527e+00</flt> <flt>-3.4821633e-02</flt>
<flt>1.2577506e+01</flt> <flt>2.5738876e+00</flt> <flt>-3.5211343e-02</flt>
<flt>1.2797436e+01</flt> <flt>2.5450634e+00</flt> <flt>-3.5223447e-02</flt>
<flt>1.3075630e+01</flt> <flt>2.6615008e+00</flt> <flt>-3.5714666e-02</flt>
<flt>1.3346648e+01</flt> <flt>2.6525697e+00</flt> <flt>-3.5715230e-02</flt>
<flt>1.3527905e+01</flt> <flt>2.2370413e+00</flt> <flt>-3.6798021e-02</flt>
<flt>1.3567175e+01</flt> <flt>2.8652857e+00</flt> <flt>-3.5505259e-02</flt>
<flt>1.3819691e+01</flt> <flt>2.7516645e+00</flt> <flt>-3.5107096e-02</flt>
<flt>1.4281887e+01</flt> <flt>2.7134827e+00</flt> <flt>-3.5102338e-02</flt>
<flt>1.4183768e+01</flt> <flt>2.2136663e+00</flt> <flt>-3.8964531e-02</flt>
<flt>1.3743306e-01</flt> <flt>5.9738590e-02</flt> <flt>1.8729863e-02</flt>
<flt>1.2051932e+01</flt> <flt>2.5334532e+00</flt> <flt>-5.0968861e-02</flt>
<flt>1.1631581e+01</flt> <flt>2.5725220e+00</flt> <flt>-8.7225012e-02</flt>
<flt>1.1597160e+01</flt> <flt>2.3523054e+00</flt> <flt>-8.5106991e-02</flt>
<flt>1.1241791e+01</flt> <flt>2.1092236e+00</flt> <flt>-6.5670096e-02</flt>
<flt>1.0781054e+01</flt> <flt>1.4844905e+00</flt> <flt>-5.1581872e-02</flt>
<flt>1.2589750e+00</flt> <flt>0.0000000e+00</flt> <flt>3.5297701e+00</flt>
<flt>6.6300504e+00</flt> <flt>5.0221808e+00</flt> <flt>1.4307848e+00</flt>
<flt>7.2039723e-01</flt> <flt>9.6352340e-01</flt> <flt>1.2071550e+00</flt>
<flt>1.2014553e+00</flt> <flt>1.0087049e+00</flt> <flt>1.4803949e+00</flt>
<flt>1.1970180e+00</flt> <flt>1.5267821e+00</flt> <flt>1.6240734e+00</flt>
<flt>1.2908467e+00</flt> <flt>1.7510100e+00</flt> <flt>1.6297662e+00</flt>
<flt>5.9983807e-01</flt> <flt>-2.7372110e-02</flt> <flt>-4.1058166e-02</flt>
<flt>-4.8566275e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-3.0190166e-01</flt> <flt>-2.9319236e-01</flt>
<flt>9.1160608e-01</flt> <flt>-1.1377898e-01</flt> <flt>3.4318822e-01</flt>
<flt>-1.4148527e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>9.4380726e+00</flt> <flt>8.1119852e-02</flt> <flt>3.8159334e+00</flt>
<flt>8.5468900e+00</flt> <flt>1.0604664e-01</flt> <flt>3.8107349e+00</flt>
<flt>6.6920262e+00</flt> <flt>1.0634657e-01</flt> <flt>4.0069169e+00</flt>
<flt>6.3269821e+00</flt> <flt>1.0358225e-01</flt> <flt>4.3067374e+00</flt>
<flt>5.9758416e+00</flt> <flt>1.0316845e-01</flt> <flt>4.4940607e+00</flt>
<flt>5.8108262e+00</flt> <flt>1.0509433e-01</flt> <flt>4.6305953e+00</flt>
<flt>5.5925165e+00</flt> <flt>1.0604504e-01</flt> <flt>4.7272691e+00</flt>
<flt>5.2672946e+00</flt> <flt>1.0420346e-01</flt> <flt>4.7636280e+00</flt>
<flt>5.5568729e+00</flt> <flt>1.0490389e-01</flt> <flt>4.8777558e+00</flt>
<flt>5.4855821e+00</flt> <flt>1.0531828e-01</flt> <flt>5.1822533e+00</flt>
<flt>5.4273962e+00</flt> <flt>1.0508573e-01</flt> <flt>5.1770618e+00</flt>
<flt>5.1111220e+00</flt> <flt>1.0447845e-01</flt> <flt>1.5692535e-01</flt>
<flt>6.8211384e-02</flt> <flt>2.1386341e-02</flt> <flt>3.7077571e+00</flt>
<flt>5.6940713e+00</flt> <flt>1.1686339e-01</flt> <flt>3.6494303e+00</flt>
<flt>5.0583185e+00</flt> <flt>1.2055862e-01</flt> <flt>3.7117439e+00</flt>
<flt>4.2477506e+00</flt> <flt>1.2809574e-01</flt> <flt>3.9932168e+00</flt>
<flt>3.1692196e+00</flt> <flt>1.7425084e-01</flt> <flt>3.8252894e+00</flt>
<flt>1.9525591e+00</flt> <flt>1.9210073e-01</flt> <flt>4.9273822e-01</flt>
<flt>0.0000000e+00</flt> <flt>2.4055609e+00</flt> <flt>4.8683327e+00</flt>
<flt>4.2148621e+00</flt> <flt>2.1483595e-01</flt> <flt>1.1302899e+00</flt>
<flt>1.2471326e+00</flt> <flt>5.4105403e-01</flt> <flt>5.1589061e-01</flt>
<flt>5.1216779e-01</flt> <flt>6.4294239e-01</flt> <flt>8.6302754e-01</flt>
<flt>8.0115931e-01</flt> <flt>5.9284031e-01</flt> <flt>7.0306236e-01</flt>
<flt>1.1246829e+00</flt> <flt>1.0084254e+00</flt> <flt>7.3112701e-01</flt>
<flt>-3.1254329e-02</flt> <flt>-4.6881493e-02</flt> <flt>-5.5454486e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-2.1586449e+00</flt> <flt>-2.9873422e+00</flt> <flt>-1.6489840e-01</flt>
<flt>6.2845287e-01</flt> <flt>8.9821959e-02</flt> <flt>-7.8894775e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.3583660e+01</flt>
<flt>-4.1209259e-02</flt> <flt>1.0179513e-01</flt> <flt>1.3306179e+01</flt>
<flt>-3.9357736e-02</flt> <flt>1.1670189e-01</flt> <flt>1.3135499e+01</flt>
<flt>-3.6711533e-02</flt> <flt>1.0958864e-01</flt> <flt>1.3135444e+01</flt>
<flt>-3.2696240e-02</flt> <flt>1.0241916e-01</flt> <flt>1.3135435e+01</flt>
<flt>-3.1453292e-02</flt> <flt>9.7767722e-02</flt> <flt>1.3135481e+01</flt>
<flt>-3.1192937e-02</flt> <flt>9.3209916e-02</flt> <flt>1.3135501e+01</flt>
<flt>-3.0898791e-02</flt> <flt>9.0330534e-02</flt> <flt>1.3135473e+01</flt>
<flt>-3.0506565e-02</flt> <flt>9.0385085e-02</flt> <flt>1.3135475e+01</flt>
<flt>-3.0532619e-02</flt> <flt>8.9972835e-02</flt> <flt>1.3135480e+01</flt>
<flt>-2.8546165e-02</flt> <flt>8.9106214e-02</flt> <flt>1.3135475e+01</flt>
<flt>-2.7703073e-02</flt> <flt>8.7234856e-02</flt> <flt>1.3135500e+01</flt>
<flt>3.2214224e-03</flt> <flt>1.4002688e-03</flt> <flt>4.3902682e-04</flt>
<flt>-6.4660474e-02</flt> <flt>1.4513097e-01</flt> <flt>1.2994792e+01</flt>
<flt>-1.0691245e-01</flt> <flt>1.7194758e-01</flt> <flt>1.2871413e+01</flt>
<flt>-1.0412880e-01</flt> <flt>2.0927638e-01</flt> <flt>1.2693567e+01</flt>
<flt>-1.0903631e-01</flt> <flt>2.6368066e-01</flt> <flt>1.2084539e+01</flt>
<flt>-9.3276824e-02</flt> <flt>3.2839534e-01</flt> <flt>1.1524656e+01</flt>
<flt>-1.7522608e-03</flt> <flt>0.0000000e+00</flt> <flt>4.9935939e-03</flt>
<flt>1.8317393e-02</flt> <flt>1.5304551e-02</flt> <flt>1.7502058e-03</flt>
<flt>1.3421864e-02</flt> <flt>1.6203332e-02</flt> <flt>-4.6178192e-04</flt>
<flt>-7.5225649e-04</flt> <flt>1.0416974e-03</flt> <flt>-7.2365279e-04</flt>
<flt>6.7260917e-03</flt> <flt>2.2047764e-03</flt> <flt>-3.1719213e-03</flt>
<flt>2.4125431e-03</flt> <flt>6.9111526e-03</flt> <flt>5.6160003e-03</flt>
<flt>9.7259418e-03</flt> <flt>-6.4160057e-04</flt> <flt>-9.6240086e-04</flt>
<flt>-1.1383905e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-5.2669822e-03</flt> <flt>8.7192106e-02</flt>
<flt>2.2628070e-02</flt> <flt>9.7996098e-03</flt> <flt>3.7588587e-03</flt>
<flt>6.8498968e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.4503085e+01</flt> <flt>3.9328090e+00</flt> <flt>3.0179591e-02</flt>
<flt>2.5904937e+01</flt> <flt>2.8552709e+00</flt> <flt>2.5696136e-02</flt>
<flt>2.6335038e+01</flt> <flt>2.8592093e+00</flt> <flt>2.6229121e-02</flt>
<flt>2.6823817e+01</flt> <flt>2.9455160e+00</flt> <flt>2.6393795e-02</flt>
<flt>2.7386611e+01</flt> <flt>3.2903148e+00</flt> <flt>2.4387299e-02</flt>
<flt>2.7940347e+01</flt> <flt>3.3719042e+00</flt> <flt>2.3942089e-02</flt>
<flt>2.8304676e+01</flt> <flt>2.5855282e+00</flt> <flt>2.2359049e-02</flt>
<flt>2.8376097e+01</flt> <flt>3.8677479e+00</flt> <flt>2.4943543e-02</flt>
<flt>2.8892404e+01</flt> <flt>3.6445949e+00</flt> <flt>2.5650666e-02</flt>
<flt>2.9792782e+01</flt> <flt>3.5854698e+00</flt> <flt>2.5770373e-02</flt>
<flt>2.9573949e+01</flt> <flt>2.6057249e+00</flt> <flt>1.7344688e-02</flt>
<flt>2.3432909e-01</flt> <flt>1.0185678e-01</flt> <flt>3.1935195e-02</flt>
<flt>2.5027554e+01</flt> <flt>3.0716329e+00</flt> <flt>-1.6349791e-02</flt>
<flt>2.4122474e+01</flt> <flt>3.4418907e+00</flt> <flt>-9.9674668e-02</flt>
<flt>2.4018519e+01</flt> <flt>3.3161874e+00</flt> <flt>-1.0037980e-01</flt>
<flt>2.3106223e+01</flt> <flt>3.2595333e+00</flt> <flt>-8.4891943e-02</flt>
<flt>2.2161263e+01</flt> <flt>2.4196564e+00</flt> <flt>-6.8063179e-02</flt>
<flt>2.6095081e+00</flt> <flt>0.0000000e+00</flt> <flt>3.8418184e+00</flt>
<flt>1.0793962e+01</flt> <flt>5.5320437e+00</flt> <flt>1.0985783e+01</flt>
<flt>3.2223883e+00</flt> <flt>2.1578160e+00</flt> <flt>2.6114511e+00</flt>
<flt>2.4992418e+00</flt> <flt>2.0663611e+00</flt> <flt>3.0477203e+00</flt>
<flt>2.2982904e+00</flt> <flt>3.0709019e+00</flt> <flt>3.3868613e+00</flt>
<flt>2.5834662e+00</flt> <flt>3.4243438e+00</flt> <flt>3.2051325e+00</flt>
<flt>1.0116752e+00</flt> <flt>-4.6670587e-02</flt> <flt>-7.0005881e-02</flt>
<flt>-8.2807519e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.9402544e-01</flt> <flt>6.8384852e-01</flt>
<flt>2.0919604e+00</flt> <flt>-5.3198327e-01</flt> <flt>7.1976978e-01</flt>
<flt>-2.7797586e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.7754819e+01</flt> <flt>6.4353197e-02</flt> <flt>5.1964956e+00</flt>
<flt>1.3887272e+01</flt> <flt>6.7788255e-02</flt> <flt>5.8142301e+00</flt>
<flt>1.3094490e+01</flt> <flt>6.2008004e-02</flt> <flt>6.5180836e+00</flt>
<flt>1.2333710e+01</flt> <flt>6.1117538e-02</flt> <flt>6.8802626e+00</flt>
<flt>1.1957050e+01</flt> <flt>6.5375202e-02</flt> <flt>7.1214112e+00</flt>
<flt>1.1488170e+01</flt> <flt>6.7424854e-02</flt> <flt>7.2914807e+00</flt>
<flt>1.0875319e+01</flt> <flt>6.3686283e-02</flt> <flt>7.3613069e+00</flt>
<flt>1.1365280e+01</flt> <flt>6.4915845e-02</flt> <flt>7.5532610e+00</flt>
<flt>1.1235810e+01</flt> <flt>6.5725862e-02</flt> <flt>8.1106961e+00</flt>
<flt>1.1118418e+01</flt> <flt>6.5223805e-02</flt> <flt>8.1205735e+00</flt>
<flt>1.0543648e+01</flt> <flt>6.4743959e-02</flt> <flt>3.0694399e-01</flt>
<flt>1.3342060e-01</flt> <flt>4.1831409e-02</flt> <flt>5.0761978e+00</flt>
<flt>1.1744027e+01</flt> <flt>9.6475872e-02</flt> <flt>5.0539923e+00</flt>
<flt>1.0352589e+01</flt> <flt>1.1508832e-01</flt> <flt>5.1978711e+00</flt>
<flt>8.6452964e+00</flt> <flt>1.3326926e-01</flt> <flt>5.8974513e+00</flt>
<flt>6.3611809e+00</flt> <flt>2.3672177e-01</flt> <flt>5.6463262e+00</flt>
<flt>3.8711964e+00</flt> <flt>2.7934999e-01</flt> <flt>7.9238485e-01</flt>
<flt>0.0000000e+00</flt> <flt>2.3833221e+00</flt> <flt>7.2482192e+00</flt>
<flt>4.0902468e+00</flt> <flt>6.3517316e+00</flt> <flt>3.9578181e+00</flt>
<flt>2.9290105e+00</flt> <flt>1.0191140e+00</flt> <flt>8.7849727e-01</flt>
<flt>9.1188629e-01</flt> <flt>1.0757834e+00</flt> <flt>1.6050631e+00</flt>
<flt>1.4009606e+00</flt> <flt>9.3041834e-01</flt> <flt>1.2391928e+00</flt>
<flt>2.0493795e+00</flt> <flt>1.8247129e+00</flt> <flt>1.4477085e+00</flt>
<flt>-6.1133068e-02</flt> <flt>-9.1699602e-02</flt> <flt>-1.0846827e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-4.6157572e+00</flt> <flt>-6.4197927e+00</flt> <flt>-5.8410105e-01</flt>
<flt>1.3935777e+00</flt> <flt>1.1023206e-01</flt> <flt>-1.3652128e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.0940516e+01</flt>
<flt>3.2229819e-02</flt> <flt>1.0758973e-01</flt> <flt>2.0671862e+01</flt>
<flt>3.4580156e-02</flt> <flt>1.0155702e-01</flt> <flt>2.0671815e+01</flt>
<flt>3.8778356e-02</flt> <flt>9.5638174e-02</flt> <flt>2.0671808e+01</flt>
<flt>4.1169759e-02</flt> <flt>9.2469622e-02</flt> <flt>2.0671843e+01</flt>
<flt>4.2751754e-02</flt> <flt>8.8745084e-02</flt> <flt>2.0671859e+01</flt>
<flt>4.3910972e-02</flt> <flt>8.4306964e-02</flt> <flt>2.0671830e+01</flt>
<flt>4.4427696e-02</flt> <flt>8.7548102e-02</flt> <flt>2.0671839e+01</flt>
<flt>4.5691854e-02</flt> <flt>8.6637209e-02</flt> <flt>2.0671845e+01</flt>
<flt>4.9647818e-02</flt> <flt>8.5743499e-02</flt> <flt>2.0671841e+01</flt>
<flt>4.9828949e-02</flt> <flt>8.1688981e-02</flt> <flt>2.0671841e+01</flt>
<flt>4.2338173e-03</flt> <flt>1.8403307e-03</flt> <flt>5.7699956e-04</flt>
<flt>-1.1141866e-02</flt> <flt>1.6731478e-01</flt> <flt>2.0450028e+01</flt>
<flt>-8.1961329e-02</flt> <flt>2.2038061e-01</flt> <flt>2.0255326e+01</flt>
<flt>-7.9028019e-02</flt> <flt>2.8959208e-01</flt> <flt>1.9975317e+01</flt>
<flt>-9.5798270e-02</flt> <flt>3.8976257e-01</flt> <flt>1.9016256e+01</flt>
<flt>-7.4031924e-02</flt> <flt>5.0362861e-01</flt> <flt>1.8134939e+01</flt>
<flt>4.9934191e-03</flt> <flt>0.0000000e+00</flt> <flt>1.0216593e-02</flt>
<flt>3.5008659e-02</flt> <flt>2.4928404e-02</flt> <flt>1.7844967e-02</flt>
<flt>1.1898218e-02</flt> <flt>1.7289968e-02</flt> <flt>5.5982315e-03</flt>
<flt>5.4708279e-03</flt> <flt>5.9377978e-03</flt> <flt>6.9398060e-03</flt>
<flt>1.1520550e-02</flt> <flt>9.5491775e-03</flt> <flt>5.7049030e-03</flt>
<flt>8.5173725e-03</flt> <flt>1.4491232e-02</flt> <flt>1.2828641e-02</flt>
<flt>1.0904240e-02</flt> <flt>-8.4323607e-04</flt> <flt>-1.2648541e-03</flt>
<flt>-1.4961519e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.3132884e-02</flt> <flt>1.8228007e-01</flt>
<flt>4.9733242e-02</flt> <flt>3.7470206e-03</flt> <flt>8.7538165e-03</flt>
<flt>1.0293995e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.5474999e+01</flt> <flt>4.3674563e+00</flt> <flt>3.2012362e-02</flt>
<flt>3.7393886e+01</flt> <flt>4.2539963e+00</flt> <flt>3.3316043e-02</flt>
<flt>3.8725741e+01</flt> <flt>4.3153512e+00</flt> <flt>3.3543305e-02</flt>
<flt>3.9649030e+01</flt> <flt>4.8361424e+00</flt> <flt>3.0667502e-02</flt>
<flt>4.0480980e+01</flt> <flt>4.9505144e+00</flt> <flt>3.0035124e-02</flt>
<flt>4.1012354e+01</flt> <flt>3.8039163e+00</flt> <flt>2.7718306e-02</flt>
<flt>4.1115318e+01</flt> <flt>5.6647903e+00</flt> <flt>3.1446592e-02</flt>
<flt>4.1864020e+01</flt> <flt>5.3402301e+00</flt> <flt>3.2486881e-02</flt>
<flt>4.3170941e+01</flt> <flt>5.2531348e+00</flt> <flt>3.2658987e-02</flt>
<flt>4.2854480e+01</flt> <flt>3.8311697e+00</flt> <flt>2.0469298e-02</flt>
<flt>3.2982585e-01</flt> <flt>1.4336675e-01</flt> <flt>4.4949830e-02</flt>
<flt>3.4275409e+01</flt> <flt>4.5886164e+00</flt> <flt>-2.4234187e-02</flt>
<flt>3.3041457e+01</flt> <flt>5.0452938e+00</flt> <flt>-1.3707803e-01</flt>
<flt>3.2904756e+01</flt> <flt>4.8153503e+00</flt> <flt>-1.3734206e-01</flt>
<flt>3.1685754e+01</flt> <flt>4.6596654e+00</flt> <flt>-1.1243817e-01</flt>
<flt>3.0389576e+01</flt> <flt>3.4297330e+00</flt> <flt>-8.7816755e-02</flt>
<flt>3.7817104e+00</flt> <flt>0.0000000e+00</flt> <flt>3.8191495e+00</flt>
<flt>1.1565822e+01</flt> <flt>5.5012465e+00</flt> <flt>2.1246374e+01</flt>
<flt>1.4618946e+01</flt> <flt>5.7898341e+00</flt> <flt>4.4465275e+00</flt>
<flt>3.7641074e+00</flt> <flt>3.1383303e+00</flt> <flt>4.4594386e+00</flt>
<flt>3.3427166e+00</flt> <flt>4.4595567e+00</flt> <flt>4.9105932e+00</flt>
<flt>3.7479668e+00</flt> <flt>4.9691989e+00</flt> <flt>4.6504252e+00</flt>
<flt>1.4735439e+00</flt> <flt>-6.5690376e-02</flt> <flt>-9.8535565e-02</flt>
<flt>-1.1655429e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.4205149e-01</flt> <flt>7.1118622e-01</flt>
<flt>2.8302998e+00</flt> <flt>-6.7697589e-01</flt> <flt>9.8449909e-01</flt>
<flt>-3.8344555e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.0635558e+01</flt> <flt>1.6302000e-01</flt> <flt>5.0275652e+00</flt>
<flt>1.9450136e+01</flt> <flt>1.5407015e-01</flt> <flt>5.9208781e+00</flt>
<flt>1.8291867e+01</flt> <flt>1.5269447e-01</flt> <flt>6.3692902e+00</flt>
<flt>1.7664581e+01</flt> <flt>1.5945792e-01</flt> <flt>6.6480962e+00</flt>
<flt>1.6940626e+01</flt> <flt>1.6263651e-01</flt> <flt>6.8515129e+00</flt>
<flt>1.6128095e+01</flt> <flt>1.5719642e-01</flt> <flt>6.9470256e+00</flt>
<flt>1.6680551e+01</flt> <flt>1.5868136e-01</flt> <flt>7.1614734e+00</flt>
<flt>1.6517365e+01</flt> <flt>1.5980388e-01</flt> <flt>7.8735850e+00</flt>
<flt>1.6348067e+01</flt> <flt>1.5902341e-01</flt> <flt>7.9211706e+00</flt>
<flt>1.5621477e+01</flt> <flt>1.5954953e-01</flt> <flt>4.3298073e-01</flt>
<flt>1.8820550e-01</flt> <flt>5.9008142e-02</flt> <flt>4.3037207e+00</flt>
<flt>1.7362345e+01</flt> <flt>2.1143653e-01</flt> <flt>4.3921207e+00</flt>
<flt>1.5206320e+01</flt> <flt>2.5026107e-01</flt> <flt>4.6239548e+00</flt>
<flt>1.2639222e+01</flt> <flt>2.7701106e-01</flt> <flt>5.8060460e+00</flt>
<flt>9.1897719e+00</flt> <flt>4.2854928e-01</flt> <flt>5.5536077e+00</flt>
<flt>5.5345192e+00</flt> <flt>4.8807840e-01</flt> <flt>8.1412476e-01</flt>
<flt>0.0000000e+00</flt> <flt>1.8454320e+00</flt> <flt>5.5897822e+00</flt>
<flt>3.1750144e+00</flt> <flt>4.5510476e+00</flt> <flt>3.8870600e+00</flt>
<flt>3.6876819e+00</flt> <flt>1.0488648e+00</flt> <flt>9.3792278e-01</flt>
<flt>1.0530600e+00</flt> <flt>1.1721995e+00</flt> <flt>2.0933932e+00</flt>
<flt>1.6683395e+00</flt> <flt>9.0734214e-01</flt> <flt>1.4962251e+00</flt>
<flt>2.6011613e+00</flt> <flt>2.2927336e+00</flt> <flt>2.0472679e+00</flt>
<flt>-8.6235411e-02</flt> <flt>-1.2935312e-01</flt> <flt>-1.5300730e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-7.0263971e+00</flt> <flt>-9.8092758e+00</flt> <flt>-1.1665046e+00</flt>
<flt>2.1812808e+00</flt> <flt>6.9677992e-02</flt> <flt>-1.6907661e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.5312253e+01</flt>
<flt>3.5633019e-02</flt> <flt>1.5374769e-01</flt> <flt>2.5312181e+01</flt>
<flt>4.1890599e-02</flt> <flt>1.4460896e-01</flt> <flt>2.5312170e+01</flt>
<flt>4.5212365e-02</flt> <flt>1.3953488e-01</flt> <flt>2.5312225e+01</flt>
<flt>4.7281891e-02</flt> <flt>1.3377480e-01</flt> <flt>2.5312250e+01</flt>
<flt>4.8821133e-02</flt> <flt>1.2748653e-01</flt> <flt>2.5312207e+01</flt>
<flt>4.9566079e-02</flt> <flt>1.3161683e-01</flt> <flt>2.5312218e+01</flt>
<flt>5.1166351e-02</flt> <flt>1.3036652e-01</flt> <flt>2.5312227e+01</flt>
<flt>5.6640520e-02</flt> <flt>1.2903557e-01</flt> <flt>2.5312221e+01</flt>
<flt>5.7060804e-02</flt> <flt>1.2346214e-01</flt> <flt>2.5312227e+01</flt>
<flt>5.7434804e-03</flt> <flt>2.4965421e-03</flt> <flt>7.8274177e-04</flt>
<flt>-2.0708338e-02</flt> <flt>2.3081747e-01</flt> <flt>2.5040725e+01</flt>
<flt>-1.0678021e-01</flt> <flt>2.9215479e-01</flt> <flt>2.4802428e+01</flt>
<flt>-1.0276138e-01</flt> <flt>3.7288300e-01</flt> <flt>2.4459609e+01</flt>
<flt>-1.2090575e-01</flt> <flt>4.9007571e-01</flt> <flt>2.3285503e+01</flt>
<flt>-9.4130078e-02</flt> <flt>6.2414599e-01</flt> <flt>2.2206445e+01</flt>
<flt>5.9490545e-03</flt> <flt>0.0000000e+00</flt> <flt>9.9603828e-03</flt>
<flt>3.4344251e-02</flt> <flt>2.4618540e-02</flt> <flt>1.6838085e-02</flt>
<flt>1.8433607e-02</flt> <flt>2.5698955e-02</flt> <flt>7.0277924e-03</flt>
<flt>6.7852744e-03</flt> <flt>7.7831868e-03</flt> <flt>8.6551882e-03</flt>
<flt>1.6154282e-02</flt> <flt>1.2629886e-02</flt> <flt>6.5329124e-03</flt>
<flt>1.1365665e-02</flt> <flt>1.9970163e-02</flt> <flt>1.7565697e-02</flt>
<flt>1.6047644e-02</flt> <flt>-1.1439109e-03</flt> <flt>-1.7158664e-03</flt>
<flt>-2.0296386e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.6970350e-02</flt> <flt>2.0719143e-01</flt>
<flt>5.7875152e-02</flt> <flt>8.3583106e-03</flt> <flt>1.0429401e-02</flt>
<flt>1.2489962e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.3203710e+01</flt> <flt>6.2794676e+00</flt> <flt>5.2659786e-02</flt>
<flt>4.6397681e+01</flt> <flt>6.1409045e+00</flt> <flt>5.2840799e-02</flt>
<flt>4.7795173e+01</flt> <flt>6.7898027e+00</flt> <flt>4.9780042e-02</flt>
<flt>4.8880273e+01</flt> <flt>6.8840788e+00</flt> <flt>4.9199416e-02</flt>
<flt>4.9536033e+01</flt> <flt>5.4526646e+00</flt> <flt>4.6110538e-02</flt>
<flt>4.9662711e+01</flt> <flt>7.7188799e+00</flt> <flt>5.0612214e-02</flt>
<flt>5.0572618e+01</flt> <flt>7.3187978e+00</flt> <flt>5.1951594e-02</flt>
<flt>5.2179690e+01</flt> <flt>7.2029105e+00</flt> <flt>5.2118790e-02</flt>
<flt>5.1803634e+01</flt> <flt>5.4569912e+00</flt> <flt>3.7560743e-02</flt>
<flt>3.5594166e-01</flt> <flt>1.5471861e-01</flt> <flt>4.8508985e-02</flt>
<flt>3.6131182e+01</flt> <flt>5.1910757e+00</flt> <flt>-2.2473070e-02</flt>
<flt>3.4835557e+01</flt> <flt>5.6257941e+00</flt> <flt>-1.4029514e-01</flt>
<flt>3.4696706e+01</flt> <flt>5.3298632e+00</flt> <flt>-1.3998874e-01</flt>
<flt>3.3439864e+01</flt> <flt>5.0934035e+00</flt> <flt>-1.1053839e-01</flt>
<flt>3.2071615e+01</flt> <flt>3.7230367e+00</flt> <flt>-8.3331098e-02</flt>
<flt>4.5776689e+00</flt> <flt>0.0000000e+00</flt> <flt>3.8811636e+00</flt>
<flt>1.1900052e+01</flt> <flt>5.6048827e+00</flt> <flt>2.3245817e+01</flt>
<flt>2.2242269e+01</flt> <flt>1.3756612e+01</flt> <flt>7.0363615e+00</flt>
<flt>4.9166004e+00</flt> <flt>4.1745135e+00</flt> <flt>5.5141622e+00</flt>
<flt>4.1396112e+00</flt> <flt>5.4537648e+00</flt> <flt>5.9430734e+00</flt>
<flt>4.5785812e+00</flt> <flt>6.1022446e+00</flt> <flt>5.7025944e+00</flt>
<flt>1.8819825e+00</flt> <flt>-7.0891780e-02</flt> <flt>-1.0633767e-01</flt>
<flt>-1.2578313e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.0632364e-01</flt> <flt>5.4091263e-01</flt>
<flt>2.9514397e+00</flt> <flt>-6.6583246e-01</flt> <flt>1.0366646e+00</flt>
<flt>-4.0675764e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.9926361e+01</flt> <flt>2.4199168e-01</flt> <flt>7.2898446e+00</flt>
<flt>2.8156454e+01</flt> <flt>2.3984986e-01</flt> <flt>7.8856359e+00</flt>
<flt>2.7145520e+01</flt> <flt>2.5048159e-01</flt> <flt>8.2614722e+00</flt>
<flt>2.6017594e+01</flt> <flt>2.5544254e-01</flt> <flt>8.5485072e+00</flt>
<flt>2.4818023e+01</flt> <flt>2.4712575e-01</flt> <flt>8.6918121e+00</flt>
<flt>2.5579492e+01</flt> <flt>2.4924953e-01</flt> <flt>8.9863308e+00</flt>
<flt>2.5343267e+01</flt> <flt>2.5093159e-01</flt> <flt>1.0024233e+01</flt>
<flt>2.5085559e+01</flt> <flt>2.4971174e-01</flt> <flt>1.0113927e+01</flt>
<flt>2.4031060e+01</flt> <flt>2.5114019e-01</flt> <flt>4.0905533e-01</flt>
<flt>1.7780575e-01</flt> <flt>5.5747504e-02</flt> <flt>4.1892038e+00</flt>
<flt>1.6368591e+01</flt> <flt>1.9911730e-01</flt> <flt>4.2675426e+00</flt>
<flt>1.4340051e+01</flt> <flt>2.3522904e-01</flt> <flt>4.4853199e+00</flt>
<flt>1.1921669e+01</flt> <flt>2.6041740e-01</flt> <flt>5.5936611e+00</flt>
<flt>8.6726597e+00</flt> <flt>4.0321715e-01</flt> <flt>5.3507812e+00</flt>
<flt>5.2255708e+00</flt> <flt>4.5937004e-01</flt> <flt>1.0710542e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.7651786e+00</flt> <flt>5.3364559e+00</flt>
<flt>3.0290542e+00</flt> <flt>4.3137692e+00</flt> <flt>3.2445877e+00</flt>
<flt>4.1120974e+00</flt> <flt>1.0739217e+00</flt> <flt>1.1937779e+00</flt>
<flt>1.4036964e+00</flt> <flt>1.5712987e+00</flt> <flt>3.0736779e+00</flt>
<flt>2.3581638e+00</flt> <flt>1.1570279e+00</flt> <flt>2.1298188e+00</flt>
<flt>3.7817205e+00</flt> <flt>3.3196637e+00</flt> <flt>3.0997103e+00</flt>
<flt>-8.1470264e-02</flt> <flt>-1.2220540e-01</flt> <flt>-1.4455251e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-6.6158831e+00</flt> <flt>-9.2346880e+00</flt> <flt>-1.0872537e+00</flt>
<flt>2.0514467e+00</flt> <flt>6.9532693e-02</flt> <flt>-1.6074673e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.7411364e+01</flt>
<flt>6.2044838e-02</flt> <flt>2.2760591e-01</flt> <flt>2.7411347e+01</flt>
<flt>6.7126883e-02</flt> <flt>2.1953574e-01</flt> <flt>2.7411432e+01</flt>
<flt>7.0286584e-02</flt> <flt>2.1044043e-01</flt> <flt>2.7411472e+01</flt>
<flt>7.2656147e-02</flt> <flt>2.0064757e-01</flt> <flt>2.7411405e+01</flt>
<flt>7.3820509e-02</flt> <flt>2.0696327e-01</flt> <flt>2.7411423e+01</flt>
<flt>7.6264881e-02</flt> <flt>2.0502626e-01</flt> <flt>2.7411436e+01</flt>
<flt>8.4759357e-02</flt> <flt>2.0293698e-01</flt> <flt>2.7411426e+01</flt>
<flt>8.5455479e-02</flt> <flt>1.9429817e-01</flt> <flt>2.7411437e+01</flt>
<flt>5.5777378e-03</flt> <flt>2.4244981e-03</flt> <flt>7.6015379e-04</flt>
<flt>-1.9486793e-02</flt> <flt>2.2337183e-01</flt> <flt>2.5040626e+01</flt>
<flt>-1.0571294e-01</flt> <flt>2.8572873e-01</flt> <flt>2.4802301e+01</flt>
<flt>-1.0181186e-01</flt> <flt>3.6759932e-01</flt> <flt>2.4459470e+01</flt>
<flt>-1.2060490e-01</flt> <flt>4.8634126e-01</flt> <flt>2.3285297e+01</flt>
<flt>-9.3834764e-02</flt> <flt>6.2195462e-01</flt> <flt>2.2206215e+01</flt>
<flt>8.9820154e-03</flt> <flt>0.0000000e+00</flt> <flt>9.3746434e-03</flt>
<flt>3.2656524e-02</flt> <flt>2.3542578e-02</flt> <flt>1.7220458e-02</flt>
<flt>2.2041094e-02</flt> <flt>3.8452818e-02</flt> <flt>1.0248137e-02</flt>
<flt>1.0224483e-02</flt> <flt>1.1864031e-02</flt> <flt>1.3154922e-02</flt>
<flt>2.5118536e-02</flt> <flt>1.9442591e-02</flt> <flt>9.7818320e-03</flt>
<flt>1.7526935e-02</flt> <flt>3.0967631e-02</flt> <flt>2.7209534e-02</flt>
<flt>2.5151244e-02</flt> <flt>-1.1109005e-03</flt> <flt>-1.6663507e-03</flt>
<flt>-1.9710683e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.0177815e-02</flt> <flt>2.1170379e-01</flt>
<flt>5.8665889e-02</flt> <flt>7.3068782e-03</flt> <flt>1.0488938e-02</flt>
<flt>1.2531114e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>6.1540134e+01</flt> <flt>7.2292460e+00</flt> <flt>6.3662743e-02</flt>
<flt>6.5285036e+01</flt> <flt>8.5704692e+00</flt> <flt>5.9147182e-02</flt>
<flt>6.7272413e+01</flt> <flt>8.7205534e+00</flt> <flt>5.8184207e-02</flt>
<flt>6.8221980e+01</flt> <flt>6.6980819e+00</flt> <flt>5.4121309e-02</flt>
<flt>6.8378376e+01</flt> <flt>9.8424588e+00</flt> <flt>5.9936305e-02</flt>
<flt>6.9631318e+01</flt> <flt>9.2831424e+00</flt> <flt>6.1940540e-02</flt>
<flt>7.1826894e+01</flt> <flt>9.1170235e+00</flt> <flt>6.2241801e-02</flt>
<flt>7.1307943e+01</flt> <flt>6.7289087e+00</flt> <flt>4.2217398e-02</flt>
<flt>3.8256352e-01</flt> <flt>1.6629045e-01</flt> <flt>5.2137107e-02</flt>
<flt>3.7421048e+01</flt> <flt>5.9729175e+00</flt> <flt>-1.6311166e-02</flt>
<flt>3.6087821e+01</flt> <flt>6.3444973e+00</flt> <flt>-1.3644994e-01</flt>
<flt>3.5952861e+01</flt> <flt>5.9477991e+00</flt> <flt>-1.3517181e-01</flt>
<flt>3.4698598e+01</flt> <flt>5.5810067e+00</flt> <flt>-9.9365180e-02</flt>
<flt>3.3278315e+01</flt> <flt>4.0373067e+00</flt> <flt>-6.9152643e-02</flt>
<flt>6.2941933e+00</flt> <flt>0.0000000e+00</flt> <flt>3.9895374e+00</flt>
<flt>1.2299915e+01</flt> <flt>5.7814104e+00</flt> <flt>2.4509690e+01</flt>
<flt>2.6188043e+01</flt> <flt>2.7632690e+01</flt> <flt>2.1051772e+01</flt>
<flt>9.1914001e+00</flt> <flt>8.1687690e+00</flt> <flt>8.2911802e+00</flt>
<flt>5.7390737e+00</flt> <flt>7.5746251e+00</flt> <flt>8.2292408e+00</flt>
<flt>6.2840874e+00</flt> <flt>8.3264612e+00</flt> <flt>7.7860364e+00</flt>
<flt>2.5142808e+00</flt> <flt>-7.6193974e-02</flt> <flt>-1.1429096e-01</flt>
<flt>-1.3519080e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.4065749e-01</flt> <flt>2.0845292e-01</flt>
<flt>3.0027201e+00</flt> <flt>-6.0906589e-01</flt> <flt>1.0717559e+00</flt>
<flt>-4.2557650e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.8254561e+01</flt> <flt>2.4059308e-01</flt> <flt>7.7525881e+00</flt>
<flt>3.6780187e+01</flt> <flt>2.5536797e-01</flt> <flt>8.1419762e+00</flt>
<flt>3.5228911e+01</flt> <flt>2.6220991e-01</flt> <flt>8.4870379e+00</flt>
<flt>3.3686282e+01</flt> <flt>2.5101187e-01</flt> <flt>8.6768668e+00</flt>
<flt>3.4578642e+01</flt> <flt>2.5366818e-01</flt> <flt>9.0208682e+00</flt>
<flt>3.4282321e+01</flt> <flt>2.5586479e-01</flt> <flt>1.0338577e+01</flt>
<flt>3.3938014e+01</flt> <flt>2.5417743e-01</flt> <flt>1.0485733e+01</flt>
<flt>3.2606735e+01</flt> <flt>2.5707112e-01</flt> <flt>3.8686518e-01</flt>
<flt>1.6816027e-01</flt> <flt>5.2723352e-02</flt> <flt>4.2436142e+00</flt>
<flt>1.5402153e+01</flt> <flt>1.8667075e-01</flt> <flt>4.3058786e+00</flt>
<flt>1.3502730e+01</flt> <flt>2.1952902e-01</flt> <flt>4.5089952e+00</flt>
<flt>1.1231219e+01</flt> <flt>2.4316288e-01</flt> <flt>5.5379526e+00</flt>
<flt>8.1809222e+00</flt> <flt>3.7739167e-01</flt> <flt>5.2982176e+00</flt>
<flt>4.9349542e+00</flt> <flt>4.3030841e-01</flt> <flt>1.1699282e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.6959941e+00</flt> <flt>5.1235135e+00</flt>
<flt>2.8993426e+00</flt> <flt>4.2196731e+00</flt> <flt>2.9929671e+00</flt>
<flt>2.9402165e+00</flt> <flt>-2.4222277e-01</flt> <flt>1.0472261e+00</flt>
<flt>1.3824906e+00</flt> <flt>1.7154357e+00</flt> <flt>3.9324315e+00</flt>
<flt>2.8657386e+00</flt> <flt>1.1931095e+00</flt> <flt>2.6194522e+00</flt>
<flt>4.7867130e+00</flt> <flt>4.1794158e+00</flt> <flt>4.1269655e+00</flt>
<flt>-7.7050721e-02</flt> <flt>-1.1557608e-01</flt> <flt>-1.3671092e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-6.2061534e+00</flt> <flt>-8.6593689e+00</flt> <flt>-9.9448021e-01</flt>
<flt>1.9189110e+00</flt> <flt>7.4224381e-02</flt> <flt>-1.5434058e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.4235666e+01</flt>
<flt>6.8915264e-02</flt> <flt>2.3200996e-01</flt> <flt>3.4235757e+01</flt>
<flt>7.2193235e-02</flt> <flt>2.2238155e-01</flt> <flt>3.4235799e+01</flt>
<flt>7.4669616e-02</flt> <flt>2.1208545e-01</flt> <flt>3.4235728e+01</flt>
<flt>7.5896578e-02</flt> <flt>2.1866621e-01</flt> <flt>3.4235746e+01</flt>
<flt>7.8442394e-02</flt> <flt>2.1663481e-01</flt> <flt>3.4235760e+01</flt>
<flt>8.7359233e-02</flt> <flt>2.1442958e-01</flt> <flt>3.4235750e+01</flt>
<flt>8.8112567e-02</flt> <flt>2.0536626e-01</flt> <flt>3.4235762e+01</flt>
<flt>5.5524470e-03</flt> <flt>2.4135048e-03</flt> <flt>7.5670707e-04</flt>
<flt>-1.9273080e-02</flt> <flt>2.2222807e-01</flt> <flt>2.5040611e+01</flt>
<flt>-1.0552392e-01</flt> <flt>2.8474241e-01</flt> <flt>2.4802281e+01</flt>
<flt>-1.0164108e-01</flt> <flt>3.6678884e-01</flt> <flt>2.4459449e+01</flt>
<flt>-1.2053497e-01</flt> <flt>4.8576935e-01</flt> <flt>2.3285266e+01</flt>
<flt>-9.3766649e-02</flt> <flt>6.2161954e-01</flt> <flt>2.2206179e+01</flt>
<flt>9.3001393e-03</flt> <flt>0.0000000e+00</flt> <flt>9.2986317e-03</flt>
<flt>3.2429990e-02</flt> <flt>2.3397082e-02</flt> <flt>1.7242059e-02</flt>
<flt>2.2162228e-02</flt> <flt>3.8513148e-02</flt> <flt>1.0140268e-02</flt>
<flt>1.0516310e-02</flt> <flt>1.2284147e-02</flt> <flt>1.3649429e-02</flt>
<flt>2.6391668e-02</flt> <flt>2.0326677e-02</flt> <flt>1.0083724e-02</flt>
<flt>1.8341666e-02</flt> <flt>3.2497014e-02</flt> <flt>2.8538116e-02</flt>
<flt>2.6530784e-02</flt> <flt>-1.1058634e-03</flt> <flt>-1.6587951e-03</flt>
<flt>-1.9621310e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.0672176e-02</flt> <flt>2.1239955e-01</flt>
<flt>5.8789827e-02</flt> <flt>7.1443779e-03</flt> <flt>1.0498844e-02</flt>
<flt>1.2537169e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>7.6365738e+01</flt> <flt>9.0085620e+00</flt> <flt>8.0701122e-02</flt>
<flt>8.0425828e+01</flt> <flt>9.1959375e+00</flt> <flt>7.9264169e-02</flt>
<flt>8.1729927e+01</flt> <flt>6.5492264e+00</flt> <flt>7.4629295e-02</flt>
<flt>8.1862585e+01</flt> <flt>1.0414828e+01</flt> <flt>8.0364496e-02</flt>
<flt>8.3370262e+01</flt> <flt>9.7077005e+00</flt> <flt>8.3383356e-02</flt>
<flt>8.5981112e+01</flt> <flt>9.4739567e+00</flt> <flt>8.3918114e-02</flt>
<flt>8.5364123e+01</flt> <flt>6.6283827e+00</flt> <flt>6.0224287e-02</flt>
<flt>3.9768296e-01</flt> <flt>1.7286248e-01</flt> <flt>5.4197637e-02</flt>
<flt>3.8314515e+01</flt> <flt>6.3721141e+00</flt> <flt>-1.3529827e-02</flt>
<flt>3.6953175e+01</flt> <flt>6.7187327e+00</flt> <flt>-1.3572598e-01</flt>
<flt>3.6818799e+01</flt> <flt>6.2737641e+00</flt> <flt>-1.3400646e-01</flt>
<flt>3.5554998e+01</flt> <flt>5.8457853e+00</flt> <flt>-9.5071292e-02</flt>
<flt>3.4099433e+01</flt> <flt>4.2117150e+00</flt> <flt>-6.3270073e-02</flt>
<flt>7.5206793e+00</flt> <flt>0.0000000e+00</flt> <flt>4.0927835e+00</flt>
<flt>1.2628677e+01</flt> <flt>5.9391116e+00</flt> <flt>2.5183764e+01</flt>
<flt>2.7348680e+01</flt> <flt>3.0563010e+01</flt> <flt>3.0335255e+01</flt>
<flt>1.9224431e+01</flt> <flt>1.8015248e+01</flt> <flt>1.2325815e+01</flt>
<flt>7.1295442e+00</flt> <flt>9.3652497e+00</flt> <flt>1.0015721e+01</flt>
<flt>7.5265149e+00</flt> <flt>9.8575303e+00</flt> <flt>9.2229488e+00</flt>
<flt>2.8971612e+00</flt> <flt>-7.9205264e-02</flt> <flt>-1.1880790e-01</flt>
<flt>-1.4053372e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-2.5188361e-01</flt> <flt>6.2122802e-02</flt>
<flt>3.0511500e+00</flt> <flt>-5.8896636e-01</flt> <flt>1.0965207e+00</flt>
<flt>-4.3758614e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.3335727e+01</flt> <flt>1.7216255e-01</flt> <flt>9.9157990e+00</flt>
<flt>4.1498423e+01</flt> <flt>1.8019971e-01</flt> <flt>1.0372616e+01</flt>
<flt>3.9601485e+01</flt> <flt>1.6696006e-01</flt> <flt>1.0584253e+01</flt>
<flt>4.0699655e+01</flt> <flt>1.6981677e-01</flt> <flt>1.0999622e+01</flt>
<flt>4.0336048e+01</flt> <flt>1.7259171e-01</flt> <flt>1.2567339e+01</flt>
<flt>3.9917896e+01</flt> <flt>1.7063691e-01</flt> <flt>1.2740775e+01</flt>
<flt>3.8332164e+01</flt> <flt>1.7405596e-01</flt> <flt>3.7820881e-01</flt>
<flt>1.6439757e-01</flt> <flt>5.1543631e-02</flt> <flt>4.7439070e+00</flt>
<flt>1.4891656e+01</flt> <flt>1.7886787e-01</flt> <flt>4.7797893e+00</flt>
<flt>1.3075042e+01</flt> <flt>2.0825665e-01</flt> <flt>4.9723445e+00</flt>
<flt>1.0887493e+01</flt> <flt>2.3096624e-01</flt> <flt>5.9375776e+00</flt>
<flt>7.9529183e+00</flt> <flt>3.6045624e-01</flt> <flt>5.6820085e+00</flt>
<flt>4.8094317e+00</flt> <flt>4.1179386e-01</flt> <flt>1.4107541e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.6962907e+00</flt> <flt>5.1315088e+00</flt>
<flt>2.8821577e+00</flt> <flt>4.5044506e+00</flt> <flt>3.4666412e+00</flt>
<flt>3.8465515e+00</flt> <flt>2.1986500e+00</flt> <flt>3.4181522e+00</flt>
<flt>3.8153545e+00</flt> <flt>2.6938681e+00</flt> <flt>4.7560208e+00</flt>
<flt>3.5086146e+00</flt> <flt>1.4929046e+00</flt> <flt>3.1346323e+00</flt>
<flt>5.6842726e+00</flt> <flt>4.9648792e+00</flt> <flt>4.8763451e+00</flt>
<flt>-7.5326659e-02</flt> <flt>-1.1298999e-01</flt> <flt>-1.3365192e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-5.9598546e+00</flt> <flt>-8.3084608e+00</flt> <flt>-9.0081309e-01</flt>
<flt>1.8310655e+00</flt> <flt>9.0449935e-02</flt> <flt>-1.5577728e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.8137923e+01</flt>
<flt>8.3560955e-02</flt> <flt>1.6526463e-01</flt> <flt>3.8137953e+01</flt>
<flt>8.5750930e-02</flt> <flt>1.5693327e-01</flt> <flt>3.8137900e+01</flt>
<flt>8.6725530e-02</flt> <flt>1.6313105e-01</flt> <flt>3.8137916e+01</flt>
<flt>8.9148347e-02</flt> <flt>1.6141090e-01</flt> <flt>3.8137927e+01</flt>
<flt>9.6625537e-02</flt> <flt>1.5974726e-01</flt> <flt>3.8137920e+01</flt>
<flt>9.6927951e-02</flt> <flt>1.5207559e-01</flt> <flt>3.8137919e+01</flt>
<flt>5.6646658e-03</flt> <flt>2.4622834e-03</flt> <flt>7.7200064e-04</flt>
<flt>-2.2021907e-02</flt> <flt>2.2780477e-01</flt> <flt>2.5040689e+01</flt>
<flt>-1.0808761e-01</flt> <flt>2.8949864e-01</flt> <flt>2.4802387e+01</flt>
<flt>-1.0410563e-01</flt> <flt>3.7066462e-01</flt> <flt>2.4459564e+01</flt>
<flt>-1.2242892e-01</flt> <flt>4.8844294e-01</flt> <flt>2.3285432e+01</flt>
<flt>-9.5588412e-02</flt> <flt>6.2315199e-01</flt> <flt>2.2206363e+01</flt>
<flt>9.6608726e-03</flt> <flt>0.0000000e+00</flt> <flt>9.5141897e-03</flt>
<flt>3.3051017e-02</flt> <flt>2.3889846e-02</flt> <flt>1.6027293e-02</flt>
<flt>2.0225085e-02</flt> <flt>3.6306871e-02</flt> <flt>7.1413008e-03</flt>
<flt>9.7506641e-03</flt> <flt>1.0549851e-02</flt> <flt>1.3109776e-02</flt>
<flt>2.1696575e-02</flt> <flt>1.8153004e-02</flt> <flt>1.1081851e-02</flt>
<flt>1.6192680e-02</flt> <flt>2.7413460e-02</flt> <flt>2.4294671e-02</flt>
<flt>2.0393170e-02</flt> <flt>-1.1282137e-03</flt> <flt>-1.6923205e-03</flt>
<flt>-2.0017870e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.8153660e-02</flt> <flt>2.0883702e-01</flt>
<flt>5.8023879e-02</flt> <flt>8.0012561e-03</flt> <flt>1.0400787e-02</flt>
<flt>1.2525094e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>8.8807007e+01</flt> <flt>1.0283283e+01</flt> <flt>8.0680574e-02</flt>
<flt>9.0655558e+01</flt> <flt>6.7218354e+00</flt> <flt>7.5147526e-02</flt>
<flt>9.0691835e+01</flt> <flt>1.1279501e+01</flt> <flt>7.8849231e-02</flt>
<flt>9.2395733e+01</flt> <flt>1.0390398e+01</flt> <flt>8.3785049e-02</flt>
<flt>9.5337494e+01</flt> <flt>1.0023343e+01</flt> <flt>8.4628076e-02</flt>
<flt>9.4682284e+01</flt> <flt>6.8127939e+00</flt> <flt>5.9491292e-02</flt>
<flt>4.0886147e-01</flt> <flt>1.7772149e-01</flt> <flt>5.5721084e-02</flt>
<flt>3.9119069e+01</flt> <flt>6.6271412e+00</flt> <flt>-1.2292867e-02</flt>
<flt>3.7730901e+01</flt> <flt>6.9650545e+00</flt> <flt>-1.3667202e-01</flt>
<flt>3.7595501e+01</flt> <flt>6.4924123e+00</flt> <flt>-1.3472260e-01</flt>
<flt>3.6314803e+01</flt> <flt>6.0306774e+00</flt> <flt>-9.3896789e-02</flt>
<flt>3.4828026e+01</flt> <flt>4.3370124e+00</flt> <flt>-6.1019025e-02</flt>
<flt>8.3301214e+00</flt> <flt>0.0000000e+00</flt> <flt>4.1852639e+00</flt>
<flt>1.2916474e+01</flt> <flt>6.0770391e+00</flt> <flt>2.5741701e+01</flt>
<flt>2.8067878e+01</flt> <flt>3.1818354e+01</flt> <flt>3.3338436e+01</flt>
<flt>2.6889997e+01</flt> <flt>2.5621996e+01</flt> <flt>1.9226290e+01</flt>
<flt>8.7704210e+00</flt> <flt>1.1222461e+01</flt> <flt>1.1484930e+01</flt>
<flt>8.5034175e+00</flt> <flt>1.0988859e+01</flt> <flt>1.0267715e+01</flt>
<flt>3.2798599e+00</flt> <flt>-8.1431653e-02</flt> <flt>-1.2214748e-01</flt>
<flt>-1.4448400e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-3.0813343e-01</flt> <flt>-8.0554455e-03</flt>
<flt>3.1042297e+00</flt> <flt>-5.8496793e-01</flt> <flt>1.1191567e+00</flt>
<flt>-4.4764818e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.7706713e+01</flt> <flt>1.3748958e-01</flt> <flt>1.0772539e+01</flt>
<flt>4.5586895e+01</flt> <flt>1.2231073e-01</flt> <flt>1.1019710e+01</flt>
<flt>4.6784475e+01</flt> <flt>1.2564334e-01</flt> <flt>1.1475261e+01</flt>
<flt>4.6380347e+01</flt> <flt>1.2872579e-01</flt> <flt>1.3242702e+01</flt>
<flt>4.5906604e+01</flt> <flt>1.2645283e-01</flt> <flt>1.3450272e+01</flt>
<flt>4.4122187e+01</flt> <flt>1.3068593e-01</flt> <flt>3.6486335e-01</flt>
<flt>1.5859664e-01</flt> <flt>4.9724864e-02</flt> <flt>4.8513286e+00</flt>
<flt>1.4289613e+01</flt> <flt>1.7089443e-01</flt> <flt>4.8744078e+00</flt>
<flt>1.2555709e+01</flt> <flt>1.9798372e-01</flt> <flt>5.0573909e+00</flt>
<flt>1.0460649e+01</flt> <flt>2.1970924e-01</flt> <flt>5.9697739e+00</flt>
<flt>7.6515393e+00</flt> <flt>3.4382832e-01</flt> <flt>5.7134359e+00</flt>
<flt>4.6327553e+00</flt> <flt>3.9317152e-01</flt> <flt>1.5178711e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.6555466e+00</flt> <flt>5.0102345e+00</flt>
<flt>2.8045412e+00</flt> <flt>4.5137954e+00</flt> <flt>3.5370633e+00</flt>
<flt>3.9179458e+00</flt> <flt>2.3073138e+00</flt> <flt>3.2897542e+00</flt>
<flt>3.6602442e+00</flt> <flt>2.6714915e+00</flt> <flt>5.3401464e+00</flt>
<flt>3.8708300e+00</flt> <flt>1.5585634e+00</flt> <flt>3.4975938e+00</flt>
<flt>6.4078767e+00</flt> <flt>5.5884836e+00</flt> <flt>5.5768967e+00</flt>
<flt>-7.2668685e-02</flt> <flt>-1.0900303e-01</flt> <flt>-1.2893589e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-5.6999559e+00</flt> <flt>-7.9427356e+00</flt> <flt>-8.3605595e-01</flt>
<flt>1.7457211e+00</flt> <flt>9.5516157e-02</flt> <flt>-1.5253823e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.0495078e+01</flt>
<flt>8.2645334e-02</flt> <flt>1.3028552e-01</flt> <flt>4.0495033e+01</flt>
<flt>8.3476209e-02</flt> <flt>1.3593826e-01</flt> <flt>4.0495047e+01</flt>
<flt>8.5691137e-02</flt> <flt>1.3442539e-01</flt> <flt>4.0495057e+01</flt>
<flt>9.2230797e-02</flt> <flt>1.3302883e-01</flt> <flt>4.0495051e+01</flt>
<flt>9.2387070e-02</flt> <flt>1.2629514e-01</flt> <flt>4.0495047e+01</flt>
<flt>5.7223624e-03</flt> <flt>2.4873627e-03</flt> <flt>7.7986375e-04</flt>
<flt>-2.2619299e-02</flt> <flt>2.3044464e-01</flt> <flt>2.5040724e+01</flt>
<flt>-1.0862406e-01</flt> <flt>2.9177192e-01</flt> <flt>2.4802433e+01</flt>
<flt>-1.0459935e-01</flt> <flt>3.7253064e-01</flt> <flt>2.4459614e+01</flt>
<flt>-1.2268507e-01</flt> <flt>4.8975594e-01</flt> <flt>2.3285506e+01</flt>
<flt>-9.5836502e-02</flt> <flt>6.2391919e-01</flt> <flt>2.2206446e+01</flt>
<flt>9.0641095e-03</flt> <flt>0.0000000e+00</flt> <flt>9.6816652e-03</flt>
<flt>3.3547643e-02</flt> <flt>2.4214568e-02</flt> <flt>1.5902790e-02</flt>
<flt>1.9804949e-02</flt> <flt>3.5802713e-02</flt> <flt>6.2115562e-03</flt>
<flt>9.1822606e-03</flt> <flt>1.0109003e-02</flt> <flt>1.2183539e-02</flt>
<flt>1.8854564e-02</flt> <flt>1.6265854e-02</flt> <flt>1.0571413e-02</flt>
<flt>1.4433071e-02</flt> <flt>2.4026817e-02</flt> <flt>2.1365678e-02</flt>
<flt>1.7220347e-02</flt> <flt>-1.1397049e-03</flt> <flt>-1.7095574e-03</flt>
<flt>-2.0221759e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.7006036e-02</flt> <flt>2.0722077e-01</flt>
<flt>5.7727960e-02</flt> <flt>8.3802593e-03</flt> <flt>1.0374888e-02</flt>
<flt>1.2512183e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>9.7932270e+01</flt> <flt>7.0407095e+00</flt> <flt>1.6551022e-01</flt>
<flt>9.4926190e+01</flt> <flt>1.2041859e+01</flt> <flt>9.7409318e-02</flt>
<flt>9.7295494e+01</flt> <flt>1.0878645e+01</flt> <flt>1.0574622e-01</flt>
<flt>1.0106743e+02</flt> <flt>1.0238353e+01</flt> <flt>1.1459110e-01</flt>
<flt>1.0095161e+02</flt> <flt>6.6594144e+00</flt> <flt>1.1459605e-01</flt>
<flt>4.1649602e-01</flt> <flt>1.8104003e-01</flt> <flt>5.6761547e-02</flt>
<flt>3.9633051e+01</flt> <flt>6.8112088e+00</flt> <flt>-1.1215795e-02</flt>
<flt>3.8228049e+01</flt> <flt>7.1407725e+00</flt> <flt>-1.3692294e-01</flt>
<flt>3.8092309e+01</flt> <flt>6.6472539e+00</flt> <flt>-1.3479313e-01</flt>
<flt>3.6802499e+01</flt> <flt>6.1596336e+00</flt> <flt>-9.2573332e-02</flt>
<flt>3.5295669e+01</flt> <flt>4.4234872e+00</flt> <flt>-5.8937450e-02</flt>
<flt>8.9488415e+00</flt> <flt>0.0000000e+00</flt> <flt>4.2480596e+00</flt>
<flt>1.3109901e+01</flt> <flt>6.1711165e+00</flt> <flt>2.6091204e+01</flt>
<flt>2.8451894e+01</flt> <flt>3.2299247e+01</flt> <flt>3.4007995e+01</flt>
<flt>2.7988792e+01</flt> <flt>2.6704011e+01</flt> <flt>2.2949290e+01</flt>
<flt>1.2628670e+01</flt> <flt>1.4495817e+01</flt> <flt>1.5449989e+01</flt>
<flt>1.0652507e+01</flt> <flt>1.2276174e+01</flt> <flt>1.0834138e+01</flt>
<flt>3.5868591e+00</flt> <flt>-8.2952202e-02</flt> <flt>-1.2442830e-01</flt>
<flt>-1.4718191e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-3.5295765e-01</flt> <flt>-6.5357437e-02</flt>
<flt>3.1362221e+00</flt> <flt>-5.7955868e-01</flt> <flt>1.1335495e+00</flt>
<flt>-4.5422854e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.8969997e+01</flt> <flt>1.7418749e-01</flt> <flt>6.3175131e+00</flt>
<flt>4.7750050e+01</flt> <flt>1.5477039e-01</flt> <flt>6.7625967e+00</flt>
<flt>4.8141227e+01</flt> <flt>1.4614562e-01</flt> <flt>8.3701528e+00</flt>
<flt>4.8443472e+01</flt> <flt>1.4671934e-01</flt> <flt>8.7234919e+00</flt>
<flt>4.7201505e+01</flt> <flt>1.5915983e-01</flt> <flt>3.4109567e-01</flt>
<flt>1.4826545e-01</flt> <flt>4.6485722e-02</flt> <flt>3.7406984e+00</flt>
<flt>1.3580185e+01</flt> <flt>1.6457480e-01</flt> <flt>3.7956325e+00</flt>
<flt>1.1905422e+01</flt> <flt>1.9354976e-01</flt> <flt>3.9747273e+00</flt>
<flt>9.9026015e+00</flt> <flt>2.1438833e-01</flt> <flt>4.8820089e+00</flt>
<flt>7.2131129e+00</flt> <flt>3.3273996e-01</flt> <flt>4.6706672e+00</flt>
<flt>4.3511278e+00</flt> <flt>3.7939747e-01</flt> <flt>1.2347247e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.4933230e+00</flt> <flt>4.5128869e+00</flt>
<flt>2.5534645e+00</flt> <flt>3.7290649e+00</flt> <flt>2.7149474e+00</flt>
<flt>2.9176401e+00</flt> <flt>1.0509867e+00</flt> <flt>1.3681839e+00</flt>
<flt>1.7603446e+00</flt> <flt>-3.2793473e+00</flt> <flt>-3.7275197e-01</flt>
<flt>-2.1660890e+00</flt> <flt>-1.7604843e-01</flt> <flt>2.7169446e+00</flt>
<flt>5.6608979e+00</flt> <flt>4.6158443e+00</flt> <flt>4.8240923e+00</flt>
<flt>-6.7934952e-02</flt> <flt>-1.0190243e-01</flt> <flt>-1.2053683e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-5.4720668e+00</flt> <flt>-7.6351177e+00</flt> <flt>-8.7692775e-01</flt>
<flt>1.6919520e+00</flt> <flt>6.5417159e-02</flt> <flt>-1.3607370e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.3344763e+01</flt>
<flt>8.4767280e-02</flt> <flt>1.7617341e-01</flt> <flt>4.1690262e+01</flt>
<flt>9.4280339e-02</flt> <flt>1.6769943e-01</flt> <flt>4.1776417e+01</flt>
<flt>1.1403951e-01</flt> <flt>1.6651949e-01</flt> <flt>4.2020856e+01</flt>
<flt>1.4524456e-01</flt> <flt>1.5825219e-01</flt> <flt>4.2211409e+01</flt>
<flt>5.6001827e-03</flt> <flt>2.4342543e-03</flt> <flt>7.6321267e-04</flt>
<flt>-2.4879306e-02</flt> <flt>2.2583664e-01</flt> <flt>2.5040671e+01</flt>
<flt>-1.1086512e-01</flt> <flt>2.8770151e-01</flt> <flt>2.4802374e+01</flt>
<flt>-1.0689526e-01</flt> <flt>3.6912641e-01</flt> <flt>2.4459548e+01</flt>
<flt>-1.2524305e-01</flt> <flt>4.8724170e-01</flt> <flt>2.3285400e+01</flt>
<flt>-9.8286016e-02</flt> <flt>6.2238396e-01</flt> <flt>2.2206324e+01</flt>
<flt>1.6057335e-02</flt> <flt>0.0000000e+00</flt> <flt>9.0836702e-03</flt>
<flt>3.1732892e-02</flt> <flt>2.3220563e-02</flt> <flt>1.3999432e-02</flt>
<flt>1.8152121e-02</flt> <flt>3.3915323e-02</flt> <flt>4.6338042e-03</flt>
<flt>6.9573138e-03</flt> <flt>7.7953513e-03</flt> <flt>7.7945907e-03</flt>
<flt>1.8892815e-02</flt> <flt>1.3169468e-02</flt> <flt>5.3980781e-02</flt>
<flt>4.3053687e-02</flt> <flt>3.8792130e-02</flt> <flt>2.1864331e-02</flt>
<flt>1.4562390e-02</flt> <flt>-1.1153708e-03</flt> <flt>-1.6730562e-03</flt>
<flt>-1.9789999e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.8800056e-02</flt> <flt>2.0971274e-01</flt>
<flt>5.7931684e-02</flt> <flt>7.8436229e-03</flt> <flt>1.0323808e-02</flt>
<flt>1.2568484e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>9.8098822e+01</flt> <flt>1.1235548e+01</flt> <flt>8.6569612e-02</flt>
<flt>1.0034597e+02</flt> <flt>9.9420303e+00</flt> <flt>9.6578674e-02</flt>
<flt>1.0310532e+02</flt> <flt>9.6249775e+00</flt> <flt>1.0199404e-01</flt>
<flt>1.0151924e+02</flt> <flt>6.2077901e+00</flt> <flt>4.6953599e-02</flt>
<flt>4.1907055e-01</flt> <flt>1.8215911e-01</flt> <flt>5.7112414e-02</flt>
<flt>3.9732880e+01</flt> <flt>6.8937601e+00</flt> <flt>-1.0405966e-02</flt>
<flt>3.8325287e+01</flt> <flt>7.2155312e+00</flt> <flt>-1.3622332e-01</flt>
<flt>3.8190175e+01</flt> <flt>6.7108811e+00</flt> <flt>-1.3398384e-01</flt>
<flt>3.6902318e+01</flt> <flt>6.2086705e+00</flt> <flt>-9.1079639e-02</flt>
<flt>3.5391343e+01</flt> <flt>4.4545128e+00</flt> <flt>-5.7139275e-02</flt>
<flt>8.7573521e+00</flt> <flt>0.0000000e+00</flt> <flt>4.2643823e+00</flt>
<flt>1.3159700e+01</flt> <flt>6.1967668e+00</flt> <flt>2.6162854e+01</flt>
<flt>2.8519763e+01</flt> <flt>3.2363168e+01</flt> <flt>3.4017635e+01</flt>
<flt>2.7854404e+01</flt> <flt>2.6570026e+01</flt> <flt>2.2056704e+01</flt>
<flt>1.1749467e+01</flt> <flt>1.3839255e+01</flt> <flt>1.8320914e+01</flt>
<flt>9.5858087e+00</flt> <flt>1.1435145e+01</flt> <flt>1.1407153e+01</flt>
<flt>4.2110284e+00</flt> <flt>-8.3464964e-02</flt> <flt>-1.2519745e-01</flt>
<flt>-1.4809170e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-3.8133827e-01</flt> <flt>-1.0408455e-01</flt>
<flt>3.1381928e+00</flt> <flt>-5.7218958e-01</flt> <flt>1.1361946e+00</flt>
<flt>-4.5584378e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.4536541e+01</flt> <flt>1.8073489e-01</flt> <flt>1.2588368e+01</flt>
<flt>5.2765223e+01</flt> <flt>2.0037124e-01</flt> <flt>1.5225794e+01</flt>
<flt>5.1105644e+01</flt> <flt>1.9731055e-01</flt> <flt>1.5516664e+01</flt>
<flt>4.8418624e+01</flt> <flt>2.0269448e-01</flt> <flt>3.6470995e-01</flt>
<flt>1.5852996e-01</flt> <flt>4.9703959e-02</flt> <flt>5.5399977e+00</flt>
<flt>1.4091140e+01</flt> <flt>1.6664619e-01</flt> <flt>5.5340706e+00</flt>
<flt>1.2404739e+01</flt> <flt>1.9055101e-01</flt> <flt>5.7099954e+00</flt>
<flt>1.0349010e+01</flt> <flt>2.1180811e-01</flt> <flt>6.5747667e+00</flt>
<flt>7.5961637e+00</flt> <flt>3.3385992e-01</flt> <flt>6.2939386e+00</flt>
<flt>4.6132871e+00</flt> <flt>3.8272260e-01</flt> <flt>1.6633040e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.7029544e+00</flt> <flt>5.1585712e+00</flt>
<flt>2.8639920e+00</flt> <flt>4.9345383e+00</flt> <flt>4.0172538e+00</flt>
<flt>4.4251336e+00</flt> <flt>2.7288704e+00</flt> <flt>3.1298926e+00</flt>
<flt>3.4690457e+00</flt> <flt>5.3515087e-02</flt> <flt>2.5638578e+00</flt>
<flt>5.3876093e+00</flt> <flt>1.0412334e+01</flt> <flt>6.6987631e+00</flt>
<flt>8.3143919e+00</flt> <flt>7.0606620e+00</flt> <flt>6.0020725e+00</flt>
<flt>-7.2638134e-02</flt> <flt>-1.0895720e-01</flt> <flt>-1.2888168e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-5.5728981e+00</flt> <flt>-7.7570443e+00</flt> <flt>-7.5283629e-01</flt>
<flt>1.6928765e+00</flt> <flt>1.1623090e-01</flt> <flt>-1.5814852e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.3596084e+01</flt>
<flt>1.0067065e-01</flt> <flt>1.8359246e-01</flt> <flt>4.3496775e+01</flt>
<flt>1.1648058e-01</flt> <flt>1.7769590e-01</flt> <flt>4.3215107e+01</flt>
<flt>9.9818245e-02</flt> <flt>1.6592809e-01</flt> <flt>4.2996206e+01</flt>
<flt>5.6548757e-03</flt> <flt>2.4580279e-03</flt> <flt>7.7066642e-04</flt>
<flt>-2.1272807e-02</flt> <flt>2.2717634e-01</flt> <flt>2.5040679e+01</flt>
<flt>-1.0737604e-01</flt> <flt>2.8897628e-01</flt> <flt>2.4802373e+01</flt>
<flt>-1.0340785e-01</flt> <flt>3.7024742e-01</flt> <flt>2.4459548e+01</flt>
<flt>-1.2181575e-01</flt> <flt>4.8817124e-01</flt> <flt>2.3285410e+01</flt>
<flt>-9.4999678e-02</flt> <flt>6.2300538e-01</flt> <flt>2.2206340e+01</flt>
<flt>1.0925164e-02</flt> <flt>0.0000000e+00</flt> <flt>9.5334717e-03</flt>
<flt>3.3113487e-02</flt> <flt>2.3895282e-02</flt> <flt>1.6432693e-02</flt>
<flt>2.0646842e-02</flt> <flt>3.6439260e-02</flt> <flt>6.0248787e-03</flt>
<flt>4.6070226e-03</flt> <flt>5.3820898e-03</flt> <flt>-1.2864371e-02</flt>
<flt>-6.3813510e-03</flt> <flt>1.0082936e-02</flt> <flt>7.0064209e-02</flt>
<flt>4.0872364e-02</flt> <flt>3.9184030e-02</flt> <flt>2.6767538e-02</flt>
<flt>1.6202998e-02</flt> <flt>-1.1262638e-03</flt> <flt>-1.6893957e-03</flt>
<flt>-1.9983274e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.8465296e-02</flt> <flt>2.0928227e-01</flt>
<flt>5.8151803e-02</flt> <flt>7.8880778e-03</flt> <flt>1.0424645e-02</flt>
<flt>1.2521964e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.0646922e+02</flt> <flt>1.3461547e+01</flt> <flt>5.8156054e-02</flt>
<flt>1.1001405e+02</flt> <flt>1.2422413e+01</flt> <flt>7.8459392e-02</flt>
<flt>1.0736387e+02</flt> <flt>8.2204872e+00</flt> <flt>-4.0261928e-03</flt>
<flt>4.2841870e-01</flt> <flt>1.8622250e-01</flt> <flt>5.8386412e-02</flt>
<flt>4.0456775e+01</flt> <flt>7.0927960e+00</flt> <flt>-9.6556287e-03</flt>
<flt>3.9024602e+01</flt> <flt>7.4107462e+00</flt> <flt>-1.3753343e-01</flt>
<flt>3.8888118e+01</flt> <flt>6.8857974e+00</flt> <flt>-1.3513600e-01</flt>
<flt>3.7582639e+01</flt> <flt>6.3594315e+00</flt> <flt>-9.0800910e-02</flt>
<flt>3.6043743e+01</flt> <flt>4.5579988e+00</flt> <flt>-5.5995345e-02</flt>
<flt>9.0430351e+00</flt> <flt>0.0000000e+00</flt> <flt>4.3482420e+00</flt>
<flt>1.3417976e+01</flt> <flt>6.3208058e+00</flt> <flt>2.6646866e+01</flt>
<flt>2.9040872e+01</flt> <flt>3.2957740e+01</flt> <flt>3.4647230e+01</flt>
<flt>2.8421956e+01</flt> <flt>2.7116738e+01</flt> <flt>2.2740615e+01</flt>
<flt>1.2214581e+01</flt> <flt>1.4814987e+01</flt> <flt>2.3657249e+01</flt>
<flt>1.5446256e+01</flt> <flt>1.3268630e+01</flt> <flt>1.3382666e+01</flt>
<flt>5.2325615e+00</flt> <flt>-8.5326804e-02</flt> <flt>-1.2799021e-01</flt>
<flt>-1.5139516e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-4.1915872e-01</flt> <flt>-1.4928623e-01</flt>
<flt>3.1887096e+00</flt> <flt>-5.7269955e-01</flt> <flt>1.1566590e+00</flt>
<flt>-4.6467788e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>6.0646581e+01</flt> <flt>4.3057492e-02</flt> <flt>1.5897295e+01</flt>
<flt>5.6962119e+01</flt> <flt>6.8320653e-02</flt> <flt>1.6086089e+01</flt>
<flt>5.3038747e+01</flt> <flt>9.0054341e-02</flt> <flt>3.5928657e-01</flt>
<flt>1.5617256e-01</flt> <flt>4.8964842e-02</flt> <flt>5.2258978e+00</flt>
<flt>1.3946167e+01</flt> <flt>1.6557097e-01</flt> <flt>5.2297865e+00</flt>
<flt>1.2269152e+01</flt> <flt>1.9018480e-01</flt> <flt>5.4054374e+00</flt>
<flt>1.0231093e+01</flt> <flt>2.1127985e-01</flt> <flt>6.2731932e+00</flt>
<flt>7.5007040e+00</flt> <flt>3.3219264e-01</flt> <flt>6.0047932e+00</flt>
<flt>4.5505636e+00</flt> <flt>3.8048288e-01</flt> <flt>1.5882233e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.6617059e+00</flt> <flt>5.0318559e+00</flt>
<flt>2.8013658e+00</flt> <flt>4.7183802e+00</flt> <flt>3.7875967e+00</flt>
<flt>4.1532345e+00</flt> <flt>2.4091603e+00</flt> <flt>2.7177731e+00</flt>
<flt>3.0645448e+00</flt> <flt>-1.0166959e+00</flt> <flt>5.8384280e-01</flt>
<flt>2.4570530e+00</flt> <flt>6.3708428e+00</flt> <flt>4.8537155e+00</flt>
<flt>9.7352502e+00</flt> <flt>9.0755598e+00</flt> <flt>6.3157182e+00</flt>
<flt>-7.1557977e-02</flt> <flt>-1.0733696e-01</flt> <flt>-1.2696516e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-5.5318482e+00</flt> <flt>-7.7028693e+00</flt> <flt>-7.6944183e-01</flt>
<flt>1.6851848e+00</flt> <flt>1.0753968e-01</flt> <flt>-1.5389315e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.5347137e+01</flt>
<flt>7.6606964e-02</flt> <flt>7.3665323e-02</flt> <flt>4.4790270e+01</flt>
<flt>5.0648896e-02</flt> <flt>8.5279312e-02</flt> <flt>4.4357792e+01</flt>
<flt>5.6839626e-03</flt> <flt>2.4706712e-03</flt> <flt>7.7463048e-04</flt>
<flt>-2.0263541e-02</flt> <flt>2.2814204e-01</flt> <flt>2.5040689e+01</flt>
<flt>-1.0639107e-01</flt> <flt>2.8984591e-01</flt> <flt>2.4802382e+01</flt>
<flt>-1.0241459e-01</flt> <flt>3.7098469e-01</flt> <flt>2.4459559e+01</flt>
<flt>-1.2079231e-01</flt> <flt>4.8873421e-01</flt> <flt>2.3285429e+01</flt>
<flt>-9.4018845e-02</flt> <flt>6.2335891e-01</flt> <flt>2.2206362e+01</flt>
<flt>1.0948593e-02</flt> <flt>0.0000000e+00</flt> <flt>9.7070324e-03</flt>
<flt>3.3644617e-02</flt> <flt>2.4170984e-02</flt> <flt>1.7181721e-02</flt>
<flt>2.1432328e-02</flt> <flt>3.7505136e-02</flt> <flt>7.7344843e-03</flt>
<flt>8.2159831e-03</flt> <flt>8.9741388e-03</flt> <flt>1.2177562e-03</flt>
<flt>2.3120996e-02</flt> <flt>5.1049022e-02</flt> <flt>1.0753730e-01</flt>
<flt>4.3949700e-02</flt> <flt>1.0228927e-02</flt> <flt>-1.8757182e-02</flt>
<flt>2.9888419e-03</flt> <flt>-1.1320570e-03</flt> <flt>-1.6980854e-03</flt>
<flt>-2.0086061e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.8123250e-02</flt> <flt>2.0881343e-01</flt>
<flt>5.8159840e-02</flt> <flt>7.9802806e-03</flt> <flt>1.0450965e-02</flt>
<flt>1.2504689e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.2144058e+02</flt> <flt>1.5778189e+01</flt> <flt>1.0682238e-01</flt>
<flt>1.1682434e+02</flt> <flt>1.0125831e+01</flt> <flt>-3.8520807e-02</flt>
<flt>4.5133109e-01</flt> <flt>1.9618193e-01</flt> <flt>6.1508994e-02</flt>
<flt>4.1721805e+01</flt> <flt>7.7225359e+00</flt> <flt>-4.7350738e-03</flt>
<flt>4.0250763e+01</flt> <flt>7.9966361e+00</flt> <flt>-1.3532362e-01</flt>
<flt>4.0116063e+01</flt> <flt>7.3935860e+00</flt> <flt>-1.3220045e-01</flt>
<flt>3.8802211e+01</flt> <flt>6.7674038e+00</flt> <flt>-8.2872667e-02</flt>
<flt>3.7213016e+01</flt> <flt>4.8245619e+00</flt> <flt>-4.5607594e-02</flt>
<flt>9.5211686e+00</flt> <flt>0.0000000e+00</flt> <flt>4.5185910e+00</flt>
<flt>1.3940693e+01</flt> <flt>6.5805150e+00</flt> <flt>2.7520299e+01</flt>
<flt>2.9952259e+01</flt> <flt>3.3994299e+01</flt> <flt>3.5701893e+01</flt>
<flt>2.9390500e+01</flt> <flt>2.8060029e+01</flt> <flt>2.3837947e+01</flt>
<flt>1.3496115e+01</flt> <flt>1.6467715e+01</flt> <flt>2.5651745e+01</flt>
<flt>2.4489935e+01</flt> <flt>2.1012176e+01</flt> <flt>1.6321557e+01</flt>
<flt>6.9286864e+00</flt> <flt>-8.9890194e-02</flt> <flt>-1.3483529e-01</flt>
<flt>-1.5949197e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-6.0376762e-01</flt> <flt>-3.9452089e-01</flt>
<flt>3.2514297e+00</flt> <flt>-5.3552920e-01</flt> <flt>1.1915153e+00</flt>
<flt>-4.8214672e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>6.3311828e+01</flt> <flt>9.0337635e-02</flt> <flt>1.6289332e+01</flt>
<flt>5.8007403e+01</flt> <flt>1.2124182e-01</flt> <flt>3.5538091e-01</flt>
<flt>1.5447487e-01</flt> <flt>4.8432564e-02</flt> <flt>5.1410852e+00</flt>
<flt>1.3802367e+01</flt> <flt>1.6394142e-01</flt> <flt>5.1461073e+00</flt>
<flt>1.2141686e+01</flt> <flt>1.8841632e-01</flt> <flt>5.3201318e+00</flt>
<flt>1.0124223e+01</flt> <flt>2.0930067e-01</flt> <flt>6.1803694e+00</flt>
<flt>7.4212815e+00</flt> <flt>3.2898072e-01</flt> <flt>5.9158844e+00</flt>
<flt>4.5018066e+00</flt> <flt>3.7676461e-01</flt> <flt>1.5352819e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.6418097e+00</flt> <flt>4.9713146e+00</flt>
<flt>2.7686225e+00</flt> <flt>4.6494035e+00</flt> <flt>3.7222846e+00</flt>
<flt>4.0678622e+00</flt> <flt>2.2897824e+00</flt> <flt>2.4628283e+00</flt>
<flt>2.8083133e+00</flt> <flt>-1.9776271e+00</flt> <flt>-1.5036399e+00</flt>
<flt>-4.0308348e-01</flt> <flt>4.5326115e+00</flt> <flt>4.7625734e+00</flt>
<flt>1.1266393e+01</flt> <flt>1.1082529e+01</flt> <flt>6.4452235e+00</flt>
<flt>-7.0780098e-02</flt> <flt>-1.0617015e-01</flt> <flt>-1.2558497e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-5.4767679e+00</flt> <flt>-7.6265276e+00</flt> <flt>-7.6443730e-01</flt>
<flt>1.6689786e+00</flt> <flt>1.0552918e-01</flt> <flt>-1.5199017e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.9257294e+01</flt>
<flt>3.2240548e-02</flt> <flt>9.9361648e-02</flt> <flt>4.8218573e+01</flt>
<flt>5.6699118e-03</flt> <flt>2.4645637e-03</flt> <flt>7.7271559e-04</flt>
<flt>-2.0100604e-02</flt> <flt>2.2749429e-01</flt> <flt>2.5040680e+01</flt>
<flt>-1.0624370e-01</flt> <flt>2.8928862e-01</flt> <flt>2.4802370e+01</flt>
<flt>-1.0227780e-01</flt> <flt>3.7052754e-01</flt> <flt>2.4459546e+01</flt>
<flt>-1.2071458e-01</flt> <flt>4.8841314e-01</flt> <flt>2.3285410e+01</flt>
<flt>-9.3943698e-02</flt> <flt>6.2317163e-01</flt> <flt>2.2206341e+01</flt>
<flt>1.2222989e-02</flt> <flt>0.0000000e+00</flt> <flt>9.6672322e-03</flt>
<flt>3.3526972e-02</flt> <flt>2.4093109e-02</flt> <flt>1.7223797e-02</flt>
<flt>2.1555838e-02</flt> <flt>3.7679123e-02</flt> <flt>8.1204469e-03</flt>
<flt>8.8041453e-03</flt> <flt>9.5280642e-03</flt> <flt>3.4872755e-03</flt>
<flt>2.4276845e-02</flt> <flt>4.9655772e-02</flt> <flt>1.1548818e-01</flt>
<flt>6.2747916e-02</flt> <flt>2.2186697e-02</flt> <flt>-2.4080497e-02</flt>
<flt>-3.5140692e-03</flt> <flt>-1.1292585e-03</flt> <flt>-1.6938877e-03</flt>
<flt>-2.0036408e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.8405880e-02</flt> <flt>2.0921164e-01</flt>
<flt>5.8233999e-02</flt> <flt>7.8866655e-03</flt> <flt>1.0457797e-02</flt>
<flt>1.2507690e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.2244150e+02</flt> <flt>1.0946945e+01</flt> <flt>2.1577174e-01</flt>
<flt>4.5007849e-01</flt> <flt>1.9563745e-01</flt> <flt>6.1338284e-02</flt>
<flt>4.1416406e+01</flt> <flt>7.7539362e+00</flt> <flt>-3.5749442e-03</flt>
<flt>3.9957407e+01</flt> <flt>8.0144361e+00</flt> <flt>-1.3293003e-01</flt>
<flt>3.9824998e+01</flt> <flt>7.4025046e+00</flt> <flt>-1.2968946e-01</flt>
<flt>3.8527757e+01</flt> <flt>6.7629398e+00</flt> <flt>-7.9945443e-02</flt>
<flt>3.6949725e+01</flt> <flt>4.8159815e+00</flt> <flt>-4.2657604e-02</flt>
<flt>9.6471869e+00</flt> <flt>0.0000000e+00</flt> <flt>4.4929094e+00</flt>
<flt>1.3860845e+01</flt> <flt>6.5456992e+00</flt> <flt>2.7327603e+01</flt>
<flt>2.9734403e+01</flt> <flt>3.3749633e+01</flt> <flt>3.5445519e+01</flt>
<flt>2.9226546e+01</flt> <flt>2.7908988e+01</flt> <flt>2.3904706e+01</flt>
<flt>1.3949571e+01</flt> <flt>1.6732109e+01</flt> <flt>2.3375532e+01</flt>
<flt>2.0881585e+01</flt> <flt>1.9229095e+01</flt> <flt>1.7872468e+01</flt>
<flt>8.3138754e+00</flt> <flt>-8.9640716e-02</flt> <flt>-1.3446107e-01</flt>
<flt>-1.5904932e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-6.3631249e-01</flt> <flt>-4.4348304e-01</flt>
<flt>3.2196578e+00</flt> <flt>-5.1973811e-01</flt> <flt>1.1825110e+00</flt>
<flt>-4.7925091e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.8273879e+01</flt> <flt>1.4253762e-01</flt> <flt>3.3139274e-01</flt>
<flt>1.4404784e-01</flt> <flt>4.5163372e-02</flt> <flt>3.7649000e+00</flt>
<flt>1.3157483e+01</flt> <flt>1.5910307e-01</flt> <flt>3.8127883e+00</flt>
<flt>1.1539206e+01</flt> <flt>1.8665378e-01</flt> <flt>3.9854684e+00</flt>
<flt>9.6006296e+00</flt> <flt>2.0681273e-01</flt> <flt>4.8580105e+00</flt>
<flt>6.9980630e+00</flt> <flt>3.2141666e-01</flt> <flt>4.6480293e+00</flt>
<flt>4.2240410e+00</flt> <flt>3.6666001e-01</flt> <flt>1.1868232e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.4598884e+00</flt> <flt>4.4128479e+00</flt>
<flt>2.4922197e+00</flt> <flt>3.7031459e+00</flt> <flt>2.7308078e+00</flt>
<flt>2.9393939e+00</flt> <flt>1.1341028e+00</flt> <flt>1.4002292e+00</flt>
<flt>1.7748075e+00</flt> <flt>-3.2115244e+00</flt> <flt>-3.1756740e+00</flt>
<flt>-2.6383856e+00</flt> <flt>2.3919138e+00</flt> <flt>2.7849917e+00</flt>
<flt>4.9977605e+00</flt> <flt>6.7096698e+00</flt> <flt>5.5542786e+00</flt>
<flt>-6.6002450e-02</flt> <flt>-9.9003675e-02</flt> <flt>-1.1710800e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-5.2928334e+00</flt> <flt>-7.3834442e+00</flt> <flt>-8.3631223e-01</flt>
<flt>1.6339682e+00</flt> <flt>6.7480968e-02</flt> <flt>-1.3327591e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.1219823e+01</flt>
<flt>5.5961495e-03</flt> <flt>2.4325012e-03</flt> <flt>7.6266300e-04</flt>
<flt>-3.1869632e-02</flt> <flt>2.2761158e-01</flt> <flt>2.5040711e+01</flt>
<flt>-1.1756449e-01</flt> <flt>2.8902588e-01</flt> <flt>2.4802445e+01</flt>
<flt>-1.1352655e-01</flt> <flt>3.7008779e-01</flt> <flt>2.4459624e+01</flt>
<flt>-1.3141011e-01</flt> <flt>4.8768094e-01</flt> <flt>2.3285494e+01</flt>
<flt>-1.0420321e-01</flt> <flt>6.2250871e-01</flt> <flt>2.2206423e+01</flt>
<flt>1.7467957e-02</flt> <flt>0.0000000e+00</flt> <flt>8.5853019e-03</flt>
<flt>3.0173254e-02</flt> <flt>2.2584972e-02</flt> <flt>9.6908699e-03</flt>
<flt>1.3156991e-02</flt> <flt>2.8257703e-02</flt> <flt>-1.5920182e-03</flt>
<flt>2.5477543e-03</flt> <flt>3.7262004e-03</flt> <flt>6.3073139e-03</flt>
<flt>3.9182960e-02</flt> <flt>5.5032828e-02</flt> <flt>3.7792898e-02</flt>
<flt>-5.2849060e-02</flt> <flt>-3.5662839e-02</flt> <flt>2.5371498e-02</flt>
<flt>4.0537745e-02</flt> <flt>-1.1145675e-03</flt> <flt>-1.6718512e-03</flt>
<flt>-1.9775746e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.7611106e-02</flt> <flt>2.0796920e-01</flt>
<flt>5.7108692e-02</flt> <flt>8.3476665e-03</flt> <flt>1.0114313e-02</flt>
<flt>1.2627157e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>7.3935376e+00</flt> <flt>2.1282337e+00</flt> <flt>9.6779373e-01</flt>
<flt>3.6805282e-01</flt> <flt>5.5445362e-01</flt> <flt>7.1903126e-03</flt>
<flt>3.7135957e-01</flt> <flt>5.7321570e-01</flt> <flt>8.0605462e-03</flt>
<flt>3.9682521e-01</flt> <flt>4.8208652e-01</flt> <flt>8.9977677e-03</flt>
<flt>4.3325352e-01</flt> <flt>3.5655854e-01</flt> <flt>1.4501225e-02</flt>
<flt>4.1522836e-01</flt> <flt>2.1967816e-01</flt> <flt>1.6765608e-02</flt>
<flt>4.1964824e-02</flt> <flt>0.0000000e+00</flt> <flt>6.2356960e-02</flt>
<flt>1.8886258e-01</flt> <flt>9.9911172e-02</flt> <flt>2.3531859e-01</flt>
<flt>1.7666755e-01</flt> <flt>1.1190929e-01</flt> <flt>5.1130779e-02</flt>
<flt>4.4260392e-02</flt> <flt>4.2194232e-02</flt> <flt>5.3627734e-02</flt>
<flt>6.3913890e-02</flt> <flt>6.3314794e-02</flt> <flt>5.1567061e-02</flt>
<flt>5.5048985e-02</flt> <flt>8.5039857e-02</flt> <flt>7.6820786e-02</flt>
<flt>5.0127603e-02</flt> <flt>1.9287782e-01</flt> <flt>2.8931674e-01</flt>
<flt>-1.9301326e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>8.4193937e-01</flt> <flt>2.5941626e-01</flt>
<flt>8.0159204e-02</flt> <flt>8.5139257e-02</flt> <flt>1.1853637e-02</flt>
<flt>-8.6920656e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.1109693e+00</flt> <flt>2.9686232e-01</flt> <flt>1.5998302e-01</flt>
<flt>2.4100662e-01</flt> <flt>3.1254425e-03</flt> <flt>1.6142038e-01</flt>
<flt>2.4916201e-01</flt> <flt>3.5037106e-03</flt> <flt>1.7248963e-01</flt>
<flt>2.0955052e-01</flt> <flt>3.9110964e-03</flt> <flt>1.8832408e-01</flt>
<flt>1.5498676e-01</flt> <flt>6.3033067e-03</flt> <flt>1.8048901e-01</flt>
<flt>9.5488405e-02</flt> <flt>7.2875751e-03</flt> <flt>1.8241021e-02</flt>
<flt>0.0000000e+00</flt> <flt>2.7104954e-02</flt> <flt>8.2093671e-02</flt>
<flt>4.3428797e-02</flt> <flt>1.0228689e-01</flt> <flt>7.6792807e-02</flt>
<flt>4.8644068e-02</flt> <flt>2.2225225e-02</flt> <flt>1.9238845e-02</flt>
<flt>1.8340739e-02</flt> <flt>2.3310586e-02</flt> <flt>2.7781712e-02</flt>
<flt>2.7521300e-02</flt> <flt>2.2414865e-02</flt> <flt>2.3928367e-02</flt>
<flt>3.6964622e-02</flt> <flt>3.3392005e-02</flt> <flt>2.1789170e-02</flt>
<flt>-7.0904954e-01</flt> <flt>-1.0635743e+00</flt> <flt>-1.1664149e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.6596922e-01</flt> <flt>1.1276153e-01</flt> <flt>3.4843129e-02</flt>
<flt>3.7007829e-02</flt> <flt>5.1524688e-03</flt> <flt>-3.7782157e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.9959806e-01</flt>
<flt>5.0159537e-02</flt> <flt>7.5562896e-02</flt> <flt>9.7992117e-04</flt>
<flt>5.0610193e-02</flt> <flt>7.8119859e-02</flt> <flt>1.0985197e-03</flt>
<flt>5.4080740e-02</flt> <flt>6.5700452e-02</flt> <flt>1.2262475e-03</flt>
<flt>5.9045319e-02</flt> <flt>4.8593055e-02</flt> <flt>1.9762781e-03</flt>
<flt>5.6588787e-02</flt> <flt>2.9938515e-02</flt> <flt>2.2848762e-03</flt>
<flt>5.7191143e-03</flt> <flt>0.0000000e+00</flt> <flt>8.4982265e-03</flt>
<flt>2.5738860e-02</flt> <flt>1.3616247e-02</flt> <flt>3.2070047e-02</flt>
<flt>2.4076878e-02</flt> <flt>1.5251393e-02</flt> <flt>6.9682830e-03</flt>
<flt>6.0319624e-03</flt> <flt>5.7503789e-03</flt> <flt>7.3085768e-03</flt>
<flt>8.7104105e-03</flt> <flt>8.6287636e-03</flt> <flt>7.0277411e-03</flt>
<flt>7.5022699e-03</flt> <flt>1.1589532e-02</flt> <flt>1.0469408e-02</flt>
<flt>6.8315666e-03</flt> <flt>-2.8013552e-03</flt> <flt>-4.2020327e-03</flt>
<flt>-6.6017089e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.1474247e-01</flt> <flt>3.5354164e-02</flt>
<flt>1.0924379e-02</flt> <flt>1.1603078e-02</flt> <flt>1.6154555e-03</flt>
<flt>-1.1845854e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.4966877e+01</flt> <flt>3.8996503e+00</flt> <flt>4.5836374e-01</flt>
<flt>4.3367219e+01</flt> <flt>5.2314715e+00</flt> <flt>3.0147231e-01</flt>
<flt>4.3265444e+01</flt> <flt>5.1839620e+00</flt> <flt>2.9148103e-01</flt>
<flt>4.1549145e+01</flt> <flt>5.3006178e+00</flt> <flt>2.8568700e-01</flt>
<flt>3.9852646e+01</flt> <flt>4.0302414e+00</flt> <flt>2.9048341e-01</flt>
<flt>3.6552879e+00</flt> <flt>0.0000000e+00</flt> <flt>3.6957581e+00</flt>
<flt>1.1192143e+01</flt> <flt>5.3256549e+00</flt> <flt>2.0536047e+01</flt>
<flt>1.4133347e+01</flt> <flt>5.6064830e+00</flt> <flt>4.2982643e+00</flt>
<flt>3.6388066e+00</flt> <flt>3.0349928e+00</flt> <flt>4.3112460e+00</flt>
<flt>3.2367080e+00</flt> <flt>4.3134323e+00</flt> <flt>4.7458064e+00</flt>
<flt>3.6255518e+00</flt> <flt>4.8094753e+00</flt> <flt>4.5003566e+00</flt>
<flt>1.4315098e+00</flt> <flt>-7.3303922e-02</flt> <flt>-1.0995588e-01</flt>
<flt>-1.3006298e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.6855797e+00</flt> <flt>5.2726880e+00</flt>
<flt>4.4429294e+00</flt> <flt>-1.0391551e+00</flt> <flt>1.3149371e+00</flt>
<flt>-4.9273741e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.1313015e+01</flt> <flt>1.9768848e-01</flt> <flt>4.3805391e+00</flt>
<flt>2.1407777e+01</flt> <flt>2.6829447e-01</flt> <flt>5.3460929e+00</flt>
<flt>1.7812704e+01</flt> <flt>3.0744099e-01</flt> <flt>7.1843257e+00</flt>
<flt>1.2832145e+01</flt> <flt>5.2540587e-01</flt> <flt>6.8769550e+00</flt>
<flt>7.7216467e+00</flt> <flt>6.1284090e-01</flt> <flt>7.8046260e-01</flt>
<flt>0.0000000e+00</flt> <flt>1.6433851e+00</flt> <flt>4.9777398e+00</flt>
<flt>2.7991357e+00</flt> <flt>4.3656207e+00</flt> <flt>3.6353884e+00</flt>
<flt>3.2352365e+00</flt> <flt>9.9423688e-01</flt> <flt>8.8346453e-01</flt>
<flt>9.6314130e-01</flt> <flt>1.0976616e+00</flt> <flt>1.8380396e+00</flt>
<flt>1.5123296e+00</flt> <flt>8.8823267e-01</flt> <flt>1.3496569e+00</flt>
<flt>2.3054458e+00</flt> <flt>2.0392356e+00</flt> <flt>1.7500464e+00</flt>
<flt>-1.1042878e-01</flt> <flt>-1.6564318e-01</flt> <flt>-1.9593355e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-1.6204801e-01</flt> <flt>6.8406109e+00</flt> <flt>1.7437991e+00</flt>
<flt>3.5676256e+00</flt> <flt>1.4569133e-01</flt> <flt>-2.2582437e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.8807994e+01</flt>
<flt>3.3958373e-01</flt> <flt>2.8802434e-01</flt> <flt>2.8531795e+01</flt>
<flt>3.3932461e-01</flt> <flt>3.9832214e-01</flt> <flt>2.8137151e+01</flt>
<flt>2.9028882e-01</flt> <flt>5.5908066e-01</flt> <flt>2.6785448e+01</flt>
<flt>3.0363989e-01</flt> <flt>7.2458553e-01</flt> <flt>2.5543846e+01</flt>
<flt>9.1518957e-04</flt> <flt>0.0000000e+00</flt> <flt>7.7388332e-03</flt>
<flt>2.7574830e-02</flt> <flt>2.2775149e-02</flt> <flt>-1.1329858e-02</flt>
<flt>1.1235349e-03</flt> <flt>2.4743606e-02</flt> <flt>1.3687008e-03</flt>
<flt>2.1277327e-03</flt> <flt>4.6465673e-03</flt> <flt>3.3038562e-03</flt>
<flt>1.5487338e-02</flt> <flt>8.6439804e-03</flt> <flt>-4.1605992e-04</flt>
<flt>8.2748002e-03</flt> <flt>1.7572112e-02</flt> <flt>1.4931704e-02</flt>
<flt>1.8849641e-02</flt> <flt>-1.4320719e-03</flt> <flt>-2.1481079e-03</flt>
<flt>-2.5409220e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.4748912e-02</flt> <flt>2.9832902e-01</flt>
<flt>1.1351661e-01</flt> <flt>-1.9025451e-02</flt> <flt>2.6126103e-02</flt>
<flt>9.9776261e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.3707384e+01</flt> <flt>5.6548574e+00</flt> <flt>1.2395174e+00</flt>
<flt>5.3614127e+01</flt> <flt>5.7486833e+00</flt> <flt>1.2133919e+00</flt>
<flt>5.1416756e+01</flt> <flt>6.0892127e+00</flt> <flt>1.1558658e+00</flt>
<flt>4.9319580e+01</flt> <flt>4.7237730e+00</flt> <flt>1.1201997e+00</flt>
<flt>3.5279144e+00</flt> <flt>0.0000000e+00</flt> <flt>3.5793732e+00</flt>
<flt>1.0839684e+01</flt> <flt>5.1641678e+00</flt> <flt>1.9820221e+01</flt>
<flt>1.3649843e+01</flt> <flt>5.4406732e+00</flt> <flt>4.1495968e+00</flt>
<flt>3.5135522e+00</flt> <flt>2.9338030e+00</flt> <flt>4.1635828e+00</flt>
<flt>3.1405470e+00</flt> <flt>4.1716972e+00</flt> <flt>4.5786193e+00</flt>
<flt>3.5075578e+00</flt> <flt>4.6604168e+00</flt> <flt>4.3591674e+00</flt>
<flt>1.4025653e+00</flt> <flt>-7.3962518e-02</flt> <flt>-1.1094378e-01</flt>
<flt>-1.3123153e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.9057586e+00</flt> <flt>7.1020472e+00</flt>
<flt>5.8609910e+00</flt> <flt>-1.3859207e+00</flt> <flt>1.6401485e+00</flt>
<flt>-6.0352005e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.7708046e+01</flt> <flt>3.2789929e-01</flt> <flt>8.1073423e+00</flt>
<flt>2.3159967e+01</flt> <flt>3.7812680e-01</flt> <flt>1.0644459e+01</flt>
<flt>1.6584172e+01</flt> <flt>6.5847360e-01</flt> <flt>1.0206723e+01</flt>
<flt>1.0037145e+01</flt> <flt>7.7190844e-01</flt> <flt>7.9077906e-01</flt>
<flt>0.0000000e+00</flt> <flt>1.5411581e+00</flt> <flt>4.6680476e+00</flt>
<flt>2.5950187e+00</flt> <flt>4.4260461e+00</flt> <flt>3.5937927e+00</flt>
<flt>2.9823050e+00</flt> <flt>9.9627999e-01</flt> <flt>8.7968846e-01</flt>
<flt>9.3015572e-01</flt> <flt>1.0864720e+00</flt> <flt>1.6959419e+00</flt>
<flt>1.4465312e+00</flt> <flt>9.1811861e-01</flt> <flt>1.2840004e+00</flt>
<flt>2.1504353e+00</flt> <flt>1.9097514e+00</flt> <flt>1.5636337e+00</flt>
<flt>-1.1416557e-01</flt> <flt>-1.7124835e-01</flt> <flt>-2.0256371e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.4081345e+00</flt> <flt>2.2924054e+01</flt> <flt>9.1035416e+00</flt>
<flt>5.4175045e+00</flt> <flt>3.8477741e-01</flt> <flt>-3.0446668e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.1796274e+01</flt>
<flt>1.2325039e+00</flt> <flt>4.6650346e-01</flt> <flt>3.1356159e+01</flt>
<flt>1.1344261e+00</flt> <flt>6.7113469e-01</flt> <flt>2.9848902e+01</flt>
<flt>1.1162524e+00</flt> <flt>8.5343667e-01</flt> <flt>2.8465146e+01</flt>
<flt>-1.0197868e-02</flt> <flt>0.0000000e+00</flt> <flt>-7.6114989e-04</flt>
<flt>1.7972922e-03</flt> <flt>1.1828724e-02</flt> <flt>-7.3670469e-02</flt>
<flt>-3.9797168e-02</flt> <flt>1.4158620e-02</flt> <flt>-1.1451166e-02</flt>
<flt>-8.5975547e-03</flt> <flt>-3.5844619e-03</flt> <flt>-9.2438873e-03</flt>
<flt>9.2675567e-03</flt> <flt>-2.6032395e-03</flt> <flt>-1.5239380e-02</flt>
<flt>-9.3100252e-04</flt> <flt>6.9860457e-03</flt> <flt>4.6534366e-03</flt>
<flt>1.9057043e-02</flt> <flt>-1.6053936e-03</flt> <flt>-2.4080905e-03</flt>
<flt>-2.8484463e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>3.3088679e-02</flt> <flt>4.0202079e-01</flt>
<flt>2.0770351e-01</flt> <flt>-5.8995604e-02</flt> <flt>5.5133154e-02</flt>
<flt>2.1522138e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>6.0466707e+01</flt> <flt>8.2479645e+00</flt> <flt>1.2071191e+00</flt>
<flt>5.9388307e+01</flt> <flt>7.3037378e+00</flt> <flt>1.1599727e+00</flt>
<flt>5.7049680e+01</flt> <flt>5.7743747e+00</flt> <flt>1.1320544e+00</flt>
<flt>3.5176542e+00</flt> <flt>0.0000000e+00</flt> <flt>3.5816713e+00</flt>
<flt>1.0846658e+01</flt> <flt>5.1738726e+00</flt> <flt>1.9762293e+01</flt>
<flt>1.3619334e+01</flt> <flt>5.4551692e+00</flt> <flt>4.1386663e+00</flt>
<flt>3.5049183e+00</flt> <flt>2.9299583e+00</flt> <flt>4.1541090e+00</flt>
<flt>3.1484751e+00</flt> <flt>4.1683613e+00</flt> <flt>4.5634427e+00</flt>
<flt>3.5059184e+00</flt> <flt>4.6658822e+00</flt> <flt>4.3625307e+00</flt>
<flt>1.4199726e+00</flt> <flt>-7.9034429e-02</flt> <flt>-1.1855164e-01</flt>
<flt>-1.4023061e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.4964169e+00</flt> <flt>1.1235904e+01</flt>
<flt>1.2744340e+01</flt> <flt>3.5650928e+00</flt> <flt>2.7566501e+00</flt>
<flt>-6.9202114e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.9727134e+01</flt> <flt>5.4082487e-01</flt> <flt>1.1531861e+01</flt>
<flt>2.1267162e+01</flt> <flt>9.0210672e-01</flt> <flt>1.1050470e+01</flt>
<flt>1.2814087e+01</flt> <flt>1.0462337e+00</flt> <flt>7.2223709e-01</flt>
<flt>0.0000000e+00</flt> <flt>1.3426631e+00</flt> <flt>4.0668051e+00</flt>
<flt>2.2438428e+00</flt> <flt>4.0437866e+00</flt> <flt>3.2353235e+00</flt>
<flt>2.5689738e+00</flt> <flt>9.0411235e-01</flt> <flt>7.9534792e-01</flt>
<flt>8.2559526e-01</flt> <flt>9.7884430e-01</flt> <flt>1.4618195e+00</flt>
<flt>1.2762317e+00</flt> <flt>8.4804001e-01</flt> <flt>1.1289886e+00</flt>
<flt>1.8669230e+00</flt> <flt>1.6623088e+00</flt> <flt>1.3183850e+00</flt>
<flt>-9.6015656e-02</flt> <flt>-1.4402348e-01</flt> <flt>-1.7036036e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.0747044e+00</flt> <flt>1.9395666e+01</flt> <flt>8.2238323e+00</flt>
<flt>6.7056842e+00</flt> <flt>3.6007458e-01</flt> <flt>-3.6909037e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.6027324e+01</flt>
<flt>1.1062344e+00</flt> <flt>7.6673226e-01</flt> <flt>3.4295893e+01</flt>
<flt>1.0933777e+00</flt> <flt>9.7370034e-01</flt> <flt>3.2706084e+01</flt>
<flt>-9.7585291e-03</flt> <flt>0.0000000e+00</flt> <flt>1.1023215e-03</flt>
<flt>7.3855405e-03</flt> <flt>1.5117842e-02</flt> <flt>-7.1010329e-02</flt>
<flt>-3.6971604e-02</flt> <flt>1.8121497e-02</flt> <flt>-1.0803119e-02</flt>
<flt>-7.9882592e-03</flt> <flt>-2.7149725e-03</flt> <flt>-8.4425363e-03</flt>
<flt>1.1486294e-02</flt> <flt>-1.1413966e-03</flt> <flt>-1.4868444e-02</flt>
<flt>4.2288667e-04</flt> <flt>9.6036524e-03</flt> <flt>6.9145151e-03</flt>
<flt>2.1533208e-02</flt> <flt>-1.7920571e-03</flt> <flt>-2.6880856e-03</flt>
<flt>-3.1796429e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>3.6615044e-02</flt> <flt>4.3957202e-01</flt>
<flt>2.1765496e-01</flt> <flt>-5.6539254e-02</flt> <flt>5.6927698e-02</flt>
<flt>4.5664469e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>7.7060939e+01</flt> <flt>5.4219456e+00</flt> <flt>8.2332346e-01</flt>
<flt>7.4908207e+01</flt> <flt>6.7776957e+00</flt> <flt>8.0954650e-01</flt>
<flt>3.4108091e+00</flt> <flt>0.0000000e+00</flt> <flt>3.5415979e+00</flt>
<flt>1.0725371e+01</flt> <flt>5.1503972e+00</flt> <flt>1.9160520e+01</flt>
<flt>1.3255358e+01</flt> <flt>5.4534071e+00</flt> <flt>4.0191117e+00</flt>
<flt>3.4070277e+00</flt> <flt>2.8663092e+00</flt> <flt>4.0421798e+00</flt>
<flt>3.1450922e+00</flt> <flt>4.0893132e+00</flt> <flt>4.4147734e+00</flt>
<flt>3.4457205e+00</flt> <flt>4.6269938e+00</flt> <flt>4.3167536e+00</flt>
<flt>1.4930147e+00</flt> <flt>-8.6289741e-02</flt> <flt>-1.2943461e-01</flt>
<flt>-1.5310370e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.6953049e+00</flt> <flt>1.3488116e+01</flt>
<flt>1.4170858e+01</flt> <flt>1.0550369e+01</flt> <flt>1.2612644e+01</flt>
<flt>-7.6296170e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.8197696e+01</flt> <flt>9.6513533e-01</flt> <flt>4.4075253e+00</flt>
<flt>1.5280683e+01</flt> <flt>1.1496043e+00</flt> <flt>6.4615024e-01</flt>
<flt>0.0000000e+00</flt> <flt>1.0911525e+00</flt> <flt>3.3049691e+00</flt>
<flt>1.7933885e+00</flt> <flt>3.6201244e+00</flt> <flt>2.8148498e+00</flt>
<flt>2.0357986e+00</flt> <flt>7.9900828e-01</flt> <flt>6.9783789e-01</flt>
<flt>6.9803084e-01</flt> <flt>8.5290796e-01</flt> <flt>1.1600907e+00</flt>
<flt>1.0656169e+00</flt> <flt>7.7480942e-01</flt> <flt>9.3592069e-01</flt>
<flt>1.5055675e+00</flt> <flt>1.3482962e+00</flt> <flt>9.9345584e-01</flt>
<flt>-7.1014642e-02</flt> <flt>-1.0652196e-01</flt> <flt>-1.2600112e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.5061118e+00</flt> <flt>1.3804966e+01</flt> <flt>5.5355928e+00</flt>
<flt>5.2452499e-01</flt> <flt>-7.8237535e+00</flt> <flt>-4.6488040e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.9498869e+01</flt>
<flt>8.3694620e-01</flt> <flt>1.3062243e+00</flt> <flt>4.7203605e+01</flt>
<flt>-4.5185366e-03</flt> <flt>0.0000000e+00</flt> <flt>1.4145946e-02</flt>
<flt>4.6701108e-02</flt> <flt>3.7437094e-02</flt> <flt>-4.0978227e-02</flt>
<flt>-1.0765542e-02</flt> <flt>4.4305475e-02</flt> <flt>-3.9329729e-03</flt>
<flt>-1.8233311e-03</flt> <flt>4.4284407e-03</flt> <flt>-6.9421879e-04</flt>
<flt>2.6265693e-02</flt> <flt>1.0269899e-02</flt> <flt>-9.1706661e-03</flt>
<flt>1.0708165e-02</flt> <flt>2.7800692e-02</flt> <flt>2.2898555e-02</flt>
<flt>3.6353939e-02</flt> <flt>-2.8881634e-03</flt> <flt>-4.3322450e-03</flt>
<flt>-5.1244618e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>5.8289061e-02</flt> <flt>6.5779671e-01</flt>
<flt>2.8677002e-01</flt> <flt>-4.2762874e-02</flt> <flt>6.3605969e-02</flt>
<flt>1.6326435e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>8.5633683e+01</flt> <flt>8.1023633e+00</flt> <flt>4.8929510e-01</flt>
<flt>3.2710232e+00</flt> <flt>0.0000000e+00</flt> <flt>3.3956955e+00</flt>
<flt>1.0283523e+01</flt> <flt>4.9378531e+00</flt> <flt>1.8375262e+01</flt>
<flt>1.2711558e+01</flt> <flt>5.2281108e+00</flt> <flt>3.8543275e+00</flt>
<flt>3.2673028e+00</flt> <flt>2.7485609e+00</flt> <flt>3.8763621e+00</flt>
<flt>3.0151857e+00</flt> <flt>3.9211989e+00</flt> <flt>4.2339519e+00</flt>
<flt>3.3039967e+00</flt> <flt>4.4362382e+00</flt> <flt>4.1388891e+00</flt>
<flt>1.4305535e+00</flt> <flt>-8.2699727e-02</flt> <flt>-1.2404959e-01</flt>
<flt>-1.4673394e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.5899634e+00</flt> <flt>1.2961713e+01</flt>
<flt>1.3668137e+01</flt> <flt>1.0572244e+01</flt> <flt>1.5560763e+01</flt>
<flt>-5.8475055e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.0362058e+01</flt> <flt>1.6928227e+00</flt> <flt>4.5427066e-01</flt>
<flt>0.0000000e+00</flt> <flt>7.1895519e-01</flt> <flt>2.1776474e+00</flt>
<flt>1.1672058e+00</flt> <flt>2.5459882e+00</flt> <flt>1.9440414e+00</flt>
<flt>1.3164079e+00</flt> <flt>5.5741957e-01</flt> <flt>4.8460711e-01</flt>
<flt>4.7299209e-01</flt> <flt>5.8965095e-01</flt> <flt>7.5098352e-01</flt>
<flt>7.1586237e-01</flt> <flt>5.5176890e-01</flt> <flt>6.2557053e-01</flt>
<flt>9.8645536e-01</flt> <flt>8.8716494e-01</flt> <flt>6.1707691e-01</flt>
<flt>-4.3752609e-02</flt> <flt>-6.5628913e-02</flt> <flt>-7.7630156e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>9.5822163e-01</flt> <flt>8.5075192e+00</flt> <flt>3.7267373e+00</flt>
<flt>1.4044775e+00</flt> <flt>2.2883387e+00</flt> <flt>3.1714084e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>6.0572053e+01</flt>
<flt>-9.0455156e-04</flt> <flt>0.0000000e+00</flt> <flt>2.0849063e-02</flt>
<flt>6.6825895e-02</flt> <flt>4.8281656e-02</flt> <flt>-2.0038796e-02</flt>
<flt>5.7294149e-03</flt> <flt>5.6817736e-02</flt> <flt>6.0342182e-04</flt>
<flt>2.1387238e-03</flt> <flt>8.4946479e-03</flt> <flt>4.1655665e-03</flt>
<flt>3.3321084e-02</flt> <flt>1.6522412e-02</flt> <flt>-4.8987309e-03</flt>
<flt>1.6227238e-02</flt> <flt>3.6853107e-02</flt> <flt>3.0972427e-02</flt>
<flt>4.2623990e-02</flt> <flt>-3.3391533e-03</flt> <flt>-5.0087300e-03</flt>
<flt>-5.9246523e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>6.7550689e-02</flt> <flt>7.4457055e-01</flt>
<flt>3.1615513e-01</flt> <flt>-2.9399485e-02</flt> <flt>8.9122529e-02</flt>
<flt>2.7059552e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.7554386e+01</flt> <flt>0.0000000e+00</flt> <flt>4.0465397e-01</flt>
<flt>1.2476688e+00</flt> <flt>5.9235820e-01</flt> <flt>2.4212298e+00</flt>
<flt>2.6242165e+00</flt> <flt>2.9765108e+00</flt> <flt>3.1077796e+00</flt>
<flt>2.5562818e+00</flt> <flt>2.4438849e+00</flt> <flt>2.0055723e+00</flt>
<flt>9.9497581e-01</flt> <flt>1.1734016e+00</flt> <flt>1.5122792e+00</flt>
<flt>1.2037234e+00</flt> <flt>1.2925149e+00</flt> <flt>9.9130110e-01</flt>
<flt>2.4329289e-01</flt> <flt>-8.3580019e-03</flt> <flt>-1.2537003e-02</flt>
<flt>-1.4829584e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-9.6568617e-02</flt> <flt>-9.5823077e-02</flt>
<flt>2.7544252e-01</flt> <flt>-3.2893012e-02</flt> <flt>1.0405601e-01</flt>
<flt>-4.2989734e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.9147783e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.4811163e+00</flt> <flt>3.2076616e+00</flt> <flt>3.0702068e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.0689313e+00</flt> <flt>3.0702068e+00</flt> <flt>2.1315076e+01</flt>
<flt>2.5318302e+00</flt> <flt>2.0107727e+00</flt> <flt>3.9902435e-01</flt>
<flt>3.8111618e-01</flt> <flt>4.6308442e-01</flt> <flt>4.0009246e-01</flt>
<flt>3.9421728e-01</flt> <flt>3.4490845e-01</flt> <flt>4.8702521e-01</flt>
<flt>4.5430036e-01</flt> <flt>5.2662883e-01</flt> <flt>5.1445795e-01</flt>
<flt>4.4978064e-01</flt> <flt>6.4026649e-01</flt> <flt>5.8916595e-01</flt>
<flt>2.8030992e-01</flt> <flt>-1.2419439e-02</flt> <flt>-1.8629159e-02</flt>
<flt>-2.2035784e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-4.5679039e-01</flt> <flt>-6.0069820e-01</flt>
<flt>2.0102721e-01</flt> <flt>8.2082247e-02</flt> <flt>1.0246112e-01</flt>
<flt>-4.9622353e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.3340983e+01</flt> <flt>3.8964665e+00</flt> <flt>5.3910547e+00</flt>
<flt>2.2807815e+00</flt> <flt>1.7094134e+00</flt> <flt>1.3069049e+00</flt>
<flt>1.2305445e+00</flt> <flt>1.0770876e+00</flt> <flt>1.5050503e+00</flt>
<flt>1.3933066e+00</flt> <flt>1.6202534e+00</flt> <flt>1.5874456e+00</flt>
<flt>1.3828486e+00</flt> <flt>1.9650858e+00</flt> <flt>1.8089382e+00</flt>
<flt>8.5405170e-01</flt> <flt>-3.7615167e-02</flt> <flt>-5.6422750e-02</flt>
<flt>-6.6740507e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.3837143e+00</flt> <flt>-1.8196446e+00</flt>
<flt>6.0871277e-01</flt> <flt>2.4870061e-01</flt> <flt>3.1028959e-01</flt>
<flt>-1.5027968e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.8131686e+01</flt> <flt>5.5524009e-01</flt> <flt>6.2887978e-01</flt>
<flt>7.5068466e-01</flt> <flt>5.9142005e-01</flt> <flt>5.8090089e-01</flt>
<flt>5.1471971e-01</flt> <flt>7.1825501e-01</flt> <flt>6.9804337e-01</flt>
<flt>7.8794780e-01</flt> <flt>7.4951612e-01</flt> <flt>6.7497091e-01</flt>
<flt>9.7402349e-01</flt> <flt>8.9346259e-01</flt> <flt>4.5186437e-01</flt>
<flt>-1.9898994e-02</flt> <flt>-2.9848491e-02</flt> <flt>-3.5306741e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-8.3939922e-01</flt> <flt>-1.1196800e+00</flt> <flt>2.5062898e-01</flt>
<flt>1.7646342e-01</flt> <flt>1.4626633e-01</flt> <flt>-7.4608207e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.4226395e+01</flt>
<flt>1.5184224e+01</flt> <flt>5.4504804e+00</flt> <flt>3.2379237e+00</flt>
<flt>2.5028405e+00</flt> <flt>2.1236635e+00</flt> <flt>2.8973333e+00</flt>
<flt>2.2602532e+00</flt> <flt>2.9188676e+00</flt> <flt>3.1330133e+00</flt>
<flt>2.4587059e+00</flt> <flt>3.3114554e+00</flt> <flt>3.0869826e+00</flt>
<flt>1.0901898e+00</flt> <flt>-4.6867662e-02</flt> <flt>-7.0301494e-02</flt>
<flt>-8.3157189e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-5.3456160e-01</flt> <flt>-5.2727935e-01</flt>
<flt>1.5491686e+00</flt> <flt>-1.8736947e-01</flt> <flt>5.8465877e-01</flt>
<flt>-2.4139489e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.8475398e+01</flt> <flt>1.6923268e+01</flt> <flt>6.3008938e+00</flt>
<flt>3.3012259e+00</flt> <flt>2.8712548e+00</flt> <flt>3.2990385e+00</flt>
<flt>2.3599372e+00</flt> <flt>3.1299349e+00</flt> <flt>3.4209113e+00</flt>
<flt>2.6111491e+00</flt> <flt>3.4602838e+00</flt> <flt>3.2369296e+00</flt>
<flt>1.0358155e+00</flt> <flt>-3.5186321e-02</flt> <flt>-5.2779481e-02</flt>
<flt>-6.2431011e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-6.3310791e-01</flt> <flt>-7.3489092e-01</flt>
<flt>1.0089768e+00</flt> <flt>-4.3778812e-02</flt> <flt>4.0034792e-01</flt>
<flt>-1.7067757e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.9350380e+01</flt> <flt>1.7164583e+01</flt> <flt>5.8889766e+00</flt>
<flt>5.4081187e+00</flt> <flt>4.3738228e+00</flt> <flt>2.7669126e+00</flt>
<flt>3.6419242e+00</flt> <flt>3.9256025e+00</flt> <flt>2.9760830e+00</flt>
<flt>3.9226803e+00</flt> <flt>3.6688532e+00</flt> <flt>1.1714763e+00</flt>
<flt>-2.2288621e-02</flt> <flt>-3.3432932e-02</flt> <flt>-3.9546651e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-1.0049581e+00</flt> <flt>-1.3488861e+00</flt> <flt>2.3767936e-01</flt>
<flt>2.2472123e-01</flt> <flt>1.5305073e-01</flt> <flt>-8.0622400e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.6685904e+01</flt>
<flt>1.4437534e+01</flt> <flt>1.3939581e+01</flt> <flt>6.9934072e+00</flt>
<flt>3.1150259e+00</flt> <flt>4.0945060e+00</flt> <flt>4.2880049e+00</flt>
<flt>3.1013888e+00</flt> <flt>3.9504431e+00</flt> <flt>3.7049786e+00</flt>
<flt>1.0552756e+00</flt> <flt>-1.0183556e-02</flt> <flt>-1.5275335e-02</flt>
<flt>-1.8068661e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.4571369e-01</flt> <flt>-1.5779227e-01</flt>
<flt>3.1695683e-01</flt> <flt>-2.8351726e-02</flt> <flt>1.2211368e-01</flt>
<flt>-5.1103177e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.3831109e+01</flt> <flt>2.0208065e+01</flt> <flt>1.3231241e+01</flt>
<flt>3.8408274e+00</flt> <flt>4.5610992e+00</flt> <flt>4.0389227e+00</flt>
<flt>2.8291407e+00</flt> <flt>3.4652884e+00</flt> <flt>3.2198811e+00</flt>
<flt>1.1003496e+00</flt> <flt>-8.8152030e-03</flt> <flt>-1.3222805e-02</flt>
<flt>-1.5640795e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.4091449e-01</flt> <flt>-1.5820689e-01</flt>
<flt>2.6454261e-01</flt> <flt>-1.8363294e-02</flt> <flt>1.0324448e-01</flt>
<flt>-4.3563371e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.3277727e+01</flt> <flt>1.3051907e+01</flt> <flt>3.7779335e+00</flt>
<flt>4.4435069e+00</flt> <flt>3.8843094e+00</flt> <flt>2.7386573e+00</flt>
<flt>3.3669439e+00</flt> <flt>3.1233535e+00</flt> <flt>1.1123842e+00</flt>
<flt>-8.4036925e-03</flt> <flt>-1.2605539e-02</flt> <flt>-1.4910653e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-2.1265660e-01</flt> <flt>-2.6538676e-01</flt> <flt>2.0013016e-01</flt>
<flt>1.5233214e-02</flt> <flt>8.5385273e-02</flt> <flt>-3.7964721e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.9881330e+01</flt>
<flt>9.1531065e+00</flt> <flt>9.5712298e+00</flt> <flt>5.9475775e+00</flt>
<flt>3.3760747e+00</flt> <flt>3.1595646e+00</flt> <flt>2.8466537e+00</flt>
<flt>1.3001789e+00</flt> <flt>-1.0680867e-02</flt> <flt>-1.6021301e-02</flt>
<flt>-1.8951039e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.8836745e-01</flt> <flt>-2.1747730e-01</flt>
<flt>3.0881164e-01</flt> <flt>-1.4880108e-02</flt> <flt>1.2216011e-01</flt>
<flt>-5.1980613e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.6398624e+01</flt> <flt>1.1965188e+01</flt> <flt>5.4149446e+00</flt>
<flt>3.5679039e+00</flt> <flt>3.1730122e+00</flt> <flt>3.0059585e+00</flt>
<flt>4.2427283e+00</flt> <flt>-1.2729528e-02</flt> <flt>-1.9094293e-02</flt>
<flt>-2.2585974e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-5.6767971e-01</flt> <flt>-7.6119010e-01</flt>
<flt>1.3991476e-01</flt> <flt>1.2572215e-01</flt> <flt>8.8454732e-02</flt>
<flt>-4.6329610e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.9236964e+01</flt> <flt>1.1329846e+01</flt> <flt>5.4034212e+00</flt>
<flt>4.2042411e+00</flt> <flt>3.9625832e+00</flt> <flt>3.9126500e+00</flt>
<flt>-1.2610208e-02</flt> <flt>-1.8915313e-02</flt> <flt>-2.2374265e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-3.6255213e-01</flt> <flt>-4.6178248e-01</flt> <flt>2.7142384e-01</flt>
<flt>4.1021001e-02</flt> <flt>1.2089143e-01</flt> <flt>-5.4990264e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.2337460e+01</flt>
<flt>1.3303332e+01</flt> <flt>5.0987998e+00</flt> <flt>5.4296000e+00</flt>
<flt>3.1380296e+00</flt> <flt>-1.0270449e-02</flt> <flt>-1.5405674e-02</flt>
<flt>-1.8222835e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-7.2799088e-02</flt> <flt>-5.0657165e-02</flt>
<flt>3.6895752e-01</flt> <flt>-5.9592291e-02</flt> <flt>1.3550197e-01</flt>
<flt>-5.4914250e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.2725786e+01</flt> <flt>9.9182688e+00</flt> <flt>5.0842749e+00</flt>
<flt>3.2590151e+00</flt> <flt>-1.0963933e-02</flt> <flt>-1.6445900e-02</flt>
<flt>-1.9453282e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-3.3773724e-01</flt> <flt>-4.3443315e-01</flt>
<flt>2.2102134e-01</flt> <flt>4.5078036e-02</flt> <flt>1.0136013e-01</flt>
<flt>-4.6786299e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.7671593e+01</flt> <flt>7.3172597e+00</flt> <flt>2.7957404e+00</flt>
<flt>-1.6937121e-02</flt> <flt>-2.5405681e-02</flt> <flt>-3.0051496e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-6.6455207e-01</flt> <flt>-8.8001974e-01</flt> <flt>2.4649914e-01</flt>
<flt>1.2933572e-01</flt> <flt>1.3280425e-01</flt> <flt>-6.5774907e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.6998054e+01</flt>
<flt>3.6536044e+00</flt> <flt>-1.5300154e-02</flt> <flt>-2.2950231e-02</flt>
<flt>-2.7147029e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-5.7221936e-01</flt> <flt>-7.5385622e-01</flt>
<flt>2.4135711e-01</flt> <flt>1.0508749e-01</flt> <flt>1.2464781e-01</flt>
<flt>-6.0697042e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.4249304e+01</flt> <flt>-9.9837570e-03</flt> <flt>-1.4975635e-02</flt>
<flt>-1.7714158e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-6.4503229e-01</flt> <flt>-8.8926622e-01</flt>
<flt>-2.3082356e-02</flt> <flt>1.8212445e-01</flt> <flt>3.6109931e-02</flt>
<flt>-2.7241560e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.7844688e+01</flt> <flt>1.7670318e+00</flt> <flt>1.6992211e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-1.6768642e-01</flt> <flt>-5.1667121e-02</flt> <flt>-1.5965057e-02</flt>
<flt>-1.6956918e-02</flt> <flt>-2.3608516e-03</flt> <flt>1.7311714e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.7650548e+01</flt>
<flt>2.5488316e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-2.5152962e-01</flt> <flt>-7.7500682e-02</flt>
<flt>-2.3947585e-02</flt> <flt>-2.5435377e-02</flt> <flt>-3.5412774e-03</flt>
<flt>2.5967571e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.7481181e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-2.9752563e-01</flt> <flt>-9.1672858e-02</flt>
<flt>-2.8326764e-02</flt> <flt>-3.0086622e-02</flt> <flt>-4.1888537e-03</flt>
<flt>3.0716135e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.9147783e+01</flt> <flt>3.2076616e+00</flt> <flt>3.0702068e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.0689313e+00</flt> <flt>3.0702068e+00</flt> <flt>3.1541284e+01</flt>
<flt>4.8323688e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>7.5924449e+00</flt> <flt>4.8323688e+00</flt>
<flt>3.7474740e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>5.1366859e+00</flt> <flt>4.1414066e+00</flt>
<flt>3.2804782e+01</flt> <flt>1.7317571e+01</flt> <flt>3.1393859e+00</flt>
<flt>6.6532967e-01</flt> <flt>1.3979824e-01</flt> <flt>-4.5078665e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.1140123e+02</flt>
<flt>1.9857660e+01</flt> <flt>5.7840695e+00</flt> <flt>7.3908510e-01</flt>
<flt>-2.9867458e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.8159960e+01</flt> <flt>5.6590802e+00</flt> <flt>1.2466464e+00</flt>
<flt>-2.0401671e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.6736617e+01</flt> <flt>4.9770186e+00</flt> <flt>-7.0432679e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.5896392e+01</flt>
<flt>3.0621531e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.9438467e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.4317574e+01</flt> <flt>5.1366859e+00</flt> <flt>3.7474740e+01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>2</ind>
<ind>3</ind>
<ind>46</ind>
<ind>5</ind>
<ind>6</ind>
<ind>7</ind>
<ind>8</ind>
<ind>9</ind>
<ind>10</ind>
<ind>12</ind>
<ind>13</ind>
<ind>14</ind>
<ind>16</ind>
<ind>17</ind>
<ind>18</ind>
<ind>21</ind>
<ind>22</ind>
<ind>23</ind>
<ind>25</ind>
<ind>26</ind>
<ind>27</ind>
<ind>29</ind>
<ind>30</ind>
<ind>31</ind>
<ind>33</ind>
<ind>34</ind>
<ind>35</ind>
<ind>37</ind>
<ind>38</ind>
<ind>39</ind>
<ind>42</ind>
<ind>43</ind>
<ind>44</ind>
<ind>48</ind>
<ind>49</ind>
<ind>50</ind>
<ind>52</ind>
<ind>53</ind>
<ind>54</ind>
<ind>56</ind>
<ind>57</ind>
<ind>58</ind>
<ind>60</ind>
<ind>61</ind>
<ind>62</ind>
<ind>66</ind>
<ind>67</ind>
<ind>68</ind>
<ind>75</ind>
<ind>76</ind>
<ind>77</ind>
<ind>79</ind>
<ind>80</ind>
<ind>81</ind>
<ind>83</ind>
<ind>84</ind>
<ind>85</ind>
<ind>87</ind>
<ind>88</ind>
<ind>89</ind>
<ind>91</ind>
<ind>92</ind>
<ind>93</ind>
<ind>1</ind>
<ind>4</ind>
<ind>11</ind>
<ind>15</ind>
<ind>19</ind>
<ind>20</ind>
<ind>24</ind>
<ind>28</ind>
<ind>32</ind>
<ind>36</ind>
<ind>40</ind>
<ind>41</ind>
<ind>45</ind>
<ind>47</ind>
<ind>51</ind>
<ind>55</ind>
<ind>59</ind>
<ind>63</ind>
<ind>64</ind>
<ind>65</ind>
<ind>69</ind>
<ind>70</ind>
<ind>71</ind>
<ind>72</ind>
<ind>73</ind>
<ind>74</ind>
<ind>78</ind>
<ind>82</ind>
<ind>86</ind>
<ind>90</ind>
<ind>94</ind>
<ind>95</ind>
<ind>96</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>1001</from> <to>04-1061</to>
   <obs>399.9969135801999300</obs> <adj>399.9996553443249923</adj> <stdev>4.2602565079690322</stdev>
   <qrr>0.819</qrr> <f>57.397</f> <std-residual>3.031</std-residual>
   <err-obs>33.497</err-obs> <err-adj>6.080</err-adj>
   </direction>
<direction> <from>1001</from> <to>04-1138</to>
   <obs>39.6929012346000007</obs> <adj>39.6944017914054115</adj> <stdev>4.9351616718105014</stdev>
   <qrr>0.756</qrr> <f>50.648</f> <std-residual>1.725</std-residual>
   <err-obs>19.837</err-obs> <err-adj>4.831</err-adj>
   </direction>
<direction> <from>1001</from> <to>04-1123</to>
   <obs>152.7932098764999864</obs> <adj>152.7931933793780104</adj> <stdev>4.8997207741329261</stdev>
   <qrr>0.760</qrr> <f>51.003</f> <std-residual>0.019</std-residual>
   <err-obs>-0.217</err-obs> <err-adj>-0.052</err-adj>
   </direction>
<direction> <from>1001</from> <to>04-1057</to>
   <obs>285.1904320987999881</obs> <adj>285.1873175796089299</adj> <stdev>5.2010587394120797</stdev>
   <qrr>0.729</qrr> <f>47.989</f> <std-residual>3.647</std-residual>
   <err-obs>-42.694</err-obs> <err-adj>-11.549</err-adj>
   </direction>
<direction> <from>1001</from> <to>504</to>
   <obs>317.3493827159999796</obs> <adj>317.3480130048710066</adj> <stdev>4.1698689016814496</stdev>
   <qrr>0.826</qrr> <f>58.301</f> <std-residual>1.507</std-residual>
   <err-obs>-16.580</err-obs> <err-adj>-2.883</err-adj>
   </direction>
<direction> <from>1001</from> <to>04-1223</to>
   <obs>340.3179012346000150</obs> <adj>340.3181596411114924</adj> <stdev>4.0977605985898302</stdev>
   <qrr>0.832</qrr> <f>59.022</f> <std-residual>0.283</std-residual>
   <err-obs>3.106</err-obs> <err-adj>0.521</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1062</to>
   <obs>399.9990740741000081</obs> <adj>399.9984686803233558</adj> <stdev>4.3758179777479551</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>0.673</std-residual>
   <err-obs>-7.488</err-obs> <err-adj>-1.434</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1061</to>
   <obs>60.0685185184999924</obs> <adj>60.0714426192071684</adj> <stdev>4.3758179777479551</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>3.252</std-residual>
   <err-obs>36.166</err-obs> <err-adj>6.925</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1138</to>
   <obs>116.2885802468999970</obs> <adj>116.2857704447613827</adj> <stdev>4.3758179777479551</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>3.125</std-residual>
   <err-obs>-34.752</err-obs> <err-adj>-6.654</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1123</to>
   <obs>174.5561728394999648</obs> <adj>174.5581851282448724</adj> <stdev>4.3758179777479551</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>2.238</std-residual>
   <err-obs>24.888</err-obs> <err-adj>4.766</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>1002</to>
   <obs>237.3771604938000053</obs> <adj>237.3767210871259294</adj> <stdev>5.5901678129585992</stdev>
   <qrr>0.688</qrr> <f>44.098</f> <std-residual>0.530</std-residual>
   <err-obs>-6.391</err-obs> <err-adj>-1.997</err-adj>
   </direction>
<slope-distance> <from>04-1125</from> <to>1002</to>
   <obs>730.7609251663890291</obs> <adj>730.7536296559508173</adj> <stdev>2.3703261189334941</stdev>
   <qrr>0.194</qrr> <f>52.593</f> <std-residual>1.657</std-residual>
   <err-obs>-9.410</err-obs> <err-adj>-2.115</err-adj>
   </slope-distance>
<zenith-angle> <from>04-1125</from> <to>1002</to>
   <obs>98.0236998320281572</obs><adj>98.0414878481887087</adj> <stdev>4.5588575922487342</stdev>
   <qrr>0.792</qrr> <f>54.411</f> <std-residual>19.986</std-residual>
   <err-obs>224.548</err-obs> <err-adj>46.668</err-adj>
   </zenith-angle>
<direction> <from>04-1125</from> <to>1003</to>
   <obs>232.8956790123000076</obs> <adj>232.8945972254372805</adj> <stdev>5.0558072368104758</stdev>
   <qrr>0.744</qrr> <f>49.442</f> <std-residual>1.254</std-residual>
   <err-obs>-14.533</err-obs> <err-adj>-3.715</err-adj>
   </direction>
<slope-distance> <from>04-1125</from> <to>1003</to>
   <obs>1008.8371673145674094</obs> <adj>1008.8115360753805589</adj> <stdev>2.0038093123945111</stdev>
   <qrr>0.210</qrr> <f>59.924</f> <std-residual>5.595</std-residual>
   <err-obs>-30.536</err-obs> <err-adj>-4.904</err-adj>
   </slope-distance>
<zenith-angle> <from>04-1125</from> <to>1003</to>
   <obs>96.5545012454040119</obs><adj>96.5623360848518502</adj> <stdev>3.3983724345690760</stdev>
   <qrr>0.885</qrr> <f>66.016</f> <std-residual>8.331</std-residual>
   <err-obs>88.578</err-obs> <err-adj>10.230</err-adj>
   </zenith-angle>
<direction> <from>04-1125</from> <to>504</to>
   <obs>0.0006172840000000</obs> <adj>0.0012563131785330</adj> <stdev>4.6168253043042036</stdev>
   <qrr>0.787</qrr> <f>53.832</f> <std-residual>0.720</std-residual>
   <err-obs>8.121</err-obs> <err-adj>1.731</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1062</to>
   <obs>76.4172839505999946</obs> <adj>76.4158606095837882</adj> <stdev>4.6168253043042036</stdev>
   <qrr>0.787</qrr> <f>53.832</f> <std-residual>1.605</std-residual>
   <err-obs>-18.089</err-obs> <err-adj>-3.856</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1061</to>
   <obs>136.4882716049000067</obs> <adj>136.4888345484675938</adj> <stdev>4.6168253043042036</stdev>
   <qrr>0.787</qrr> <f>53.832</f> <std-residual>0.635</std-residual>
   <err-obs>7.154</err-obs> <err-adj>1.525</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1138</to>
   <obs>192.7160493826999641</obs> <adj>192.7031623740217583</adj> <stdev>4.6168253043042036</stdev>
   <qrr>0.787</qrr> <f>53.832</f> <std-residual>14.528</std-residual>
   <err-obs>-163.780</err-obs> <err-adj>-34.910</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>1004</to>
   <obs>285.8416666666999504</obs> <adj>285.8547750436482602</adj> <stdev>6.4063417210930691</stdev>
   <qrr>0.590</qrr> <f>35.937</f> <std-residual>17.072</std-residual>
   <err-obs>222.331</err-obs> <err-adj>91.247</err-adj>
   </direction>
<slope-distance> <from>04-1125</from> <to>1004</to>
   <obs>413.5526221853387483</obs> <adj>413.5784473024848467</adj> <stdev>2.7379290572524102</stdev>
   <qrr>0.175</qrr> <f>45.241</f> <std-residual>6.173</std-residual>
   <err-obs>36.885</err-obs> <err-adj>11.060</err-adj>
   </slope-distance>
<zenith-angle> <from>04-1125</from> <to>1004</to>
   <obs>99.1146953408226921</obs><adj>99.0988477883428232</adj> <stdev>5.6734963814824901</stdev>
   <qrr>0.678</qrr> <f>43.265</f> <std-residual>19.245</std-residual>
   <err-obs>-233.700</err-obs> <err-adj>-75.225</err-adj>
   </zenith-angle>
<direction> <from>1004</from> <to>04-1125</to>
   <obs>0.0123456790000000</obs> <adj>0.0094221011361365</adj> <stdev>5.5587388792986872</stdev>
   <qrr>0.691</qrr> <f>44.413</f> <std-residual>3.517</std-residual>
   <err-obs>-42.309</err-obs> <err-adj>-13.073</err-adj>
   </direction>
<direction> <from>1004</from> <to>04-1061</to>
   <obs>43.2762345678999978</obs> <adj>43.2890319359728579</adj> <stdev>4.5599836358314896</stdev>
   <qrr>0.792</qrr> <f>54.400</f> <std-residual>14.379</std-residual>
   <err-obs>161.570</err-obs> <err-adj>33.596</err-adj>
   </direction>
<direction> <from>1004</from> <to>04-1138</to>
   <obs>94.5956790122999962</obs> <adj>94.6079315529618583</adj> <stdev>4.8448461001593000</stdev>
   <qrr>0.765</qrr> <f>51.552</f> <std-residual>14.006</std-residual>
   <err-obs>160.106</err-obs> <err-adj>37.581</err-adj>
   </direction>
<direction> <from>1004</from> <to>04-1223</to>
   <obs>357.5308641975000228</obs> <adj>357.5247058097042441</adj> <stdev>4.6441299929028510</stdev>
   <qrr>0.784</qrr> <f>53.559</f> <std-residual>6.954</std-residual>
   <err-obs>-78.519</err-obs> <err-adj>-16.935</err-adj>
   </direction>
<direction> <from>1004</from> <to>04-1125</to>
   <obs>0.0138888889000000</obs> <adj>0.0094221011361365</adj> <stdev>5.5587388792986872</stdev>
   <qrr>0.691</qrr> <f>44.413</f> <std-residual>5.373</std-residual>
   <err-obs>-64.642</err-obs> <err-adj>-19.974</err-adj>
   </direction>
<slope-distance> <from>1004</from> <to>04-1125</to>
   <obs>413.5514691640837555</obs> <adj>413.5784473024848467</adj> <stdev>2.7379290572524102</stdev>
   <qrr>0.175</qrr> <f>45.241</f> <std-residual>6.448</std-residual>
   <err-obs>38.532</err-obs> <err-adj>11.554</err-adj>
   </slope-distance>
<zenith-angle> <from>1004</from> <to>04-1125</to>
   <obs>100.9049780153946045</obs><adj>100.9011522116571768</adj> <stdev>5.6734963814824901</stdev>
   <qrr>0.678</qrr> <f>43.265</f> <std-residual>4.646</std-residual>
   <err-obs>-56.418</err-obs> <err-adj>-18.160</err-adj>
   </zenith-angle>
<direction> <from>1004</from> <to>1005</to>
   <obs>204.1271604938000053</obs> <adj>204.1156593384887685</adj> <stdev>8.0305156804962134</stdev>
   <qrr>0.355</qrr> <f>19.695</f> <std-residual>19.300</std-residual>
   <err-obs>-323.878</err-obs> <err-adj>-208.866</err-adj>
   </direction>
<slope-distance> <from>1004</from> <to>1005</to>
   <obs>255.6977055281658124</obs> <adj>255.7283871298149336</adj> <stdev>3.3146409139435762</stdev>
   <qrr>0.140</qrr> <f>33.707</f> <std-residual>8.196</std-residual>
   <err-obs>54.737</err-obs> <err-adj>24.056</err-adj>
   </slope-distance>
<zenith-angle> <from>1004</from> <to>1005</to>
   <obs>98.2266552452529567</obs><adj>98.2365955700598192</adj> <stdev>7.0010852950386173</stdev>
   <qrr>0.510</qrr> <f>29.989</f> <std-residual>13.921</std-residual>
   <err-obs>194.966</err-obs> <err-adj>95.563</err-adj>
   </zenith-angle>
<direction> <from>1004</from> <to>04-1125</to>
   <obs>0.0509259259000000</obs> <adj>0.0389177696923618</adj> <stdev>6.3953777506418028</stdev>
   <qrr>0.591</qrr> <f>36.046</f> <std-residual>15.620</std-residual>
   <err-obs>-203.187</err-obs> <err-adj>-83.105</err-adj>
   </direction>
<slope-distance> <from>1004</from> <to>04-1125</to>
   <obs>413.5494715884387347</obs> <adj>413.5784473024848467</adj> <stdev>2.7379290572524102</stdev>
   <qrr>0.175</qrr> <f>45.241</f> <std-residual>6.926</std-residual>
   <err-obs>41.385</err-obs> <err-adj>12.409</err-adj>
   </slope-distance>
<zenith-angle> <from>1004</from> <to>04-1125</to>
   <obs>100.9034347257545932</obs><adj>100.9011522116571768</adj> <stdev>5.6734963814824901</stdev>
   <qrr>0.678</qrr> <f>43.265</f> <std-residual>2.772</std-residual>
   <err-obs>-33.660</err-obs> <err-adj>-10.835</err-adj>
   </zenith-angle>
<direction> <from>1004</from> <to>04-1061</to>
   <obs>43.3148148148000018</obs> <adj>43.3185276045290806</adj> <stdev>5.1105708918988597</stdev>
   <qrr>0.739</qrr> <f>48.894</f> <std-residual>4.319</std-residual>
   <err-obs>50.253</err-obs> <err-adj>13.125</err-adj>
   </direction>
<direction> <from>1004</from> <to>04-1138</to>
   <obs>94.6333333332999871</obs> <adj>94.6374272215180667</adj> <stdev>5.3029227241789734</stdev>
   <qrr>0.719</qrr> <f>46.971</f> <std-residual>4.829</std-residual>
   <err-obs>56.955</err-obs> <err-adj>16.016</err-adj>
   </direction>
<direction> <from>1004</from> <to>04-1223</to>
   <obs>357.5500000000000114</obs> <adj>357.5542014782604952</adj> <stdev>5.1840892382277648</stdev>
   <qrr>0.731</qrr> <f>48.159</f> <std-residual>4.913</std-residual>
   <err-obs>57.456</err-obs> <err-adj>15.441</err-adj>
   </direction>
<direction> <from>1005</from> <to>504</to>
   <obs>0.0021604938000000</obs> <adj>0.0007578391222595</adj> <stdev>7.2191475506431857</stdev>
   <qrr>0.479</qrr> <f>27.809</f> <std-residual>2.027</std-residual>
   <err-obs>-29.293</err-obs> <err-adj>-15.266</err-adj>
   </direction>
<direction> <from>1005</from> <to>1004</to>
   <obs>73.8540123456999993</obs> <adj>73.8623303860960476</adj> <stdev>7.9193346354789504</stdev>
   <qrr>0.373</qrr> <f>20.807</f> <std-residual>13.623</std-residual>
   <err-obs>223.099</err-obs> <err-adj>139.918</err-adj>
   </direction>
<slope-distance> <from>1005</from> <to>1004</to>
   <obs>255.6969358564564629</obs> <adj>255.7283871298149336</adj> <stdev>3.3146409139435762</stdev>
   <qrr>0.140</qrr> <f>33.707</f> <std-residual>8.402</std-residual>
   <err-obs>56.110</err-obs> <err-adj>24.659</err-adj>
   </slope-distance>
<zenith-angle> <from>1005</from> <to>1004</to>
   <obs>101.7475308641999874</obs><adj>101.7634044299401666</adj> <stdev>7.0010852950386173</stdev>
   <qrr>0.510</qrr> <f>29.989</f> <std-residual>22.231</std-residual>
   <err-obs>311.339</err-obs> <err-adj>152.603</err-adj>
   </zenith-angle>
<direction> <from>1005</from> <to>1006</to>
   <obs>225.6580246913999588</obs> <adj>225.6511093056816435</adj> <stdev>8.3879134856205848</stdev>
   <qrr>0.296</qrr> <f>16.121</f> <std-residual>12.702</std-residual>
   <err-obs>-233.290</err-obs> <err-adj>-164.136</err-adj>
   </direction>
<slope-distance> <from>1005</from> <to>1006</to>
   <obs>200.6623086867083714</obs> <adj>200.6916926648746085</adj> <stdev>3.2619813141115692</stdev>
   <qrr>0.144</qrr> <f>34.760</f> <std-residual>7.754</std-residual>
   <err-obs>51.158</err-obs> <err-adj>21.774</err-adj>
   </slope-distance>
<zenith-angle> <from>1005</from> <to>1006</to>
   <obs>100.3942007152184743</obs><adj>100.4301013274889272</adj> <stdev>7.0279652698215509</stdev>
   <qrr>0.506</qrr> <f>29.720</f> <std-residual>50.465</std-residual>
   <err-obs>709.390</err-obs> <err-adj>350.384</err-adj>
   </zenith-angle>
<direction> <from>1006</from> <to>1005</to>
   <obs>1.0817901235000000</obs> <adj>1.0920822142280675</adj> <stdev>8.2664844102869566</stdev>
   <qrr>0.317</qrr> <f>17.335</f> <std-residual>18.290</std-residual>
   <err-obs>325.028</err-obs> <err-adj>222.107</err-adj>
   </direction>
<slope-distance> <from>1006</from> <to>1005</to>
   <obs>200.6636676087269961</obs> <adj>200.6916926648746085</adj> <stdev>3.2619813141115692</stdev>
   <qrr>0.144</qrr> <f>34.760</f> <std-residual>7.396</std-residual>
   <err-obs>48.792</err-obs> <err-adj>20.767</err-adj>
   </slope-distance>
<zenith-angle> <from>1006</from> <to>1005</to>
   <obs>99.5290775183106433</obs><adj>99.5698986725110586</adj> <stdev>7.0279652698215509</stdev>
   <qrr>0.506</qrr> <f>29.720</f> <std-residual>57.382</std-residual>
   <err-obs>806.619</err-obs> <err-adj>398.408</err-adj>
   </zenith-angle>
<direction> <from>1006</from> <to>04-1061</to>
   <obs>80.7237654320999951</obs> <adj>80.7153589166312884</adj> <stdev>7.4569709138439597</stdev>
   <qrr>0.444</qrr> <f>25.430</f> <std-residual>12.617</std-residual>
   <err-obs>-189.363</err-obs> <err-adj>-105.298</err-adj>
   </direction>
<direction> <from>1006</from> <to>1007</to>
   <obs>197.4033950616999675</obs> <adj>197.4015094864406024</adj> <stdev>8.4398707973817402</stdev>
   <qrr>0.288</qrr> <f>15.601</f> <std-residual>3.515</std-residual>
   <err-obs>-65.543</err-obs> <err-adj>-46.687</err-adj>
   </direction>
<slope-distance> <from>1006</from> <to>1007</to>
   <obs>130.4030467848322417</obs> <adj>130.4143210376943784</adj> <stdev>3.4480636867155705</stdev>
   <qrr>0.131</qrr> <f>31.039</f> <std-residual>3.114</std-residual>
   <err-obs>21.498</err-obs> <err-adj>10.224</err-adj>
   </slope-distance>
<zenith-angle> <from>1006</from> <to>1007</to>
   <obs>100.5629112614636114</obs><adj>100.6334800572808916</adj> <stdev>7.0710649400011718</stdev>
   <qrr>0.500</qrr> <f>29.289</f> <std-residual>99.799</std-residual>
   <err-obs>1411.375</err-obs> <err-adj>705.687</err-adj>
   </zenith-angle>
<direction> <from>1007</from> <to>1006</to>
   <obs>0.0046296296000000</obs> <adj>0.0071416235100685</adj> <stdev>8.3815769892341088</stdev>
   <qrr>0.297</qrr> <f>16.184</f> <std-residual>4.606</std-residual>
   <err-obs>84.439</err-obs> <err-adj>59.319</err-adj>
   </direction>
<slope-distance> <from>1007</from> <to>1006</to>
   <obs>130.4110369077062899</obs> <adj>130.4143210376943784</adj> <stdev>3.4480636867155705</stdev>
   <qrr>0.131</qrr> <f>31.039</f> <std-residual>0.907</std-residual>
   <err-obs>6.262</err-obs> <err-adj>2.978</err-adj>
   </slope-distance>
<zenith-angle> <from>1007</from> <to>1006</to>
   <obs>99.2959392760239439</obs><adj>99.3665199427191084</adj> <stdev>7.0710649400011718</stdev>
   <qrr>0.500</qrr> <f>29.289</f> <std-residual>99.816</std-residual>
   <err-obs>1411.612</err-obs> <err-adj>705.806</err-adj>
   </zenith-angle>
<direction> <from>1007</from> <to>04-1061</to>
   <obs>80.5253086419999988</obs> <adj>80.5240722139588456</adj> <stdev>7.5433318820690465</stdev>
   <qrr>0.431</qrr> <f>24.567</f> <std-residual>1.883</std-residual>
   <err-obs>-28.689</err-obs> <err-adj>-16.324</err-adj>
   </direction>
<direction> <from>1007</from> <to>1008</to>
   <obs>203.4089506173000075</obs> <adj>203.4076750514310845</adj> <stdev>8.4500808709172919</stdev>
   <qrr>0.286</qrr> <f>15.499</f> <std-residual>2.385</std-residual>
   <err-obs>-44.606</err-obs> <err-adj>-31.851</err-adj>
   </direction>
<slope-distance> <from>1007</from> <to>1008</to>
   <obs>235.1836837882691498</obs> <adj>235.1927598496598648</adj> <stdev>3.4470670675858872</stdev>
   <qrr>0.131</qrr> <f>31.059</f> <std-residual>2.506</std-residual>
   <err-obs>17.297</err-obs> <err-adj>8.221</err-adj>
   </slope-distance>
<zenith-angle> <from>1007</from> <to>1008</to>
   <obs>100.1525606978728575</obs><adj>100.1793175961288398</adj> <stdev>7.0710670550740993</stdev>
   <qrr>0.500</qrr> <f>29.289</f> <std-residual>37.840</std-residual>
   <err-obs>535.138</err-obs> <err-adj>267.569</err-adj>
   </zenith-angle>
<direction> <from>1008</from> <to>504</to>
   <obs>0.0006172840000000</obs> <adj>399.9998329911119299</adj> <stdev>7.1421740795355380</stdev>
   <qrr>0.490</qrr> <f>28.578</f> <std-residual>1.121</std-residual>
   <err-obs>-16.009</err-obs> <err-adj>-8.167</err-adj>
   </direction>
<direction> <from>1008</from> <to>1007</to>
   <obs>21.0330246914000014</obs> <adj>21.0352778610283977</adj> <stdev>8.2413367784547393</stdev>
   <qrr>0.321</qrr> <f>17.587</f> <std-residual>3.978</std-residual>
   <err-obs>70.235</err-obs> <err-adj>47.703</err-adj>
   </direction>
<slope-distance> <from>1008</from> <to>1007</to>
   <obs>235.1862471403115933</obs> <adj>235.1927598496598648</adj> <stdev>3.4470670675858872</stdev>
   <qrr>0.131</qrr> <f>31.059</f> <std-residual>1.798</std-residual>
   <err-obs>12.412</err-obs> <err-adj>5.899</err-adj>
   </slope-distance>
<zenith-angle> <from>1008</from> <to>1007</to>
   <obs>99.7939190169019525</obs><adj>99.8206824038711602</adj> <stdev>7.0710670550740993</stdev>
   <qrr>0.500</qrr> <f>29.289</f> <std-residual>37.849</std-residual>
   <err-obs>535.268</err-obs> <err-adj>267.634</err-adj>
   </zenith-angle>
<direction> <from>1008</from> <to>1009</to>
   <obs>240.8919753085999957</obs> <adj>240.8905064318596771</adj> <stdev>7.9543603226140629</stdev>
   <qrr>0.367</qrr> <f>20.456</f> <std-residual>2.424</std-residual>
   <err-obs>-39.993</err-obs> <err-adj>-25.304</err-adj>
   </direction>
<slope-distance> <from>1008</from> <to>1009</to>
   <obs>217.7687862957808420</obs> <adj>217.7765874931868950</adj> <stdev>2.8344253045890442</stdev>
   <qrr>0.170</qrr> <f>43.311</f> <std-residual>1.894</std-residual>
   <err-obs>11.495</err-obs> <err-adj>3.694</err-adj>
   </slope-distance>
<zenith-angle> <from>1008</from> <to>1009</to>
   <obs>98.8155241580042087</obs><adj>98.8619167870274254</adj> <stdev>5.7734871752835373</stdev>
   <qrr>0.667</qrr> <f>42.265</f> <std-residual>56.819</std-residual>
   <err-obs>695.888</err-obs> <err-adj>231.961</err-adj>
   </zenith-angle>
<direction> <from>1009</from> <to>04-1223</to>
   <obs>399.9984567901000219</obs> <adj>399.9972823694953945</adj> <stdev>7.0782906881287886</stdev>
   <qrr>0.499</qrr> <f>29.217</f> <std-residual>1.663</std-residual>
   <err-obs>-23.537</err-obs> <err-adj>-11.792</err-adj>
   </direction>
<direction> <from>1009</from> <to>1008</to>
   <obs>15.1966049383000001</obs> <adj>15.1987038327514199</adj> <stdev>7.4989854988589340</stdev>
   <qrr>0.438</qrr> <f>25.010</f> <std-residual>3.173</std-residual>
   <err-obs>47.958</err-obs> <err-adj>26.969</err-adj>
   </direction>
<slope-distance> <from>1009</from> <to>1008</to>
   <obs>217.7741625092468780</obs> <adj>217.7765874931868950</adj> <stdev>2.8344253045890442</stdev>
   <qrr>0.170</qrr> <f>43.311</f> <std-residual>0.589</std-residual>
   <err-obs>3.573</err-obs> <err-adj>1.148</err-adj>
   </slope-distance>
<zenith-angle> <from>1009</from> <to>1008</to>
   <obs>101.1226236165740744</obs><adj>101.1380832129725746</adj> <stdev>5.7734871752835373</stdev>
   <qrr>0.667</qrr> <f>42.265</f> <std-residual>18.934</std-residual>
   <err-obs>231.893</err-obs> <err-adj>77.297</err-adj>
   </zenith-angle>
<direction> <from>1009</from> <to>1010</to>
   <obs>198.7969135801999698</obs> <adj>198.7959891063532041</adj> <stdev>7.5616250171672839</stdev>
   <qrr>0.428</qrr> <f>24.384</f> <std-residual>1.413</std-residual>
   <err-obs>-21.589</err-obs> <err-adj>-12.344</err-adj>
   </direction>
<slope-distance> <from>1009</from> <to>1010</to>
   <obs>169.2786005867755819</obs> <adj>169.2811305745684365</adj> <stdev>2.8379021472366386</stdev>
   <qrr>0.169</qrr> <f>43.242</f> <std-residual>0.615</std-residual>
   <err-obs>3.732</err-obs> <err-adj>1.202</err-adj>
   </slope-distance>
<zenith-angle> <from>1009</from> <to>1010</to>
   <obs>99.5735040078674842</obs><adj>99.6049576641496515</adj> <stdev>5.7735016368925063</stdev>
   <qrr>0.667</qrr> <f>42.265</f> <std-residual>38.523</std-residual>
   <err-obs>471.805</err-obs> <err-adj>157.268</err-adj>
   </zenith-angle>
<direction> <from>1009</from> <to>04-1062</to>
   <obs>399.9990740741000081</obs> <adj>399.9990179307791891</adj> <stdev>7.1221889717031095</stdev>
   <qrr>0.493</qrr> <f>28.778</f> <std-residual>0.080</std-residual>
   <err-obs>-1.139</err-obs> <err-adj>-0.578</err-adj>
   </direction>
<direction> <from>1009</from> <to>1010</to>
   <obs>170.5669753086000071</obs> <adj>170.5674978689113175</adj> <stdev>7.5538229569028363</stdev>
   <qrr>0.429</qrr> <f>24.462</f> <std-residual>0.797</std-residual>
   <err-obs>12.170</err-obs> <err-adj>6.944</err-adj>
   </direction>
<slope-distance> <from>1009</from> <to>1010</to>
   <obs>169.2755971943852558</obs> <adj>169.2811305745684365</adj> <stdev>2.8379021472366386</stdev>
   <qrr>0.169</qrr> <f>43.242</f> <std-residual>1.344</std-residual>
   <err-obs>8.163</err-obs> <err-adj>2.630</err-adj>
   </slope-distance>
<zenith-angle> <from>1009</from> <to>1010</to>
   <obs>99.5756638266437335</obs><adj>99.6049576641496515</adj> <stdev>5.7735016368925063</stdev>
   <qrr>0.667</qrr> <f>42.265</f> <std-residual>35.877</std-residual>
   <err-obs>439.407</err-obs> <err-adj>146.469</err-adj>
   </zenith-angle>
<direction> <from>1009</from> <to>1008</to>
   <obs>386.9706790123000246</obs> <adj>386.9702125953095333</adj> <stdev>7.5275762028433579</stdev>
   <qrr>0.433</qrr> <f>24.724</f> <std-residual>0.709</std-residual>
   <err-obs>-10.763</err-obs> <err-adj>-6.099</err-adj>
   </direction>
<slope-distance> <from>1009</from> <to>1008</to>
   <obs>217.7701867475904578</obs> <adj>217.7765874931868950</adj> <stdev>2.8344253045890442</stdev>
   <qrr>0.170</qrr> <f>43.311</f> <std-residual>1.554</std-residual>
   <err-obs>9.432</err-obs> <err-adj>3.031</err-adj>
   </slope-distance>
<zenith-angle> <from>1009</from> <to>1008</to>
   <obs>101.1071908568146540</obs><adj>101.1380832129725746</adj> <stdev>5.7734871752835373</stdev>
   <qrr>0.667</qrr> <f>42.265</f> <std-residual>37.835</std-residual>
   <err-obs>463.384</err-obs> <err-adj>154.461</err-adj>
   </zenith-angle>
<direction> <from>1010</from> <to>504</to>
   <obs>0.0006172840000000</obs> <adj>399.9993907941759517</adj> <stdev>6.7988516664882575</stdev>
   <qrr>0.538</qrr> <f>32.011</f> <std-residual>1.673</std-residual>
   <err-obs>-22.808</err-obs> <err-adj>-10.543</err-adj>
   </direction>
<direction> <from>1010</from> <to>1009</to>
   <obs>20.9459876543000014</obs> <adj>20.9469209825399290</adj> <stdev>7.6815705923663549</stdev>
   <qrr>0.410</qrr> <f>23.184</f> <std-residual>1.458</std-residual>
   <err-obs>22.768</err-obs> <err-adj>13.434</err-adj>
   </direction>
<slope-distance> <from>1010</from> <to>1009</to>
   <obs>169.2734055301385752</obs> <adj>169.2811305745684365</adj> <stdev>2.8379021472366386</stdev>
   <qrr>0.169</qrr> <f>43.242</f> <std-residual>1.877</std-residual>
   <err-obs>11.396</err-obs> <err-adj>3.671</err-adj>
   </slope-distance>
<zenith-angle> <from>1010</from> <to>1009</to>
   <obs>100.3343052627601253</obs><adj>100.3950423358503485</adj> <stdev>5.7735016368925063</stdev>
   <qrr>0.667</qrr> <f>42.265</f> <std-residual>74.387</std-residual>
   <err-obs>911.056</err-obs> <err-adj>303.685</err-adj>
   </zenith-angle>
<direction> <from>1010</from> <to>1011</to>
   <obs>158.5253086419999988</obs> <adj>158.5256018035841237</adj> <stdev>7.5633768399862076</stdev>
   <qrr>0.428</qrr> <f>24.366</f> <std-residual>0.448</std-residual>
   <err-obs>6.850</err-obs> <err-adj>3.919</err-adj>
   </direction>
<slope-distance> <from>1010</from> <to>1011</to>
   <obs>217.1465315054344671</obs> <adj>217.1766878622422610</adj> <stdev>2.3023358440755493</stdev>
   <qrr>0.197</qrr> <f>53.953</f> <std-residual>6.794</std-residual>
   <err-obs>38.271</err-obs> <err-adj>8.115</err-adj>
   </slope-distance>
<zenith-angle> <from>1010</from> <to>1011</to>
   <obs>102.7984891807830365</obs><adj>102.8682762631710119</adj> <stdev>4.9444868217205995</stdev>
   <qrr>0.756</qrr> <f>50.555</f> <std-residual>80.288</std-residual>
   <err-obs>923.695</err-obs> <err-adj>225.825</err-adj>
   </zenith-angle>
<direction> <from>1011</from> <to>1010</to>
   <obs>399.9984567901000219</obs> <adj>399.9987701533825657</adj> <stdev>7.3815890186925017</stdev>
   <qrr>0.455</qrr> <f>26.184</f> <std-residual>0.464</std-residual>
   <err-obs>6.885</err-obs> <err-adj>3.752</err-adj>
   </direction>
<slope-distance> <from>1011</from> <to>1010</to>
   <obs>217.1594249002891672</obs> <adj>217.1766878622422610</adj> <stdev>2.3023358440755493</stdev>
   <qrr>0.197</qrr> <f>53.953</f> <std-residual>3.889</std-residual>
   <err-obs>21.908</err-obs> <err-adj>4.645</err-adj>
   </slope-distance>
<zenith-angle> <from>1011</from> <to>1010</to>
   <obs>97.1349108377938677</obs><adj>97.1317237368289881</adj> <stdev>4.9444868217205995</stdev>
   <qrr>0.756</qrr> <f>50.555</f> <std-residual>3.667</std-residual>
   <err-obs>-42.184</err-obs> <err-adj>-10.313</err-adj>
   </zenith-angle>
<direction> <from>1011</from> <to>04-1062</to>
   <obs>89.3709876542999950</obs> <adj>89.3699407144286226</adj> <stdev>6.7176498377085476</stdev>
   <qrr>0.549</qrr> <f>32.824</f> <std-residual>1.413</std-residual>
   <err-obs>-19.079</err-obs> <err-adj>-8.610</err-adj>
   </direction>
<direction> <from>1011</from> <to>1001</to>
   <obs>161.3679012345999979</obs> <adj>161.3686348111888265</adj> <stdev>7.2627927870429563</stdev>
   <qrr>0.473</qrr> <f>27.372</f> <std-residual>1.067</std-residual>
   <err-obs>15.525</err-obs> <err-adj>8.189</err-adj>
   </direction>
<slope-distance> <from>1011</from> <to>1001</to>
   <obs>237.2893839038211752</obs> <adj>237.2853847734284614</adj> <stdev>2.6868410235316236</stdev>
   <qrr>0.178</qrr> <f>46.263</f> <std-residual>0.948</std-residual>
   <err-obs>-5.623</err-obs> <err-adj>-1.624</err-adj>
   </slope-distance>
<zenith-angle> <from>1011</from> <to>1001</to>
   <obs>101.6166986288443042</obs><adj>101.6211165798721225</adj> <stdev>5.4551268256489314</stdev>
   <qrr>0.702</qrr> <f>45.449</f> <std-residual>5.271</std-residual>
   <err-obs>62.897</err-obs> <err-adj>18.717</err-adj>
   </zenith-angle>
<direction> <from>1011</from> <to>1001</to>
   <obs>0.0015432099000000</obs> <adj>0.0005937266370335</adj> <stdev>7.2225751115125902</stdev>
   <qrr>0.478</qrr> <f>27.774</f> <std-residual>1.373</std-residual>
   <err-obs>-19.849</err-obs> <err-adj>-10.355</err-adj>
   </direction>
<slope-distance> <from>1011</from> <to>1001</to>
   <obs>237.2794202565634976</obs> <adj>237.2853847734284614</adj> <stdev>2.6868410235316236</stdev>
   <qrr>0.178</qrr> <f>46.263</f> <std-residual>1.414</std-residual>
   <err-obs>8.386</err-obs> <err-adj>2.422</err-adj>
   </slope-distance>
<zenith-angle> <from>1011</from> <to>1001</to>
   <obs>101.5935491044933912</obs><adj>101.6211165798721225</adj> <stdev>5.4551268256489314</stdev>
   <qrr>0.702</qrr> <f>45.449</f> <std-residual>32.893</std-residual>
   <err-obs>392.467</err-obs> <err-adj>116.792</err-adj>
   </zenith-angle>
<direction> <from>1011</from> <to>1012</to>
   <obs>201.6003086419999590</obs> <adj>201.5992544714375470</adj> <stdev>7.3744553774725841</stdev>
   <qrr>0.456</qrr> <f>26.255</f> <std-residual>1.561</std-residual>
   <err-obs>-23.109</err-obs> <err-adj>-12.567</err-adj>
   </direction>
<slope-distance> <from>1011</from> <to>1012</to>
   <obs>244.1774568507309482</obs> <adj>244.1512021944878938</adj> <stdev>2.4870907758596812</stdev>
   <qrr>0.188</qrr> <f>50.258</f> <std-residual>6.053</std-residual>
   <err-obs>-34.886</err-obs> <err-adj>-8.632</err-adj>
   </slope-distance>
<zenith-angle> <from>1011</from> <to>1012</to>
   <obs>97.7492525527308800</obs><adj>97.8117160687768887</adj> <stdev>4.9188573549844303</stdev>
   <qrr>0.758</qrr> <f>50.811</f> <std-residual>71.743</std-residual>
   <err-obs>824.004</err-obs> <err-adj>199.369</err-adj>
   </zenith-angle>
<direction> <from>1011</from> <to>1010</to>
   <obs>238.6287037036999834</obs> <adj>238.6307290688307887</adj> <stdev>6.8939219750511107</stdev>
   <qrr>0.525</qrr> <f>31.061</f> <std-residual>2.796</std-residual>
   <err-obs>38.598</err-obs> <err-adj>18.344</err-adj>
   </direction>
<slope-distance> <from>1011</from> <to>1010</to>
   <obs>217.1594563809979661</obs> <adj>217.1766878622422610</adj> <stdev>2.3023358440755493</stdev>
   <qrr>0.197</qrr> <f>53.953</f> <std-residual>3.882</std-residual>
   <err-obs>21.868</err-obs> <err-adj>4.637</err-adj>
   </slope-distance>
<zenith-angle> <from>1011</from> <to>1010</to>
   <obs>97.1148495264744298</obs><adj>97.1317237368290023</adj> <stdev>4.9444868217205995</stdev>
   <qrr>0.756</qrr> <f>50.555</f> <std-residual>19.413</std-residual>
   <err-obs>223.345</err-obs> <err-adj>54.603</err-adj>
   </zenith-angle>
<direction> <from>1011</from> <to>504</to>
   <obs>277.8185185185000137</obs> <adj>277.8184968071946059</adj> <stdev>6.0732338516817874</stdev>
   <qrr>0.631</qrr> <f>39.268</f> <std-residual>0.027</std-residual>
   <err-obs>-0.344</err-obs> <err-adj>-0.127</err-adj>
   </direction>
<direction> <from>1012</from> <to>1011</to>
   <obs>399.9969135801999300</obs> <adj>399.9935778772232879</adj> <stdev>7.1551477490830724</stdev>
   <qrr>0.488</qrr> <f>28.449</f> <std-residual>4.775</std-residual>
   <err-obs>-68.349</err-obs> <err-adj>-34.992</err-adj>
   </direction>
<slope-distance> <from>1012</from> <to>1011</to>
   <obs>244.1694997253704003</obs> <adj>244.1512021944878938</adj> <stdev>2.4870907758596812</stdev>
   <qrr>0.188</qrr> <f>50.258</f> <std-residual>4.218</std-residual>
   <err-obs>-24.313</err-obs> <err-adj>-6.016</err-adj>
   </slope-distance>
<zenith-angle> <from>1012</from> <to>1011</to>
   <obs>102.1791896977393463</obs><adj>102.1882839312230971</adj> <stdev>4.9188573549844303</stdev>
   <qrr>0.758</qrr> <f>50.811</f> <std-residual>10.445</std-residual>
   <err-obs>119.969</err-obs> <err-adj>29.027</err-adj>
   </zenith-angle>
<direction> <from>1012</from> <to>1013</to>
   <obs>79.9243827159999825</obs> <adj>79.9238466939638101</adj> <stdev>8.1540661613587755</stdev>
   <qrr>0.335</qrr> <f>18.459</f> <std-residual>0.926</std-residual>
   <err-obs>-15.995</err-obs> <err-adj>-10.635</err-adj>
   </direction>
<slope-distance> <from>1012</from> <to>1013</to>
   <obs>128.6850688864285530</obs> <adj>128.6830751169710538</adj> <stdev>3.2211788749289401</stdev>
   <qrr>0.146</qrr> <f>35.576</f> <std-residual>0.521</std-residual>
   <err-obs>-3.408</err-obs> <err-adj>-1.415</err-adj>
   </slope-distance>
<zenith-angle> <from>1012</from> <to>1013</to>
   <obs>98.6388109677320841</obs><adj>98.6856729031025850</adj> <stdev>6.9018277861627606</stdev>
   <qrr>0.524</qrr> <f>30.982</f> <std-residual>64.759</std-residual>
   <err-obs>894.913</err-obs> <err-adj>426.294</err-adj>
   </zenith-angle>
<direction> <from>1012</from> <to>504</to>
   <obs>280.2521604937999768</obs> <adj>280.2526024306301906</adj> <stdev>7.0804721513897695</stdev>
   <qrr>0.499</qrr> <f>29.195</f> <std-residual>0.626</std-residual>
   <err-obs>8.862</err-obs> <err-adj>4.443</err-adj>
   </direction>
<direction> <from>1012</from> <to>1010</to>
   <obs>330.8302469135999786</obs> <adj>330.8336767017825650</adj> <stdev>8.9800518030461518</stdev>
   <qrr>0.194</qrr> <f>10.199</f> <std-residual>7.795</std-residual>
   <err-obs>177.171</err-obs> <err-adj>142.873</err-adj>
   </direction>
<slope-distance> <from>1012</from> <to>1010</to>
   <obs>134.7220186692464949</obs> <adj>134.7099223152864340</adj> <stdev>2.9453216888834710</stdev>
   <qrr>0.163</qrr> <f>41.094</f> <std-residual>2.994</std-residual>
   <err-obs>-18.524</err-obs> <err-adj>-6.428</err-adj>
   </slope-distance>
<zenith-angle> <from>1012</from> <to>1010</to>
   <obs>99.3076863817308748</obs><adj>99.3426866048132666</adj> <stdev>8.3215613021117072</stdev>
   <qrr>0.308</qrr> <f>16.784</f> <std-residual>63.116</std-residual>
   <err-obs>1138.159</err-obs> <err-adj>788.157</err-adj>
   </zenith-angle>
<direction> <from>1013</from> <to>1012</to>
   <obs>0.0015432099000000</obs> <adj>0.0021390033198086</adj> <stdev>8.3209211420186904</stdev>
   <qrr>0.308</qrr> <f>16.791</f> <std-residual>1.074</std-residual>
   <err-obs>19.368</err-obs> <err-adj>13.410</err-adj>
   </direction>
<slope-distance> <from>1013</from> <to>1012</to>
   <obs>128.6769482651783392</obs> <adj>128.6830751169710538</adj> <stdev>3.2211788749289401</stdev>
   <qrr>0.146</qrr> <f>35.576</f> <std-residual>1.602</std-residual>
   <err-obs>10.474</err-obs> <err-adj>4.347</err-adj>
   </slope-distance>
<zenith-angle> <from>1013</from> <to>1012</to>
   <obs>101.2622646360387222</obs><adj>101.3143270968974150</adj> <stdev>6.9018277861627606</stdev>
   <qrr>0.524</qrr> <f>30.982</f> <std-residual>71.946</std-residual>
   <err-obs>994.227</err-obs> <err-adj>473.602</err-adj>
   </zenith-angle>
<direction> <from>1013</from> <to>04-1062</to>
   <obs>47.6172839505999974</obs> <adj>47.6184200459365172</adj> <stdev>7.1275068821491843</stdev>
   <qrr>0.492</qrr> <f>28.725</f> <std-residual>1.620</std-residual>
   <err-obs>23.092</err-obs> <err-adj>11.731</err-adj>
   </direction>
<direction> <from>1013</from> <to>1014</to>
   <obs>215.7330246914000043</obs> <adj>215.7312928026436794</adj> <stdev>8.1493244838085541</stdev>
   <qrr>0.336</qrr> <f>18.507</f> <std-residual>2.988</std-residual>
   <err-obs>-51.562</err-obs> <err-adj>-34.243</err-adj>
   </direction>
<slope-distance> <from>1013</from> <to>1014</to>
   <obs>216.8940932472150109</obs> <adj>216.8974079026085349</adj> <stdev>3.1915126391254649</stdev>
   <qrr>0.148</qrr> <f>36.170</f> <std-residual>0.861</std-residual>
   <err-obs>5.594</err-obs> <err-adj>2.279</err-adj>
   </slope-distance>
<zenith-angle> <from>1013</from> <to>1014</to>
   <obs>99.8934878918796727</obs><adj>99.9196863989536439</adj> <stdev>6.5787813723680539</stdev>
   <qrr>0.567</qrr> <f>34.212</f> <std-residual>34.786</std-residual>
   <err-obs>461.895</err-obs> <err-adj>199.910</err-adj>
   </zenith-angle>
<direction> <from>1014</from> <to>504</to>
   <obs>0.0015432099000000</obs> <adj>399.9963420305573436</adj> <stdev>5.9291027975698700</stdev>
   <qrr>0.648</qrr> <f>40.709</f> <std-residual>6.459</std-residual>
   <err-obs>-80.208</err-obs> <err-adj>-28.197</err-adj>
   </direction>
<direction> <from>1014</from> <to>1013</to>
   <obs>14.5623456789999981</obs> <adj>14.5641100442970952</adj> <stdev>7.7356804119746103</stdev>
   <qrr>0.402</qrr> <f>22.643</f> <std-residual>2.784</std-residual>
   <err-obs>43.934</err-obs> <err-adj>26.291</err-adj>
   </direction>
<slope-distance> <from>1014</from> <to>1013</to>
   <obs>216.8978547176062364</obs> <adj>216.8974079026085349</adj> <stdev>3.1915126391254649</stdev>
   <qrr>0.148</qrr> <f>36.170</f> <std-residual>0.116</std-residual>
   <err-obs>-0.754</err-obs> <err-adj>-0.307</err-adj>
   </slope-distance>
<zenith-angle> <from>1014</from> <to>1013</to>
   <obs>100.0453402513242338</obs><adj>100.0803136010463561</adj> <stdev>6.5787813723680539</stdev>
   <qrr>0.567</qrr> <f>34.212</f> <std-residual>46.438</std-residual>
   <err-obs>616.600</err-obs> <err-adj>266.867</err-adj>
   </zenith-angle>
<direction> <from>1014</from> <to>04-1138</to>
   <obs>104.1626543209999909</obs> <adj>104.1671902011375153</adj> <stdev>5.8959150090941739</stdev>
   <qrr>0.652</qrr> <f>41.041</f> <std-residual>5.616</std-residual>
   <err-obs>69.528</err-obs> <err-adj>24.169</err-adj>
   </direction>
<direction> <from>1014</from> <to>1015</to>
   <obs>121.7546296295999895</obs> <adj>121.7535305635079936</adj> <stdev>7.6247608248562528</stdev>
   <qrr>0.419</qrr> <f>23.752</f> <std-residual>1.699</std-residual>
   <err-obs>-26.254</err-obs> <err-adj>-15.263</err-adj>
   </direction>
<slope-distance> <from>1014</from> <to>1015</to>
   <obs>190.7473991148333994</obs> <adj>190.7532477327750655</adj> <stdev>3.2033188829556898</stdev>
   <qrr>0.147</qrr> <f>35.934</f> <std-residual>1.523</std-residual>
   <err-obs>9.920</err-obs> <err-adj>4.072</err-adj>
   </slope-distance>
<zenith-angle> <from>1014</from> <to>1015</to>
   <obs>103.5222325837815731</obs><adj>103.5563273081288429</adj> <stdev>6.6936466615492964</stdev>
   <qrr>0.552</qrr> <f>33.064</f> <std-residual>45.892</std-residual>
   <err-obs>617.713</err-obs> <err-adj>276.766</err-adj>
   </zenith-angle>
<direction> <from>1015</from> <to>504</to>
   <obs>0.0061728395000000</obs> <adj>0.0006745053379551</adj> <stdev>5.0162204069404916</stdev>
   <qrr>0.748</qrr> <f>49.838</f> <std-residual>6.356</std-residual>
   <err-obs>-73.470</err-obs> <err-adj>-18.487</err-adj>
   </direction>
<direction> <from>1015</from> <to>04-1062</to>
   <obs>47.0231481480999989</obs> <adj>47.0234787901865516</adj> <stdev>4.9685316227526286</stdev>
   <qrr>0.753</qrr> <f>50.315</f> <std-residual>0.381</std-residual>
   <err-obs>4.390</err-obs> <err-adj>1.084</err-adj>
   </direction>
<direction> <from>1015</from> <to>1001</to>
   <obs>59.2984567900999977</obs> <adj>59.3001949474508692</adj> <stdev>6.7538013585404331</stdev>
   <qrr>0.544</qrr> <f>32.462</f> <std-residual>2.357</std-residual>
   <err-obs>31.960</err-obs> <err-adj>14.578</err-adj>
   </direction>
<slope-distance> <from>1015</from> <to>1001</to>
   <obs>424.9423207331306571</obs> <adj>424.9452991994925810</adj> <stdev>3.1079589531577807</stdev>
   <qrr>0.153</qrr> <f>37.841</f> <std-residual>0.760</std-residual>
   <err-obs>4.854</err-obs> <err-adj>1.875</err-adj>
   </slope-distance>
<zenith-angle> <from>1015</from> <to>1001</to>
   <obs>100.9979835407953175</obs><adj>101.0055921451965162</adj> <stdev>4.9197728077666074</stdev>
   <qrr>0.758</qrr> <f>50.802</f> <std-residual>8.739</std-residual>
   <err-obs>100.383</err-obs> <err-adj>24.297</err-adj>
   </zenith-angle>
<direction> <from>1015</from> <to>04-1138</to>
   <obs>105.2824074074000009</obs> <adj>105.2848891518220142</adj> <stdev>5.2097072087675631</stdev>
   <qrr>0.729</qrr> <f>47.903</f> <std-residual>2.907</std-residual>
   <err-obs>34.062</err-obs> <err-adj>9.245</err-adj>
   </direction>
<direction> <from>1015</from> <to>1014</to>
   <obs>324.6209876542999950</obs> <adj>324.6219354446026273</adj> <stdev>7.7259481543027508</stdev>
   <qrr>0.403</qrr> <f>22.741</f> <std-residual>1.493</std-residual>
   <err-obs>23.513</err-obs> <err-adj>14.035</err-adj>
   </direction>
<slope-distance> <from>1015</from> <to>1014</to>
   <obs>190.7615779342276028</obs> <adj>190.7532477327750655</adj> <stdev>3.2033188829556898</stdev>
   <qrr>0.147</qrr> <f>35.934</f> <std-residual>2.170</std-residual>
   <err-obs>-14.130</err-obs> <err-adj>-5.800</err-adj>
   </slope-distance>
<zenith-angle> <from>1015</from> <to>1014</to>
   <obs>96.4018649624118780</obs><adj>96.4436726918711571</adj> <stdev>6.6936466615492964</stdev>
   <qrr>0.552</qrr> <f>33.064</f> <std-residual>56.274</std-residual>
   <err-obs>757.454</err-obs> <err-adj>339.376</err-adj>
   </zenith-angle>
<direction> <from>1001</from> <to>1015</to>
   <obs>0.0030864198000000</obs> <adj>0.0013409080493510</adj> <stdev>6.7986423508778850</stdev>
   <qrr>0.538</qrr> <f>32.014</f> <std-residual>2.380</std-residual>
   <err-obs>-32.457</err-obs> <err-adj>-15.002</err-adj>
   </direction>
<slope-distance> <from>1001</from> <to>1015</to>
   <obs>424.9445067939690830</obs> <adj>424.9452991994925810</adj> <stdev>3.1079589531577807</stdev>
   <qrr>0.153</qrr> <f>37.841</f> <std-residual>0.202</std-residual>
   <err-obs>1.291</err-obs> <err-adj>0.499</err-adj>
   </slope-distance>
<zenith-angle> <from>1001</from> <to>1015</to>
   <obs>98.9695885654283956</obs><adj>98.9944078548034838</adj> <stdev>4.9197728077666074</stdev>
   <qrr>0.758</qrr> <f>50.802</f> <std-residual>28.508</std-residual>
   <err-obs>327.449</err-obs> <err-adj>79.256</err-adj>
   </zenith-angle>
<direction> <from>1001</from> <to>1011</to>
   <obs>60.8734567900999934</obs> <adj>60.8755775251252516</adj> <stdev>6.8350273375410797</stdev>
   <qrr>0.533</qrr> <f>31.650</f> <std-residual>2.905</std-residual>
   <err-obs>39.802</err-obs> <err-adj>18.594</err-adj>
   </direction>
<slope-distance> <from>1001</from> <to>1011</to>
   <obs>237.2905044322950801</obs> <adj>237.2853847734284614</adj> <stdev>2.6868410235316236</stdev>
   <qrr>0.178</qrr> <f>46.263</f> <std-residual>1.214</std-residual>
   <err-obs>-7.198</err-obs> <err-adj>-2.079</err-adj>
   </slope-distance>
<zenith-angle> <from>1001</from> <to>1011</to>
   <obs>98.3565132809108178</obs><adj>98.3788834201278775</adj> <stdev>5.4551268256489314</stdev>
   <qrr>0.702</qrr> <f>45.449</f> <std-residual>26.691</std-residual>
   <err-obs>318.474</err-obs> <err-adj>94.773</err-adj>
   </zenith-angle>
<direction> <from>1001</from> <to>04-1223</to>
   <obs>157.8811728395000102</obs> <adj>157.8783590944216826</adj> <stdev>5.0222134329335022</stdev>
   <qrr>0.748</qrr> <f>49.778</f> <std-residual>3.254</std-residual>
   <err-obs>-37.628</err-obs> <err-adj>-9.491</err-adj>
   </direction>
<direction> <from>1001</from> <to>04-1138</to>
   <obs>257.2515432098999781</obs> <adj>257.2546012447155590</adj> <stdev>5.6129951115709273</stdev>
   <qrr>0.685</qrr> <f>43.870</f> <std-residual>3.695</std-residual>
   <err-obs>44.647</err-obs> <err-adj>14.066</err-adj>
   </direction>
<direction> <from>1001</from> <to>04-1123</to>
   <obs>370.3540123456999709</obs> <adj>370.3533928326881437</adj> <stdev>5.3173414336012348</stdev>
   <qrr>0.717</qrr> <f>46.827</f> <std-residual>0.731</std-residual>
   <err-obs>-8.637</err-obs> <err-adj>-2.442</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>04-1053</to>
   <obs>399.9959876542999950</obs> <adj>0.0117574461939408</adj> <stdev>4.2242973237304486</stdev>
   <qrr>0.822</qrr> <f>57.757</f> <std-residual>17.398</std-residual>
   <err-obs>191.951</err-obs> <err-adj>34.253</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>504</to>
   <obs>52.6975308641999902</obs> <adj>52.7073406173152677</adj> <stdev>4.2242973237304486</stdev>
   <qrr>0.822</qrr> <f>57.757</f> <std-residual>10.823</std-residual>
   <err-obs>119.405</err-obs> <err-adj>21.307</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>04-1057</to>
   <obs>57.2654320987999910</obs> <adj>57.2103089379375831</adj> <stdev>4.2242973237304486</stdev>
   <qrr>0.822</qrr> <f>57.757</f> <std-residual>60.816</std-residual>
   <err-obs>-670.963</err-obs> <err-adj>-119.731</err-adj>
   </direction>
<slope-distance> <from>04-1057/1</from> <to>04-1057</to>
   <obs>30.6137611770100904</obs> <adj>30.7780831112244719</adj> <stdev>0.0000000000000000</stdev>
   <qrr>0.250</qrr> <f>100.000</f> <std-residual>32.864</std-residual>
   <err-obs>164.322</err-obs> <err-adj>0.000</err-adj>
   </slope-distance>
<direction> <from>04-1057/1</from> <to>1016</to>
   <obs>184.3293209876999583</obs> <adj>184.3357715428579127</adj> <stdev>6.7909643631744823</stdev>
   <qrr>0.539</qrr> <f>32.090</f> <std-residual>8.788</std-residual>
   <err-obs>119.715</err-obs> <err-adj>55.209</err-adj>
   </direction>
<slope-distance> <from>04-1057/1</from> <to>1016</to>
   <obs>66.7169058346693902</obs> <adj>66.7248346273617017</adj> <stdev>2.8600691677078274</stdev>
   <qrr>0.168</qrr> <f>42.799</f> <std-residual>1.933</std-residual>
   <err-obs>11.785</err-obs> <err-adj>3.856</err-adj>
   </slope-distance>
<zenith-angle> <from>04-1057/1</from> <to>1016</to>
   <obs>108.3026300359625367</obs><adj>108.3354825628802587</adj> <stdev>5.7734622152468056</stdev>
   <qrr>0.667</qrr> <f>42.265</f> <std-residual>40.236</std-residual>
   <err-obs>492.784</err-obs> <err-adj>164.259</err-adj>
   </zenith-angle>
<direction> <from>04-1057/1</from> <to>04-1123</to>
   <obs>254.4805555556000058</obs> <adj>254.4933923118850885</adj> <stdev>4.2242973237304486</stdev>
   <qrr>0.822</qrr> <f>57.757</f> <std-residual>14.162</std-residual>
   <err-obs>156.250</err-obs> <err-adj>27.882</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>04-1121</to>
   <obs>260.8456790122999678</obs> <adj>260.8559353167100880</adj> <stdev>4.2242973237304486</stdev>
   <qrr>0.822</qrr> <f>57.757</f> <std-residual>11.315</std-residual>
   <err-obs>124.840</err-obs> <err-adj>22.277</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>04-1054</to>
   <obs>256.7629629630000068</obs> <adj>256.7644800394533604</adj> <stdev>5.2583788117985115</stdev>
   <qrr>0.723</qrr> <f>47.416</f> <std-residual>1.784</std-residual>
   <err-obs>20.969</err-obs> <err-adj>5.798</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>504</to>
   <obs>350.9419753085999787</obs> <adj>350.9455643939631955</adj> <stdev>5.2583788117985115</stdev>
   <qrr>0.723</qrr> <f>47.416</f> <std-residual>4.220</std-residual>
   <err-obs>49.608</err-obs> <err-adj>13.717</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>1016</to>
   <obs>82.5817901234999994</obs> <adj>82.5739953195058689</adj> <stdev>6.9896301443884488</stdev>
   <qrr>0.511</qrr> <f>30.104</f> <std-residual>10.899</std-residual>
   <err-obs>-152.406</err-obs> <err-adj>-74.458</err-adj>
   </direction>
<slope-distance> <from>04-1057/1</from> <to>1016</to>
   <obs>66.7179082368198380</obs> <adj>66.7248346273617017</adj> <stdev>2.8600691677078274</stdev>
   <qrr>0.168</qrr> <f>42.799</f> <std-residual>1.689</std-residual>
   <err-obs>10.295</err-obs> <err-adj>3.368</err-adj>
   </slope-distance>
<zenith-angle> <from>04-1057/1</from> <to>1016</to>
   <obs>108.3010879430773770</obs><adj>108.3354825628802729</adj> <stdev>5.7734622152468056</stdev>
   <qrr>0.667</qrr> <f>42.265</f> <std-residual>42.124</std-residual>
   <err-obs>515.916</err-obs> <err-adj>171.969</err-adj>
   </zenith-angle>
<direction> <from>04-1057/1</from> <to>04-1137</to>
   <obs>112.4620370370000018</obs> <adj>112.4647256791775902</adj> <stdev>5.2583788117985115</stdev>
   <qrr>0.723</qrr> <f>47.416</f> <std-residual>3.161</std-residual>
   <err-obs>37.162</err-obs> <err-adj>10.275</err-adj>
   </direction>
<direction> <from>1016</from> <to>04-1057/1</to>
   <obs>0.0015432099000000</obs> <adj>0.0033790235629393</adj> <stdev>7.0355733397155431</stdev>
   <qrr>0.505</qrr> <f>29.644</f> <std-residual>2.583</std-residual>
   <err-obs>36.352</err-obs> <err-adj>17.994</err-adj>
   </direction>
<slope-distance> <from>1016</from> <to>04-1057/1</to>
   <obs>66.7309832604062336</obs> <adj>66.7248346273617017</adj> <stdev>2.8600691677078274</stdev>
   <qrr>0.168</qrr> <f>42.799</f> <std-residual>1.499</std-residual>
   <err-obs>-9.139</err-obs> <err-adj>-2.990</err-adj>
   </slope-distance>
<zenith-angle> <from>1016</from> <to>04-1057/1</to>
   <obs>91.5972222221999886</obs><adj>91.6645174371197271</adj> <stdev>5.7734622152468056</stdev>
   <qrr>0.667</qrr> <f>42.265</f> <std-residual>82.419</std-residual>
   <err-obs>1009.421</err-obs> <err-adj>336.469</err-adj>
   </zenith-angle>
<direction> <from>1016</from> <to>04-1062</to>
   <obs>115.3564814814999835</obs> <adj>115.3552059483719745</adj> <stdev>5.2609043381934439</stdev>
   <qrr>0.723</qrr> <f>47.391</f> <std-residual>1.500</std-residual>
   <err-obs>-17.637</err-obs> <err-adj>-4.881</err-adj>
   </direction>
<direction> <from>1016</from> <to>04-1138</to>
   <obs>194.5808641975000057</obs> <adj>194.5840492481210333</adj> <stdev>5.2940113184859658</stdev>
   <qrr>0.720</qrr> <f>47.060</f> <std-residual>3.754</std-residual>
   <err-obs>44.253</err-obs> <err-adj>12.403</err-adj>
   </direction>
<direction> <from>1016</from> <to>04-1121</to>
   <obs>278.8209876542999268</obs> <adj>278.8172423231439438</adj> <stdev>5.3261719097414337</stdev>
   <qrr>0.716</qrr> <f>46.738</f> <std-residual>4.425</std-residual>
   <err-obs>-52.286</err-obs> <err-adj>-14.832</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>504</to>
   <obs>0.0000000000000000</obs> <adj>0.0017305321023253</adj> <stdev>4.3758179777479560</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>1.925</std-residual>
   <err-obs>21.404</err-obs> <err-adj>4.098</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1061</to>
   <obs>136.4907407407000051</obs> <adj>136.4893087673913783</adj> <stdev>4.3758179777479560</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>1.593</std-residual>
   <err-obs>-17.711</err-obs> <err-adj>-3.391</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1138</to>
   <obs>192.7067901235000136</obs> <adj>192.7036365929455712</adj> <stdev>4.3758179777479560</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>3.507</std-residual>
   <err-obs>-39.004</err-obs> <err-adj>-7.468</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1123</to>
   <obs>250.9753086419999875</obs> <adj>250.9760512764290752</adj> <stdev>4.3758179777479560</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>0.826</std-residual>
   <err-obs>9.185</err-obs> <err-adj>1.759</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>1003</to>
   <obs>309.3117283950999763</obs> <adj>309.3124633736214832</adj> <stdev>5.0558072368104767</stdev>
   <qrr>0.744</qrr> <f>49.442</f> <std-residual>0.852</std-residual>
   <err-obs>9.874</err-obs> <err-adj>2.524</err-adj>
   </direction>
<slope-distance> <from>04-1125</from> <to>1003</to>
   <obs>1008.8301392382542190</obs> <adj>1008.8115360753805589</adj> <stdev>2.0038093123945111</stdev>
   <qrr>0.210</qrr> <f>59.924</f> <std-residual>4.061</std-residual>
   <err-obs>-22.163</err-obs> <err-adj>-3.560</err-adj>
   </slope-distance>
<zenith-angle> <from>04-1125</from> <to>1003</to>
   <obs>96.5724023405405205</obs><adj>96.5623360848518359</adj> <stdev>3.3983724345690760</stdev>
   <qrr>0.885</qrr> <f>66.016</f> <std-residual>10.703</std-residual>
   <err-obs>-113.806</err-obs> <err-adj>-13.143</err-adj>
   </zenith-angle>
<direction> <from>04-1125</from> <to>1002</to>
   <obs>313.7932098764999296</obs> <adj>313.7945872353100754</adj> <stdev>5.5901678129585992</stdev>
   <qrr>0.688</qrr> <f>44.098</f> <std-residual>1.661</std-residual>
   <err-obs>20.034</err-obs> <err-adj>6.261</err-adj>
   </direction>
<slope-distance> <from>04-1125</from> <to>1002</to>
   <obs>730.7598985147131998</obs> <adj>730.7536296559508173</adj> <stdev>2.3703261189334941</stdev>
   <qrr>0.194</qrr> <f>52.593</f> <std-residual>1.424</std-residual>
   <err-obs>-8.086</err-obs> <err-adj>-1.817</err-adj>
   </slope-distance>
<zenith-angle> <from>04-1125</from> <to>1002</to>
   <obs>98.0406750569196106</obs><adj>98.0414878481887087</adj> <stdev>4.5588575922487342</stdev>
   <qrr>0.792</qrr> <f>54.411</f> <std-residual>0.913</std-residual>
   <err-obs>10.260</err-obs> <err-adj>2.132</err-adj>
   </zenith-angle>
<direction> <from>1002</from> <to>04-1125</to>
   <obs>0.0046296296000000</obs> <adj>0.0060250723169085</adj> <stdev>6.5361695284541703</stdev>
   <qrr>0.573</qrr> <f>34.638</f> <std-residual>1.844</std-residual>
   <err-obs>24.362</err-obs> <err-adj>10.408</err-adj>
   </direction>
<slope-distance> <from>1002</from> <to>04-1125</to>
   <obs>730.7527656139626515</obs> <adj>730.7536296559508173</adj> <stdev>2.3703261189334941</stdev>
   <qrr>0.194</qrr> <f>52.593</f> <std-residual>0.196</std-residual>
   <err-obs>1.115</err-obs> <err-adj>0.250</err-adj>
   </slope-distance>
<zenith-angle> <from>1002</from> <to>04-1125</to>
   <obs>101.9456132590341326</obs><adj>101.9585121518112771</adj> <stdev>4.5588575922487342</stdev>
   <qrr>0.792</qrr> <f>54.411</f> <std-residual>14.493</std-residual>
   <err-obs>162.830</err-obs> <err-adj>33.841</err-adj>
   </zenith-angle>
<direction> <from>1002</from> <to>04-1138</to>
   <obs>61.0200617283999946</obs> <adj>61.0212229184800066</adj> <stdev>5.4358310484164543</stdev>
   <qrr>0.705</qrr> <f>45.642</f> <std-residual>1.383</std-residual>
   <err-obs>16.482</err-obs> <err-adj>4.870</err-adj>
   </direction>
<direction> <from>1002</from> <to>1003</to>
   <obs>183.9197530863999930</obs> <adj>183.9190718519240306</adj> <stdev>7.9290173813096709</stdev>
   <qrr>0.371</qrr> <f>20.710</f> <std-residual>1.118</std-residual>
   <err-obs>-18.347</err-obs> <err-adj>-11.535</err-adj>
   </direction>
<slope-distance> <from>1002</from> <to>1003</to>
   <obs>285.2471187742356165</obs> <adj>285.2363167262765273</adj> <stdev>2.5851868063462273</stdev>
   <qrr>0.183</qrr> <f>48.296</f> <std-residual>2.524</std-residual>
   <err-obs>-14.743</err-obs> <err-adj>-3.941</err-adj>
   </slope-distance>
<zenith-angle> <from>1002</from> <to>1003</to>
   <obs>92.8528214532019405</obs><adj>92.8494672542833115</adj> <stdev>6.7552500384348511</stdev>
   <qrr>0.544</qrr> <f>32.447</f> <std-residual>4.549</std-residual>
   <err-obs>-61.696</err-obs> <err-adj>-28.154</err-adj>
   </zenith-angle>
<direction> <from>1002</from> <to>504</to>
   <obs>305.7623456790000205</obs> <adj>305.7604702806790442</adj> <stdev>5.6252331057279257</stdev>
   <qrr>0.684</qrr> <f>43.748</f> <std-residual>2.268</std-residual>
   <err-obs>-27.435</err-obs> <err-adj>-8.681</err-adj>
   </direction>
<direction> <from>1003</from> <to>04-1125</to>
   <obs>0.0006172840000000</obs> <adj>399.9997581201861863</adj> <stdev>6.2634079220436085</stdev>
   <qrr>0.608</qrr> <f>37.366</f> <std-residual>1.102</std-residual>
   <err-obs>-14.138</err-obs> <err-adj>-5.546</err-adj>
   </direction>
<slope-distance> <from>1003</from> <to>04-1125</to>
   <obs>1008.8177627478277145</obs> <adj>1008.8115360753805589</adj> <stdev>2.0038093123945111</stdev>
   <qrr>0.210</qrr> <f>59.924</f> <std-residual>1.359</std-residual>
   <err-obs>-7.418</err-obs> <err-adj>-1.191</err-adj>
   </slope-distance>
<zenith-angle> <from>1003</from> <to>04-1125</to>
   <obs>103.4265432098999895</obs><adj>103.4376639151481498</adj> <stdev>3.3983724345690760</stdev>
   <qrr>0.885</qrr> <f>66.016</f> <std-residual>11.824</std-residual>
   <err-obs>125.727</err-obs> <err-adj>14.520</err-adj>
   </zenith-angle>
<direction> <from>1003</from> <to>04-1138</to>
   <obs>58.9953703703999963</obs> <adj>58.9979668237988619</adj> <stdev>5.8644713935659984</stdev>
   <qrr>0.656</qrr> <f>41.355</f> <std-residual>3.206</std-residual>
   <err-obs>39.575</err-obs> <err-adj>13.611</err-adj>
   </direction>
<direction> <from>1003</from> <to>04-1062</to>
   <obs>371.7592592592999949</obs> <adj>371.7575219697149578</adj> <stdev>5.9530063441299017</stdev>
   <qrr>0.646</qrr> <f>40.470</f> <std-residual>2.162</std-residual>
   <err-obs>-26.909</err-obs> <err-adj>-9.536</err-adj>
   </direction>
<direction> <from>1006</from> <to>04-1061</to>
   <obs>0.0006172840000000</obs> <adj>0.0017661673150111</adj> <stdev>6.0816718853208576</stdev>
   <qrr>0.630</qrr> <f>39.183</f> <std-residual>1.447</std-residual>
   <err-obs>18.232</err-obs> <err-adj>6.744</err-adj>
   </direction>
<direction> <from>1006</from> <to>1017</to>
   <obs>213.4290123456999595</obs> <adj>213.4211677949435000</adj> <stdev>8.5050966270014534</stdev>
   <qrr>0.277</qrr> <f>14.949</f> <std-residual>14.915</std-residual>
   <err-obs>-283.572</err-obs> <err-adj>-205.127</err-adj>
   </direction>
<slope-distance> <from>1006</from> <to>1017</to>
   <obs>180.9869574357089732</obs> <adj>181.0016446623844502</adj> <stdev>3.4629365311851421</stdev>
   <qrr>0.130</qrr> <f>30.741</f> <std-residual>4.072</std-residual>
   <err-obs>28.227</err-obs> <err-adj>13.540</err-adj>
   </slope-distance>
<zenith-angle> <from>1006</from> <to>1017</to>
   <obs>95.6719135801999840</obs><adj>95.6671943443352006</adj> <stdev>7.0361600344740722</stdev>
   <qrr>0.505</qrr> <f>29.638</f> <std-residual>6.641</std-residual>
   <err-obs>-93.464</err-obs> <err-adj>-46.272</err-adj>
   </zenith-angle>
<direction> <from>1006</from> <to>1016</to>
   <obs>214.8663580246999629</obs> <adj>214.8715073310903847</adj> <stdev>6.4042825529008702</stdev>
   <qrr>0.590</qrr> <f>35.957</f> <std-residual>6.705</std-residual>
   <err-obs>87.298</err-obs> <err-adj>35.805</err-adj>
   </direction>
<direction> <from>1006</from> <to>504</to>
   <obs>296.5114197530999718</obs> <adj>296.5129661141509700</adj> <stdev>5.7266475210838141</stdev>
   <qrr>0.672</qrr> <f>42.734</f> <std-residual>1.886</std-residual>
   <err-obs>23.009</err-obs> <err-adj>7.546</err-adj>
   </direction>
<direction> <from>1017</from> <to>1006</to>
   <obs>0.0006172840000000</obs> <adj>0.0019976423677739</adj> <stdev>8.8886207810488838</stdev>
   <qrr>0.210</qrr> <f>11.114</f> <std-residual>3.013</std-residual>
   <err-obs>65.755</err-obs> <err-adj>51.951</err-adj>
   </direction>
<slope-distance> <from>1017</from> <to>1006</to>
   <obs>180.9889574352386319</obs> <adj>181.0016446623844502</adj> <stdev>3.4629365311851421</stdev>
   <qrr>0.130</qrr> <f>30.741</f> <std-residual>3.518</std-residual>
   <err-obs>24.383</err-obs> <err-adj>11.696</err-adj>
   </slope-distance>
<zenith-angle> <from>1017</from> <to>1006</to>
   <obs>104.3333333332999899</obs><adj>104.3328056556647851</adj> <stdev>7.0361600344740722</stdev>
   <qrr>0.505</qrr> <f>29.638</f> <std-residual>0.743</std-residual>
   <err-obs>-10.451</err-obs> <err-adj>-5.174</err-adj>
   </zenith-angle>
<direction> <from>1017</from> <to>1018</to>
   <obs>208.4074074073999725</obs> <adj>208.4060270490321898</adj> <stdev>8.8886207810488855</stdev>
   <qrr>0.210</qrr> <f>11.114</f> <std-residual>3.013</std-residual>
   <err-obs>-65.755</err-obs> <err-adj>-51.951</err-adj>
   </direction>
<slope-distance> <from>1017</from> <to>1018</to>
   <obs>166.9329607410118115</obs> <adj>166.9443189499533275</adj> <stdev>3.4723203273568992</stdev>
   <qrr>0.129</qrr> <f>30.554</f> <std-residual>3.157</std-residual>
   <err-obs>21.939</err-obs> <err-adj>10.581</err-adj>
   </slope-distance>
<zenith-angle> <from>1017</from> <to>1018</to>
   <obs>92.1435185185000023</obs><adj>92.1416181192376058</adj> <stdev>7.0413654594851138</stdev>
   <qrr>0.504</qrr> <f>29.586</f> <std-residual>2.676</std-residual>
   <err-obs>-37.692</err-obs> <err-adj>-18.688</err-adj>
   </zenith-angle>
<direction> <from>1018</from> <to>504</to>
   <obs>0.0015432099000000</obs> <adj>0.0087214253360989</adj> <stdev>6.2913129332898441</stdev>
   <qrr>0.604</qrr> <f>37.087</f> <std-residual>9.235</std-residual>
   <err-obs>118.807</err-obs> <err-adj>47.024</err-adj>
   </direction>
<direction> <from>1018</from> <to>04-1061</to>
   <obs>97.6975308642000044</obs> <adj>97.6924007916627204</adj> <stdev>5.9419335157968058</stdev>
   <qrr>0.647</qrr> <f>40.581</f> <std-residual>6.378</std-residual>
   <err-obs>-79.298</err-obs> <err-adj>-27.997</err-adj>
   </direction>
<direction> <from>1018</from> <to>1017</to>
   <obs>117.6404320988000052</obs> <adj>117.6355936660633148</adj> <stdev>8.5368815458203891</stdev>
   <qrr>0.271</qrr> <f>14.631</f> <std-residual>9.291</std-residual>
   <err-obs>-178.397</err-obs> <err-adj>-130.013</err-adj>
   </direction>
<slope-distance> <from>1018</from> <to>1017</to>
   <obs>166.9339607407766266</obs> <adj>166.9443189499533275</adj> <stdev>3.4723203273568992</stdev>
   <qrr>0.129</qrr> <f>30.554</f> <std-residual>2.879</std-residual>
   <err-obs>20.007</err-obs> <err-adj>9.649</err-adj>
   </slope-distance>
<zenith-angle> <from>1018</from> <to>1017</to>
   <obs>107.8564814814999835</obs><adj>107.8583818807623942</adj> <stdev>7.0413654594851138</stdev>
   <qrr>0.504</qrr> <f>29.586</f> <std-residual>2.676</std-residual>
   <err-obs>37.692</err-obs> <err-adj>18.688</err-adj>
   </zenith-angle>
<direction> <from>1018</from> <to>1019</to>
   <obs>222.2669753085999957</obs> <adj>222.2697655984378571</adj> <stdev>7.9089427638666336</stdev>
   <qrr>0.374</qrr> <f>20.911</f> <std-residual>4.560</std-residual>
   <err-obs>74.510</err-obs> <err-adj>46.607</err-adj>
   </direction>
<slope-distance> <from>1018</from> <to>1019</to>
   <obs>204.8139518323064294</obs> <adj>204.8437551390832709</adj> <stdev>3.3336901345105781</stdev>
   <qrr>0.139</qrr> <f>33.326</f> <std-residual>7.998</std-residual>
   <err-obs>53.655</err-obs> <err-adj>23.852</err-adj>
   </slope-distance>
<zenith-angle> <from>1018</from> <to>1019</to>
   <obs>100.0669753085999787</obs><adj>100.0823850057943787</adj> <stdev>7.0261917036362673</stdev>
   <qrr>0.506</qrr> <f>29.738</f> <std-residual>21.656</std-residual>
   <err-obs>304.343</err-obs> <err-adj>150.246</err-adj>
   </zenith-angle>
<direction> <from>1019</from> <to>1018</to>
   <obs>399.9913580246999345</obs> <adj>399.9905860055995959</adj> <stdev>7.9353842044643983</stdev>
   <qrr>0.370</qrr> <f>20.646</f> <std-residual>1.269</std-residual>
   <err-obs>-20.849</err-obs> <err-adj>-13.128</err-adj>
   </direction>
<slope-distance> <from>1019</from> <to>1018</to>
   <obs>204.8089518334823254</obs> <adj>204.8437551390832709</adj> <stdev>3.3336901345105781</stdev>
   <qrr>0.139</qrr> <f>33.326</f> <std-residual>9.340</std-residual>
   <err-obs>62.657</err-obs> <err-adj>27.853</err-adj>
   </slope-distance>
<zenith-angle> <from>1019</from> <to>1018</to>
   <obs>99.8972222221999857</obs><adj>99.9176149942056071</adj> <stdev>7.0261917036362673</stdev>
   <qrr>0.506</qrr> <f>29.738</f> <std-residual>28.659</std-residual>
   <err-obs>402.759</err-obs> <err-adj>198.832</err-adj>
   </zenith-angle>
<direction> <from>1019</from> <to>04-1062</to>
   <obs>30.4475308641999973</obs> <adj>30.4434733776950104</adj> <stdev>5.1081336772038979</stdev>
   <qrr>0.739</qrr> <f>48.919</f> <std-residual>4.720</std-residual>
   <err-obs>-54.900</err-obs> <err-adj>-14.325</err-adj>
   </direction>
<direction> <from>1019</from> <to>04-1138</to>
   <obs>110.6858024690999827</obs> <adj>110.6822492196429550</adj> <stdev>5.0533770131468092</stdev>
   <qrr>0.745</qrr> <f>49.466</f> <std-residual>4.118</std-residual>
   <err-obs>-47.718</err-obs> <err-adj>-12.186</err-adj>
   </direction>
<direction> <from>1019</from> <to>04-1137</to>
   <obs>150.6518518518999770</obs> <adj>150.6526027335239064</adj> <stdev>5.2325073687307766</stdev>
   <qrr>0.726</qrr> <f>47.675</f> <std-residual>0.881</std-residual>
   <err-obs>10.340</err-obs> <err-adj>2.831</err-adj>
   </direction>
<direction> <from>1019</from> <to>1020</to>
   <obs>155.1543209876999754</obs> <adj>155.1619528611383885</adj> <stdev>7.6804461192801927</stdev>
   <qrr>0.410</qrr> <f>23.196</f> <std-residual>11.917</std-residual>
   <err-obs>186.094</err-obs> <err-adj>109.776</err-adj>
   </direction>
<slope-distance> <from>1019</from> <to>1020</to>
   <obs>379.0429108573435428</obs> <adj>379.0612912607284670</adj> <stdev>3.4160358432151621</stdev>
   <qrr>0.133</qrr> <f>31.679</f> <std-residual>5.034</std-residual>
   <err-obs>34.470</err-obs> <err-adj>16.090</err-adj>
   </slope-distance>
<zenith-angle> <from>1019</from> <to>1020</to>
   <obs>104.3055555555999945</obs><adj>104.2987804303943733</adj> <stdev>6.9139337412226167</stdev>
   <qrr>0.522</qrr> <f>30.861</f> <std-residual>9.378</std-residual>
   <err-obs>-129.798</err-obs> <err-adj>-62.047</err-adj>
   </zenith-angle>
<direction> <from>1020</from> <to>1019</to>
   <obs>0.0092592593000000</obs> <adj>0.0146762827723176</adj> <stdev>7.5103456182897785</stdev>
   <qrr>0.436</qrr> <f>24.897</f> <std-residual>8.204</std-residual>
   <err-obs>124.259</err-obs> <err-adj>70.089</err-adj>
   </direction>
<slope-distance> <from>1020</from> <to>1019</to>
   <obs>379.0409108578138557</obs> <adj>379.0612912607284670</adj> <stdev>3.4160358432151621</stdev>
   <qrr>0.133</qrr> <f>31.679</f> <std-residual>5.582</std-residual>
   <err-obs>38.221</err-obs> <err-adj>17.840</err-adj>
   </slope-distance>
<zenith-angle> <from>1020</from> <to>1019</to>
   <obs>95.6981481481000031</obs><adj>95.7012195696056267</adj> <stdev>6.9139337412226167</stdev>
   <qrr>0.522</qrr> <f>30.861</f> <std-residual>4.251</std-residual>
   <err-obs>58.842</err-obs> <err-adj>28.128</err-adj>
   </zenith-angle>
<direction> <from>1020</from> <to>504</to>
   <obs>21.3904320987999981</obs> <adj>21.3901403219643989</adj> <stdev>5.7264375316078713</stdev>
   <qrr>0.672</qrr> <f>42.736</f> <std-residual>0.356</std-residual>
   <err-obs>-4.341</err-obs> <err-adj>-1.424</err-adj>
   </direction>
<direction> <from>1020</from> <to>04-1062</to>
   <obs>72.2336419753000030</obs> <adj>72.2347629367138637</adj> <stdev>5.9196465919143044</stdev>
   <qrr>0.650</qrr> <f>40.804</f> <std-residual>1.391</std-residual>
   <err-obs>17.257</err-obs> <err-adj>6.047</err-adj>
   </direction>
<direction> <from>1020</from> <to>1021</to>
   <obs>322.1342592592999949</obs> <adj>322.1280130512494111</adj> <stdev>7.5717086833396188</stdev>
   <qrr>0.427</qrr> <f>24.283</f> <std-residual>9.562</std-residual>
   <err-obs>-146.387</err-obs> <err-adj>-83.925</err-adj>
   </direction>
<slope-distance> <from>1020</from> <to>1021</to>
   <obs>364.0469143841511936</obs> <adj>364.0695487751371502</adj> <stdev>3.4548362538208863</stdev>
   <qrr>0.131</qrr> <f>30.903</f> <std-residual>6.262</std-residual>
   <err-obs>43.314</err-obs> <err-adj>20.680</err-adj>
   </slope-distance>
<zenith-angle> <from>1020</from> <to>1021</to>
   <obs>93.5515432099000037</obs><adj>93.5426438823767228</adj> <stdev>6.9292543286773691</stdev>
   <qrr>0.520</qrr> <f>30.707</f> <std-residual>12.343</std-residual>
   <err-obs>-171.189</err-obs> <err-adj>-82.196</err-adj>
   </zenith-angle>
<direction> <from>1021</from> <to>1020</to>
   <obs>399.9990740741000081</obs> <adj>399.9922338454513806</adj> <stdev>7.7356513570334666</stdev>
   <qrr>0.402</qrr> <f>22.643</f> <std-residual>10.794</std-residual>
   <err-obs>-170.326</err-obs> <err-adj>-101.923</err-adj>
   </direction>
<slope-distance> <from>1021</from> <to>1020</to>
   <obs>364.0509143832104542</obs> <adj>364.0695487751371502</adj> <stdev>3.4548362538208863</stdev>
   <qrr>0.131</qrr> <f>30.903</f> <std-residual>5.156</std-residual>
   <err-obs>35.660</err-obs> <err-adj>17.025</err-adj>
   </slope-distance>
<zenith-angle> <from>1021</from> <to>1020</to>
   <obs>106.4583333333000041</obs><adj>106.4573561176232772</adj> <stdev>6.9292543286773691</stdev>
   <qrr>0.520</qrr> <f>30.707</f> <std-residual>1.355</std-residual>
   <err-obs>-18.798</err-obs> <err-adj>-9.026</err-adj>
   </zenith-angle>
<direction> <from>1021</from> <to>04-1138</to>
   <obs>22.3000000000000007</obs> <adj>22.2995453167285262</adj> <stdev>5.3982542850221904</stdev>
   <qrr>0.709</qrr> <f>46.017</f> <std-residual>0.540</std-residual>
   <err-obs>-6.417</err-obs> <err-adj>-1.870</err-adj>
   </direction>
<direction> <from>1021</from> <to>04-1121</to>
   <obs>129.4706790122999678</obs> <adj>129.4767067356694099</adj> <stdev>7.0184367503213316</stdev>
   <qrr>0.507</qrr> <f>29.816</f> <std-residual>8.462</std-residual>
   <err-obs>118.793</err-obs> <err-adj>58.515</err-adj>
   </direction>
<slope-distance> <from>1021</from> <to>04-1121</to>
   <obs>1168.6867251522985498</obs> <adj>1168.7562463794565701</adj> <stdev>4.3940942872883131</stdev>
   <qrr>0.057</qrr> <f>12.118</f> <std-residual>29.140</std-residual>
   <err-obs>305.350</err-obs> <err-adj>235.828</err-adj>
   </slope-distance>
<zenith-angle> <from>1021</from> <to>04-1121</to>
   <obs>97.5293209876999896</obs><adj>97.5029326565663439</adj> <stdev>4.2415152310408128</stdev>
   <qrr>0.820</qrr> <f>57.585</f> <std-residual>29.139</std-residual>
   <err-obs>-321.771</err-obs> <err-adj>-57.888</err-adj>
   </zenith-angle>
<direction> <from>1021</from> <to>04-1061</to>
   <obs>388.3740740740999513</obs> <adj>388.3753412626506361</adj> <stdev>5.5624065146293855</stdev>
   <qrr>0.691</qrr> <f>44.376</f> <std-residual>1.525</std-residual>
   <err-obs>18.349</err-obs> <err-adj>5.677</err-adj>
   </direction>
<direction> <from>1003</from> <to>1002</to>
   <obs>399.9589506172999336</obs> <adj>399.9599311389864056</adj> <stdev>7.3260137502031766</stdev>
   <qrr>0.463</qrr> <f>26.740</f> <std-residual>1.441</std-residual>
   <err-obs>21.164</err-obs> <err-adj>11.359</err-adj>
   </direction>
<slope-distance> <from>1003</from> <to>1002</to>
   <obs>285.2419329173708320</obs> <adj>285.2363167262765273</adj> <stdev>2.5851868063462273</stdev>
   <qrr>0.183</qrr> <f>48.296</f> <std-residual>1.312</std-residual>
   <err-obs>-7.665</err-obs> <err-adj>-2.049</err-adj>
   </slope-distance>
<zenith-angle> <from>1003</from> <to>1002</to>
   <obs>107.1558641974999944</obs><adj>107.1505327457166885</adj> <stdev>6.7552500384348511</stdev>
   <qrr>0.544</qrr> <f>32.447</f> <std-residual>7.231</std-residual>
   <err-obs>-98.065</err-obs> <err-adj>-44.750</err-adj>
   </zenith-angle>
<direction> <from>1003</from> <to>04-1125</to>
   <obs>11.5663580246999995</obs> <adj>11.5647604976906901</adj> <stdev>5.6240557889963396</stdev>
   <qrr>0.684</qrr> <f>43.759</f> <std-residual>1.932</std-residual>
   <err-obs>-23.366</err-obs> <err-adj>-7.391</err-adj>
   </direction>
<slope-distance> <from>1003</from> <to>04-1125</to>
   <obs>1008.8157627482980843</obs> <adj>1008.8115360753805589</adj> <stdev>2.0038093123945111</stdev>
   <qrr>0.210</qrr> <f>59.924</f> <std-residual>0.923</std-residual>
   <err-obs>-5.035</err-obs> <err-adj>-0.809</err-adj>
   </slope-distance>
<zenith-angle> <from>1003</from> <to>04-1125</to>
   <obs>103.4435185184999852</obs><adj>103.4376639151481498</adj> <stdev>3.3983724345690760</stdev>
   <qrr>0.885</qrr> <f>66.016</f> <std-residual>6.225</std-residual>
   <err-obs>-66.190</err-obs> <err-adj>-7.644</err-adj>
   </zenith-angle>
<direction> <from>1003</from> <to>04-1138</to>
   <obs>70.5623456790000034</obs> <adj>70.5629692013033889</adj> <stdev>5.5067776632282435</stdev>
   <qrr>0.697</qrr> <f>44.932</f> <std-residual>0.747</std-residual>
   <err-obs>8.949</err-obs> <err-adj>2.714</err-adj>
   </direction>
<direction> <from>1003</from> <to>04-1062</to>
   <obs>383.3225308642000186</obs> <adj>383.3225243472194848</adj> <stdev>5.6269716659916327</stdev>
   <qrr>0.683</qrr> <f>43.730</f> <std-residual>0.008</std-residual>
   <err-obs>-0.095</err-obs> <err-adj>-0.030</err-adj>
   </direction>
<direction> <from>1003</from> <to>04-1125</to>
   <obs>0.0006172840000000</obs> <adj>399.9997581201861863</adj> <stdev>6.2634079220436085</stdev>
   <qrr>0.608</qrr> <f>37.366</f> <std-residual>1.102</std-residual>
   <err-obs>-14.138</err-obs> <err-adj>-5.546</err-adj>
   </direction>
<slope-distance> <from>1003</from> <to>04-1125</to>
   <obs>1008.7384668155582403</obs> <adj>1008.8115360753805589</adj> <stdev>2.0038093123945111</stdev>
   <qrr>0.210</qrr> <f>59.924</f> <std-residual>15.951</std-residual>
   <err-obs>87.050</err-obs> <err-adj>13.981</err-adj>
   </slope-distance>
<direction> <from>1003</from> <to>04-1138</to>
   <obs>58.9953703703999963</obs> <adj>58.9979668237988619</adj> <stdev>5.8644713935659984</stdev>
   <qrr>0.656</qrr> <f>41.355</f> <std-residual>3.206</std-residual>
   <err-obs>39.575</err-obs> <err-adj>13.611</err-adj>
   </direction>
<direction> <from>1003</from> <to>04-1062</to>
   <obs>371.7592592592999949</obs> <adj>371.7575219697149578</adj> <stdev>5.9530063441299017</stdev>
   <qrr>0.646</qrr> <f>40.470</f> <std-residual>2.162</std-residual>
   <err-obs>-26.909</err-obs> <err-adj>-9.536</err-adj>
   </direction>

</observations>

</gama-local-adjustment>
