<?xml version="1.0" ?>

<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
test_2d_dms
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
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>21</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>13</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>59</distances>
   <directions>133</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
</observations-summary>

<project-equations>
   <equations>192</equations>
   <unknowns>75</unknowns>
   <degrees-of-freedom>117</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>6.6672639e+05</sum-of-squares>
   <disconnected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>7.5488517e+01</aposteriori>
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
   <point> <id>04-1053</id> <x>62405.350000</x> <y>586852.050000</y> </point>
   <point> <id>04-1054</id> <x>61544.550000</x> <y>585391.140000</y> </point>
   <point> <id>04-1057</id> <x>60225.470000</x> <y>585567.010000</y> </point>
   <point> <id>04-1057/1</id> <x>60221.490000</x> <y>585536.610000</y> </point>
   <point> <id>04-1061</id> <x>56907.540000</x> <y>586738.790000</y> </point>
   <point> <id>04-1062</id> <x>56496.310000</x> <y>591667.350000</y> </point>
   <point> <id>04-1121</id> <x>60095.040000</x> <y>583805.480000</y> </point>
   <point> <id>04-1123</id> <x>59455.190000</x> <y>581147.730000</y> </point>
   <point> <id>04-1125</id> <x>59132.070000</x> <y>586366.720000</y> </point>
   <point> <id>04-1137</id> <x>57618.600000</x> <y>583035.660000</y> </point>
   <point> <id>04-1138</id> <x>57508.330000</x> <y>584950.360000</y> </point>
   <point> <id>04-1223</id> <x>59591.620000</x> <y>589888.250000</y> </point>
</fixed>

<approximate>
   <point> <id>1001</id> <x>59094.563548</x> <y>584780.300856</y> </point>
   <point> <id>1002</id> <x>59765.131926</x> <y>586002.389574</y> </point>
   <point> <id>1003</id> <x>59967.653313</x> <y>585804.076681</y> </point>
   <point> <id>1004</id> <x>59368.875457</x> <y>586027.698497</y> </point>
   <point> <id>1005</id> <x>59528.461149</x> <y>585828.002105</y> </point>
   <point> <id>1006</id> <x>59511.806287</x> <y>585628.008357</y> </point>
   <point> <id>1007</id> <x>59493.472438</x> <y>585498.895524</y> </point>
   <point> <id>1008</id> <x>59472.886497</x> <y>585264.606092</y> </point>
   <point> <id>1009</id> <x>59521.305738</x> <y>585052.315893</y> </point>
   <point> <id>1010</id> <x>59515.651469</x> <y>584883.132360</y> </point>
   <point> <id>1011</id> <x>59331.476270</x> <y>584768.463380</y> </point>
   <point> <id>1012</id> <x>59575.408582</x> <y>584762.408303</y> </point>
   <point> <id>1013</id> <x>59532.495742</x> <y>584641.121182</y> </point>
   <point> <id>1014</id> <x>59512.354650</x> <y>584425.161338</y> </point>
   <point> <id>1015</id> <x>59321.935696</x> <y>584421.364595</y> </point>
   <point> <id>1016</id> <x>60158.211500</x> <y>585517.319274</y> </point>
   <point> <id>1017</id> <x>59689.056730</x> <y>585593.485063</y> </point>
   <point> <id>1018</id> <x>59854.427201</x> <y>585583.492487</y> </point>
   <point> <id>1019</id> <x>59856.974126</x> <y>585378.666535</y> </point>
   <point> <id>1020</id> <x>59615.731811</x> <y>585087.403586</y> </point>
   <point> <id>1021</id> <x>59956.664546</x> <y>584965.124404</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>1001</id> <x>59094.5635173898699577</x> <y>584780.3008444807492197</y> </point>
   <point> <id>1002</id> <x>59765.1319254150221241</x> <y>586002.3895736089907587</y> </point>
   <point> <id>1003</id> <x>59967.6533131069081719</x> <y>585804.0766807842301205</y> </point>
   <point> <id>1004</id> <x>59368.8754247224569554</x> <y>586027.6984832962043583</y> </point>
   <point> <id>1005</id> <x>59528.4611148016119841</x> <y>585828.0020918243099004</y> </point>
   <point> <id>1006</id> <x>59511.8062603534854134</x> <y>585628.0083440861199051</y> </point>
   <point> <id>1007</id> <x>59493.4724118030208047</x> <y>585498.8955110599054024</y> </point>
   <point> <id>1008</id> <x>59472.8864710479610949</x> <y>585264.6060789310140535</y> </point>
   <point> <id>1009</id> <x>59521.3057111436719424</x> <y>585052.3158801589161158</y> </point>
   <point> <id>1010</id> <x>59515.6514418209917494</x> <y>584883.1323468453483656</y> </point>
   <point> <id>1011</id> <x>59331.4762390394898830</x> <y>584768.4633664308348671</y> </point>
   <point> <id>1012</id> <x>59575.4085496741681709</x> <y>584762.4082919711945578</y> </point>
   <point> <id>1013</id> <x>59532.4957095346617280</x> <y>584641.1211701419670135</y> </point>
   <point> <id>1014</id> <x>59512.3546147838060278</x> <y>584425.1613254162948579</y> </point>
   <point> <id>1015</id> <x>59321.9356620336693595</x> <y>584421.3645827880827710</y> </point>
   <point> <id>1016</id> <x>60158.2115235760356882</x> <y>585517.3192425821907818</y> </point>
   <point> <id>1017</id> <x>59689.0566993530082982</x> <y>585593.4850315605290234</y> </point>
   <point> <id>1018</id> <x>59854.4271660675367457</x> <y>585583.4923938909778371</y> </point>
   <point> <id>1019</id> <x>59856.9740824772816268</x> <y>585378.6664440776221454</y> </point>
   <point> <id>1020</id> <x>59615.7317707017718931</x> <y>585087.4034939670236781</y> </point>
   <point> <id>1021</id> <x>59956.6645372390703415</x> <y>584965.1244009379297495</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>1001</id> <approx>153.506314</approx> <adj>153.506314</adj> </orientation>
   <orientation> <id>04-1125</id> <approx>129.378216</approx> <adj>129.378216</adj> </orientation>
   <orientation> <id>04-1125</id> <approx>52.960884</approx> <adj>52.960884</adj> </orientation>
   <orientation> <id>1004</id> <approx>138.806282</approx> <adj>138.806282</adj> </orientation>
   <orientation> <id>1004</id> <approx>138.776758</approx> <adj>138.776758</adj> </orientation>
   <orientation> <id>1005</id> <approx>69.059573</approx> <adj>69.059573</adj> </orientation>
   <orientation> <id>1006</id> <approx>93.618600</approx> <adj>93.618600</adj> </orientation>
   <orientation> <id>1007</id> <approx>91.012982</approx> <adj>91.012982</adj> </orientation>
   <orientation> <id>1008</id> <approx>73.385341</approx> <adj>73.385340</adj> </orientation>
   <orientation> <id>1009</id> <approx>99.077149</approx> <adj>99.077148</adj> </orientation>
   <orientation> <id>1009</id> <approx>127.305643</approx> <adj>127.305643</adj> </orientation>
   <orientation> <id>1010</id> <approx>76.926248</approx> <adj>76.926248</adj> </orientation>
   <orientation> <id>1011</id> <approx>35.453105</approx> <adj>35.453104</adj> </orientation>
   <orientation> <id>1011</id> <approx>196.821056</approx> <adj>196.821056</adj> </orientation>
   <orientation> <id>1012</id> <approx>198.426858</approx> <adj>198.426857</adj> </orientation>
   <orientation> <id>1013</id> <approx>78.348515</approx> <adj>78.348514</adj> </orientation>
   <orientation> <id>1014</id> <approx>79.515692</approx> <adj>79.515692</adj> </orientation>
   <orientation> <id>1015</id> <approx>76.647262</approx> <adj>76.647261</adj> </orientation>
   <orientation> <id>1001</id> <approx>335.946121</approx> <adj>335.946121</adj> </orientation>
   <orientation> <id>04-1057/1</id> <approx>34.502132</approx> <adj>34.502132</adj> </orientation>
   <orientation> <id>04-1057/1</id> <approx>136.263907</approx> <adj>136.263907</adj> </orientation>
   <orientation> <id>1016</id> <approx>18.834523</approx> <adj>18.834523</adj> </orientation>
   <orientation> <id>04-1125</id> <approx>52.960350</approx> <adj>52.960350</adj> </orientation>
   <orientation> <id>1002</id> <approx>166.749007</approx> <adj>166.749007</adj> </orientation>
   <orientation> <id>1003</id> <approx>162.272976</approx> <adj>162.272976</adj> </orientation>
   <orientation> <id>1006</id> <approx>174.332213</approx> <adj>174.332211</adj> </orientation>
   <orientation> <id>1017</id> <approx>187.751817</approx> <adj>187.751806</adj> </orientation>
   <orientation> <id>1018</id> <approx>78.521897</approx> <adj>78.521892</adj> </orientation>
   <orientation> <id>1019</id> <approx>100.800964</approx> <adj>100.800962</adj> </orientation>
   <orientation> <id>1020</id> <approx>55.948242</approx> <adj>55.948244</adj> </orientation>
   <orientation> <id>1021</id> <approx>178.084284</approx> <adj>178.084287</adj> </orientation>
   <orientation> <id>1003</id> <approx>150.708093</approx> <adj>150.708093</adj> </orientation>
   <orientation> <id>1003</id> <approx>162.272976</approx> <adj>162.272976</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>75</dim> <band>74</band>
<flt>1.0245194e+02</flt> <flt>3.8412238e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.3408800e+01</flt> <flt>4.6875564e+00</flt> <flt>2.8056183e+01</flt>
<flt>7.2293085e+00</flt> <flt>4.0651476e+01</flt> <flt>6.7949163e+00</flt>
<flt>4.9099334e+01</flt> <flt>8.4798174e+00</flt> <flt>6.7614890e+01</flt>
<flt>8.4221853e+00</flt> <flt>8.0986719e+01</flt> <flt>1.0288852e+01</flt>
<flt>8.9796426e+01</flt> <flt>1.0688484e+01</flt> <flt>9.6571492e+01</flt>
<flt>7.0123041e+00</flt> <flt>9.4593545e+01</flt> <flt>1.1911773e+01</flt>
<flt>9.7643772e+01</flt> <flt>1.0871941e+01</flt> <flt>1.0271266e+02</flt>
<flt>1.0061090e+01</flt> <flt>1.0408825e+02</flt> <flt>6.3086836e+00</flt>
<flt>4.1984273e-01</flt> <flt>1.8160451e-01</flt> <flt>3.9280628e+01</flt>
<flt>6.7549347e+00</flt> <flt>3.7872519e+01</flt> <flt>7.0816634e+00</flt>
<flt>3.7738141e+01</flt> <flt>6.5916840e+00</flt> <flt>3.6462280e+01</flt>
<flt>6.1090781e+00</flt> <flt>3.4971906e+01</flt> <flt>4.3866235e+00</flt>
<flt>9.4942734e+00</flt> <flt>0.0000000e+00</flt> <flt>4.2109979e+00</flt>
<flt>1.2995476e+01</flt> <flt>6.1174396e+00</flt> <flt>2.5861416e+01</flt>
<flt>2.8199140e+01</flt> <flt>3.2007824e+01</flt> <flt>3.3685515e+01</flt>
<flt>2.7677563e+01</flt> <flt>2.6404599e+01</flt> <flt>2.2451517e+01</flt>
<flt>1.1742874e+01</flt> <flt>1.3754896e+01</flt> <flt>1.6664819e+01</flt>
<flt>1.2931177e+01</flt> <flt>1.3489592e+01</flt> <flt>1.0362344e+01</flt>
<flt>2.4802303e+00</flt> <flt>-8.2253255e-02</flt> <flt>-1.2337988e-01</flt>
<flt>-1.4638062e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-3.5051603e-01</flt> <flt>-6.7707753e-02</flt>
<flt>3.1066176e+00</flt> <flt>-5.7317144e-01</flt> <flt>1.1229485e+00</flt>
<flt>-4.5007813e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.1338197e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.8201682e+00</flt>
<flt>4.8626145e+00</flt> <flt>1.8321330e+00</flt> <flt>1.0094042e+01</flt>
<flt>2.7077263e+00</flt> <flt>1.5053874e+01</flt> <flt>4.0760668e+00</flt>
<flt>2.3211243e+01</flt> <flt>4.8244646e+00</flt> <flt>3.1576193e+01</flt>
<flt>4.3072278e+00</flt> <flt>3.7092566e+01</flt> <flt>4.0791911e+00</flt>
<flt>4.2734545e+01</flt> <flt>3.6236523e+00</flt> <flt>4.7228279e+01</flt>
<flt>2.8761560e+00</flt> <flt>4.5362140e+01</flt> <flt>3.2369444e+00</flt>
<flt>4.7036716e+01</flt> <flt>4.1050201e+00</flt> <flt>4.8789422e+01</flt>
<flt>4.0537523e+00</flt> <flt>4.8589794e+01</flt> <flt>3.1775491e-01</flt>
<flt>1.3744605e-01</flt> <flt>2.6772552e+00</flt> <flt>1.2651215e+01</flt>
<flt>2.7570206e+00</flt> <flt>1.1063739e+01</flt> <flt>2.9286487e+00</flt>
<flt>9.1837255e+00</flt> <flt>3.8152325e+00</flt> <flt>6.6588521e+00</flt>
<flt>3.6475665e+00</flt> <flt>3.9942271e+00</flt> <flt>9.9360733e-01</flt>
<flt>0.0000000e+00</flt> <flt>1.3167542e+00</flt> <flt>3.9732685e+00</flt>
<flt>2.2747835e+00</flt> <flt>2.9557856e+00</flt> <flt>1.9432241e+00</flt>
<flt>2.0295023e+00</flt> <flt>1.4996517e-01</flt> <flt>3.4737561e-01</flt>
<flt>7.4637407e-01</flt> <flt>-5.1782547e+00</flt> <flt>-7.0425398e+00</flt>
<flt>-7.6160589e+00</flt> <flt>-1.9374814e+00</flt> <flt>9.2577893e-01</flt>
<flt>3.9182017e+00</flt> <flt>2.8815768e+00</flt> <flt>1.1718982e+00</flt>
<flt>-6.2252776e-02</flt> <flt>-9.3379164e-02</flt> <flt>-1.1078711e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-5.1511364e+00</flt> <flt>-7.2025697e+00</flt> <flt>-8.9600955e-01</flt>
<flt>1.6075233e+00</flt> <flt>3.7027940e-02</flt> <flt>-1.1883455e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.3913435e+01</flt>
<flt>1.3965283e+01</flt> <flt>1.1689343e+01</flt> <flt>1.5272995e+01</flt>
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
<flt>0.0000000e+00</flt> <flt>4.7884662e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>4.7884662e+00</flt> <flt>4.6918220e+00</flt>
<flt>5.4633373e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>3.7484080e+00</flt> <flt>5.4633373e+00</flt>
<flt>2.9104319e+01</flt> <flt>1.6866787e+01</flt> <flt>2.7129737e+01</flt>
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
<flt>0.0000000e+00</flt> <flt>8.0387650e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>8.0387650e+00</flt> <flt>8.7048661e+00</flt>
<flt>9.2458323e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>7.2820513e+00</flt> <flt>9.2458323e+00</flt>
<flt>1.7980163e+01</flt> <flt>2.1073118e+01</flt> <flt>0.0000000e+00</flt>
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
<flt>5.8694532e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.8694532e+00</flt> <flt>9.5160444e+00</flt> <flt>7.7560984e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>9.9759158e+00</flt> <flt>7.7560984e+00</flt> <flt>3.5805946e+01</flt>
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
<flt>0.0000000e+00</flt> <flt>8.8903923e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>8.8903923e+00</flt> <flt>1.3871837e+01</flt>
<flt>1.2062862e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.4806462e+01</flt> <flt>1.2062862e+01</flt>
<flt>1.1931998e+01</flt> <flt>2.9383821e+00</flt> <flt>1.2555164e+01</flt>
<flt>3.4728171e+00</flt> <flt>1.2469172e+01</flt> <flt>2.6373436e+00</flt>
<flt>1.2577873e+01</flt> <flt>2.5743479e+00</flt> <flt>1.2797845e+01</flt>
<flt>2.5454989e+00</flt> <flt>1.3076057e+01</flt> <flt>2.6619360e+00</flt>
<flt>1.3347089e+01</flt> <flt>2.6529905e+00</flt> <flt>1.3528295e+01</flt>
<flt>2.2374084e+00</flt> <flt>1.3567616e+01</flt> <flt>2.8657014e+00</flt>
<flt>1.3820150e+01</flt> <flt>2.7520697e+00</flt> <flt>1.4282393e+01</flt>
<flt>2.7138801e+00</flt> <flt>1.4184084e+01</flt> <flt>2.2140305e+00</flt>
<flt>1.3975746e-01</flt> <flt>6.0452602e-02</flt> <flt>1.2050992e+01</flt>
<flt>2.5341650e+00</flt> <flt>1.1625652e+01</flt> <flt>2.5734237e+00</flt>
<flt>1.1591274e+01</flt> <flt>2.3531496e+00</flt> <flt>1.1236729e+01</flt>
<flt>2.1106905e+00</flt> <flt>1.0776990e+01</flt> <flt>1.4857626e+00</flt>
<flt>1.2590093e+00</flt> <flt>0.0000000e+00</flt> <flt>3.5298406e+00</flt>
<flt>6.6302979e+00</flt> <flt>5.0223298e+00</flt> <flt>1.4311552e+00</flt>
<flt>7.2072568e-01</flt> <flt>9.6368691e-01</flt> <flt>1.2072252e+00</flt>
<flt>1.2015090e+00</flt> <flt>1.0087566e+00</flt> <flt>1.4804496e+00</flt>
<flt>1.1970772e+00</flt> <flt>1.5268578e+00</flt> <flt>1.6241418e+00</flt>
<flt>1.2909458e+00</flt> <flt>1.7511199e+00</flt> <flt>1.6298218e+00</flt>
<flt>5.9987290e-01</flt> <flt>-2.7380505e-02</flt> <flt>-4.1070758e-02</flt>
<flt>-4.8727256e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-3.0176215e-01</flt> <flt>-2.9343983e-01</flt>
<flt>9.1112326e-01</flt> <flt>-1.1346967e-01</flt> <flt>3.4301522e-01</flt>
<flt>-1.4142003e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>9.4368319e+00</flt> <flt>3.8167741e+00</flt> <flt>8.5450234e+00</flt>
<flt>3.8116206e+00</flt> <flt>6.6895040e+00</flt> <flt>4.0077624e+00</flt>
<flt>6.3245913e+00</flt> <flt>4.3075066e+00</flt> <flt>5.9736105e+00</flt>
<flt>4.4948136e+00</flt> <flt>5.8086674e+00</flt> <flt>4.6313444e+00</flt>
<flt>5.5904549e+00</flt> <flt>4.7279481e+00</flt> <flt>5.2652595e+00</flt>
<flt>4.7643432e+00</flt> <flt>5.5548565e+00</flt> <flt>4.8784586e+00</flt>
<flt>5.4835571e+00</flt> <flt>5.1829027e+00</flt> <flt>5.4253922e+00</flt>
<flt>5.1776797e+00</flt> <flt>5.1091595e+00</flt> <flt>1.5948698e-01</flt>
<flt>6.8986679e-02</flt> <flt>3.7083036e+00</flt> <flt>5.6909308e+00</flt>
<flt>3.6482159e+00</flt> <flt>5.0545187e+00</flt> <flt>3.7104680e+00</flt>
<flt>4.2428184e+00</flt> <flt>3.9935641e+00</flt> <flt>3.1643045e+00</flt>
<flt>3.8254712e+00</flt> <flt>1.9458417e+00</flt> <flt>4.9277457e-01</flt>
<flt>0.0000000e+00</flt> <flt>2.4054798e+00</flt> <flt>4.8680454e+00</flt>
<flt>4.2146210e+00</flt> <flt>2.1495463e-01</flt> <flt>1.1301529e+00</flt>
<flt>1.2468231e+00</flt> <flt>5.4108064e-01</flt> <flt>5.1591614e-01</flt>
<flt>5.1215266e-01</flt> <flt>6.4296415e-01</flt> <flt>8.6287953e-01</flt>
<flt>8.0112551e-01</flt> <flt>5.9288877e-01</flt> <flt>7.0299090e-01</flt>
<flt>1.1245197e+00</flt> <flt>1.0083020e+00</flt> <flt>7.3091339e-01</flt>
<flt>-3.1245803e-02</flt> <flt>-4.6868705e-02</flt> <flt>-5.5606069e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-2.1583906e+00</flt> <flt>-2.9900235e+00</flt> <flt>-1.6589213e-01</flt>
<flt>6.2841881e-01</flt> <flt>8.9635485e-02</flt> <flt>-7.9032481e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.4504857e+01</flt>
<flt>3.9323835e+00</flt> <flt>2.5907049e+01</flt> <flt>2.8550664e+00</flt>
<flt>2.6337215e+01</flt> <flt>2.8590349e+00</flt> <flt>2.6826044e+01</flt>
<flt>2.9453740e+00</flt> <flt>2.7388878e+01</flt> <flt>3.2902531e+00</flt>
<flt>2.7942661e+01</flt> <flt>3.3718685e+00</flt> <flt>2.8306913e+01</flt>
<flt>2.5853952e+00</flt> <flt>2.8378425e+01</flt> <flt>3.8677596e+00</flt>
<flt>2.8894797e+01</flt> <flt>3.6445884e+00</flt> <flt>2.9795293e+01</flt>
<flt>3.5854529e+00</flt> <flt>2.9576021e+01</flt> <flt>2.6056209e+00</flt>
<flt>2.3828403e-01</flt> <flt>1.0307063e-01</flt> <flt>2.5027266e+01</flt>
<flt>3.0720814e+00</flt> <flt>2.4112346e+01</flt> <flt>3.4429019e+00</flt>
<flt>2.4008461e+01</flt> <flt>3.3172984e+00</flt> <flt>2.3097193e+01</flt>
<flt>3.2616001e+00</flt> <flt>2.2154293e+01</flt> <flt>2.4215266e+00</flt>
<flt>2.6096987e+00</flt> <flt>0.0000000e+00</flt> <flt>3.8420035e+00</flt>
<flt>1.0794554e+01</flt> <flt>5.5323796e+00</flt> <flt>1.0986704e+01</flt>
<flt>3.2228808e+00</flt> <flt>2.1580117e+00</flt> <flt>2.6116901e+00</flt>
<flt>2.4994534e+00</flt> <flt>2.0665321e+00</flt> <flt>3.0479557e+00</flt>
<flt>2.2984243e+00</flt> <flt>3.0711470e+00</flt> <flt>3.3871817e+00</flt>
<flt>2.5837600e+00</flt> <flt>3.4246343e+00</flt> <flt>3.2053032e+00</flt>
<flt>1.0116734e+00</flt> <flt>-4.6683283e-02</flt> <flt>-7.0024925e-02</flt>
<flt>-8.3079122e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.9472844e-01</flt> <flt>6.8414108e-01</flt>
<flt>2.0912775e+00</flt> <flt>-5.3156168e-01</flt> <flt>7.1946755e-01</flt>
<flt>-2.7785533e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.7753492e+01</flt> <flt>5.1961522e+00</flt> <flt>1.3884422e+01</flt>
<flt>5.8138511e+00</flt> <flt>1.3091756e+01</flt> <flt>6.5176140e+00</flt>
<flt>1.2331148e+01</flt> <flt>6.8797590e+00</flt> <flt>1.1954516e+01</flt>
<flt>7.1208774e+00</flt> <flt>1.1485735e+01</flt> <flt>7.2907971e+00</flt>
<flt>1.0872919e+01</flt> <flt>7.3606967e+00</flt> <flt>1.1362851e+01</flt>
<flt>7.5525955e+00</flt> <flt>1.1233366e+01</flt> <flt>8.1099115e+00</flt>
<flt>1.1116002e+01</flt> <flt>8.1197924e+00</flt> <flt>1.0541329e+01</flt>
<flt>3.1198989e-01</flt> <flt>1.3495237e-01</flt> <flt>5.0751607e+00</flt>
<flt>1.1739905e+01</flt> <flt>5.0498859e+00</flt> <flt>1.0347159e+01</flt>
<flt>5.1936811e+00</flt> <flt>8.6377386e+00</flt> <flt>5.8966729e+00</flt>
<flt>6.3539814e+00</flt> <flt>5.6452019e+00</flt> <flt>3.8607840e+00</flt>
<flt>7.9229210e-01</flt> <flt>0.0000000e+00</flt> <flt>2.3831438e+00</flt>
<flt>7.2476121e+00</flt> <flt>4.0898094e+00</flt> <flt>6.3516470e+00</flt>
<flt>3.9577565e+00</flt> <flt>2.9286345e+00</flt> <flt>1.0190323e+00</flt>
<flt>8.7840822e-01</flt> <flt>9.1177357e-01</flt> <flt>1.0756599e+00</flt>
<flt>1.6047873e+00</flt> <flt>1.4007822e+00</flt> <flt>9.3027388e-01</flt>
<flt>1.2389558e+00</flt> <flt>2.0490122e+00</flt> <flt>1.8244217e+00</flt>
<flt>1.4474289e+00</flt> <flt>-6.1123325e-02</flt> <flt>-9.1684988e-02</flt>
<flt>-1.0877710e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-4.6158219e+00</flt> <flt>-6.4251553e+00</flt>
<flt>-5.8608626e-01</flt> <flt>1.3937486e+00</flt> <flt>1.0986874e-01</flt>
<flt>-1.3673762e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.5477504e+01</flt> <flt>4.3673535e+00</flt> <flt>3.7396480e+01</flt>
<flt>4.2539280e+00</flt> <flt>3.8728405e+01</flt> <flt>4.3153132e+00</flt>
<flt>3.9651746e+01</flt> <flt>4.8362038e+00</flt> <flt>4.0483752e+01</flt>
<flt>4.9506022e+00</flt> <flt>4.1015008e+01</flt> <flt>3.8038710e+00</flt>
<flt>4.1118106e+01</flt> <flt>5.6649313e+00</flt> <flt>4.1866891e+01</flt>
<flt>5.3403475e+00</flt> <flt>4.3173972e+01</flt> <flt>5.2532365e+00</flt>
<flt>4.2856880e+01</flt> <flt>3.8311592e+00</flt> <flt>3.3539134e-01</flt>
<flt>1.4507475e-01</flt> <flt>3.4274622e+01</flt> <flt>4.5893248e+00</flt>
<flt>3.3027156e+01</flt> <flt>5.0467008e+00</flt> <flt>3.2890554e+01</flt>
<flt>4.8168034e+00</flt> <flt>3.1673097e+01</flt> <flt>4.6624109e+00</flt>
<flt>3.0379732e+01</flt> <flt>3.4320917e+00</flt> <flt>3.7819348e+00</flt>
<flt>0.0000000e+00</flt> <flt>3.8193894e+00</flt> <flt>1.1566576e+01</flt>
<flt>5.5016604e+00</flt> <flt>2.1247543e+01</flt> <flt>1.4619593e+01</flt>
<flt>5.7901033e+00</flt> <flt>4.4468226e+00</flt> <flt>3.7643660e+00</flt>
<flt>3.1385419e+00</flt> <flt>4.4597221e+00</flt> <flt>3.3428831e+00</flt>
<flt>4.4598603e+00</flt> <flt>4.9109879e+00</flt> <flt>3.7483497e+00</flt>
<flt>4.9695716e+00</flt> <flt>4.6506260e+00</flt> <flt>1.4735439e+00</flt>
<flt>-6.5708007e-02</flt> <flt>-9.8562011e-02</flt> <flt>-1.1693615e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.4290823e-01</flt> <flt>7.1129655e-01</flt> <flt>2.8292626e+00</flt>
<flt>-6.7635474e-01</flt> <flt>9.8406608e-01</flt> <flt>-3.8328388e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.0630648e+01</flt>
<flt>5.0273861e+00</flt> <flt>1.9445440e+01</flt> <flt>5.9205377e+00</flt>
<flt>1.8287468e+01</flt> <flt>6.3688954e+00</flt> <flt>1.7660247e+01</flt>
<flt>6.6476577e+00</flt> <flt>1.6936464e+01</flt> <flt>6.8508636e+00</flt>
<flt>1.6124003e+01</flt> <flt>6.9464732e+00</flt> <flt>1.6676419e+01</flt>
<flt>7.1608377e+00</flt> <flt>1.6513209e+01</flt> <flt>7.8727567e+00</flt>
<flt>1.6343960e+01</flt> <flt>7.9204041e+00</flt> <flt>1.5617522e+01</flt>
<flt>4.4007124e-01</flt> <flt>1.9035443e-01</flt> <flt>4.3029971e+00</flt>
<flt>1.7355307e+01</flt> <flt>4.3882661e+00</flt> <flt>1.5197114e+01</flt>
<flt>4.6199471e+00</flt> <flt>1.2626612e+01</flt> <flt>5.8070620e+00</flt>
<flt>9.1773291e+00</flt> <flt>5.5537273e+00</flt> <flt>5.5169281e+00</flt>
<flt>8.1401583e-01</flt> <flt>0.0000000e+00</flt> <flt>1.8451158e+00</flt>
<flt>5.5887609e+00</flt> <flt>3.1743232e+00</flt> <flt>4.5508376e+00</flt>
<flt>3.8868370e+00</flt> <flt>3.6870196e+00</flt> <flt>1.0487553e+00</flt>
<flt>9.3780789e-01</flt> <flt>1.0528966e+00</flt> <flt>1.1720395e+00</flt>
<flt>2.0929603e+00</flt> <flt>1.6680785e+00</flt> <flt>9.0715846e-01</flt>
<flt>1.4958573e+00</flt> <flt>2.6005866e+00</flt> <flt>2.2922957e+00</flt>
<flt>2.0468074e+00</flt> <flt>-8.6216313e-02</flt> <flt>-1.2932447e-01</flt>
<flt>-1.5343341e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-7.0265192e+00</flt> <flt>-9.8177878e+00</flt>
<flt>-1.1694777e+00</flt> <flt>2.1814117e+00</flt> <flt>6.9165050e-02</flt>
<flt>-1.6945846e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.3206428e+01</flt> <flt>6.2794691e+00</flt> <flt>4.6400481e+01</flt>
<flt>6.1409346e+00</flt> <flt>4.7798028e+01</flt> <flt>6.7899358e+00</flt>
<flt>4.8883189e+01</flt> <flt>6.8842369e+00</flt> <flt>4.9538795e+01</flt>
<flt>5.4526653e+00</flt> <flt>4.9665638e+01</flt> <flt>7.7190887e+00</flt>
<flt>5.0575634e+01</flt> <flt>7.3189774e+00</flt> <flt>5.2182885e+01</flt>
<flt>7.2030718e+00</flt> <flt>5.1806083e+01</flt> <flt>5.4570299e+00</flt>
<flt>3.6194380e-01</flt> <flt>1.5656012e-01</flt> <flt>3.6130300e+01</flt>
<flt>5.1917039e+00</flt> <flt>3.4820396e+01</flt> <flt>5.6271110e+00</flt>
<flt>3.4681647e+01</flt> <flt>5.3311583e+00</flt> <flt>3.3426537e+01</flt>
<flt>5.0960632e+00</flt> <flt>3.2061229e+01</flt> <flt>3.7251852e+00</flt>
<flt>4.5779003e+00</flt> <flt>0.0000000e+00</flt> <flt>3.8814084e+00</flt>
<flt>1.1900819e+01</flt> <flt>5.6052988e+00</flt> <flt>2.3247046e+01</flt>
<flt>2.2242968e+01</flt> <flt>1.3756917e+01</flt> <flt>7.0366780e+00</flt>
<flt>4.9168760e+00</flt> <flt>4.1747405e+00</flt> <flt>5.5144607e+00</flt>
<flt>4.1397872e+00</flt> <flt>5.4540914e+00</flt> <flt>5.9434917e+00</flt>
<flt>4.5790023e+00</flt> <flt>6.1026490e+00</flt> <flt>5.7027983e+00</flt>
<flt>1.8819799e+00</flt> <flt>-7.0910018e-02</flt> <flt>-1.0636503e-01</flt>
<flt>-1.2619382e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.0721279e-01</flt> <flt>5.4084650e-01</flt>
<flt>2.9502844e+00</flt> <flt>-6.6517216e-01</flt> <flt>1.0361979e+00</flt>
<flt>-4.0659472e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.9922778e+01</flt> <flt>7.2897253e+00</flt> <flt>2.8153109e+01</flt>
<flt>7.8854987e+00</flt> <flt>2.7142138e+01</flt> <flt>8.2613044e+00</flt>
<flt>2.6014337e+01</flt> <flt>8.5480493e+00</flt> <flt>2.4814741e+01</flt>
<flt>8.6915148e+00</flt> <flt>2.5576216e+01</flt> <flt>8.9859299e+00</flt>
<flt>2.5339930e+01</flt> <flt>1.0023642e+01</flt> <flt>2.5082268e+01</flt>
<flt>1.0113478e+01</flt> <flt>2.4027892e+01</flt> <flt>4.1575338e-01</flt>
<flt>1.7983565e-01</flt> <flt>4.1885372e+00</flt> <flt>1.6361905e+01</flt>
<flt>4.2638725e+00</flt> <flt>1.4331336e+01</flt> <flt>4.4815051e+00</flt>
<flt>1.1909757e+01</flt> <flt>5.5945778e+00</flt> <flt>8.6609220e+00</flt>
<flt>5.3508645e+00</flt> <flt>5.2089950e+00</flt> <flt>1.0709722e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.7648776e+00</flt> <flt>5.3354853e+00</flt>
<flt>3.0283973e+00</flt> <flt>4.3135833e+00</flt> <flt>3.2444191e+00</flt>
<flt>4.1115992e+00</flt> <flt>1.0738503e+00</flt> <flt>1.1937049e+00</flt>
<flt>1.4035827e+00</flt> <flt>1.5711920e+00</flt> <flt>3.0733506e+00</flt>
<flt>2.3579966e+00</flt> <flt>1.1568217e+00</flt> <flt>2.1294600e+00</flt>
<flt>3.7812359e+00</flt> <flt>3.3193453e+00</flt> <flt>3.0993694e+00</flt>
<flt>-8.1452093e-02</flt> <flt>-1.2217814e-01</flt> <flt>-1.4495485e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-6.6159687e+00</flt> <flt>-9.2426674e+00</flt> <flt>-1.0900508e+00</flt>
<flt>2.0515637e+00</flt> <flt>6.9048597e-02</flt> <flt>-1.6110548e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>6.1543047e+01</flt>
<flt>7.2291645e+00</flt> <flt>6.5288008e+01</flt> <flt>8.5705236e+00</flt>
<flt>6.7275451e+01</flt> <flt>8.7206408e+00</flt> <flt>6.8224804e+01</flt>
<flt>6.6979862e+00</flt> <flt>6.8381416e+01</flt> <flt>9.8426008e+00</flt>
<flt>6.9634464e+01</flt> <flt>9.2832524e+00</flt> <flt>7.1830259e+01</flt>
<flt>9.1171108e+00</flt> <flt>7.1310283e+01</flt> <flt>6.7288615e+00</flt>
<flt>3.8900746e-01</flt> <flt>1.6826661e-01</flt> <flt>3.7420104e+01</flt>
<flt>5.9733330e+00</flt> <flt>3.6072034e+01</flt> <flt>6.3455458e+00</flt>
<flt>3.5937175e+01</flt> <flt>5.9487039e+00</flt> <flt>3.4684878e+01</flt>
<flt>5.5833255e+00</flt> <flt>3.3267598e+01</flt> <flt>4.0389159e+00</flt>
<flt>6.2944213e+00</flt> <flt>0.0000000e+00</flt> <flt>3.9897795e+00</flt>
<flt>1.2300672e+01</flt> <flt>5.7818147e+00</flt> <flt>2.4510957e+01</flt>
<flt>2.6188774e+01</flt> <flt>2.7633013e+01</flt> <flt>2.1052123e+01</flt>
<flt>9.1916935e+00</flt> <flt>8.1690105e+00</flt> <flt>8.2914866e+00</flt>
<flt>5.7392368e+00</flt> <flt>7.5749659e+00</flt> <flt>8.2297016e+00</flt>
<flt>6.2845811e+00</flt> <flt>8.3268998e+00</flt> <flt>7.7862025e+00</flt>
<flt>2.5142395e+00</flt> <flt>-7.6212181e-02</flt> <flt>-1.1431827e-01</flt>
<flt>-1.3562973e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.3974996e-01</flt> <flt>2.0807887e-01</flt>
<flt>3.0014222e+00</flt> <flt>-6.0837796e-01</flt> <flt>1.0712563e+00</flt>
<flt>-4.2542173e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.8251488e+01</flt> <flt>7.7525097e+00</flt> <flt>3.6777000e+01</flt>
<flt>8.1418702e+00</flt> <flt>3.5225832e+01</flt> <flt>8.4865574e+00</flt>
<flt>3.3683118e+01</flt> <flt>8.6766037e+00</flt> <flt>3.4575509e+01</flt>
<flt>9.0204708e+00</flt> <flt>3.4279094e+01</flt> <flt>1.0337960e+01</flt>
<flt>3.3934836e+01</flt> <flt>1.0485365e+01</flt> <flt>3.2603681e+01</flt>
<flt>3.9320159e-01</flt> <flt>1.7008079e-01</flt> <flt>4.2429848e+00</flt>
<flt>1.5395894e+01</flt> <flt>4.3023077e+00</flt> <flt>1.3494572e+01</flt>
<flt>4.5052894e+00</flt> <flt>1.1220060e+01</flt> <flt>5.5387016e+00</flt>
<flt>8.1699364e+00</flt> <flt>5.2982099e+00</flt> <flt>4.9194228e+00</flt>
<flt>1.1698463e+00</flt> <flt>0.0000000e+00</flt> <flt>1.6957148e+00</flt>
<flt>5.1226125e+00</flt> <flt>2.8987317e+00</flt> <flt>4.2195117e+00</flt>
<flt>2.9928171e+00</flt> <flt>2.9397575e+00</flt> <flt>-2.4228417e-01</flt>
<flt>1.0471632e+00</flt> <flt>1.3823886e+00</flt> <flt>1.7153412e+00</flt>
<flt>3.9321270e+00</flt> <flt>2.8656014e+00</flt> <flt>1.1928463e+00</flt>
<flt>2.6190361e+00</flt> <flt>4.7862113e+00</flt> <flt>4.1791309e+00</flt>
<flt>4.1266617e+00</flt> <flt>-7.7033872e-02</flt> <flt>-1.1555081e-01</flt>
<flt>-1.3709204e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-6.2062293e+00</flt> <flt>-8.6668609e+00</flt>
<flt>-9.9711498e-01</flt> <flt>1.9190275e+00</flt> <flt>7.3766207e-02</flt>
<flt>-1.5467587e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>7.6368839e+01</flt> <flt>9.0083508e+00</flt> <flt>8.0428998e+01</flt>
<flt>9.1957757e+00</flt> <flt>8.1732860e+01</flt> <flt>6.5488786e+00</flt>
<flt>8.1865756e+01</flt> <flt>1.0414729e+01</flt> <flt>8.3373551e+01</flt>
<flt>9.7075657e+00</flt> <flt>8.5984645e+01</flt> <flt>9.4737993e+00</flt>
<flt>8.5366435e+01</flt> <flt>6.6280874e+00</flt> <flt>4.0437899e-01</flt>
<flt>1.7491562e-01</flt> <flt>3.8313533e+01</flt> <flt>6.3724547e+00</flt>
<flt>3.6936974e+01</flt> <flt>6.7196840e+00</flt> <flt>3.6802699e+01</flt>
<flt>6.2745129e+00</flt> <flt>3.5540987e+01</flt> <flt>5.8479775e+00</flt>
<flt>3.4088478e+01</flt> <flt>4.2130985e+00</flt> <flt>7.5209086e+00</flt>
<flt>0.0000000e+00</flt> <flt>4.0930275e+00</flt> <flt>1.2629439e+01</flt>
<flt>5.9395167e+00</flt> <flt>2.5185056e+01</flt> <flt>2.7349423e+01</flt>
<flt>3.0563331e+01</flt> <flt>3.0335613e+01</flt> <flt>1.9224737e+01</flt>
<flt>1.8015497e+01</flt> <flt>1.2326133e+01</flt> <flt>7.1296892e+00</flt>
<flt>9.3655935e+00</flt> <flt>1.0016217e+01</flt> <flt>7.5270583e+00</flt>
<flt>9.8579786e+00</flt> <flt>9.2230719e+00</flt> <flt>2.8970696e+00</flt>
<flt>-7.9223685e-02</flt> <flt>-1.1883553e-01</flt> <flt>-1.4098910e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-2.5096795e-01</flt> <flt>6.1596136e-02</flt> <flt>3.0497751e+00</flt>
<flt>-5.8825781e-01</flt> <flt>1.0960019e+00</flt> <flt>-4.3743387e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.3333681e+01</flt>
<flt>9.9155706e+00</flt> <flt>4.1496429e+01</flt> <flt>1.0371961e+01</flt>
<flt>3.9599331e+01</flt> <flt>1.0583859e+01</flt> <flt>4.0697555e+01</flt>
<flt>1.0999077e+01</flt> <flt>4.0333824e+01</flt> <flt>1.2566583e+01</flt>
<flt>3.9915716e+01</flt> <flt>1.2740321e+01</flt> <flt>3.8330084e+01</flt>
<flt>3.8440486e-01</flt> <flt>1.6627573e-01</flt> <flt>4.7433337e+00</flt>
<flt>1.4885567e+01</flt> <flt>4.7761233e+00</flt> <flt>1.3067155e+01</flt>
<flt>4.9685493e+00</flt> <flt>1.0876737e+01</flt> <flt>5.9380845e+00</flt>
<flt>7.9423731e+00</flt> <flt>5.6818416e+00</flt> <flt>4.7945286e+00</flt>
<flt>1.4106677e+00</flt> <flt>0.0000000e+00</flt> <flt>1.6960239e+00</flt>
<flt>5.1306490e+00</flt> <flt>2.8815713e+00</flt> <flt>4.5043408e+00</flt>
<flt>3.4665448e+00</flt> <flt>3.8461563e+00</flt> <flt>2.1986509e+00</flt>
<flt>3.4181139e+00</flt> <flt>3.8152939e+00</flt> <flt>2.6937955e+00</flt>
<flt>4.7558136e+00</flt> <flt>3.5085380e+00</flt> <flt>1.4925916e+00</flt>
<flt>3.1342233e+00</flt> <flt>5.6838511e+00</flt> <flt>4.9646866e+00</flt>
<flt>4.8761671e+00</flt> <flt>-7.5310466e-02</flt> <flt>-1.1296570e-01</flt>
<flt>-1.3402501e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-5.9598711e+00</flt> <flt>-8.3156021e+00</flt>
<flt>-9.0335290e-01</flt> <flt>1.8311760e+00</flt> <flt>9.0002869e-02</flt>
<flt>-1.5609620e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>8.8810256e+01</flt> <flt>1.0283114e+01</flt> <flt>9.0658578e+01</flt>
<flt>6.7214762e+00</flt> <flt>9.0695090e+01</flt> <flt>1.1279389e+01</flt>
<flt>9.2399104e+01</flt> <flt>1.0390230e+01</flt> <flt>9.5341126e+01</flt>
<flt>1.0023156e+01</flt> <flt>9.4684606e+01</flt> <flt>6.8124648e+00</flt>
<flt>4.1574429e-01</flt> <flt>1.7983172e-01</flt> <flt>3.9118064e+01</flt>
<flt>6.6274377e+00</flt> <flt>3.7714347e+01</flt> <flt>6.9659583e+00</flt>
<flt>3.7579049e+01</flt> <flt>6.4930849e+00</flt> <flt>3.6300519e+01</flt>
<flt>6.0328239e+00</flt> <flt>3.4816853e+01</flt> <flt>4.3382966e+00</flt>
<flt>8.3303544e+00</flt> <flt>0.0000000e+00</flt> <flt>4.1855108e+00</flt>
<flt>1.2917245e+01</flt> <flt>6.0774476e+00</flt> <flt>2.5743020e+01</flt>
<flt>2.8068637e+01</flt> <flt>3.1818681e+01</flt> <flt>3.3338805e+01</flt>
<flt>2.6890320e+01</flt> <flt>2.5622260e+01</flt> <flt>1.9226634e+01</flt>
<flt>8.7705840e+00</flt> <flt>1.1222819e+01</flt> <flt>1.1485432e+01</flt>
<flt>8.5039902e+00</flt> <flt>1.0989323e+01</flt> <flt>1.0267823e+01</flt>
<flt>3.2797549e+00</flt> <flt>-8.1450312e-02</flt> <flt>-1.2217547e-01</flt>
<flt>-1.4495168e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-3.0719999e-01</flt> <flt>-8.6542005e-03</flt>
<flt>3.1028059e+00</flt> <flt>-5.8424422e-01</flt> <flt>1.1186237e+00</flt>
<flt>-4.4749563e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.7704982e+01</flt> <flt>1.0771885e+01</flt> <flt>4.5584957e+01</flt>
<flt>1.1019358e+01</flt> <flt>4.6782611e+01</flt> <flt>1.1474739e+01</flt>
<flt>4.6378338e+01</flt> <flt>1.3241956e+01</flt> <flt>4.5904640e+01</flt>
<flt>1.3449892e+01</flt> <flt>4.4120317e+01</flt> <flt>3.7084202e-01</flt>
<flt>1.6040908e-01</flt> <flt>4.8507789e+00</flt> <flt>1.4283783e+01</flt>
<flt>4.8707754e+00</flt> <flt>1.2548167e+01</flt> <flt>5.0536356e+00</flt>
<flt>1.0450364e+01</flt> <flt>5.9701476e+00</flt> <flt>7.6414702e+00</flt>
<flt>5.7131905e+00</flt> <flt>4.6185155e+00</flt> <flt>1.5177878e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.6552932e+00</flt> <flt>5.0094177e+00</flt>
<flt>2.8039829e+00</flt> <flt>4.5137041e+00</flt> <flt>3.5369820e+00</flt>
<flt>3.9175760e+00</flt> <flt>2.3073254e+00</flt> <flt>3.2897262e+00</flt>
<flt>3.6601937e+00</flt> <flt>2.6714320e+00</flt> <flt>5.3399685e+00</flt>
<flt>3.8707837e+00</flt> <flt>1.5582164e+00</flt> <flt>3.4971576e+00</flt>
<flt>6.4074626e+00</flt> <flt>5.5883280e+00</flt> <flt>5.5767592e+00</flt>
<flt>-7.2653309e-02</flt> <flt>-1.0897996e-01</flt> <flt>-1.2929624e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-5.6999588e+00</flt> <flt>-7.9495598e+00</flt> <flt>-8.3849377e-01</flt>
<flt>1.7458308e+00</flt> <flt>9.5084691e-02</flt> <flt>-1.5284186e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>9.7938538e+01</flt>
<flt>7.0417873e+00</flt> <flt>9.4930151e+01</flt> <flt>1.2042282e+01</flt>
<flt>9.7299979e+01</flt> <flt>1.0879434e+01</flt> <flt>1.0107256e+02</flt>
<flt>1.0239274e+01</flt> <flt>1.0095623e+02</flt> <flt>6.6601898e+00</flt>
<flt>4.2350163e-01</flt> <flt>1.8318719e-01</flt> <flt>3.9631882e+01</flt>
<flt>6.8113163e+00</flt> <flt>3.8211123e+01</flt> <flt>7.1414978e+00</flt>
<flt>3.8075483e+01</flt> <flt>6.6477462e+00</flt> <flt>3.6787893e+01</flt>
<flt>6.1616469e+00</flt> <flt>3.5284213e+01</flt> <flt>4.4246302e+00</flt>
<flt>8.9493655e+00</flt> <flt>0.0000000e+00</flt> <flt>4.2482812e+00</flt>
<flt>1.3110594e+01</flt> <flt>6.1714838e+00</flt> <flt>2.6092429e+01</flt>
<flt>2.8452557e+01</flt> <flt>3.2299461e+01</flt> <flt>3.4008282e+01</flt>
<flt>2.7989083e+01</flt> <flt>2.6704242e+01</flt> <flt>2.2949865e+01</flt>
<flt>1.2629245e+01</flt> <flt>1.4495880e+01</flt> <flt>1.5451688e+01</flt>
<flt>1.0653885e+01</flt> <flt>1.2277075e+01</flt> <flt>1.0834257e+01</flt>
<flt>3.5866886e+00</flt> <flt>-8.2970087e-02</flt> <flt>-1.2445513e-01</flt>
<flt>-1.4765632e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-3.5195879e-01</flt> <flt>-6.5938420e-02</flt>
<flt>3.1347629e+00</flt> <flt>-5.7884008e-01</flt> <flt>1.1330031e+00</flt>
<flt>-4.5407372e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.8968937e+01</flt> <flt>6.3175086e+00</flt> <flt>4.7748656e+01</flt>
<flt>6.7627564e+00</flt> <flt>4.8140100e+01</flt> <flt>8.3703352e+00</flt>
<flt>4.8442431e+01</flt> <flt>8.7242973e+00</flt> <flt>4.7200527e+01</flt>
<flt>3.4667810e-01</flt> <flt>1.4995689e-01</flt> <flt>3.7401312e+00</flt>
<flt>1.3574487e+01</flt> <flt>3.7924699e+00</flt> <flt>1.1898072e+01</flt>
<flt>3.9714433e+00</flt> <flt>9.8926336e+00</flt> <flt>4.8826389e+00</flt>
<flt>7.2033342e+00</flt> <flt>4.6706314e+00</flt> <flt>4.3373788e+00</flt>
<flt>1.2348018e+00</flt> <flt>0.0000000e+00</flt> <flt>1.4930605e+00</flt>
<flt>4.5120436e+00</flt> <flt>2.5528969e+00</flt> <flt>3.7288975e+00</flt>
<flt>2.7148064e+00</flt> <flt>2.9172278e+00</flt> <flt>1.0509527e+00</flt>
<flt>1.3681269e+00</flt> <flt>1.7602663e+00</flt> <flt>-3.2793508e+00</flt>
<flt>-3.7277836e-01</flt> <flt>-2.1662969e+00</flt> <flt>-1.7549725e-01</flt>
<flt>2.7170660e+00</flt> <flt>5.6608073e+00</flt> <flt>4.6157384e+00</flt>
<flt>4.8239276e+00</flt> <flt>-6.7919248e-02</flt> <flt>-1.0187887e-01</flt>
<flt>-1.2087135e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-5.4720592e+00</flt> <flt>-7.6416187e+00</flt>
<flt>-8.7923567e-01</flt> <flt>1.6920310e+00</flt> <flt>6.5013424e-02</flt>
<flt>-1.3636791e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>9.8103695e+01</flt> <flt>1.1235077e+01</flt> <flt>1.0035132e+02</flt>
<flt>9.9417669e+00</flt> <flt>1.0311124e+02</flt> <flt>9.6248892e+00</flt>
<flt>1.0152186e+02</flt> <flt>6.2075739e+00</flt> <flt>4.2612195e-01</flt>
<flt>1.8432061e-01</flt> <flt>3.9731830e+01</flt> <flt>6.8939418e+00</flt>
<flt>3.8308431e+01</flt> <flt>7.2163139e+00</flt> <flt>3.8173420e+01</flt>
<flt>6.7114032e+00</flt> <flt>3.6887808e+01</flt> <flt>6.2106995e+00</flt>
<flt>3.5379982e+01</flt> <flt>4.4556271e+00</flt> <flt>8.7576815e+00</flt>
<flt>0.0000000e+00</flt> <flt>4.2646233e+00</flt> <flt>1.3160452e+01</flt>
<flt>6.1971638e+00</flt> <flt>2.6164171e+01</flt> <flt>2.8520515e+01</flt>
<flt>3.2363478e+01</flt> <flt>3.4018001e+01</flt> <flt>2.7854730e+01</flt>
<flt>2.6570290e+01</flt> <flt>2.2057109e+01</flt> <flt>1.1749740e+01</flt>
<flt>1.3839257e+01</flt> <flt>1.8322909e+01</flt> <flt>9.5871266e+00</flt>
<flt>1.1435908e+01</flt> <flt>1.1407039e+01</flt> <flt>4.2107525e+00</flt>
<flt>-8.3483444e-02</flt> <flt>-1.2522517e-01</flt> <flt>-1.4856991e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-3.8037271e-01</flt> <flt>-1.0474791e-01</flt> <flt>3.1367214e+00</flt>
<flt>-5.7145992e-01</flt> <flt>1.1356483e+00</flt> <flt>-4.5569213e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.4535379e+01</flt>
<flt>1.2587738e+01</flt> <flt>5.2763545e+01</flt> <flt>1.5225164e+01</flt>
<flt>5.1103988e+01</flt> <flt>1.5516882e+01</flt> <flt>4.8417025e+01</flt>
<flt>3.7068869e-01</flt> <flt>1.6034275e-01</flt> <flt>5.5394384e+00</flt>
<flt>1.4085403e+01</flt> <flt>5.5301813e+00</flt> <flt>1.2397349e+01</flt>
<flt>5.7059874e+00</flt> <flt>1.0338944e+01</flt> <flt>6.5748317e+00</flt>
<flt>7.5863488e+00</flt> <flt>6.2934631e+00</flt> <flt>4.5993917e+00</flt>
<flt>1.6633068e+00</flt> <flt>0.0000000e+00</flt> <flt>1.7027076e+00</flt>
<flt>5.1577762e+00</flt> <flt>2.8634475e+00</flt> <flt>4.9344701e+00</flt>
<flt>4.0171881e+00</flt> <flt>4.4247767e+00</flt> <flt>2.7288904e+00</flt>
<flt>3.1298587e+00</flt> <flt>3.4689868e+00</flt> <flt>5.3406179e-02</flt>
<flt>2.5636742e+00</flt> <flt>5.3876451e+00</flt> <flt>1.0412551e+01</flt>
<flt>6.6987798e+00</flt> <flt>8.3142040e+00</flt> <flt>7.0604771e+00</flt>
<flt>6.0018675e+00</flt> <flt>-7.2623268e-02</flt> <flt>-1.0893490e-01</flt>
<flt>-1.2924278e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-5.5728612e+00</flt> <flt>-7.7636922e+00</flt>
<flt>-7.5524196e-01</flt> <flt>1.6929918e+00</flt> <flt>1.1579871e-01</flt>
<flt>-1.5844154e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.0647584e+02</flt> <flt>1.3462603e+01</flt> <flt>1.1002187e+02</flt>
<flt>1.2423371e+01</flt> <flt>1.0736577e+02</flt> <flt>8.2210326e+00</flt>
<flt>4.3562573e-01</flt> <flt>1.8843151e-01</flt> <flt>4.0455736e+01</flt>
<flt>7.0929074e+00</flt> <flt>3.9007460e+01</flt> <flt>7.4114662e+00</flt>
<flt>3.8871078e+01</flt> <flt>6.8862440e+00</flt> <flt>3.7567901e+01</flt>
<flt>6.3614219e+00</flt> <flt>3.6032204e+01</flt> <flt>4.5590442e+00</flt>
<flt>9.0434169e+00</flt> <flt>0.0000000e+00</flt> <flt>4.3484852e+00</flt>
<flt>1.3418736e+01</flt> <flt>6.3212046e+00</flt> <flt>2.6648221e+01</flt>
<flt>2.9041659e+01</flt> <flt>3.2958078e+01</flt> <flt>3.4647631e+01</flt>
<flt>2.8422293e+01</flt> <flt>2.7117010e+01</flt> <flt>2.2740966e+01</flt>
<flt>1.2214626e+01</flt> <flt>1.4814611e+01</flt> <flt>2.3659789e+01</flt>
<flt>1.5448729e+01</flt> <flt>1.3270240e+01</flt> <flt>1.3382452e+01</flt>
<flt>5.2319523e+00</flt> <flt>-8.5345373e-02</flt> <flt>-1.2801806e-01</flt>
<flt>-1.5188346e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-4.1815668e-01</flt> <flt>-1.4997071e-01</flt>
<flt>3.1872059e+00</flt> <flt>-5.7196332e-01</flt> <flt>1.1561019e+00</flt>
<flt>-4.6452526e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>6.0648056e+01</flt> <flt>1.5898847e+01</flt> <flt>5.6962911e+01</flt>
<flt>1.6086521e+01</flt> <flt>5.3039026e+01</flt> <flt>3.6517402e-01</flt>
<flt>1.5795736e-01</flt> <flt>5.2253462e+00</flt> <flt>1.3940422e+01</flt>
<flt>5.2260372e+00</flt> <flt>1.2261767e+01</flt> <flt>5.4015687e+00</flt>
<flt>1.0221059e+01</flt> <flt>6.2733503e+00</flt> <flt>7.4909185e+00</flt>
<flt>6.0043920e+00</flt> <flt>4.5367418e+00</flt> <flt>1.5882880e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.6614549e+00</flt> <flt>5.0310485e+00</flt>
<flt>2.8008147e+00</flt> <flt>4.7182965e+00</flt> <flt>3.7875229e+00</flt>
<flt>4.1528725e+00</flt> <flt>2.4091705e+00</flt> <flt>2.7177032e+00</flt>
<flt>3.0644490e+00</flt> <flt>-1.0169572e+00</flt> <flt>5.8315868e-01</flt>
<flt>2.4562022e+00</flt> <flt>6.3708637e+00</flt> <flt>4.8546514e+00</flt>
<flt>9.7361857e+00</flt> <flt>9.0759488e+00</flt> <flt>6.3154309e+00</flt>
<flt>-7.1542865e-02</flt> <flt>-1.0731430e-01</flt> <flt>-1.2732006e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-5.5317989e+00</flt> <flt>-7.7094395e+00</flt> <flt>-7.7181679e-01</flt>
<flt>1.6852881e+00</flt> <flt>1.0711431e-01</flt> <flt>-1.5418482e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.2145051e+02</flt>
<flt>1.5779544e+01</flt> <flt>1.1682452e+02</flt> <flt>1.0126581e+01</flt>
<flt>4.5891832e-01</flt> <flt>1.9850680e-01</flt> <flt>4.1720795e+01</flt>
<flt>7.7224346e+00</flt> <flt>4.0233110e+01</flt> <flt>7.9971158e+00</flt>
<flt>4.0098509e+01</flt> <flt>7.3937084e+00</flt> <flt>3.8787142e+01</flt>
<flt>6.7691289e+00</flt> <flt>3.7201214e+01</flt> <flt>4.8251967e+00</flt>
<flt>9.5215987e+00</flt> <flt>0.0000000e+00</flt> <flt>4.5188371e+00</flt>
<flt>1.3941461e+01</flt> <flt>6.5809118e+00</flt> <flt>2.7521734e+01</flt>
<flt>2.9953120e+01</flt> <flt>3.3994696e+01</flt> <flt>3.5702376e+01</flt>
<flt>2.9390896e+01</flt> <flt>2.8060352e+01</flt> <flt>2.3838334e+01</flt>
<flt>1.3496075e+01</flt> <flt>1.6467269e+01</flt> <flt>2.5655281e+01</flt>
<flt>2.4494071e+01</flt> <flt>2.1014699e+01</flt> <flt>1.6320766e+01</flt>
<flt>6.9274768e+00</flt> <flt>-8.9908727e-02</flt> <flt>-1.3486309e-01</flt>
<flt>-1.6000456e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-6.0271691e-01</flt> <flt>-3.9540103e-01</flt>
<flt>3.2498211e+00</flt> <flt>-5.3477739e-01</flt> <flt>1.1909320e+00</flt>
<flt>-4.8199959e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>6.3312061e+01</flt> <flt>1.6290203e+01</flt> <flt>5.8007199e+01</flt>
<flt>3.6120426e-01</flt> <flt>1.5624023e-01</flt> <flt>5.1405283e+00</flt>
<flt>1.3796685e+01</flt> <flt>5.1423979e+00</flt> <flt>1.2134378e+01</flt>
<flt>5.3163044e+00</flt> <flt>1.0114292e+01</flt> <flt>6.1805270e+00</flt>
<flt>7.4115935e+00</flt> <flt>5.9154870e+00</flt> <flt>4.4881218e+00</flt>
<flt>1.5353551e+00</flt> <flt>0.0000000e+00</flt> <flt>1.6415604e+00</flt>
<flt>4.9705127e+00</flt> <flt>2.7680760e+00</flt> <flt>4.6493126e+00</flt>
<flt>3.7222027e+00</flt> <flt>4.0674948e+00</flt> <flt>2.2897843e+00</flt>
<flt>2.4627604e+00</flt> <flt>2.8082204e+00</flt> <flt>-1.9778470e+00</flt>
<flt>-1.5042244e+00</flt> <flt>-4.0389777e-01</flt> <flt>4.5327530e+00</flt>
<flt>4.7633594e+00</flt> <flt>1.1267151e+01</flt> <flt>1.1082879e+01</flt>
<flt>6.4449790e+00</flt> <flt>-7.0765133e-02</flt> <flt>-1.0614770e-01</flt>
<flt>-1.2593598e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-5.4767231e+00</flt> <flt>-7.6330370e+00</flt>
<flt>-7.6678919e-01</flt> <flt>1.6690815e+00</flt> <flt>1.0510811e-01</flt>
<flt>-1.5227901e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.2245196e+02</flt> <flt>1.0948146e+01</flt> <flt>4.5764102e-01</flt>
<flt>1.9795430e-01</flt> <flt>4.1414816e+01</flt> <flt>7.7538503e+00</flt>
<flt>3.9939310e+01</flt> <flt>8.0148901e+00</flt> <flt>3.9807002e+01</flt>
<flt>7.4025703e+00</flt> <flt>3.8512285e+01</flt> <flt>6.7645723e+00</flt>
<flt>3.6937511e+01</flt> <flt>4.8164988e+00</flt> <flt>9.6477939e+00</flt>
<flt>0.0000000e+00</flt> <flt>4.4931020e+00</flt> <flt>1.3861446e+01</flt>
<flt>6.5460212e+00</flt> <flt>2.7328656e+01</flt> <flt>2.9734838e+01</flt>
<flt>3.3749553e+01</flt> <flt>3.5445499e+01</flt> <flt>2.9226599e+01</flt>
<flt>2.7908994e+01</flt> <flt>2.3905100e+01</flt> <flt>1.3950317e+01</flt>
<flt>1.6732325e+01</flt> <flt>2.3374915e+01</flt> <flt>2.0878756e+01</flt>
<flt>1.9227744e+01</flt> <flt>1.7874213e+01</flt> <flt>8.3152139e+00</flt>
<flt>-8.9658486e-02</flt> <flt>-1.3448773e-01</flt> <flt>-1.5955922e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-6.3532963e-01</flt> <flt>-4.4449051e-01</flt> <flt>3.2179860e+00</flt>
<flt>-5.1896238e-01</flt> <flt>1.1819124e+00</flt> <flt>-4.7910136e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.8273382e+01</flt>
<flt>3.3681734e-01</flt> <flt>1.4569157e-01</flt> <flt>3.7643698e+00</flt>
<flt>1.3151978e+01</flt> <flt>3.8096888e+00</flt> <flt>1.1532107e+01</flt>
<flt>3.9822517e+00</flt> <flt>9.5909966e+00</flt> <flt>4.8585863e+00</flt>
<flt>6.9886183e+00</flt> <flt>4.6479721e+00</flt> <flt>4.2107526e+00</flt>
<flt>1.1868836e+00</flt> <flt>0.0000000e+00</flt> <flt>1.4596378e+00</flt>
<flt>4.4120427e+00</flt> <flt>2.4916759e+00</flt> <flt>3.7030034e+00</flt>
<flt>2.7306891e+00</flt> <flt>2.9390103e+00</flt> <flt>1.1340743e+00</flt>
<flt>1.4001426e+00</flt> <flt>1.7746996e+00</flt> <flt>-3.2117380e+00</flt>
<flt>-3.1761946e+00</flt> <flt>-2.6391584e+00</flt> <flt>2.3919343e+00</flt>
<flt>2.7854273e+00</flt> <flt>4.9982292e+00</flt> <flt>6.7100305e+00</flt>
<flt>5.5541344e+00</flt> <flt>-6.5987381e-02</flt> <flt>-9.8981072e-02</flt>
<flt>-1.1743334e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-5.2928228e+00</flt> <flt>-7.3897334e+00</flt>
<flt>-8.3854772e-01</flt> <flt>1.6340470e+00</flt> <flt>6.7089161e-02</flt>
<flt>-1.3356010e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>7.5130930e+00</flt> <flt>2.1649041e+00</flt> <flt>3.7422074e-01</flt>
<flt>5.6351383e-01</flt> <flt>3.7740987e-01</flt> <flt>5.8251740e-01</flt>
<flt>4.0329789e-01</flt> <flt>4.8973708e-01</flt> <flt>4.4052620e-01</flt>
<flt>3.6211764e-01</flt> <flt>4.2218459e-01</flt> <flt>2.2275066e-01</flt>
<flt>4.2668713e-02</flt> <flt>0.0000000e+00</flt> <flt>6.3395413e-02</flt>
<flt>1.9200631e-01</flt> <flt>1.0156951e-01</flt> <flt>2.3927462e-01</flt>
<flt>1.7963142e-01</flt> <flt>1.1376705e-01</flt> <flt>5.1988719e-02</flt>
<flt>4.5002435e-02</flt> <flt>4.2899285e-02</flt> <flt>5.4525958e-02</flt>
<flt>6.4973834e-02</flt> <flt>6.4371757e-02</flt> <flt>5.2432465e-02</flt>
<flt>5.5965699e-02</flt> <flt>8.6452442e-02</flt> <flt>7.8097877e-02</flt>
<flt>5.0952951e-02</flt> <flt>1.9253271e-01</flt> <flt>2.8879906e-01</flt>
<flt>-2.0116732e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>8.5609183e-01</flt> <flt>2.6347865e-01</flt>
<flt>8.1397207e-02</flt> <flt>8.6575408e-02</flt> <flt>1.2032771e-02</flt>
<flt>-8.8511989e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.1222153e+00</flt> <flt>1.6187056e-01</flt> <flt>2.4374998e-01</flt>
<flt>1.6325003e-01</flt> <flt>2.5197004e-01</flt> <flt>1.7444798e-01</flt>
<flt>2.1183757e-01</flt> <flt>1.9055122e-01</flt> <flt>1.5663531e-01</flt>
<flt>1.8261749e-01</flt> <flt>9.6351614e-02</flt> <flt>1.8456509e-02</flt>
<flt>0.0000000e+00</flt> <flt>2.7421918e-02</flt> <flt>8.3053035e-02</flt>
<flt>4.3934262e-02</flt> <flt>1.0349911e-01</flt> <flt>7.7700229e-02</flt>
<flt>4.9210353e-02</flt> <flt>2.2487911e-02</flt> <flt>1.9465969e-02</flt>
<flt>1.8556243e-02</flt> <flt>2.3585403e-02</flt> <flt>2.8104671e-02</flt>
<flt>2.7844240e-02</flt> <flt>2.2679855e-02</flt> <flt>2.4208169e-02</flt>
<flt>3.7395321e-02</flt> <flt>3.3781523e-02</flt> <flt>2.2039886e-02</flt>
<flt>-7.0915399e-01</flt> <flt>-1.0637310e+00</flt> <flt>-1.1689140e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.7030566e-01</flt> <flt>1.1396866e-01</flt> <flt>3.5208661e-02</flt>
<flt>3.7448510e-02</flt> <flt>5.2048194e-03</flt> <flt>-3.8286186e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.4999234e+01</flt>
<flt>3.8925937e+00</flt> <flt>4.3382538e+01</flt> <flt>5.2255287e+00</flt>
<flt>4.3280497e+01</flt> <flt>5.1778584e+00</flt> <flt>4.1564247e+01</flt>
<flt>5.2954629e+00</flt> <flt>3.9869827e+01</flt> <flt>4.0229671e+00</flt>
<flt>3.6551584e+00</flt> <flt>0.0000000e+00</flt> <flt>3.6956200e+00</flt>
<flt>1.1191759e+01</flt> <flt>5.3255283e+00</flt> <flt>2.0535198e+01</flt>
<flt>1.4132605e+01</flt> <flt>5.6061797e+00</flt> <flt>4.2981398e+00</flt>
<flt>3.6387101e+00</flt> <flt>3.0349053e+00</flt> <flt>4.3111091e+00</flt>
<flt>3.2365470e+00</flt> <flt>4.3133093e+00</flt> <flt>4.7457394e+00</flt>
<flt>3.6255702e+00</flt> <flt>4.8093627e+00</flt> <flt>4.5001100e+00</flt>
<flt>1.4313552e+00</flt> <flt>-7.3315249e-02</flt> <flt>-1.0997287e-01</flt>
<flt>-1.3047425e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.6864272e+00</flt> <flt>5.2730018e+00</flt>
<flt>4.4437937e+00</flt> <flt>-1.0403948e+00</flt> <flt>1.3151653e+00</flt>
<flt>-4.9304708e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.1304291e+01</flt> <flt>4.3707089e+00</flt> <flt>2.1395900e+01</flt>
<flt>5.3360875e+00</flt> <flt>1.7796190e+01</flt> <flt>7.1815534e+00</flt>
<flt>1.2816079e+01</flt> <flt>6.8730919e+00</flt> <flt>7.6987630e+00</flt>
<flt>7.8040354e-01</flt> <flt>0.0000000e+00</flt> <flt>1.6430150e+00</flt>
<flt>4.9765507e+00</flt> <flt>2.7983068e+00</flt> <flt>4.3656865e+00</flt>
<flt>3.6352471e+00</flt> <flt>3.2343730e+00</flt> <flt>9.9417260e-01</flt>
<flt>8.8338262e-01</flt> <flt>9.6297573e-01</flt> <flt>1.0975344e+00</flt>
<flt>1.8374985e+00</flt> <flt>1.5120437e+00</flt> <flt>8.8814596e-01</flt>
<flt>1.3492818e+00</flt> <flt>2.3047792e+00</flt> <flt>2.0387126e+00</flt>
<flt>1.7494114e+00</flt> <flt>-1.1040050e-01</flt> <flt>-1.6560075e-01</flt>
<flt>-1.9647239e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.6223096e-01</flt> <flt>6.8287741e+00</flt>
<flt>1.7393861e+00</flt> <flt>3.5680421e+00</flt> <flt>1.4488151e-01</flt>
<flt>-2.2627962e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.3837340e+01</flt> <flt>5.6392174e+00</flt> <flt>5.3742786e+01</flt>
<flt>5.7320032e+00</flt> <flt>5.1540501e+01</flt> <flt>6.0725508e+00</flt>
<flt>4.9440921e+01</flt> <flt>4.6995814e+00</flt> <flt>3.5263192e+00</flt>
<flt>0.0000000e+00</flt> <flt>3.5776652e+00</flt> <flt>1.0834559e+01</flt>
<flt>5.1617591e+00</flt> <flt>1.9811091e+01</flt> <flt>1.3643357e+01</flt>
<flt>5.4379404e+00</flt> <flt>4.1477391e+00</flt> <flt>3.5119858e+00</flt>
<flt>2.9324701e+00</flt> <flt>4.1617013e+00</flt> <flt>3.1389904e+00</flt>
<flt>4.1697926e+00</flt> <flt>4.5766553e+00</flt> <flt>3.5060658e+00</flt>
<flt>4.6582618e+00</flt> <flt>4.3570262e+00</flt> <flt>1.4017153e+00</flt>
<flt>-7.3940046e-02</flt> <flt>-1.1091007e-01</flt> <flt>-1.3158616e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.9065428e+00</flt> <flt>7.1036230e+00</flt> <flt>5.8701353e+00</flt>
<flt>-1.3923543e+00</flt> <flt>1.6433175e+00</flt> <flt>-6.0544463e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.7692358e+01</flt>
<flt>8.0914575e+00</flt> <flt>2.3138447e+01</flt> <flt>1.0637943e+01</flt>
<flt>1.6563408e+01</flt> <flt>1.0199052e+01</flt> <flt>1.0007850e+01</flt>
<flt>7.9075658e-01</flt> <flt>0.0000000e+00</flt> <flt>1.5407192e+00</flt>
<flt>4.6666450e+00</flt> <flt>2.5940279e+00</flt> <flt>4.4263247e+00</flt>
<flt>3.5936951e+00</flt> <flt>2.9812207e+00</flt> <flt>9.9624698e-01</flt>
<flt>8.7962741e-01</flt> <flt>9.2997743e-01</flt> <flt>1.0863627e+00</flt>
<flt>1.6952792e+00</flt> <flt>1.4462061e+00</flt> <flt>9.1810756e-01</flt>
<flt>1.2835990e+00</flt> <flt>2.1496544e+00</flt> <flt>1.9091261e+00</flt>
<flt>1.5628172e+00</flt> <flt>-1.1412357e-01</flt> <flt>-1.7118536e-01</flt>
<flt>-2.0309810e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.4076878e+00</flt> <flt>2.2908758e+01</flt>
<flt>9.0975809e+00</flt> <flt>5.4180567e+00</flt> <flt>3.8365205e-01</flt>
<flt>-3.0500680e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>6.0593940e+01</flt> <flt>8.2309196e+00</flt> <flt>5.9511043e+01</flt>
<flt>7.2870266e+00</flt> <flt>5.7170596e+01</flt> <flt>5.7497628e+00</flt>
<flt>3.5160667e+00</flt> <flt>0.0000000e+00</flt> <flt>3.5799635e+00</flt>
<flt>1.0841532e+01</flt> <flt>5.1714576e+00</flt> <flt>1.9753214e+01</flt>
<flt>1.3612878e+01</flt> <flt>5.4524298e+00</flt> <flt>4.1368174e+00</flt>
<flt>3.5033587e+00</flt> <flt>2.9286288e+00</flt> <flt>4.1522350e+00</flt>
<flt>3.1469140e+00</flt> <flt>4.1664602e+00</flt> <flt>4.5614885e+00</flt>
<flt>3.5044263e+00</flt> <flt>4.6637235e+00</flt> <flt>4.3603888e+00</flt>
<flt>1.4191117e+00</flt> <flt>-7.9011881e-02</flt> <flt>-1.1851782e-01</flt>
<flt>-1.4061217e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.4972101e+00</flt> <flt>1.1237112e+01</flt>
<flt>1.2753219e+01</flt> <flt>3.5586579e+00</flt> <flt>2.7597420e+00</flt>
<flt>-6.9395027e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.9698043e+01</flt> <flt>1.1526755e+01</flt> <flt>2.1238978e+01</flt>
<flt>1.1043518e+01</flt> <flt>1.2774741e+01</flt> <flt>7.2216261e-01</flt>
<flt>0.0000000e+00</flt> <flt>1.3420095e+00</flt> <flt>4.0647437e+00</flt>
<flt>2.2424449e+00</flt> <flt>4.0437914e+00</flt> <flt>3.2348911e+00</flt>
<flt>2.5673939e+00</flt> <flt>9.0400052e-01</flt> <flt>7.9521128e-01</flt>
<flt>8.2530823e-01</flt> <flt>9.7863545e-01</flt> <flt>1.4608779e+00</flt>
<flt>1.2757204e+00</flt> <flt>8.4799775e-01</flt> <flt>1.1284318e+00</flt>
<flt>1.8658221e+00</flt> <flt>1.6613985e+00</flt> <flt>1.3172537e+00</flt>
<flt>-9.5946568e-02</flt> <flt>-1.4391985e-01</flt> <flt>-1.7074970e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.0736795e+00</flt> <flt>1.9375732e+01</flt> <flt>8.2163223e+00</flt>
<flt>6.7061501e+00</flt> <flt>3.5870142e-01</flt> <flt>-3.6984616e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>7.7168773e+01</flt>
<flt>5.4084017e+00</flt> <flt>7.5016863e+01</flt> <flt>6.7599020e+00</flt>
<flt>3.4094706e+00</flt> <flt>0.0000000e+00</flt> <flt>3.5403844e+00</flt>
<flt>1.0721741e+01</flt> <flt>5.1488147e+00</flt> <flt>1.9152846e+01</flt>
<flt>1.3250065e+01</flt> <flt>5.4516406e+00</flt> <flt>4.0175780e+00</flt>
<flt>3.4057464e+00</flt> <flt>2.8652768e+00</flt> <flt>4.0406506e+00</flt>
<flt>3.1440816e+00</flt> <flt>4.0878763e+00</flt> <flt>4.4130968e+00</flt>
<flt>3.4446274e+00</flt> <flt>4.6255219e+00</flt> <flt>4.3152312e+00</flt>
<flt>1.4926693e+00</flt> <flt>-8.6305445e-02</flt> <flt>-1.2945817e-01</flt>
<flt>-1.5359204e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.6968454e+00</flt> <flt>1.3496202e+01</flt>
<flt>1.4181761e+01</flt> <flt>1.0544570e+01</flt> <flt>1.2615644e+01</flt>
<flt>-7.6449958e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.8159141e+01</flt> <flt>4.3912158e+00</flt> <flt>1.5231804e+01</flt>
<flt>6.4621657e-01</flt> <flt>0.0000000e+00</flt> <flt>1.0906583e+00</flt>
<flt>3.3033781e+00</flt> <flt>1.7922053e+00</flt> <flt>3.6209447e+00</flt>
<flt>2.8149535e+00</flt> <flt>2.0344334e+00</flt> <flt>7.9905956e-01</flt>
<flt>6.9783870e-01</flt> <flt>6.9785892e-01</flt> <flt>8.5286238e-01</flt>
<flt>1.1592743e+00</flt> <flt>1.0652660e+00</flt> <flt>7.7496509e-01</flt>
<flt>9.3552225e-01</flt> <flt>1.5046639e+00</flt> <flt>1.3475567e+00</flt>
<flt>9.9237831e-01</flt> <flt>-7.0944076e-02</flt> <flt>-1.0641611e-01</flt>
<flt>-1.2625443e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.5050248e+00</flt> <flt>1.3785820e+01</flt>
<flt>5.5285640e+00</flt> <flt>5.2536456e-01</flt> <flt>-7.8252582e+00</flt>
<flt>-4.6559443e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>8.5711461e+01</flt> <flt>8.0946275e+00</flt> <flt>3.2699645e+00</flt>
<flt>0.0000000e+00</flt> <flt>3.3947047e+00</flt> <flt>1.0280561e+01</flt>
<flt>4.9365500e+00</flt> <flt>1.8369182e+01</flt> <flt>1.2707318e+01</flt>
<flt>5.2266252e+00</flt> <flt>3.8531167e+00</flt> <flt>3.2662908e+00</flt>
<flt>2.7477362e+00</flt> <flt>3.8751490e+00</flt> <flt>3.0143376e+00</flt>
<flt>3.9200462e+00</flt> <flt>4.2326448e+00</flt> <flt>3.3031325e+00</flt>
<flt>4.4350357e+00</flt> <flt>4.1376326e+00</flt> <flt>1.4302120e+00</flt>
<flt>-8.2712059e-02</flt> <flt>-1.2406809e-01</flt> <flt>-1.4719713e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.5914589e+00</flt> <flt>1.2968576e+01</flt> <flt>1.3678956e+01</flt>
<flt>1.0567563e+01</flt> <flt>1.5565504e+01</flt> <flt>-5.8579353e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.0293107e+01</flt>
<flt>4.5421146e-01</flt> <flt>0.0000000e+00</flt> <flt>7.1809329e-01</flt>
<flt>2.1749262e+00</flt> <flt>1.1653401e+00</flt> <flt>2.5461466e+00</flt>
<flt>1.9434757e+00</flt> <flt>1.3142315e+00</flt> <flt>5.5729687e-01</flt>
<flt>4.8444673e-01</flt> <flt>4.7261736e-01</flt> <flt>5.8939992e-01</flt>
<flt>7.4970768e-01</flt> <flt>7.1517585e-01</flt> <flt>5.5181206e-01</flt>
<flt>6.2488637e-01</flt> <flt>9.8500667e-01</flt> <flt>8.8594189e-01</flt>
<flt>6.1551124e-01</flt> <flt>-4.3640071e-02</flt> <flt>-6.5460107e-02</flt>
<flt>-7.7663320e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>9.5617969e-01</flt> <flt>8.4809332e+00</flt>
<flt>3.7166313e+00</flt> <flt>1.4050359e+00</flt> <flt>2.2855015e+00</flt>
<flt>3.1594351e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.7554448e+01</flt> <flt>0.0000000e+00</flt> <flt>4.0466942e-01</flt>
<flt>1.2477170e+00</flt> <flt>5.9238261e-01</flt> <flt>2.4213289e+00</flt>
<flt>2.6242635e+00</flt> <flt>2.9765122e+00</flt> <flt>3.1077910e+00</flt>
<flt>2.5562955e+00</flt> <flt>2.4438934e+00</flt> <flt>2.0056122e+00</flt>
<flt>9.9501734e-01</flt> <flt>1.1733895e+00</flt> <flt>1.5124231e+00</flt>
<flt>1.2038309e+00</flt> <flt>1.2925903e+00</flt> <flt>9.9133557e-01</flt>
<flt>2.4328232e-01</flt> <flt>-8.3594173e-03</flt> <flt>-1.2539126e-02</flt>
<flt>-1.4876697e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-9.6477794e-02</flt> <flt>-9.5953105e-02</flt>
<flt>2.7528102e-01</flt> <flt>-3.2826231e-02</flt> <flt>1.0400100e-01</flt>
<flt>-4.2978910e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.9147770e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.4811035e+00</flt> <flt>3.2077114e+00</flt> <flt>3.0701400e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.0689267e+00</flt> <flt>3.0701400e+00</flt> <flt>2.1315081e+01</flt>
<flt>2.5318455e+00</flt> <flt>2.0107707e+00</flt> <flt>3.9913894e-01</flt>
<flt>3.8117571e-01</flt> <flt>4.6307200e-01</flt> <flt>4.0011529e-01</flt>
<flt>3.9423573e-01</flt> <flt>3.4491920e-01</flt> <flt>4.8704333e-01</flt>
<flt>4.5428982e-01</flt> <flt>5.2664257e-01</flt> <flt>5.1448421e-01</flt>
<flt>4.4979357e-01</flt> <flt>6.4026625e-01</flt> <flt>5.8915895e-01</flt>
<flt>2.8028156e-01</flt> <flt>-1.2420077e-02</flt> <flt>-1.8630116e-02</flt>
<flt>-2.2103182e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-4.5671180e-01</flt> <flt>-6.0123542e-01</flt>
<flt>2.0073006e-01</flt> <flt>8.2154732e-02</flt> <flt>1.0238464e-01</flt>
<flt>-4.9630221e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.3341025e+01</flt> <flt>3.8964557e+00</flt> <flt>5.3914063e+00</flt>
<flt>2.2809545e+00</flt> <flt>1.7093674e+00</flt> <flt>1.3069750e+00</flt>
<flt>1.2306014e+00</flt> <flt>1.0771202e+00</flt> <flt>1.5051062e+00</flt>
<flt>1.3932714e+00</flt> <flt>1.6202946e+00</flt> <flt>1.5875282e+00</flt>
<flt>1.3828881e+00</flt> <flt>1.9650827e+00</flt> <flt>1.8089141e+00</flt>
<flt>8.5396032e-01</flt> <flt>-3.7616810e-02</flt> <flt>-5.6425215e-02</flt>
<flt>-6.6944124e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.3834646e+00</flt> <flt>-1.8212854e+00</flt>
<flt>6.0780881e-01</flt> <flt>2.4891355e-01</flt> <flt>3.1005725e-01</flt>
<flt>-1.5030568e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.8131657e+01</flt> <flt>5.5540556e-01</flt> <flt>6.2894451e-01</flt>
<flt>7.5063499e-01</flt> <flt>5.9145327e-01</flt> <flt>5.8092816e-01</flt>
<flt>5.1473238e-01</flt> <flt>7.1828142e-01</flt> <flt>6.9801343e-01</flt>
<flt>7.8796243e-01</flt> <flt>7.4955624e-01</flt> <flt>6.7498047e-01</flt>
<flt>9.7400564e-01</flt> <flt>8.9343999e-01</flt> <flt>4.5180371e-01</flt>
<flt>-1.9898933e-02</flt> <flt>-2.9848400e-02</flt> <flt>-3.5412802e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-8.3926710e-01</flt> <flt>-1.1206822e+00</flt> <flt>2.5012666e-01</flt>
<flt>1.7655645e-01</flt> <flt>1.4614442e-01</flt> <flt>-7.4633366e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.4227089e+01</flt>
<flt>1.5184664e+01</flt> <flt>5.4506262e+00</flt> <flt>3.2380737e+00</flt>
<flt>2.5029648e+00</flt> <flt>2.1237636e+00</flt> <flt>2.8974632e+00</flt>
<flt>2.2603140e+00</flt> <flt>2.9190086e+00</flt> <flt>3.1332002e+00</flt>
<flt>2.4588926e+00</flt> <flt>3.3116213e+00</flt> <flt>3.0870520e+00</flt>
<flt>1.0901656e+00</flt> <flt>-4.6877354e-02</flt> <flt>-7.0316031e-02</flt>
<flt>-8.3424496e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-5.3414788e-01</flt> <flt>-5.2801844e-01</flt>
<flt>1.5482699e+00</flt> <flt>-1.8695242e-01</flt> <flt>5.8435308e-01</flt>
<flt>-2.4132616e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.8475705e+01</flt> <flt>1.6923363e+01</flt> <flt>6.3009893e+00</flt>
<flt>3.3013012e+00</flt> <flt>2.8713155e+00</flt> <flt>3.2991088e+00</flt>
<flt>2.3599575e+00</flt> <flt>3.1300177e+00</flt> <flt>3.4210427e+00</flt>
<flt>2.6113060e+00</flt> <flt>3.4603989e+00</flt> <flt>3.2369353e+00</flt>
<flt>1.0357733e+00</flt> <flt>-3.5192389e-02</flt> <flt>-5.2788584e-02</flt>
<flt>-6.2629545e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-6.3287852e-01</flt> <flt>-7.3579334e-01</flt>
<flt>1.0082285e+00</flt> <flt>-4.3472900e-02</flt> <flt>4.0011570e-01</flt>
<flt>-1.7064506e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.9350365e+01</flt> <flt>1.7164626e+01</flt> <flt>5.8890079e+00</flt>
<flt>5.4081389e+00</flt> <flt>4.3738396e+00</flt> <flt>2.7668734e+00</flt>
<flt>3.6419472e+00</flt> <flt>3.9256845e+00</flt> <flt>2.9762000e+00</flt>
<flt>3.9227217e+00</flt> <flt>3.6687778e+00</flt> <flt>1.1713852e+00</flt>
<flt>-2.2288608e-02</flt> <flt>-3.3432912e-02</flt> <flt>-3.9665547e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-1.0048749e+00</flt> <flt>-1.3501410e+00</flt> <flt>2.3708405e-01</flt>
<flt>2.2484112e-01</flt> <flt>1.5291082e-01</flt> <flt>-8.0653497e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.6685958e+01</flt>
<flt>1.4437578e+01</flt> <flt>1.3939618e+01</flt> <flt>6.9934453e+00</flt>
<flt>3.1150329e+00</flt> <flt>4.0945544e+00</flt> <flt>4.2881027e+00</flt>
<flt>3.1015471e+00</flt> <flt>3.9505400e+00</flt> <flt>3.7049369e+00</flt>
<flt>1.0552227e+00</flt> <flt>-1.0185341e-02</flt> <flt>-1.5278011e-02</flt>
<flt>-1.8126171e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.4561868e-01</flt> <flt>-1.5799375e-01</flt>
<flt>3.1675565e-01</flt> <flt>-2.8269674e-02</flt> <flt>1.2204800e-01</flt>
<flt>-5.1092485e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.3831149e+01</flt> <flt>2.0208098e+01</flt> <flt>1.3231295e+01</flt>
<flt>3.8408571e+00</flt> <flt>4.5611440e+00</flt> <flt>4.0389741e+00</flt>
<flt>2.8292500e+00</flt> <flt>3.4653523e+00</flt> <flt>3.2198439e+00</flt>
<flt>1.1003065e+00</flt> <flt>-8.8166272e-03</flt> <flt>-1.3224941e-02</flt>
<flt>-1.5690363e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.4083187e-01</flt> <flt>-1.5839789e-01</flt>
<flt>2.6436569e-01</flt> <flt>-1.8294999e-02</flt> <flt>1.0318787e-01</flt>
<flt>-4.3555598e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.3277755e+01</flt> <flt>1.3051954e+01</flt> <flt>3.7779579e+00</flt>
<flt>4.4435446e+00</flt> <flt>3.8843481e+00</flt> <flt>2.7387518e+00</flt>
<flt>3.3669944e+00</flt> <flt>3.1233117e+00</flt> <flt>1.1123404e+00</flt>
<flt>-8.4045896e-03</flt> <flt>-1.2606884e-02</flt> <flt>-1.4957087e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-2.1259011e-01</flt> <flt>-2.6565988e-01</flt> <flt>1.9994459e-01</flt>
<flt>1.5290657e-02</flt> <flt>8.5331928e-02</flt> <flt>-3.7963655e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.9881494e+01</flt>
<flt>9.1532691e+00</flt> <flt>9.5712892e+00</flt> <flt>5.9475178e+00</flt>
<flt>3.3761189e+00</flt> <flt>3.1595838e+00</flt> <flt>2.8466136e+00</flt>
<flt>1.3001508e+00</flt> <flt>-1.0682423e-02</flt> <flt>-1.6023634e-02</flt>
<flt>-1.9010794e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.8826859e-01</flt> <flt>-2.1772829e-01</flt>
<flt>3.0859180e-01</flt> <flt>-1.4799283e-02</flt> <flt>1.2209101e-01</flt>
<flt>-5.1972425e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.6398827e+01</flt> <flt>1.1965242e+01</flt> <flt>5.4148561e+00</flt>
<flt>3.5677305e+00</flt> <flt>3.1728545e+00</flt> <flt>3.0059391e+00</flt>
<flt>4.2427591e+00</flt> <flt>-1.2729313e-02</flt> <flt>-1.9093969e-02</flt>
<flt>-2.2653508e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-5.6761458e-01</flt> <flt>-7.6188741e-01</flt>
<flt>1.3957726e-01</flt> <flt>1.2578482e-01</flt> <flt>8.8374583e-02</flt>
<flt>-4.6347466e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.9237163e+01</flt> <flt>1.1329585e+01</flt> <flt>5.4032428e+00</flt>
<flt>4.2040749e+00</flt> <flt>3.9625179e+00</flt> <flt>3.9126460e+00</flt>
<flt>-1.2611357e-02</flt> <flt>-1.8917035e-02</flt> <flt>-2.2443590e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-3.6246448e-01</flt> <flt>-4.6225182e-01</flt> <flt>2.7113482e-01</flt>
<flt>4.1104433e-02</flt> <flt>1.2081176e-01</flt> <flt>-5.4992444e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.2339965e+01</flt>
<flt>1.3305369e+01</flt> <flt>5.0997504e+00</flt> <flt>5.4289525e+00</flt>
<flt>3.1374241e+00</flt> <flt>-1.0272277e-02</flt> <flt>-1.5408416e-02</flt>
<flt>-1.8280886e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-7.2646770e-02</flt> <flt>-5.0715483e-02</flt>
<flt>3.6878390e-01</flt> <flt>-5.9518158e-02</flt> <flt>1.3543698e-01</flt>
<flt>-5.4897725e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.2728853e+01</flt> <flt>9.9199518e+00</flt> <flt>5.0832675e+00</flt>
<flt>3.2579467e+00</flt> <flt>-1.0964489e-02</flt> <flt>-1.6446733e-02</flt>
<flt>-1.9512769e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-3.3761408e-01</flt> <flt>-4.3479524e-01</flt>
<flt>2.2078613e-01</flt> <flt>4.5129992e-02</flt> <flt>1.0129498e-01</flt>
<flt>-4.6790556e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.7672616e+01</flt> <flt>7.3168308e+00</flt> <flt>2.7951687e+00</flt>
<flt>-1.6937282e-02</flt> <flt>-2.5405923e-02</flt> <flt>-3.0142150e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-6.6442418e-01</flt> <flt>-8.8080296e-01</flt> <flt>2.4608417e-01</flt>
<flt>1.2941745e-01</flt> <flt>1.3270015e-01</flt> <flt>-6.5792055e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.6998615e+01</flt>
<flt>3.6540176e+00</flt> <flt>-1.5300502e-02</flt> <flt>-2.2950753e-02</flt>
<flt>-2.7229282e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-5.7212860e-01</flt> <flt>-7.5457356e-01</flt>
<flt>2.4097043e-01</flt> <flt>1.0517594e-01</flt> <flt>1.2454923e-01</flt>
<flt>-6.0709140e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.4249687e+01</flt> <flt>-9.9824191e-03</flt> <flt>-1.4973629e-02</flt>
<flt>-1.7765045e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-6.4502044e-01</flt> <flt>-8.9005712e-01</flt>
<flt>-2.3395221e-02</flt> <flt>1.8215729e-01</flt> <flt>3.6047447e-02</flt>
<flt>-2.7271442e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.7844689e+01</flt> <flt>1.7670330e+00</flt> <flt>1.6992444e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-1.6772076e-01</flt> <flt>-5.1619273e-02</flt> <flt>-1.5946889e-02</flt>
<flt>-1.6961373e-02</flt> <flt>-2.3573937e-03</flt> <flt>1.7340777e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.7650549e+01</flt>
<flt>2.5488665e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-2.5158113e-01</flt> <flt>-7.7428910e-02</flt>
<flt>-2.3920333e-02</flt> <flt>-2.5442059e-02</flt> <flt>-3.5360906e-03</flt>
<flt>2.6011166e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.7481737e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-2.9848143e-01</flt> <flt>-9.1863373e-02</flt>
<flt>-2.8379613e-02</flt> <flt>-3.0185023e-02</flt> <flt>-4.1952961e-03</flt>
<flt>3.0860223e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.9147770e+01</flt> <flt>3.2077114e+00</flt> <flt>3.0701400e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.0689267e+00</flt> <flt>3.0701400e+00</flt> <flt>3.1541250e+01</flt>
<flt>4.8325202e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>7.5924770e+00</flt> <flt>4.8325202e+00</flt>
<flt>3.7474563e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>5.1367734e+00</flt> <flt>4.1412298e+00</flt>
<flt>3.2806442e+01</flt> <flt>1.7317100e+01</flt> <flt>3.1392088e+00</flt>
<flt>6.6543379e-01</flt> <flt>1.3976582e-01</flt> <flt>-4.5153393e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.1138963e+02</flt>
<flt>1.9853985e+01</flt> <flt>5.7836680e+00</flt> <flt>7.3852914e-01</flt>
<flt>-2.9931051e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.8159369e+01</flt> <flt>5.6585071e+00</flt> <flt>1.2466628e+00</flt>
<flt>-2.0435469e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.6736926e+01</flt> <flt>4.9768094e+00</flt> <flt>-7.0368462e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.5896348e+01</flt>
<flt>3.0611016e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.9437330e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.4317710e+01</flt> <flt>5.1367734e+00</flt> <flt>3.7474563e+01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>2</ind>
<ind>3</ind>
<ind>5</ind>
<ind>6</ind>
<ind>7</ind>
<ind>8</ind>
<ind>10</ind>
<ind>11</ind>
<ind>13</ind>
<ind>14</ind>
<ind>17</ind>
<ind>18</ind>
<ind>20</ind>
<ind>21</ind>
<ind>23</ind>
<ind>24</ind>
<ind>26</ind>
<ind>27</ind>
<ind>29</ind>
<ind>30</ind>
<ind>33</ind>
<ind>34</ind>
<ind>37</ind>
<ind>38</ind>
<ind>40</ind>
<ind>41</ind>
<ind>43</ind>
<ind>44</ind>
<ind>46</ind>
<ind>47</ind>
<ind>51</ind>
<ind>52</ind>
<ind>59</ind>
<ind>60</ind>
<ind>62</ind>
<ind>63</ind>
<ind>65</ind>
<ind>66</ind>
<ind>68</ind>
<ind>69</ind>
<ind>71</ind>
<ind>72</ind>
<ind>1</ind>
<ind>4</ind>
<ind>9</ind>
<ind>12</ind>
<ind>15</ind>
<ind>16</ind>
<ind>19</ind>
<ind>22</ind>
<ind>25</ind>
<ind>28</ind>
<ind>31</ind>
<ind>32</ind>
<ind>35</ind>
<ind>36</ind>
<ind>39</ind>
<ind>42</ind>
<ind>45</ind>
<ind>48</ind>
<ind>49</ind>
<ind>50</ind>
<ind>53</ind>
<ind>54</ind>
<ind>55</ind>
<ind>56</ind>
<ind>57</ind>
<ind>58</ind>
<ind>61</ind>
<ind>64</ind>
<ind>67</ind>
<ind>70</ind>
<ind>73</ind>
<ind>74</ind>
<ind>75</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>1001</from> <to>04-1061</to>
   <obs>399.9969135802469395</obs> <adj>399.9997030866011301</adj> <stdev>4.2602587196042601</stdev>
   <qrr>0.819</qrr> <f>57.397</f> <std-residual>3.083</std-residual>
   <err-obs>34.081</err-obs> <err-adj>6.186</err-adj>
   </direction>
<direction> <from>1001</from> <to>04-1138</to>
   <obs>39.6929012345678984</obs> <adj>39.6944936002263020</adj> <stdev>4.9351462625433262</stdev>
   <qrr>0.756</qrr> <f>50.649</f> <std-residual>1.831</std-residual>
   <err-obs>21.051</err-obs> <err-adj>5.127</err-adj>
   </direction>
<direction> <from>1001</from> <to>04-1123</to>
   <obs>152.7932098765432158</obs> <adj>152.7931407061802247</adj> <stdev>4.8997731199087688</stdev>
   <qrr>0.760</qrr> <f>51.002</f> <std-residual>0.079</std-residual>
   <err-obs>-0.910</err-obs> <err-adj>-0.219</err-adj>
   </direction>
<direction> <from>1001</from> <to>04-1057</to>
   <obs>285.1904320987653705</obs> <adj>285.1872444526189270</adj> <stdev>5.2010578221590631</stdev>
   <qrr>0.729</qrr> <f>47.989</f> <std-residual>3.732</std-residual>
   <err-obs>-43.697</err-obs> <err-adj>-11.820</err-adj>
   </direction>
<direction> <from>1001</from> <to>504</to>
   <obs>317.3493827160493765</obs> <adj>317.3480003484239091</adj> <stdev>4.1698701910140334</stdev>
   <qrr>0.826</qrr> <f>58.301</f> <std-residual>1.521</std-residual>
   <err-obs>-16.733</err-obs> <err-adj>-2.910</err-adj>
   </direction>
<direction> <from>1001</from> <to>04-1223</to>
   <obs>340.3179012345678984</obs> <adj>340.3181585466901993</adj> <stdev>4.0977612812988280</stdev>
   <qrr>0.832</qrr> <f>59.022</f> <std-residual>0.282</std-residual>
   <err-obs>3.092</err-obs> <err-adj>0.519</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1062</to>
   <obs>399.9990740740740307</obs> <adj>399.9985062207534838</adj> <stdev>4.3758165163070091</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>0.632</std-residual>
   <err-obs>-7.023</err-obs> <err-adj>-1.345</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1061</to>
   <obs>60.0685185185185162</obs> <adj>60.0714801596373320</adj> <stdev>4.3758165163070091</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>3.294</std-residual>
   <err-obs>36.630</err-obs> <err-adj>7.014</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1138</to>
   <obs>116.2885802469135825</obs> <adj>116.2858079851915392</adj> <stdev>4.3758165163070091</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>3.083</std-residual>
   <err-obs>-34.288</err-obs> <err-adj>-6.565</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1123</to>
   <obs>174.5561728395061323</obs> <adj>174.5582226686750289</adj> <stdev>4.3758165163070091</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>2.280</std-residual>
   <err-obs>25.353</err-obs> <err-adj>4.854</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>1002</to>
   <obs>237.3771604938271480</obs> <adj>237.3766166628314238</adj> <stdev>5.5901876713641485</stdev>
   <qrr>0.687</qrr> <f>44.098</f> <std-residual>0.656</std-residual>
   <err-obs>-7.910</err-obs> <err-adj>-2.472</err-adj>
   </direction>
<distance> <from>04-1125</from> <to>1002</to>
   <obs>730.4089999999999918</obs> <adj>730.4136232330042731</adj> <stdev>2.3702422455566103</stdev>
   <qrr>0.194</qrr> <f>52.595</f> <std-residual>1.050</std-residual>
   <err-obs>5.963</err-obs> <err-adj>1.340</err-adj>
   </distance>
<direction> <from>04-1125</from> <to>1003</to>
   <obs>232.8956790123456528</obs> <adj>232.8945514880962548</adj> <stdev>5.0558185716389072</stdev>
   <qrr>0.744</qrr> <f>49.442</f> <std-residual>1.307</std-residual>
   <err-obs>-15.147</err-obs> <err-adj>-3.872</err-adj>
   </direction>
<distance> <from>04-1125</from> <to>1003</to>
   <obs>1007.3601999999999634</obs> <adj>1007.3564303665368698</adj> <stdev>2.0037499417444544</stdev>
   <qrr>0.210</qrr> <f>59.925</f> <std-residual>0.823</std-residual>
   <err-obs>-4.491</err-obs> <err-adj>-0.721</err-adj>
   </distance>
<direction> <from>04-1125</from> <to>504</to>
   <obs>0.0006172839506173</obs> <adj>0.0012339666030309</adj> <stdev>4.6168258687951171</stdev>
   <qrr>0.787</qrr> <f>53.832</f> <std-residual>0.695</std-residual>
   <err-obs>7.837</err-obs> <err-adj>1.671</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1062</to>
   <obs>76.4172839506172750</obs> <adj>76.4158382630082684</adj> <stdev>4.6168258687951171</stdev>
   <qrr>0.787</qrr> <f>53.832</f> <std-residual>1.630</std-residual>
   <err-obs>-18.373</err-obs> <err-adj>-3.916</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1061</to>
   <obs>136.4882716049382623</obs> <adj>136.4888122018920740</adj> <stdev>4.6168258687951171</stdev>
   <qrr>0.787</qrr> <f>53.832</f> <std-residual>0.609</std-residual>
   <err-obs>6.870</err-obs> <err-adj>1.464</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1138</to>
   <obs>192.7160493827160224</obs> <adj>192.7031400274462669</adj> <stdev>4.6168258687951171</stdev>
   <qrr>0.787</qrr> <f>53.832</f> <std-residual>14.553</std-residual>
   <err-obs>-164.064</err-obs> <err-adj>-34.970</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>1004</to>
   <obs>285.8416666666666401</obs> <adj>285.8548644299391412</adj> <stdev>6.4063482300303107</stdev>
   <qrr>0.590</qrr> <f>35.937</f> <std-residual>17.188</std-residual>
   <err-obs>223.848</err-obs> <err-adj>91.870</err-adj>
   </direction>
<distance> <from>04-1125</from> <to>1004</to>
   <obs>413.5126999999999953</obs> <adj>413.5364530075855214</adj> <stdev>2.7379123946900146</stdev>
   <qrr>0.175</qrr> <f>45.242</f> <std-residual>5.677</std-residual>
   <err-obs>33.925</err-obs> <err-adj>10.172</err-adj>
   </distance>
<direction> <from>1004</from> <to>04-1125</to>
   <obs>0.0123456790123457</obs> <adj>0.0094671052278585</adj> <stdev>5.5587407105463518</stdev>
   <qrr>0.691</qrr> <f>44.413</f> <std-residual>3.463</std-residual>
   <err-obs>-41.658</err-obs> <err-adj>-12.872</err-adj>
   </direction>
<direction> <from>1004</from> <to>04-1061</to>
   <obs>43.2762345679012341</obs> <adj>43.2889879854403432</adj> <stdev>4.5599937796244499</stdev>
   <qrr>0.792</qrr> <f>54.400</f> <std-residual>14.330</std-residual>
   <err-obs>161.015</err-obs> <err-adj>33.481</err-adj>
   </direction>
<direction> <from>1004</from> <to>04-1138</to>
   <obs>94.5956790123456841</obs> <adj>94.6078831770738589</adj> <stdev>4.8448606999023891</stdev>
   <qrr>0.765</qrr> <f>51.551</f> <std-residual>13.951</std-residual>
   <err-obs>159.475</err-obs> <err-adj>37.433</err-adj>
   </direction>
<direction> <from>1004</from> <to>04-1223</to>
   <obs>357.5308641975308888</obs> <adj>357.5246427572660082</adj> <stdev>4.6441247455135386</stdev>
   <qrr>0.784</qrr> <f>53.559</f> <std-residual>7.025</std-residual>
   <err-obs>-79.323</err-obs> <err-adj>-17.108</err-adj>
   </direction>
<direction> <from>1004</from> <to>04-1125</to>
   <obs>0.0138888888888889</obs> <adj>0.0094671052278585</adj> <stdev>5.5587407105463518</stdev>
   <qrr>0.691</qrr> <f>44.413</f> <std-residual>5.319</std-residual>
   <err-obs>-63.991</err-obs> <err-adj>-19.773</err-adj>
   </direction>
<distance> <from>1004</from> <to>04-1125</to>
   <obs>413.5097999999999843</obs> <adj>413.5364530075855214</adj> <stdev>2.7379123946900155</stdev>
   <qrr>0.175</qrr> <f>45.242</f> <std-residual>6.371</std-residual>
   <err-obs>38.067</err-obs> <err-adj>11.414</err-adj>
   </distance>
<direction> <from>1004</from> <to>1005</to>
   <obs>204.1271604938271480</obs> <adj>204.1157247092702676</adj> <stdev>8.0305361148245602</stdev>
   <qrr>0.355</qrr> <f>19.695</f> <std-residual>19.191</std-residual>
   <err-obs>-322.040</err-obs> <err-adj>-207.682</err-adj>
   </direction>
<distance> <from>1004</from> <to>1005</to>
   <obs>255.5986000000000047</obs> <adj>255.6291087590385018</adj> <stdev>3.3146192742927223</stdev>
   <qrr>0.140</qrr> <f>33.708</f> <std-residual>8.150</std-residual>
   <err-obs>54.428</err-obs> <err-adj>23.919</err-adj>
   </distance>
<direction> <from>1004</from> <to>04-1125</to>
   <obs>0.0509259259259259</obs> <adj>0.0389903674943664</adj> <stdev>6.3953872153469380</stdev>
   <qrr>0.591</qrr> <f>36.046</f> <std-residual>15.526</std-residual>
   <err-obs>-201.959</err-obs> <err-adj>-82.603</err-adj>
   </direction>
<distance> <from>1004</from> <to>04-1125</to>
   <obs>413.5079000000000065</obs> <adj>413.5364530075855214</adj> <stdev>2.7379123946900155</stdev>
   <qrr>0.175</qrr> <f>45.242</f> <std-residual>6.825</std-residual>
   <err-obs>40.781</err-obs> <err-adj>12.228</err-adj>
   </distance>
<direction> <from>1004</from> <to>04-1061</to>
   <obs>43.3148148148148167</obs> <adj>43.3185112477068515</adj> <stdev>5.1105721004806837</stdev>
   <qrr>0.739</qrr> <f>48.894</f> <std-residual>4.300</std-residual>
   <err-obs>50.032</err-obs> <err-adj>13.067</err-adj>
   </direction>
<direction> <from>1004</from> <to>04-1138</to>
   <obs>94.6333333333333400</obs> <adj>94.6374064393403529</adj> <stdev>5.3029243136800144</stdev>
   <qrr>0.719</qrr> <f>46.971</f> <std-residual>4.804</std-residual>
   <err-obs>56.666</err-obs> <err-adj>15.935</err-adj>
   </direction>
<direction> <from>1004</from> <to>04-1223</to>
   <obs>357.5500000000000114</obs> <adj>357.5541660195325449</adj> <stdev>5.1840808661711870</stdev>
   <qrr>0.731</qrr> <f>48.159</f> <std-residual>4.872</std-residual>
   <err-obs>56.971</err-obs> <err-adj>15.311</err-adj>
   </direction>
<direction> <from>1005</from> <to>504</to>
   <obs>0.0021604938271605</obs> <adj>0.0007033037015846</adj> <stdev>7.2191728878634578</stdev>
   <qrr>0.479</qrr> <f>27.808</f> <std-residual>2.106</std-residual>
   <err-obs>-30.432</err-obs> <err-adj>-15.860</err-adj>
   </direction>
<direction> <from>1005</from> <to>1004</to>
   <obs>73.8540123456789956</obs> <adj>73.8624331068246107</adj> <stdev>7.9193141550592712</stdev>
   <qrr>0.373</qrr> <f>20.807</f> <std-residual>13.791</std-residual>
   <err-obs>225.852</err-obs> <err-adj>141.644</err-adj>
   </direction>
<distance> <from>1005</from> <to>1004</to>
   <obs>255.6006999999999891</obs> <adj>255.6291087590385018</adj> <stdev>3.3146192742927214</stdev>
   <qrr>0.140</qrr> <f>33.708</f> <std-residual>7.589</std-residual>
   <err-obs>50.682</err-obs> <err-adj>22.273</err-adj>
   </distance>
<direction> <from>1005</from> <to>1006</to>
   <obs>225.6580246913580083</obs> <adj>225.6510611203379710</adj> <stdev>8.3879160615190305</stdev>
   <qrr>0.296</qrr> <f>16.121</f> <std-residual>12.790</std-residual>
   <err-obs>-234.916</err-obs> <err-adj>-165.280</err-adj>
   </direction>
<distance> <from>1005</from> <to>1006</to>
   <obs>200.6585000000000036</obs> <adj>200.6860316789378658</adj> <stdev>3.2618323530303717</stdev>
   <qrr>0.144</qrr> <f>34.763</f> <std-residual>7.265</std-residual>
   <err-obs>47.930</err-obs> <err-adj>20.398</err-adj>
   </distance>
<direction> <from>1006</from> <to>1005</to>
   <obs>1.0817901234567899</obs> <adj>1.0920345766202144</adj> <stdev>8.2664967238101852</stdev>
   <qrr>0.317</qrr> <f>17.335</f> <std-residual>18.205</std-residual>
   <err-obs>323.526</err-obs> <err-adj>221.081</err-adj>
   </direction>
<distance> <from>1006</from> <to>1005</to>
   <obs>200.6581999999999937</obs> <adj>200.6860316789378658</adj> <stdev>3.2618323530303721</stdev>
   <qrr>0.144</qrr> <f>34.763</f> <std-residual>7.344</std-residual>
   <err-obs>48.452</err-obs> <err-adj>20.620</err-adj>
   </distance>
<direction> <from>1006</from> <to>04-1061</to>
   <obs>80.7237654320987588</obs> <adj>80.7153963141879842</adj> <stdev>7.4569772561793988</stdev>
   <qrr>0.444</qrr> <f>25.430</f> <std-residual>12.561</std-residual>
   <err-obs>-188.521</err-obs> <err-adj>-104.830</err-adj>
   </direction>
<direction> <from>1006</from> <to>1007</to>
   <obs>197.4033950617283608</obs> <adj>197.4015197264756978</adj> <stdev>8.4398727264249018</stdev>
   <qrr>0.288</qrr> <f>15.601</f> <std-residual>3.496</std-residual>
   <err-obs>-65.187</err-obs> <err-adj>-46.434</err-adj>
   </direction>
<distance> <from>1006</from> <to>1007</to>
   <obs>130.3979999999999961</obs> <adj>130.4080275701239771</adj> <stdev>3.4480541044483948</stdev>
   <qrr>0.131</qrr> <f>31.039</f> <std-residual>2.769</std-residual>
   <err-obs>19.121</err-obs> <err-adj>9.093</err-adj>
   </distance>
<direction> <from>1007</from> <to>1006</to>
   <obs>0.0046296296296296</obs> <adj>0.0071378691889153</adj> <stdev>8.3815783579730496</stdev>
   <qrr>0.297</qrr> <f>16.184</f> <std-residual>4.599</std-residual>
   <err-obs>84.313</err-obs> <err-adj>59.231</err-adj>
   </direction>
<distance> <from>1007</from> <to>1006</to>
   <obs>130.4030999999999949</obs> <adj>130.4080275701239771</adj> <stdev>3.4480541044483948</stdev>
   <qrr>0.131</qrr> <f>31.039</f> <std-residual>1.361</std-residual>
   <err-obs>9.396</err-obs> <err-adj>4.468</err-adj>
   </distance>
<direction> <from>1007</from> <to>04-1061</to>
   <obs>80.5253086419753146</obs> <adj>80.5240905511413700</adj> <stdev>7.5433326089842021</stdev>
   <qrr>0.431</qrr> <f>24.567</f> <std-residual>1.855</std-residual>
   <err-obs>-28.263</err-obs> <err-adj>-16.082</err-adj>
   </direction>
<direction> <from>1007</from> <to>1008</to>
   <obs>203.4089506172839492</obs> <adj>203.4076604685586176</adj> <stdev>8.4500814593379658</stdev>
   <qrr>0.286</qrr> <f>15.499</f> <std-residual>2.413</std-residual>
   <err-obs>-45.116</err-obs> <err-adj>-32.215</err-adj>
   </direction>
<distance> <from>1007</from> <to>1008</to>
   <obs>235.1830999999999960</obs> <adj>235.1920895015177280</adj> <stdev>3.4470656387732928</stdev>
   <qrr>0.131</qrr> <f>31.059</f> <std-residual>2.482</std-residual>
   <err-obs>17.132</err-obs> <err-adj>8.143</err-adj>
   </distance>
<direction> <from>1008</from> <to>504</to>
   <obs>0.0006172839506173</obs> <adj>399.9998079590143334</adj> <stdev>7.1421736286070452</stdev>
   <qrr>0.490</qrr> <f>28.578</f> <std-residual>1.156</std-residual>
   <err-obs>-16.520</err-obs> <err-adj>-8.427</err-adj>
   </direction>
<direction> <from>1008</from> <to>1007</to>
   <obs>21.0330246913580261</obs> <adj>21.0353015290422256</adj> <stdev>8.2413356082082654</stdev>
   <qrr>0.321</qrr> <f>17.587</f> <std-residual>4.020</std-residual>
   <err-obs>70.973</err-obs> <err-adj>48.205</err-adj>
   </direction>
<distance> <from>1008</from> <to>1007</to>
   <obs>235.1851000000000056</obs> <adj>235.1920895015177280</adj> <stdev>3.4470656387732932</stdev>
   <qrr>0.131</qrr> <f>31.059</f> <std-residual>1.930</std-residual>
   <err-obs>13.321</err-obs> <err-adj>6.331</err-adj>
   </distance>
<direction> <from>1008</from> <to>1009</to>
   <obs>240.8919753086419462</obs> <adj>240.8905077958940240</adj> <stdev>7.9543607403100172</stdev>
   <qrr>0.367</qrr> <f>20.456</f> <std-residual>2.421</std-residual>
   <err-obs>-39.956</err-obs> <err-adj>-25.281</err-adj>
   </direction>
<distance> <from>1008</from> <to>1009</to>
   <obs>217.7310999999999979</obs> <adj>217.7419374078853025</adj> <stdev>2.8344080546849155</stdev>
   <qrr>0.170</qrr> <f>43.312</f> <std-residual>2.631</std-residual>
   <err-obs>15.969</err-obs> <err-adj>5.132</err-adj>
   </distance>
<direction> <from>1009</from> <to>04-1223</to>
   <obs>399.9984567901234414</obs> <adj>399.9972741700962615</adj> <stdev>7.0782914773097270</stdev>
   <qrr>0.499</qrr> <f>29.217</f> <std-residual>1.674</std-residual>
   <err-obs>-23.701</err-obs> <err-adj>-11.875</err-adj>
   </direction>
<direction> <from>1009</from> <to>1008</to>
   <obs>15.1966049382716051</obs> <adj>15.1986997983271444</adj> <stdev>7.4989857913881810</stdev>
   <qrr>0.438</qrr> <f>25.010</f> <std-residual>3.167</std-residual>
   <err-obs>47.866</err-obs> <err-adj>26.917</err-adj>
   </direction>
<distance> <from>1009</from> <to>1008</to>
   <obs>217.7403999999999940</obs> <adj>217.7419374078853025</adj> <stdev>2.8344080546849151</stdev>
   <qrr>0.170</qrr> <f>43.312</f> <std-residual>0.373</std-residual>
   <err-obs>2.265</err-obs> <err-adj>0.728</err-adj>
   </distance>
<direction> <from>1009</from> <to>1010</to>
   <obs>198.7969135802468941</obs> <adj>198.7960013402185666</adj> <stdev>7.5616256292247446</stdev>
   <qrr>0.428</qrr> <f>24.384</f> <std-residual>1.394</std-residual>
   <err-obs>-21.303</err-obs> <err-adj>-12.181</err-adj>
   </direction>
<distance> <from>1009</from> <to>1010</to>
   <obs>169.2747999999999990</obs> <adj>169.2779923854204185</adj> <stdev>2.8378998841161103</stdev>
   <qrr>0.169</qrr> <f>43.242</f> <std-residual>0.775</std-residual>
   <err-obs>4.710</err-obs> <err-adj>1.517</err-adj>
   </distance>
<direction> <from>1009</from> <to>04-1062</to>
   <obs>399.9990740740740307</obs> <adj>399.9990158387611814</adj> <stdev>7.1221895373251174</stdev>
   <qrr>0.493</qrr> <f>28.778</f> <std-residual>0.083</std-residual>
   <err-obs>-1.182</err-obs> <err-adj>-0.600</err-adj>
   </direction>
<direction> <from>1009</from> <to>1010</to>
   <obs>170.5669753086419860</obs> <adj>170.5675070490959797</adj> <stdev>7.5538235227837855</stdev>
   <qrr>0.429</qrr> <f>24.462</f> <std-residual>0.811</std-residual>
   <err-obs>12.383</err-obs> <err-adj>7.066</err-adj>
   </direction>
<distance> <from>1009</from> <to>1010</to>
   <obs>169.2718999999999880</obs> <adj>169.2779923854204185</adj> <stdev>2.8378998841161103</stdev>
   <qrr>0.169</qrr> <f>43.242</f> <std-residual>1.480</std-residual>
   <err-obs>8.988</err-obs> <err-adj>2.895</err-adj>
   </distance>
<direction> <from>1009</from> <to>1008</to>
   <obs>386.9706790123456130</obs> <adj>386.9702055072044686</adj> <stdev>7.5275764377748260</stdev>
   <qrr>0.433</qrr> <f>24.724</f> <std-residual>0.719</std-residual>
   <err-obs>-10.926</err-obs> <err-adj>-6.191</err-adj>
   </direction>
<distance> <from>1009</from> <to>1008</to>
   <obs>217.7373000000000047</obs> <adj>217.7419374078853025</adj> <stdev>2.8344080546849151</stdev>
   <qrr>0.170</qrr> <f>43.312</f> <std-residual>1.126</std-residual>
   <err-obs>6.833</err-obs> <err-adj>2.196</err-adj>
   </distance>
<direction> <from>1010</from> <to>504</to>
   <obs>0.0006172839506173</obs> <adj>399.9993375724611724</adj> <stdev>6.7988611899451703</stdev>
   <qrr>0.538</qrr> <f>32.011</f> <std-residual>1.745</std-residual>
   <err-obs>-23.797</err-obs> <err-adj>-11.000</err-adj>
   </direction>
<direction> <from>1010</from> <to>1009</to>
   <obs>20.9459876543209838</obs> <adj>20.9469022723745368</adj> <stdev>7.6815739743511706</stdev>
   <qrr>0.410</qrr> <f>23.184</f> <std-residual>1.429</std-residual>
   <err-obs>22.311</err-obs> <err-adj>13.165</err-adj>
   </direction>
<distance> <from>1010</from> <to>1009</to>
   <obs>169.2710999999999899</obs> <adj>169.2779923854204185</adj> <stdev>2.8378998841161094</stdev>
   <qrr>0.169</qrr> <f>43.242</f> <std-residual>1.674</std-residual>
   <err-obs>10.168</err-obs> <err-adj>3.276</err-adj>
   </distance>
<direction> <from>1010</from> <to>1011</to>
   <obs>158.5253086419753004</obs> <adj>158.5256737354112317</adj> <stdev>7.5633984041601456</stdev>
   <qrr>0.428</qrr> <f>24.366</f> <std-residual>0.558</std-residual>
   <err-obs>8.531</err-obs> <err-adj>4.880</err-adj>
   </direction>
<distance> <from>1010</from> <to>1011</to>
   <obs>216.9368000000000052</obs> <adj>216.9550192756297804</adj> <stdev>2.3023215535174244</stdev>
   <qrr>0.197</qrr> <f>53.954</f> <std-residual>4.105</std-residual>
   <err-obs>23.122</err-obs> <err-adj>4.902</err-adj>
   </distance>
<direction> <from>1011</from> <to>1010</to>
   <obs>399.9984567901234414</obs> <adj>399.9988171723800860</adj> <stdev>7.3816082233037044</stdev>
   <qrr>0.455</qrr> <f>26.184</f> <std-residual>0.534</std-residual>
   <err-obs>7.918</err-obs> <err-adj>4.315</err-adj>
   </direction>
<distance> <from>1011</from> <to>1010</to>
   <obs>216.9396000000000129</obs> <adj>216.9550192756297804</adj> <stdev>2.3023215535174248</stdev>
   <qrr>0.197</qrr> <f>53.954</f> <std-residual>3.474</std-residual>
   <err-obs>19.568</err-obs> <err-adj>4.149</err-adj>
   </distance>
<direction> <from>1011</from> <to>04-1062</to>
   <obs>89.3709876543209703</obs> <adj>89.3698961136352068</adj> <stdev>6.7176615401938298</stdev>
   <qrr>0.549</qrr> <f>32.823</f> <std-residual>1.474</std-residual>
   <err-obs>-19.892</err-obs> <err-adj>-8.977</err-adj>
   </direction>
<direction> <from>1011</from> <to>1001</to>
   <obs>161.3679012345679098</obs> <adj>161.3686323929970001</adj> <stdev>7.2628007476799636</stdev>
   <qrr>0.473</qrr> <f>27.372</f> <std-residual>1.064</std-residual>
   <err-obs>15.474</err-obs> <err-adj>8.162</err-adj>
   </direction>
<distance> <from>1011</from> <to>1001</to>
   <obs>237.2128999999999905</obs> <adj>237.2082704418430410</adj> <stdev>2.6868918530818364</stdev>
   <qrr>0.178</qrr> <f>46.262</f> <std-residual>1.098</std-residual>
   <err-obs>-6.509</err-obs> <err-adj>-1.880</err-adj>
   </distance>
<direction> <from>1011</from> <to>1001</to>
   <obs>0.0015432098765432</obs> <adj>0.0006807230016383</adj> <stdev>7.2225941859658542</stdev>
   <qrr>0.478</qrr> <f>27.774</f> <std-residual>1.247</std-residual>
   <err-obs>-18.031</err-obs> <err-adj>-9.406</err-adj>
   </direction>
<distance> <from>1011</from> <to>1001</to>
   <obs>237.2050999999999874</obs> <adj>237.2082704418430410</adj> <stdev>2.6868918530818364</stdev>
   <qrr>0.178</qrr> <f>46.262</f> <std-residual>0.752</std-residual>
   <err-obs>4.458</err-obs> <err-adj>1.287</err-adj>
   </distance>
<direction> <from>1011</from> <to>1012</to>
   <obs>201.6003086419753174</obs> <adj>201.5990023931578321</adj> <stdev>7.3746451545873928</stdev>
   <qrr>0.456</qrr> <f>26.254</f> <std-residual>1.934</std-residual>
   <err-obs>-28.637</err-obs> <err-adj>-15.574</err-adj>
   </direction>
<distance> <from>1011</from> <to>1012</to>
   <obs>244.0249000000000024</obs> <adj>244.0074509073199920</adj> <stdev>2.4874022967628227</stdev>
   <qrr>0.188</qrr> <f>50.252</f> <std-residual>4.023</std-residual>
   <err-obs>-23.188</err-obs> <err-adj>-5.739</err-adj>
   </distance>
<direction> <from>1011</from> <to>1010</to>
   <obs>238.6287037037037067</obs> <adj>238.6308655023847223</adj> <stdev>6.8939884087443088</stdev>
   <qrr>0.525</qrr> <f>31.060</f> <std-residual>2.984</std-residual>
   <err-obs>41.198</err-obs> <err-adj>19.580</err-adj>
   </direction>
<distance> <from>1011</from> <to>1010</to>
   <obs>216.9364999999999952</obs> <adj>216.9550192756297804</adj> <stdev>2.3023215535174248</stdev>
   <qrr>0.197</qrr> <f>53.954</f> <std-residual>4.173</std-residual>
   <err-obs>23.502</err-obs> <err-adj>4.983</err-adj>
   </distance>
<direction> <from>1011</from> <to>504</to>
   <obs>277.8185185185184878</obs> <adj>277.8185254555298229</adj> <stdev>6.0732572313313034</stdev>
   <qrr>0.631</qrr> <f>39.267</f> <std-residual>0.009</std-residual>
   <err-obs>0.110</err-obs> <err-adj>0.041</err-adj>
   </direction>
<direction> <from>1012</from> <to>1011</to>
   <obs>399.9969135802469395</obs> <adj>399.9932010233185338</adj> <stdev>7.1557101511341097</stdev>
   <qrr>0.488</qrr> <f>28.443</f> <std-residual>5.315</std-residual>
   <err-obs>-76.084</err-obs> <err-adj>-38.958</err-adj>
   </direction>
<distance> <from>1012</from> <to>1011</to>
   <obs>244.0264999999999986</obs> <adj>244.0074509073199920</adj> <stdev>2.4874022967628227</stdev>
   <qrr>0.188</qrr> <f>50.252</f> <std-residual>4.392</std-residual>
   <err-obs>-25.314</err-obs> <err-adj>-6.265</err-adj>
   </distance>
<direction> <from>1012</from> <to>1013</to>
   <obs>79.9243827160493794</obs> <adj>79.9238197171685414</adj> <stdev>8.1541826388083063</stdev>
   <qrr>0.335</qrr> <f>18.458</f> <std-residual>0.973</std-residual>
   <err-obs>-16.801</err-obs> <err-adj>-11.171</err-adj>
   </direction>
<distance> <from>1012</from> <to>1013</to>
   <obs>128.6556999999999960</obs> <adj>128.6548785334695992</adj> <stdev>3.2213207075949271</stdev>
   <qrr>0.146</qrr> <f>35.574</f> <std-residual>0.215</std-residual>
   <err-obs>-1.404</err-obs> <err-adj>-0.583</err-adj>
   </distance>
<direction> <from>1012</from> <to>504</to>
   <obs>280.2521604938270912</obs> <adj>280.2525237390804591</adj> <stdev>7.0806135378871291</stdev>
   <qrr>0.499</qrr> <f>29.194</f> <std-residual>0.514</std-residual>
   <err-obs>7.285</err-obs> <err-adj>3.652</err-adj>
   </direction>
<direction> <from>1012</from> <to>1010</to>
   <obs>330.8302469135801971</obs> <adj>330.8341592241361013</adj> <stdev>8.9809519500159052</stdev>
   <qrr>0.193</qrr> <f>10.190</f> <std-residual>8.896</std-residual>
   <err-obs>202.265</err-obs> <err-adj>163.142</err-adj>
   </direction>
<distance> <from>1012</from> <to>1010</to>
   <obs>134.7141000000000020</obs> <adj>134.7041549627296888</adj> <stdev>2.9454412516073418</stdev>
   <qrr>0.163</qrr> <f>41.091</f> <std-residual>2.461</std-residual>
   <err-obs>-15.230</err-obs> <err-adj>-5.285</err-adj>
   </distance>
<direction> <from>1013</from> <to>1012</to>
   <obs>0.0015432098765432</obs> <adj>0.0021623478647124</adj> <stdev>8.3209471514952451</stdev>
   <qrr>0.308</qrr> <f>16.791</f> <std-residual>1.116</std-residual>
   <err-obs>20.127</err-obs> <err-adj>13.935</err-adj>
   </direction>
<distance> <from>1013</from> <to>1012</to>
   <obs>128.6517000000000053</obs> <adj>128.6548785334695992</adj> <stdev>3.2213207075949271</stdev>
   <qrr>0.146</qrr> <f>35.574</f> <std-residual>0.831</std-residual>
   <err-obs>5.434</err-obs> <err-adj>2.256</err-adj>
   </distance>
<direction> <from>1013</from> <to>04-1062</to>
   <obs>47.6172839506172849</obs> <adj>47.6183953294928699</adj> <stdev>7.1276943487983893</stdev>
   <qrr>0.492</qrr> <f>28.723</f> <std-residual>1.585</std-residual>
   <err-obs>22.591</err-obs> <err-adj>11.477</err-adj>
   </direction>
<direction> <from>1013</from> <to>1014</to>
   <obs>215.7330246913580254</obs> <adj>215.7312941744942805</adj> <stdev>8.1494021918570105</stdev>
   <qrr>0.336</qrr> <f>18.506</f> <std-residual>2.986</std-residual>
   <err-obs>-51.523</err-obs> <err-adj>-34.218</err-adj>
   </direction>
<distance> <from>1013</from> <to>1014</to>
   <obs>216.8937999999999988</obs> <adj>216.8970221826182012</adj> <stdev>3.1915284216881252</stdev>
   <qrr>0.148</qrr> <f>36.169</f> <std-residual>0.837</std-residual>
   <err-obs>5.438</err-obs> <err-adj>2.215</err-adj>
   </distance>
<direction> <from>1014</from> <to>504</to>
   <obs>0.0015432098765432</obs> <adj>399.9963225113069143</adj> <stdev>5.9291481191441697</stdev>
   <qrr>0.648</qrr> <f>40.709</f> <std-residual>6.483</std-residual>
   <err-obs>-80.510</err-obs> <err-adj>-28.303</err-adj>
   </direction>
<direction> <from>1014</from> <to>1013</to>
   <obs>14.5623456790123456</obs> <adj>14.5641170301712162</adj> <stdev>7.7359125898320933</stdev>
   <qrr>0.402</qrr> <f>22.641</f> <std-residual>2.795</std-residual>
   <err-obs>44.112</err-obs> <err-adj>26.399</err-adj>
   </direction>
<distance> <from>1014</from> <to>1013</to>
   <obs>216.8978999999999928</obs> <adj>216.8970221826182012</adj> <stdev>3.1915284216881252</stdev>
   <qrr>0.148</qrr> <f>36.169</f> <std-residual>0.228</std-residual>
   <err-obs>-1.481</err-obs> <err-adj>-0.604</err-adj>
   </distance>
<direction> <from>1014</from> <to>04-1138</to>
   <obs>104.1626543209876559</obs> <adj>104.1672439163433523</adj> <stdev>5.8959429915011814</stdev>
   <qrr>0.652</qrr> <f>41.041</f> <std-residual>5.682</std-residual>
   <err-obs>70.352</err-obs> <err-adj>24.456</err-adj>
   </direction>
<direction> <from>1014</from> <to>1015</to>
   <obs>121.7546296296296191</obs> <adj>121.7534893816846875</adj> <stdev>7.6247899998294413</stdev>
   <qrr>0.419</qrr> <f>23.752</f> <std-residual>1.762</std-residual>
   <err-obs>-27.238</err-obs> <err-adj>-15.835</err-adj>
   </direction>
<distance> <from>1014</from> <to>1015</to>
   <obs>190.4556000000000040</obs> <adj>190.4568004063992817</adj> <stdev>3.2037404573537303</stdev>
   <qrr>0.147</qrr> <f>35.925</f> <std-residual>0.313</std-residual>
   <err-obs>2.037</err-obs> <err-adj>0.836</err-adj>
   </distance>
<direction> <from>1015</from> <to>504</to>
   <obs>0.0061728395061728</obs> <adj>0.0006613217543704</adj> <stdev>5.0162496827257188</stdev>
   <qrr>0.748</qrr> <f>49.838</f> <std-residual>6.371</std-residual>
   <err-obs>-73.647</err-obs> <err-adj>-18.532</err-adj>
   </direction>
<direction> <from>1015</from> <to>04-1062</to>
   <obs>47.0231481481481453</obs> <adj>47.0234779130193132</adj> <stdev>4.9685657591438170</stdev>
   <qrr>0.753</qrr> <f>50.314</f> <std-residual>0.380</std-residual>
   <err-obs>4.379</err-obs> <err-adj>1.081</err-adj>
   </direction>
<direction> <from>1015</from> <to>1001</to>
   <obs>59.2984567901234527</obs> <adj>59.3001458063185254</adj> <stdev>6.7542014117423514</stdev>
   <qrr>0.544</qrr> <f>32.458</f> <std-residual>2.290</std-residual>
   <err-obs>31.059</err-obs> <err-adj>14.169</err-adj>
   </direction>
<distance> <from>1015</from> <to>1001</to>
   <obs>424.8901999999999930</obs> <adj>424.8921417463799344</adj> <stdev>3.1079817034364483</stdev>
   <qrr>0.153</qrr> <f>37.840</f> <std-residual>0.496</std-residual>
   <err-obs>3.164</err-obs> <err-adj>1.223</err-adj>
   </distance>
<direction> <from>1015</from> <to>04-1138</to>
   <obs>105.2824074074073906</obs> <adj>105.2849680006757325</adj> <stdev>5.2097187316903861</stdev>
   <qrr>0.729</qrr> <f>47.903</f> <std-residual>3.000</std-residual>
   <err-obs>35.145</err-obs> <err-adj>9.539</err-adj>
   </direction>
<direction> <from>1015</from> <to>1014</to>
   <obs>324.6209876543209703</obs> <adj>324.6219197977382009</adj> <stdev>7.7260170589814674</stdev>
   <qrr>0.403</qrr> <f>22.740</f> <std-residual>1.468</std-residual>
   <err-obs>23.125</err-obs> <err-adj>13.804</err-adj>
   </direction>
<distance> <from>1015</from> <to>1014</to>
   <obs>190.4569999999999936</obs> <adj>190.4568004063992817</adj> <stdev>3.2037404573537303</stdev>
   <qrr>0.147</qrr> <f>35.925</f> <std-residual>0.052</std-residual>
   <err-obs>-0.339</err-obs> <err-adj>-0.139</err-adj>
   </distance>
<direction> <from>1001</from> <to>1015</to>
   <obs>0.0030864197530864</obs> <adj>0.0012857784266411</adj> <stdev>6.7990612618341135</stdev>
   <qrr>0.538</qrr> <f>32.009</f> <std-residual>2.456</std-residual>
   <err-obs>-33.486</err-obs> <err-adj>-15.480</err-adj>
   </direction>
<distance> <from>1001</from> <to>1015</to>
   <obs>424.8888999999999783</obs> <adj>424.8921417463799344</adj> <stdev>3.1079817034364483</stdev>
   <qrr>0.153</qrr> <f>37.840</f> <std-residual>0.828</std-residual>
   <err-obs>5.283</err-obs> <err-adj>2.041</err-adj>
   </distance>
<direction> <from>1001</from> <to>1011</to>
   <obs>60.8734567901234556</obs> <adj>60.8756152276969900</adj> <stdev>6.8350555887951998</stdev>
   <qrr>0.533</qrr> <f>31.649</f> <std-residual>2.957</std-residual>
   <err-obs>40.510</err-obs> <err-adj>18.925</err-adj>
   </direction>
<distance> <from>1001</from> <to>1011</to>
   <obs>237.2115000000000009</obs> <adj>237.2082704418430410</adj> <stdev>2.6868918530818364</stdev>
   <qrr>0.178</qrr> <f>46.262</f> <std-residual>0.766</std-residual>
   <err-obs>-4.541</err-obs> <err-adj>-1.311</err-adj>
   </distance>
<direction> <from>1001</from> <to>04-1223</to>
   <obs>157.8811728395061778</obs> <adj>157.8783511285961936</adj> <stdev>5.0222639173620891</stdev>
   <qrr>0.748</qrr> <f>49.777</f> <std-residual>3.263</std-residual>
   <err-obs>-37.735</err-obs> <err-adj>-9.518</err-adj>
   </direction>
<direction> <from>1001</from> <to>04-1138</to>
   <obs>257.2515432098765586</obs> <adj>257.2546861821322182</adj> <stdev>5.6130346268119879</stdev>
   <qrr>0.685</qrr> <f>43.870</f> <std-residual>3.798</std-residual>
   <err-obs>45.887</err-obs> <err-adj>14.457</err-adj>
   </direction>
<direction> <from>1001</from> <to>04-1123</to>
   <obs>370.3540123456789388</obs> <adj>370.3533332880861622</adj> <stdev>5.3173945964879827</stdev>
   <qrr>0.717</qrr> <f>46.826</f> <std-residual>0.802</std-residual>
   <err-obs>-9.467</err-obs> <err-adj>-2.677</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>04-1053</to>
   <obs>399.9959876543209703</obs> <adj>0.0117597179770334</adj> <stdev>4.2242974140610299</stdev>
   <qrr>0.822</qrr> <f>57.757</f> <std-residual>17.401</std-residual>
   <err-obs>191.979</err-obs> <err-adj>34.258</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>504</to>
   <obs>52.6975308641975317</obs> <adj>52.7073428890983635</adj> <stdev>4.2242974140610299</stdev>
   <qrr>0.822</qrr> <f>57.757</f> <std-residual>10.825</std-residual>
   <err-obs>119.433</err-obs> <err-adj>21.312</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>04-1057</to>
   <obs>57.2654320987654302</obs> <adj>57.2103112097206790</adj> <stdev>4.2242974140610299</stdev>
   <qrr>0.822</qrr> <f>57.757</f> <std-residual>60.813</std-residual>
   <err-obs>-670.935</err-obs> <err-adj>-119.726</err-adj>
   </direction>
<distance> <from>04-1057/1</from> <to>04-1057</to>
   <obs>30.5900999999999996</obs> <adj>30.6594259568153227</adj> <stdev>0.0000000000000000</stdev>
   <qrr>0.250</qrr> <f>100.000</f> <std-residual>13.865</std-residual>
   <err-obs>69.326</err-obs> <err-adj>0.000</err-adj>
   </distance>
<direction> <from>04-1057/1</from> <to>1016</to>
   <obs>184.3293209876543131</obs> <adj>184.3357601838819733</adj> <stdev>6.7909657679204587</stdev>
   <qrr>0.539</qrr> <f>32.090</f> <std-residual>8.772</std-residual>
   <err-obs>119.504</err-obs> <err-adj>55.112</err-adj>
   </direction>
<distance> <from>04-1057/1</from> <to>1016</to>
   <obs>66.1503000000000014</obs> <adj>66.1536008111951048</adj> <stdev>2.8596108755046217</stdev>
   <qrr>0.168</qrr> <f>42.808</f> <std-residual>0.805</std-residual>
   <err-obs>4.905</err-obs> <err-adj>1.605</err-adj>
   </distance>
<direction> <from>04-1057/1</from> <to>04-1123</to>
   <obs>254.4805555555555259</obs> <adj>254.4933945836681914</adj> <stdev>4.2242974140610299</stdev>
   <qrr>0.822</qrr> <f>57.757</f> <std-residual>14.165</std-residual>
   <err-obs>156.278</err-obs> <err-adj>27.887</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>04-1121</to>
   <obs>260.8456790123456699</obs> <adj>260.8559375884931910</adj> <stdev>4.2242974140610299</stdev>
   <qrr>0.822</qrr> <f>57.757</f> <std-residual>11.318</std-residual>
   <err-obs>124.868</err-obs> <err-adj>22.282</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>04-1054</to>
   <obs>256.7629629629628880</obs> <adj>256.7644834471427657</adj> <stdev>5.2583789750735992</stdev>
   <qrr>0.723</qrr> <f>47.416</f> <std-residual>1.788</std-residual>
   <err-obs>21.016</err-obs> <err-adj>5.811</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>504</to>
   <obs>350.9419753086419291</obs> <adj>350.9455678016526008</adj> <stdev>5.2583789750735992</stdev>
   <qrr>0.723</qrr> <f>47.416</f> <std-residual>4.224</std-residual>
   <err-obs>49.655</err-obs> <err-adj>13.730</err-adj>
   </direction>
<direction> <from>04-1057/1</from> <to>1016</to>
   <obs>82.5817901234567699</obs> <adj>82.5739850964362319</adj> <stdev>6.9896312498918487</stdev>
   <qrr>0.511</qrr> <f>30.104</f> <std-residual>10.914</std-residual>
   <err-obs>-152.606</err-obs> <err-adj>-74.555</err-adj>
   </direction>
<distance> <from>04-1057/1</from> <to>1016</to>
   <obs>66.1514999999999986</obs> <adj>66.1536008111951048</adj> <stdev>2.8596108755046217</stdev>
   <qrr>0.168</qrr> <f>42.808</f> <std-residual>0.512</std-residual>
   <err-obs>3.122</err-obs> <err-adj>1.021</err-adj>
   </distance>
<direction> <from>04-1057/1</from> <to>04-1137</to>
   <obs>112.4620370370370210</obs> <adj>112.4647290868670098</adj> <stdev>5.2583789750735992</stdev>
   <qrr>0.723</qrr> <f>47.416</f> <std-residual>3.165</std-residual>
   <err-obs>37.209</err-obs> <err-adj>10.288</err-adj>
   </direction>
<direction> <from>1016</from> <to>04-1057/1</to>
   <obs>0.0015432098765432</obs> <adj>0.0033692765497918</adj> <stdev>7.0355949378719167</stdev>
   <qrr>0.505</qrr> <f>29.644</f> <std-residual>2.570</std-residual>
   <err-obs>36.159</err-obs> <err-adj>17.899</err-adj>
   </direction>
<distance> <from>1016</from> <to>04-1057/1</to>
   <obs>66.1505999999999972</obs> <adj>66.1536008111951048</adj> <stdev>2.8596108755046226</stdev>
   <qrr>0.168</qrr> <f>42.808</f> <std-residual>0.732</std-residual>
   <err-obs>4.459</err-obs> <err-adj>1.459</err-adj>
   </distance>
<direction> <from>1016</from> <to>04-1062</to>
   <obs>115.3564814814814667</obs> <adj>115.3552107219258573</adj> <stdev>5.2611900380055436</stdev>
   <qrr>0.723</qrr> <f>47.388</f> <std-residual>1.494</std-residual>
   <err-obs>-17.571</err-obs> <err-adj>-4.864</err-adj>
   </direction>
<direction> <from>1016</from> <to>04-1138</to>
   <obs>194.5808641975308717</obs> <adj>194.5840536622469870</adj> <stdev>5.2941016757681991</stdev>
   <qrr>0.720</qrr> <f>47.059</f> <std-residual>3.760</std-residual>
   <err-obs>44.315</err-obs> <err-adj>12.420</err-adj>
   </direction>
<direction> <from>1016</from> <to>04-1121</to>
   <obs>278.8209876543209589</obs> <adj>278.8172428824872213</adj> <stdev>5.3271750297136578</stdev>
   <qrr>0.716</qrr> <f>46.728</f> <std-residual>4.425</std-residual>
   <err-obs>-52.286</err-obs> <err-adj>-14.838</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>504</to>
   <obs>0.0000000000000000</obs> <adj>0.0017680725145889</adj> <stdev>4.3758165163070100</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>1.966</std-residual>
   <err-obs>21.868</err-obs> <err-adj>4.187</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1061</to>
   <obs>136.4907407407407334</obs> <adj>136.4893463078036291</adj> <stdev>4.3758165163070100</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>1.551</std-residual>
   <err-obs>-17.247</err-obs> <err-adj>-3.302</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1138</to>
   <obs>192.7067901234567842</obs> <adj>192.7036741333578505</adj> <stdev>4.3758165163070100</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>3.465</std-residual>
   <err-obs>-38.539</err-obs> <err-adj>-7.379</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>04-1123</to>
   <obs>250.9753086419753174</obs> <adj>250.9760888168413544</adj> <stdev>4.3758165163070100</stdev>
   <qrr>0.809</qrr> <f>56.242</f> <std-residual>0.868</std-residual>
   <err-obs>9.649</err-obs> <err-adj>1.848</err-adj>
   </direction>
<direction> <from>04-1125</from> <to>1003</to>
   <obs>309.3117283950617207</obs> <adj>309.3124176362625803</adj> <stdev>5.0558185716389072</stdev>
   <qrr>0.744</qrr> <f>49.442</f> <std-residual>0.799</std-residual>
   <err-obs>9.259</err-obs> <err-adj>2.367</err-adj>
   </direction>
<distance> <from>04-1125</from> <to>1003</to>
   <obs>1007.3685000000000400</obs> <adj>1007.3564303665368698</adj> <stdev>2.0037499417444544</stdev>
   <qrr>0.210</qrr> <f>59.925</f> <std-residual>2.635</std-residual>
   <err-obs>-14.379</err-obs> <err-adj>-2.309</err-adj>
   </distance>
<direction> <from>04-1125</from> <to>1002</to>
   <obs>313.7932098765431306</obs> <adj>313.7944828109976925</adj> <stdev>5.5901876713641485</stdev>
   <qrr>0.687</qrr> <f>44.098</f> <std-residual>1.535</std-residual>
   <err-obs>18.515</err-obs> <err-adj>5.786</err-adj>
   </direction>
<distance> <from>04-1125</from> <to>1002</to>
   <obs>730.4139999999999873</obs> <adj>730.4136232330042731</adj> <stdev>2.3702422455566103</stdev>
   <qrr>0.194</qrr> <f>52.595</f> <std-residual>0.086</std-residual>
   <err-obs>-0.486</err-obs> <err-adj>-0.109</err-adj>
   </distance>
<direction> <from>1002</from> <to>04-1125</to>
   <obs>0.0046296296296296</obs> <adj>0.0058263806260261</adj> <stdev>6.5361561594929798</stdev>
   <qrr>0.573</qrr> <f>34.638</f> <std-residual>1.581</std-residual>
   <err-obs>20.893</err-obs> <err-adj>8.926</err-adj>
   </direction>
<distance> <from>1002</from> <to>04-1125</to>
   <obs>730.4116999999999962</obs> <adj>730.4136232330042731</adj> <stdev>2.3702422455566108</stdev>
   <qrr>0.194</qrr> <f>52.595</f> <std-residual>0.437</std-residual>
   <err-obs>2.481</err-obs> <err-adj>0.557</err-adj>
   </distance>
<direction> <from>1002</from> <to>04-1138</to>
   <obs>61.0200617283950635</obs> <adj>61.0210214761386638</adj> <stdev>5.4356775978748990</stdev>
   <qrr>0.705</qrr> <f>45.643</f> <std-residual>1.143</std-residual>
   <err-obs>13.622</err-obs> <err-adj>4.025</err-adj>
   </direction>
<direction> <from>1002</from> <to>1003</to>
   <obs>183.9197530864197461</obs> <adj>183.9193775950121221</adj> <stdev>7.9289610235097516</stdev>
   <qrr>0.371</qrr> <f>20.710</f> <std-residual>0.616</std-residual>
   <err-obs>-10.112</err-obs> <err-adj>-6.358</err-adj>
   </direction>
<distance> <from>1002</from> <to>1003</to>
   <obs>283.4513999999999783</obs> <adj>283.4482597109938524</adj> <stdev>2.5811719624078329</stdev>
   <qrr>0.183</qrr> <f>48.377</f> <std-residual>0.733</std-residual>
   <err-obs>-4.281</err-obs> <err-adj>-1.141</err-adj>
   </distance>
<direction> <from>1002</from> <to>504</to>
   <obs>305.7623456790123555</obs> <adj>305.7605646716800152</adj> <stdev>5.6250657125991061</stdev>
   <qrr>0.684</qrr> <f>43.749</f> <std-residual>2.154</std-residual>
   <err-obs>-26.054</err-obs> <err-adj>-8.244</err-adj>
   </direction>
<direction> <from>1003</from> <to>04-1125</to>
   <obs>0.0006172839506173</obs> <adj>399.9997921073859857</adj> <stdev>6.2633969251486379</stdev>
   <qrr>0.608</qrr> <f>37.366</f> <std-residual>1.059</std-residual>
   <err-obs>-13.579</err-obs> <err-adj>-5.327</err-adj>
   </direction>
<distance> <from>1003</from> <to>04-1125</to>
   <obs>1007.3570999999999458</obs> <adj>1007.3564303665368698</adj> <stdev>2.0037499417444544</stdev>
   <qrr>0.210</qrr> <f>59.925</f> <std-residual>0.146</std-residual>
   <err-obs>-0.798</err-obs> <err-adj>-0.128</err-adj>
   </distance>
<direction> <from>1003</from> <to>04-1138</to>
   <obs>58.9953703703703738</obs> <adj>58.9977652819604401</adj> <stdev>5.8643677623444326</stdev>
   <qrr>0.656</qrr> <f>41.356</f> <std-residual>2.957</std-residual>
   <err-obs>36.503</err-obs> <err-adj>12.554</err-adj>
   </direction>
<direction> <from>1003</from> <to>04-1062</to>
   <obs>371.7592592592591814</obs> <adj>371.7576895242337400</adj> <stdev>5.9529575347058534</stdev>
   <qrr>0.646</qrr> <f>40.470</f> <std-residual>1.954</std-residual>
   <err-obs>-24.313</err-obs> <err-adj>-8.616</err-adj>
   </direction>
<direction> <from>1006</from> <to>04-1061</to>
   <obs>0.0006172839506173</obs> <adj>0.0017847085069887</adj> <stdev>6.0817843658342596</stdev>
   <qrr>0.630</qrr> <f>39.182</f> <std-residual>1.471</std-residual>
   <err-obs>18.527</err-obs> <err-adj>6.853</err-adj>
   </direction>
<direction> <from>1006</from> <to>1017</to>
   <obs>213.4290123456789843</obs> <adj>213.4215783905866601</adj> <stdev>8.5046006432425845</stdev>
   <qrr>0.277</qrr> <f>14.954</f> <std-residual>14.132</std-residual>
   <err-obs>-268.648</err-obs> <err-adj>-194.308</err-adj>
   </direction>
<distance> <from>1006</from> <to>1017</to>
   <obs>180.5689000000000135</obs> <adj>180.5812205996644195</adj> <stdev>3.4630809984518613</stdev>
   <qrr>0.130</qrr> <f>30.738</f> <std-residual>3.416</std-residual>
   <err-obs>23.681</err-obs> <err-adj>11.360</err-adj>
   </distance>
<direction> <from>1006</from> <to>1016</to>
   <obs>214.8663580246913511</obs> <adj>214.8711584094813816</adj> <stdev>6.4044682230242254</stdev>
   <qrr>0.590</qrr> <f>35.955</f> <std-residual>6.250</std-residual>
   <err-obs>81.386</err-obs> <err-adj>33.382</err-adj>
   </direction>
<direction> <from>1006</from> <to>504</to>
   <obs>296.5114197530864431</obs> <adj>296.5128858988323941</adj> <stdev>5.7267649789864761</stdev>
   <qrr>0.672</qrr> <f>42.732</f> <std-residual>1.788</std-residual>
   <err-obs>21.816</err-obs> <err-adj>7.155</err-adj>
   </direction>
<direction> <from>1017</from> <to>1006</to>
   <obs>0.0006172839506173</obs> <adj>0.0019832920144413</adj> <stdev>8.8886272012594176</stdev>
   <qrr>0.210</qrr> <f>11.114</f> <std-residual>2.981</std-residual>
   <err-obs>65.072</err-obs> <err-adj>51.412</err-adj>
   </direction>
<distance> <from>1017</from> <to>1006</to>
   <obs>180.5698999999999899</obs> <adj>180.5812205996644195</adj> <stdev>3.4630809984518613</stdev>
   <qrr>0.130</qrr> <f>30.738</f> <std-residual>3.139</std-residual>
   <err-obs>21.759</err-obs> <err-adj>10.438</err-adj>
   </distance>
<direction> <from>1017</from> <to>1018</to>
   <obs>208.4074074074074190</obs> <adj>208.4060413993435930</adj> <stdev>8.8886272012594176</stdev>
   <qrr>0.210</qrr> <f>11.114</f> <std-residual>2.981</std-residual>
   <err-obs>-65.072</err-obs> <err-adj>-51.412</err-adj>
   </direction>
<distance> <from>1017</from> <to>1018</to>
   <obs>165.6633999999999958</obs> <adj>165.6720980399944949</adj> <stdev>3.4724506036980642</stdev>
   <qrr>0.129</qrr> <f>30.551</f> <std-residual>2.418</std-residual>
   <err-obs>16.802</err-obs> <err-adj>8.104</err-adj>
   </distance>
<direction> <from>1018</from> <to>504</to>
   <obs>0.0015432098765432</obs> <adj>0.0084826960902507</adj> <stdev>6.2914126802370332</stdev>
   <qrr>0.604</qrr> <f>37.086</f> <std-residual>8.928</std-residual>
   <err-obs>114.858</err-obs> <err-adj>45.463</err-adj>
   </direction>
<direction> <from>1018</from> <to>04-1061</to>
   <obs>97.6975308641975317</obs> <adj>97.6923686487406826</adj> <stdev>5.9419348878090084</stdev>
   <qrr>0.647</qrr> <f>40.581</f> <std-residual>6.418</std-residual>
   <err-obs>-79.795</err-obs> <err-adj>-28.173</err-adj>
   </direction>
<direction> <from>1018</from> <to>1017</to>
   <obs>117.6404320987654302</obs> <adj>117.6359556513717024</adj> <stdev>8.5365304871436187</stdev>
   <qrr>0.271</qrr> <f>14.635</f> <std-residual>8.595</std-residual>
   <err-obs>-165.014</err-obs> <err-adj>-120.250</err-adj>
   </direction>
<distance> <from>1018</from> <to>1017</to>
   <obs>165.6644000000000005</obs> <adj>165.6720980399944949</adj> <stdev>3.4724506036980634</stdev>
   <qrr>0.129</qrr> <f>30.551</f> <std-residual>2.140</std-residual>
   <err-obs>14.870</err-obs> <err-adj>7.172</err-adj>
   </distance>
<direction> <from>1018</from> <to>1019</to>
   <obs>222.2669753086419746</obs> <adj>222.2696744852788413</adj> <stdev>7.9089880417618943</stdev>
   <qrr>0.374</qrr> <f>20.910</f> <std-residual>4.411</std-residual>
   <err-obs>72.078</err-obs> <err-adj>45.086</err-adj>
   </direction>
<distance> <from>1018</from> <to>1019</to>
   <obs>204.8138999999999896</obs> <adj>204.8417840679100550</adj> <stdev>3.3334219195060895</stdev>
   <qrr>0.139</qrr> <f>33.332</f> <std-residual>7.482</std-residual>
   <err-obs>50.193</err-obs> <err-adj>22.309</err-adj>
   </distance>
<direction> <from>1019</from> <to>1018</to>
   <obs>399.9913580246913511</obs> <adj>399.9906042440335909</adj> <stdev>7.9353818817421811</stdev>
   <qrr>0.370</qrr> <f>20.646</f> <std-residual>1.239</std-residual>
   <err-obs>-20.356</err-obs> <err-adj>-12.818</err-adj>
   </direction>
<distance> <from>1019</from> <to>1018</to>
   <obs>204.8086999999999875</obs> <adj>204.8417840679100550</adj> <stdev>3.3334219195060895</stdev>
   <qrr>0.139</qrr> <f>33.332</f> <std-residual>8.878</std-residual>
   <err-obs>59.554</err-obs> <err-adj>26.470</err-adj>
   </distance>
<direction> <from>1019</from> <to>04-1062</to>
   <obs>30.4475308641975317</obs> <adj>30.4434682430667678</adj> <stdev>5.1083203410525062</stdev>
   <qrr>0.739</qrr> <f>48.917</f> <std-residual>4.726</std-residual>
   <err-obs>-54.971</err-obs> <err-adj>-14.345</err-adj>
   </direction>
<direction> <from>1019</from> <to>04-1138</to>
   <obs>110.6858024691358082</obs> <adj>110.6824555496284432</adj> <stdev>5.0531963003800184</stdev>
   <qrr>0.745</qrr> <f>49.468</f> <std-residual>3.879</std-residual>
   <err-obs>-44.946</err-obs> <err-adj>-11.477</err-adj>
   </direction>
<direction> <from>1019</from> <to>04-1137</to>
   <obs>150.6518518518518306</obs> <adj>150.6527359876034211</adj> <stdev>5.2326077128167254</stdev>
   <qrr>0.726</qrr> <f>47.674</f> <std-residual>1.038</std-residual>
   <err-obs>12.175</err-obs> <err-adj>3.333</err-adj>
   </direction>
<direction> <from>1019</from> <to>1020</to>
   <obs>155.1543209876543301</obs> <adj>155.1616001731986216</adj> <stdev>7.6800435771252467</stdev>
   <qrr>0.410</qrr> <f>23.200</f> <std-residual>11.366</std-residual>
   <err-obs>177.468</err-obs> <err-adj>104.676</err-adj>
   </direction>
<distance> <from>1019</from> <to>1020</to>
   <obs>378.1764999999999759</obs> <adj>378.1956624525753341</adj> <stdev>3.4151126241753813</stdev>
   <qrr>0.133</qrr> <f>31.698</f> <std-residual>5.247</std-residual>
   <err-obs>35.920</err-obs> <err-adj>16.757</err-adj>
   </distance>
<direction> <from>1020</from> <to>1019</to>
   <obs>0.0092592592592593</obs> <adj>0.0143183591473984</adj> <stdev>7.5099604338129549</stdev>
   <qrr>0.436</qrr> <f>24.900</f> <std-residual>7.662</std-residual>
   <err-obs>116.033</err-obs> <err-adj>65.442</err-adj>
   </direction>
<distance> <from>1020</from> <to>1019</to>
   <obs>378.1759000000000128</obs> <adj>378.1956624525753341</adj> <stdev>3.4151126241753813</stdev>
   <qrr>0.133</qrr> <f>31.698</f> <std-residual>5.411</std-residual>
   <err-obs>37.044</err-obs> <err-adj>17.282</err-adj>
   </distance>
<direction> <from>1020</from> <to>504</to>
   <obs>21.3904320987654337</obs> <adj>21.3899868741496562</adj> <stdev>5.7266480716404091</stdev>
   <qrr>0.672</qrr> <f>42.734</f> <std-residual>0.543</std-residual>
   <err-obs>-6.625</err-obs> <err-adj>-2.173</err-adj>
   </direction>
<direction> <from>1020</from> <to>04-1062</to>
   <obs>72.2336419753086432</obs> <adj>72.2347554158924225</adj> <stdev>5.9196578134729920</stdev>
   <qrr>0.650</qrr> <f>40.803</f> <std-residual>1.382</std-residual>
   <err-obs>17.141</err-obs> <err-adj>6.007</err-adj>
   </direction>
<direction> <from>1020</from> <to>1021</to>
   <obs>322.1342592592592382</obs> <adj>322.1285319434031180</adj> <stdev>7.5710279284904871</stdev>
   <qrr>0.427</qrr> <f>24.290</f> <std-residual>8.767</std-residual>
   <err-obs>-134.193</err-obs> <err-adj>-76.920</err-adj>
   </direction>
<distance> <from>1020</from> <to>1021</to>
   <obs>362.1809999999999832</obs> <adj>362.1979125985835708</adj> <stdev>3.4551117855089251</stdev>
   <qrr>0.131</qrr> <f>30.898</f> <std-residual>4.680</std-residual>
   <err-obs>32.369</err-obs> <err-adj>15.457</err-adj>
   </distance>
<direction> <from>1021</from> <to>1020</to>
   <obs>399.9990740740740307</obs> <adj>399.9924893332795932</adj> <stdev>7.7354170307453458</stdev>
   <qrr>0.402</qrr> <f>22.646</f> <std-residual>10.390</std-residual>
   <err-obs>-163.949</err-obs> <err-adj>-98.102</err-adj>
   </direction>
<distance> <from>1021</from> <to>1020</to>
   <obs>362.1793000000000120</obs> <adj>362.1979125985835708</adj> <stdev>3.4551117855089251</stdev>
   <qrr>0.131</qrr> <f>30.898</f> <std-residual>5.150</std-residual>
   <err-obs>35.623</err-obs> <err-adj>17.010</err-adj>
   </distance>
<direction> <from>1021</from> <to>04-1138</to>
   <obs>22.3000000000000007</obs> <adj>22.2996148368433396</adj> <stdev>5.3982895271730049</stdev>
   <qrr>0.709</qrr> <f>46.017</f> <std-residual>0.458</std-residual>
   <err-obs>-5.436</err-obs> <err-adj>-1.584</err-adj>
   </direction>
<direction> <from>1021</from> <to>04-1121</to>
   <obs>129.4706790123456699</obs> <adj>129.4764780217753355</adj> <stdev>7.0189674816551912</stdev>
   <qrr>0.507</qrr> <f>29.810</f> <std-residual>8.141</std-residual>
   <err-obs>114.302</err-obs> <err-adj>56.312</err-adj>
   </direction>
<distance> <from>1021</from> <to>04-1121</to>
   <obs>1167.8070000000000164</obs> <adj>1167.8710996171735133</adj> <stdev>4.3939530257250512</stdev>
   <qrr>0.057</qrr> <f>12.121</f> <std-residual>26.864</std-residual>
   <err-obs>281.476</err-obs> <err-adj>217.376</err-adj>
   </distance>
<direction> <from>1021</from> <to>04-1061</to>
   <obs>388.3740740740740875</obs> <adj>388.3752449685955526</adj> <stdev>5.5626968131286780</stdev>
   <qrr>0.691</qrr> <f>44.373</f> <std-residual>1.409</std-residual>
   <err-obs>16.956</err-obs> <err-adj>5.247</err-adj>
   </direction>
<direction> <from>1003</from> <to>1002</to>
   <obs>399.9589506172839606</obs> <adj>399.9602909402816522</adj> <stdev>7.3258813567538530</stdev>
   <qrr>0.463</qrr> <f>26.741</f> <std-residual>1.969</std-residual>
   <err-obs>28.929</err-obs> <err-adj>15.526</err-adj>
   </direction>
<distance> <from>1003</from> <to>1002</to>
   <obs>283.4418999999999755</obs> <adj>283.4482597109938524</adj> <stdev>2.5811719624078329</stdev>
   <qrr>0.183</qrr> <f>48.377</f> <std-residual>1.485</std-residual>
   <err-obs>8.670</err-obs> <err-adj>2.311</err-adj>
   </distance>
<direction> <from>1003</from> <to>04-1125</to>
   <obs>11.5663580246913575</obs> <adj>11.5646745511604170</adj> <stdev>5.6240344169843697</stdev>
   <qrr>0.684</qrr> <f>43.760</f> <std-residual>2.036</std-residual>
   <err-obs>-24.623</err-obs> <err-adj>-7.788</err-adj>
   </direction>
<distance> <from>1003</from> <to>04-1125</to>
   <obs>1007.3405999999999949</obs> <adj>1007.3564303665368698</adj> <stdev>2.0037499417444544</stdev>
   <qrr>0.210</qrr> <f>59.925</f> <std-residual>3.456</std-residual>
   <err-obs>18.859</err-obs> <err-adj>3.029</err-adj>
   </distance>
<direction> <from>1003</from> <to>04-1138</to>
   <obs>70.5623456790123527</obs> <adj>70.5626477257348625</adj> <stdev>5.5065720410892753</stdev>
   <qrr>0.697</qrr> <f>44.934</f> <std-residual>0.362</std-residual>
   <err-obs>4.335</err-obs> <err-adj>1.314</err-adj>
   </direction>
<direction> <from>1003</from> <to>04-1062</to>
   <obs>383.3225308641974607</obs> <adj>383.3225719680081625</adj> <stdev>5.6269649149973349</stdev>
   <qrr>0.683</qrr> <f>43.730</f> <std-residual>0.050</std-residual>
   <err-obs>0.601</err-obs> <err-adj>0.190</err-adj>
   </direction>
<direction> <from>1003</from> <to>04-1125</to>
   <obs>0.0006172839506173</obs> <adj>399.9997921073859857</adj> <stdev>6.2633969251486379</stdev>
   <qrr>0.608</qrr> <f>37.366</f> <std-residual>1.059</std-residual>
   <err-obs>-13.579</err-obs> <err-adj>-5.327</err-adj>
   </direction>
<distance> <from>1003</from> <to>04-1125</to>
   <obs>1007.3570999999999458</obs> <adj>1007.3564303665368698</adj> <stdev>2.0037499417444544</stdev>
   <qrr>0.210</qrr> <f>59.925</f> <std-residual>0.146</std-residual>
   <err-obs>-0.798</err-obs> <err-adj>-0.128</err-adj>
   </distance>
<direction> <from>1003</from> <to>04-1138</to>
   <obs>58.9953703703703738</obs> <adj>58.9977652819604401</adj> <stdev>5.8643677623444326</stdev>
   <qrr>0.656</qrr> <f>41.356</f> <std-residual>2.957</std-residual>
   <err-obs>36.503</err-obs> <err-adj>12.554</err-adj>
   </direction>
<direction> <from>1003</from> <to>04-1062</to>
   <obs>371.7592592592591814</obs> <adj>371.7576895242337400</adj> <stdev>5.9529575347058534</stdev>
   <qrr>0.646</qrr> <f>40.470</f> <std-residual>1.954</std-residual>
   <err-obs>-24.313</err-obs> <err-adj>-8.616</err-adj>
   </direction>

</observations>

</gama-local-adjustment>
