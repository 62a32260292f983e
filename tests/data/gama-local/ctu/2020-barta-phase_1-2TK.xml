<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Ales Barta,
Geodetic measurement of the displacement of metro tunnels
on route B in Krizikova station,
https://dspace.cvut.cz/handle/10467/88808

Appendix A.4
Fixed network configuration, phase 1, tunnel 2
(Konfigurace vazane site na 2TK v prvni etape)
</description>

<network-general-parameters
   gama-local-version="2.16"
   gama-local-algorithm="gso"
   gama-local-compiler="GNU C/C++ 11.2"
   axes-xy="sw"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>13</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>13</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>8</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>52</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>52</z-angles>
   <s-dists>52</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>156</equations>
   <unknowns>42</unknowns>
   <degrees-of-freedom>114</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>1.1708045e+02</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>1.0134207e+00</aposteriori>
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
   <point> <id>101</id> <x>2076.931290</x> <y>9999.998690</y> <z>199.956270</z> </point>
   <point> <id>102</id> <x>2076.708590</x> <y>10001.287900</y> <z>203.010500</z> </point>
   <point> <id>103</id> <x>2076.520490</x> <y>10004.077770</y> <z>203.001700</z> </point>
   <point> <id>104</id> <x>2076.627370</x> <y>10004.959370</y> <z>199.788310</z> </point>
   <point> <id>111</id> <x>1968.665140</x> <y>9996.258160</y> <z>198.989160</z> </point>
   <point> <id>112</id> <x>1968.745100</x> <y>9997.364310</y> <z>202.009380</z> </point>
   <point> <id>113</id> <x>1968.703870</x> <y>9999.873910</y> <z>202.033170</z> </point>
   <point> <id>114</id> <x>1968.386770</x> <y>10000.955540</y> <z>198.820930</z> </point>
</fixed>

<approximate>
   <point> <id>11</id> <X>2019.370130</X> <Y>9998.225720</Y> <Z>199.653100</Z> </point>
   <point> <id>12</id> <X>2019.089540</X> <Y>9998.846700</Y> <Z>202.345270</Z> </point>
   <point> <id>13</id> <X>2019.029810</X> <Y>10000.706450</Y> <Z>203.051530</Z> </point>
   <point> <id>14</id> <X>2018.920840</X> <Y>10002.367640</Y> <Z>202.298430</Z> </point>
   <point> <id>15</id> <X>2018.939540</X> <Y>10002.841710</Y> <Z>199.397590</Z> </point>
   <point> <id>21</id> <X>1992.071120</X> <Y>9997.133490</Y> <Z>199.488210</Z> </point>
   <point> <id>22</id> <X>1992.232360</X> <Y>9997.743770</Y> <Z>202.117000</Z> </point>
   <point> <id>23</id> <X>1992.118270</X> <Y>9999.715570</Y> <Z>202.862590</Z> </point>
   <point> <id>24</id> <X>1992.035430</X> <Y>10001.249600</Y> <Z>202.087240</Z> </point>
   <point> <id>25</id> <X>1991.885460</X> <Y>10001.827520</Y> <Z>199.303650</Z> </point>
   <point> <id>4903</id> <X>2006.751103</X> <Y>10000.143888</Y> <Z>200.029062</Z> </point>
   <point> <id>4904</id> <X>2006.751451</X> <Y>10000.143758</Y> <Z>200.029029</Z> </point>
   <point> <id>4905</id> <X>1999.997889</X> <Y>9999.927979</Y> <Z>199.985767</Z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>11</id> <X>2019.3699434075297177</X> <Y>9998.2261589324480155</Y> <Z>199.6536311708049141</Z> </point>
   <point> <id>12</id> <X>2019.0889190193265676</X> <Y>9998.8472480635409738</Y> <Z>202.3459399809354693</Z> </point>
   <point> <id>13</id> <X>2019.0293062211576398</X> <Y>10000.7069327199023974</Y> <Z>203.0519872584991106</Z> </point>
   <point> <id>14</id> <X>2018.9206709545783269</X> <Y>10002.3682685582462000</Y> <Z>202.2992929817824290</Z> </point>
   <point> <id>15</id> <X>2018.9398811331143406</X> <Y>10002.8422954923371435</Y> <Z>199.3982194604541291</Z> </point>
   <point> <id>21</id> <X>1992.0717431116249827</X> <Y>9997.1340166788249917</Y> <Z>199.4887801997440420</Z> </point>
   <point> <id>22</id> <X>1992.2317886121215906</X> <Y>9997.7438906847801263</Y> <Z>202.1176808385318395</Z> </point>
   <point> <id>23</id> <X>1992.1182785023772794</X> <Y>9999.7157487327058334</Y> <Z>202.8631901723714464</Z> </point>
   <point> <id>24</id> <X>1992.0343377966437401</X> <Y>10001.2500453070879303</Y> <Z>202.0880923628718620</Z> </point>
   <point> <id>25</id> <X>1991.8853399606362018</X> <Y>10001.8277804431127151</Y> <Z>199.3043856424622220</Z> </point>
   <point> <id>4903</id> <X>2006.7510395387130302</X> <Y>10000.1443119124342047</Y> <Z>200.0295812816963803</Z> </point>
   <point> <id>4904</id> <X>2006.7510159725316043</X> <Y>10000.1441336258540105</Y> <Z>200.0295477379177669</Z> </point>
   <point> <id>4905</id> <X>1999.9977899972234354</X> <Y>9999.9282959084030153</Y> <Z>199.9862502823342538</Z> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>4903</id> <approx>399.868033</approx> <adj>399.868547</adj> </orientation>
   <orientation> <id>4904</id> <approx>399.868193</approx> <adj>399.868469</adj> </orientation>
   <orientation> <id>4905</id> <approx>0.058361</approx> <adj>0.058826</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>42</dim> <band>41</band>
<flt>3.4316734e-01</flt> <flt>-3.7908937e-02</flt> <flt>-8.4720620e-03</flt>
<flt>4.8368993e-02</flt> <flt>1.1139539e-03</flt> <flt>-8.0053249e-05</flt>
<flt>4.4839259e-02</flt> <flt>1.5057875e-03</flt> <flt>-6.4169822e-04</flt>
<flt>4.1725949e-02</flt> <flt>1.0449697e-03</flt> <flt>-1.1869848e-03</flt>
<flt>4.0598177e-02</flt> <flt>7.2687498e-04</flt> <flt>-5.8919452e-04</flt>
<flt>4.0631403e-02</flt> <flt>3.9518350e-04</flt> <flt>-8.9214906e-04</flt>
<flt>3.8585786e-02</flt> <flt>-1.1904451e-04</flt> <flt>-3.5108739e-04</flt>
<flt>3.7042847e-02</flt> <flt>3.2526516e-04</flt> <flt>3.4284815e-04</flt>
<flt>3.6325906e-02</flt> <flt>1.0867180e-03</flt> <flt>1.7770315e-04</flt>
<flt>3.7275271e-02</flt> <flt>1.1798635e-03</flt> <flt>-1.1686459e-03</flt>
<flt>4.5506029e-02</flt> <flt>1.7636674e-03</flt> <flt>-6.7651457e-04</flt>
<flt>4.5511282e-02</flt> <flt>1.7636622e-03</flt> <flt>-6.9227949e-04</flt>
<flt>4.0001626e-02</flt> <flt>-1.1515430e-05</flt> <flt>-9.4401086e-04</flt>
<flt>2.9690462e-02</flt> <flt>2.9687601e-02</flt> <flt>-2.1494755e-02</flt>
<flt>1.2162739e-02</flt> <flt>9.7732666e-04</flt> <flt>8.8646998e-04</flt>
<flt>4.4901457e-03</flt> <flt>-6.3226386e-05</flt> <flt>1.0193605e-03</flt>
<flt>4.4761157e-03</flt> <flt>-2.5177337e-05</flt> <flt>1.1095436e-03</flt>
<flt>4.5052146e-03</flt> <flt>-1.8560747e-06</flt> <flt>1.0878399e-03</flt>
<flt>4.5130443e-03</flt> <flt>-4.7286316e-05</flt> <flt>1.7033813e-03</flt>
<flt>3.4757431e-03</flt> <flt>8.3182698e-06</flt> <flt>1.6716015e-03</flt>
<flt>3.4506005e-03</flt> <flt>-1.3508620e-04</flt> <flt>1.3095835e-03</flt>
<flt>3.3288444e-03</flt> <flt>-8.6164737e-05</flt> <flt>9.3767057e-04</flt>
<flt>3.3338038e-03</flt> <flt>3.0375832e-06</flt> <flt>5.8320075e-04</flt>
<flt>3.4008171e-03</flt> <flt>-4.8925127e-05</flt> <flt>9.5387807e-04</flt>
<flt>3.9668012e-03</flt> <flt>-4.9843921e-05</flt> <flt>9.5355245e-04</flt>
<flt>3.9668487e-03</flt> <flt>-4.8894976e-05</flt> <flt>1.1160881e-03</flt>
<flt>3.6731035e-03</flt> <flt>-9.2662535e-06</flt> <flt>2.3907932e-02</flt>
<flt>2.3908505e-02</flt> <flt>3.0563955e-02</flt> <flt>6.3142132e-03</flt>
<flt>-1.3572276e-03</flt> <flt>1.0846862e-05</flt> <flt>3.5374695e-03</flt>
<flt>-1.3797930e-03</flt> <flt>-5.7825319e-05</flt> <flt>3.5059636e-03</flt>
<flt>-1.1726590e-03</flt> <flt>-8.7101617e-05</flt> <flt>3.5689189e-03</flt>
<flt>-6.0581926e-04</flt> <flt>1.6913765e-05</flt> <flt>3.6105101e-03</flt>
<flt>-7.3456916e-04</flt> <flt>2.3869796e-05</flt> <flt>3.4983313e-03</flt>
<flt>-1.5739518e-03</flt> <flt>-1.9682440e-04</flt> <flt>3.6684597e-03</flt>
<flt>-1.7819740e-03</flt> <flt>-3.7623926e-05</flt> <flt>3.7944390e-03</flt>
<flt>-1.5840831e-03</flt> <flt>9.4406727e-05</flt> <flt>3.6637058e-03</flt>
<flt>-6.2849447e-04</flt> <flt>-5.8255773e-05</flt> <flt>3.4792760e-03</flt>
<flt>-8.6668455e-04</flt> <flt>-4.2563967e-05</flt> <flt>3.7088711e-03</flt>
<flt>-8.6211042e-04</flt> <flt>-4.2521593e-05</flt> <flt>3.7011235e-03</flt>
<flt>-8.4753599e-04</flt> <flt>-4.0124363e-07</flt> <flt>3.4233079e-03</flt>
<flt>-6.9588666e-04</flt> <flt>-6.9541849e-04</flt> <flt>5.9621791e-04</flt>
<flt>3.2531339e-01</flt> <flt>-2.3902011e-02</flt> <flt>4.5634825e-02</flt>
<flt>4.9367790e-02</flt> <flt>1.5870155e-03</flt> <flt>-2.2555747e-04</flt>
<flt>4.6247973e-02</flt> <flt>1.6348233e-03</flt> <flt>-9.9911027e-04</flt>
<flt>4.1646072e-02</flt> <flt>7.5710635e-04</flt> <flt>-1.1275801e-03</flt>
<flt>3.6751004e-02</flt> <flt>-3.9258153e-04</flt> <flt>-6.9645292e-04</flt>
<flt>4.0245215e-02</flt> <flt>6.7937943e-04</flt> <flt>-7.0597552e-04</flt>
<flt>4.0705186e-02</flt> <flt>5.2153067e-04</flt> <flt>-8.9984729e-04</flt>
<flt>3.9377805e-02</flt> <flt>5.1964572e-04</flt> <flt>-4.8281069e-04</flt>
<flt>3.4791922e-02</flt> <flt>1.4920632e-03</flt> <flt>-7.0049970e-04</flt>
<flt>4.6474764e-02</flt> <flt>1.6001202e-03</flt> <flt>-1.8003795e-03</flt>
<flt>4.6422198e-02</flt> <flt>1.5986991e-03</flt> <flt>-1.6805551e-03</flt>
<flt>3.8382247e-02</flt> <flt>1.5923427e-04</flt> <flt>-1.4401876e-04</flt>
<flt>2.2403117e-02</flt> <flt>2.2396962e-02</flt> <flt>-1.4767286e-02</flt>
<flt>9.1249531e-03</flt> <flt>-4.1895063e-03</flt> <flt>6.0965097e-04</flt>
<flt>4.4708564e-03</flt> <flt>-6.1535485e-05</flt> <flt>5.6778285e-04</flt>
<flt>4.4295771e-03</flt> <flt>-3.9010780e-05</flt> <flt>8.2938631e-04</flt>
<flt>4.4764485e-03</flt> <flt>1.4313121e-05</flt> <flt>2.0663592e-03</flt>
<flt>3.5526785e-03</flt> <flt>-7.5592343e-06</flt> <flt>1.4456337e-03</flt>
<flt>3.3567485e-03</flt> <flt>-1.0009428e-04</flt> <flt>8.2174781e-04</flt>
<flt>3.2915810e-03</flt> <flt>5.8176388e-05</flt> <flt>4.5849957e-04</flt>
<flt>3.3910742e-03</flt> <flt>9.6855888e-05</flt> <flt>6.2871209e-04</flt>
<flt>3.3837141e-03</flt> <flt>-1.0478768e-04</flt> <flt>9.0343413e-04</flt>
<flt>4.0084010e-03</flt> <flt>6.1150846e-05</flt> <flt>9.0870658e-04</flt>
<flt>4.0085783e-03</flt> <flt>4.8864592e-05</flt> <flt>1.1954818e-03</flt>
<flt>3.6144427e-03</flt> <flt>-8.7103145e-05</flt> <flt>2.5223072e-02</flt>
<flt>2.5223780e-02</flt> <flt>2.8457387e-02</flt> <flt>1.3812483e-02</flt>
<flt>-6.0359323e-04</flt> <flt>2.9787754e-05</flt> <flt>3.5812109e-03</flt>
<flt>-9.8849240e-04</flt> <flt>-2.0557897e-05</flt> <flt>3.5103582e-03</flt>
<flt>-1.1577699e-03</flt> <flt>-6.4182016e-05</flt> <flt>3.5741289e-03</flt>
<flt>-1.3587310e-03</flt> <flt>-1.0058985e-04</flt> <flt>3.5376271e-03</flt>
<flt>-1.6063506e-03</flt> <flt>-1.5869717e-04</flt> <flt>3.6236625e-03</flt>
<flt>-1.7907822e-03</flt> <flt>-8.9463227e-05</flt> <flt>3.7133228e-03</flt>
<flt>-1.8764341e-03</flt> <flt>1.4645013e-05</flt> <flt>3.6873004e-03</flt>
<flt>-1.7589818e-03</flt> <flt>3.0149902e-05</flt> <flt>3.5053751e-03</flt>
<flt>-5.3956884e-04</flt> <flt>7.6347367e-05</flt> <flt>3.5551145e-03</flt>
<flt>-5.4340175e-04</flt> <flt>7.6149876e-05</flt> <flt>3.5665806e-03</flt>
<flt>-1.3908786e-03</flt> <flt>-1.3999197e-04</flt> <flt>3.5372079e-03</flt>
<flt>2.7976072e-03</flt> <flt>2.7967577e-03</flt> <flt>-3.4005865e-03</flt>
<flt>3.1787379e-01</flt> <flt>1.3041901e-02</flt> <flt>5.8351657e-02</flt>
<flt>4.9795468e-02</flt> <flt>1.8623101e-03</flt> <flt>-5.3723017e-04</flt>
<flt>4.5211015e-02</flt> <flt>1.1096293e-03</flt> <flt>-1.4031946e-03</flt>
<flt>3.4469472e-02</flt> <flt>-7.8662443e-04</flt> <flt>-7.3454481e-04</flt>
<flt>3.9708049e-02</flt> <flt>8.7064637e-04</flt> <flt>-5.4991101e-04</flt>
<flt>4.1630838e-02</flt> <flt>8.2668144e-04</flt> <flt>-1.2062760e-03</flt>
<flt>4.1051088e-02</flt> <flt>5.0094340e-04</flt> <flt>-8.6514648e-04</flt>
<flt>3.5765516e-02</flt> <flt>1.4904417e-03</flt> <flt>-4.6831735e-04</flt>
<flt>4.6674914e-02</flt> <flt>1.0075080e-03</flt> <flt>-2.0609077e-03</flt>
<flt>4.6608225e-02</flt> <flt>1.0056139e-03</flt> <flt>-1.9056057e-03</flt>
<flt>3.8033745e-02</flt> <flt>7.8935829e-04</flt> <flt>3.9233230e-05</flt>
<flt>1.3927833e-03</flt> <flt>1.3825969e-03</flt> <flt>4.8510003e-03</flt>
<flt>7.3784117e-03</flt> <flt>2.5977444e-03</flt> <flt>9.2753050e-04</flt>
<flt>4.4974158e-03</flt> <flt>-5.7102491e-05</flt> <flt>6.1311845e-04</flt>
<flt>4.4364236e-03</flt> <flt>-3.2856503e-05</flt> <flt>1.4710812e-03</flt>
<flt>3.4357219e-03</flt> <flt>2.2004191e-05</flt> <flt>1.4422677e-03</flt>
<flt>3.4078778e-03</flt> <flt>-1.3263558e-04</flt> <flt>9.3525680e-04</flt>
<flt>3.2724503e-03</flt> <flt>-3.6653993e-05</flt> <flt>3.9484540e-04</flt>
<flt>3.3233734e-03</flt> <flt>8.3174332e-05</flt> <flt>-1.5363888e-04</flt>
<flt>3.4502488e-03</flt> <flt>-6.7704146e-05</flt> <flt>1.1537891e-03</flt>
<flt>4.0633038e-03</flt> <flt>-7.8145644e-05</flt> <flt>1.1515340e-03</flt>
<flt>4.0632665e-03</flt> <flt>-7.3028639e-05</flt> <flt>7.7917894e-04</flt>
<flt>3.5478839e-03</flt> <flt>1.4962745e-05</flt> <flt>2.6661260e-02</flt>
<flt>2.6660797e-02</flt> <flt>2.6664028e-02</flt> <flt>1.8986439e-02</flt>
<flt>-1.2249214e-04</flt> <flt>6.8659889e-05</flt> <flt>3.5975320e-03</flt>
<flt>-5.1410247e-04</flt> <flt>8.3248594e-06</flt> <flt>3.4994337e-03</flt>
<flt>-2.0730096e-03</flt> <flt>-2.3284092e-04</flt> <flt>3.5403123e-03</flt>
<flt>-1.7286057e-03</flt> <flt>-1.0320783e-04</flt> <flt>3.6460214e-03</flt>
<flt>-1.5581461e-03</flt> <flt>-3.4849018e-05</flt> <flt>3.6142057e-03</flt>
<flt>-1.5507049e-03</flt> <flt>-1.7163810e-05</flt> <flt>3.6017617e-03</flt>
<flt>-1.8499758e-03</flt> <flt>5.2120129e-05</flt> <flt>3.5685231e-03</flt>
<flt>-3.9718202e-04</flt> <flt>-1.5954938e-05</flt> <flt>3.4474577e-03</flt>
<flt>-4.0685550e-04</flt> <flt>-1.6332676e-05</flt> <flt>3.4730166e-03</flt>
<flt>-1.6243778e-03</flt> <flt>-3.2044407e-05</flt> <flt>3.6144445e-03</flt>
<flt>-4.4455547e-04</flt> <flt>-4.4665630e-04</flt> <flt>2.5532450e-04</flt>
<flt>3.1842473e-01</flt> <flt>4.5985643e-02</flt> <flt>4.4132344e-02</flt>
<flt>4.8546455e-02</flt> <flt>1.4771437e-03</flt> <flt>-1.4283098e-03</flt>
<flt>3.3731150e-02</flt> <flt>-8.5313386e-04</flt> <flt>-8.7693204e-04</flt>
<flt>3.8039744e-02</flt> <flt>6.3730481e-04</flt> <flt>-1.7233565e-04</flt>
<flt>4.0518985e-02</flt> <flt>1.0447510e-03</flt> <flt>-8.6667848e-04</flt>
<flt>4.1048162e-02</flt> <flt>7.7690257e-04</flt> <flt>-9.1093760e-04</flt>
<flt>3.7806610e-02</flt> <flt>1.3482732e-03</flt> <flt>-4.5847079e-04</flt>
<flt>4.6513150e-02</flt> <flt>4.6602432e-04</flt> <flt>-1.7790426e-03</flt>
<flt>4.6459866e-02</flt> <flt>4.6433817e-04</flt> <flt>-1.6525251e-03</flt>
<flt>3.8292525e-02</flt> <flt>1.3663175e-03</flt> <flt>-1.6158573e-04</flt>
<flt>-1.7246126e-02</flt> <flt>-1.7258694e-02</flt> <flt>2.2279128e-02</flt>
<flt>1.4316052e-02</flt> <flt>7.4212391e-03</flt> <flt>1.2768839e-03</flt>
<flt>4.5067117e-03</flt> <flt>-1.0290055e-04</flt> <flt>6.0389541e-04</flt>
<flt>3.2800799e-03</flt> <flt>2.0594643e-05</flt> <flt>1.1059123e-03</flt>
<flt>3.4280154e-03</flt> <flt>-8.2767703e-05</flt> <flt>9.3177450e-04</flt>
<flt>3.3173716e-03</flt> <flt>-9.1269308e-05</flt> <flt>4.8988066e-04</flt>
<flt>3.3052350e-03</flt> <flt>2.8399079e-05</flt> <flt>-4.1758640e-04</flt>
<flt>3.4825485e-03</flt> <flt>-1.1672005e-05</flt> <flt>1.3720223e-03</flt>
<flt>3.9788203e-03</flt> <flt>-1.7872411e-04</flt> <flt>1.3640092e-03</flt>
<flt>3.9785834e-03</flt> <flt>-1.5968079e-04</flt> <flt>4.1933443e-04</flt>
<flt>3.6427327e-03</flt> <flt>8.8866635e-05</flt> <flt>2.3526378e-02</flt>
<flt>2.3524125e-02</flt> <flt>2.9947579e-02</flt> <flt>1.3486871e-02</flt>
<flt>-4.2203262e-06</flt> <flt>7.9886248e-05</flt> <flt>3.5244116e-03</flt>
<flt>-1.8741853e-03</flt> <flt>-1.8420919e-04</flt> <flt>3.5057064e-03</flt>
<flt>-1.9847234e-03</flt> <flt>-1.7049054e-04</flt> <flt>3.7169649e-03</flt>
<flt>-1.8178737e-03</flt> <flt>-2.0079560e-06</flt> <flt>3.7195129e-03</flt>
<flt>-1.5779045e-03</flt> <flt>5.5774281e-05</flt> <flt>3.6121444e-03</flt>
<flt>-1.2191631e-03</flt> <flt>-2.4504294e-07</flt> <flt>3.5473076e-03</flt>
<flt>-5.3282334e-04</flt> <flt>-1.0320283e-04</flt> <flt>3.5600880e-03</flt>
<flt>-5.3671206e-04</flt> <flt>-1.0344316e-04</flt> <flt>3.5725386e-03</flt>
<flt>-1.3970366e-03</flt> <flt>7.0180337e-05</flt> <flt>3.5330678e-03</flt>
<flt>-3.1333303e-03</flt> <flt>-3.1352220e-03</flt> <flt>3.3193010e-03</flt>
<flt>3.3232417e-01</flt> <flt>5.8088469e-02</flt> <flt>-1.3739678e-02</flt>
<flt>3.6526460e-02</flt> <flt>-2.2080080e-04</flt> <flt>-1.1586582e-03</flt>
<flt>3.5146315e-02</flt> <flt>-2.8209371e-04</flt> <flt>4.4399081e-04</flt>
<flt>3.6211025e-02</flt> <flt>1.0143903e-03</flt> <flt>5.3373429e-04</flt>
<flt>3.8089799e-02</flt> <flt>1.4944126e-03</flt> <flt>-3.2252757e-04</flt>
<flt>4.1331110e-02</flt> <flt>9.7438131e-04</flt> <flt>-8.7750258e-04</flt>
<flt>4.5605073e-02</flt> <flt>2.3932218e-04</flt> <flt>-5.6312749e-04</flt>
<flt>4.5613255e-02</flt> <flt>2.3902751e-04</flt> <flt>-5.7891425e-04</flt>
<flt>3.9806825e-02</flt> <flt>1.6146159e-03</flt> <flt>-1.0256134e-03</flt>
<flt>-2.3558251e-02</flt> <flt>-2.3569672e-02</flt> <flt>2.8508341e-02</flt>
<flt>1.8324807e-02</flt> <flt>-2.6016268e-03</flt> <flt>9.2628021e-04</flt>
<flt>3.3626958e-03</flt> <flt>-3.5520094e-05</flt> <flt>4.3821898e-04</flt>
<flt>3.2487547e-03</flt> <flt>5.2983122e-05</flt> <flt>6.7872242e-05</flt>
<flt>3.3210935e-03</flt> <flt>1.7361466e-04</flt> <flt>-8.3338801e-05</flt>
<flt>3.4418360e-03</flt> <flt>1.3247039e-04</flt> <flt>1.9858488e-04</flt>
<flt>3.4167869e-03</flt> <flt>-8.0528234e-05</flt> <flt>1.2542651e-03</flt>
<flt>3.9179525e-03</flt> <flt>3.5713968e-05</flt> <flt>1.2569021e-03</flt>
<flt>3.9179383e-03</flt> <flt>3.0245074e-05</flt> <flt>6.1904811e-04</flt>
<flt>3.7143922e-03</flt> <flt>-6.2817407e-05</flt> <flt>2.1736981e-02</flt>
<flt>2.1734490e-02</flt> <flt>3.2036910e-02</flt> <flt>6.6066844e-03</flt>
<flt>-5.4412051e-04</flt> <flt>5.4182868e-05</flt> <flt>3.5099117e-03</flt>
<flt>-1.3908739e-03</flt> <flt>-1.8023552e-04</flt> <flt>3.6307746e-03</flt>
<flt>-1.6940851e-03</flt> <flt>-6.0760982e-05</flt> <flt>3.7758244e-03</flt>
<flt>-1.5994584e-03</flt> <flt>7.6361105e-05</flt> <flt>3.6758037e-03</flt>
<flt>-7.5149963e-04</flt> <flt>-5.0714166e-05</flt> <flt>3.4699172e-03</flt>
<flt>-8.8799783e-04</flt> <flt>8.6881538e-06</flt> <flt>3.7018672e-03</flt>
<flt>-8.8360611e-04</flt> <flt>8.7456633e-06</flt> <flt>3.6942788e-03</flt>
<flt>-8.1406641e-04</flt> <flt>-6.0298155e-05</flt> <flt>3.4279886e-03</flt>
<flt>1.0137718e-03</flt> <flt>1.0147056e-03</flt> <flt>-1.3395365e-03</flt>
<flt>2.2766702e-01</flt> <flt>5.5615581e-02</flt> <flt>8.7262126e-03</flt>
<flt>6.9604715e-02</flt> <flt>4.8912559e-03</flt> <flt>-5.3281433e-03</flt>
<flt>5.8519299e-02</flt> <flt>6.2938351e-04</flt> <flt>-3.1789525e-03</flt>
<flt>4.8912904e-02</flt> <flt>9.4736315e-04</flt> <flt>-3.6362912e-04</flt>
<flt>4.3095627e-02</flt> <flt>2.3346058e-03</flt> <flt>-2.0072495e-03</flt>
<flt>3.6519567e-02</flt> <flt>2.5745255e-03</flt> <flt>-3.9147257e-04</flt>
<flt>3.6586884e-02</flt> <flt>2.5764034e-03</flt> <flt>-5.5035338e-04</flt>
<flt>5.4853833e-02</flt> <flt>6.2373964e-05</flt> <flt>-1.3130909e-03</flt>
<flt>-3.0596806e-02</flt> <flt>-3.0602603e-02</flt> <flt>4.0818369e-02</flt>
<flt>2.1306807e-02</flt> <flt>2.9289194e-03</flt> <flt>6.0423559e-03</flt>
<flt>4.2005928e-03</flt> <flt>-9.8567104e-04</flt> <flt>3.0141169e-03</flt>
<flt>3.2640980e-03</flt> <flt>-3.1406229e-04</flt> <flt>4.9452078e-04</flt>
<flt>3.5107221e-03</flt> <flt>3.3932630e-04</flt> <flt>-7.9664619e-04</flt>
<flt>3.8867247e-03</flt> <flt>-3.6289953e-04</flt> <flt>-2.9103898e-04</flt>
<flt>3.7793014e-03</flt> <flt>1.1218684e-04</flt> <flt>-2.7590241e-04</flt>
<flt>3.7797177e-03</flt> <flt>7.6928724e-05</flt> <flt>2.7369005e-03</flt>
<flt>3.1108061e-03</flt> <flt>-1.3390487e-04</flt> <flt>-1.2984930e-02</flt>
<flt>-1.2986679e-02</flt> <flt>9.9728503e-03</flt> <flt>5.2901510e-03</flt>
<flt>4.1569778e-04</flt> <flt>2.3081931e-04</flt> <flt>3.2988720e-03</flt>
<flt>-2.5096768e-05</flt> <flt>-3.3947357e-05</flt> <flt>3.3507544e-03</flt>
<flt>-6.3480955e-04</flt> <flt>-5.9885096e-05</flt> <flt>3.5535580e-03</flt>
<flt>-1.5011061e-03</flt> <flt>1.1557426e-04</flt> <flt>3.5194266e-03</flt>
<flt>-9.9431809e-04</flt> <flt>7.5437223e-05</flt> <flt>3.4458757e-03</flt>
<flt>-1.0010888e-03</flt> <flt>7.5219885e-05</flt> <flt>3.4641728e-03</flt>
<flt>-6.4111810e-04</flt> <flt>-8.4490176e-05</flt> <flt>3.6043335e-03</flt>
<flt>-2.1463656e-03</flt> <flt>-2.1469589e-03</flt> <flt>1.7279259e-03</flt>
<flt>2.0265058e-01</flt> <flt>3.8377190e-02</flt> <flt>-3.6530969e-02</flt>
<flt>7.0518792e-02</flt> <flt>1.1591003e-03</flt> <flt>-6.3063624e-03</flt>
<flt>6.1835116e-02</flt> <flt>-6.2371432e-04</flt> <flt>-2.6775577e-03</flt>
<flt>4.7176010e-02</flt> <flt>1.8334046e-03</flt> <flt>-8.3350053e-04</flt>
<flt>3.5961405e-02</flt> <flt>1.9463026e-03</flt> <flt>-2.3224693e-03</flt>
<flt>3.5932631e-02</flt> <flt>1.9459095e-03</flt> <flt>-2.2591163e-03</flt>
<flt>5.5703385e-02</flt> <flt>4.6525010e-04</flt> <flt>1.4429091e-05</flt>
<flt>-1.9327220e-02</flt> <flt>-1.9336541e-02</flt> <flt>2.9764080e-02</flt>
<flt>1.3617085e-02</flt> <flt>-8.6836081e-03</flt> <flt>5.6629858e-03</flt>
<flt>3.4283940e-03</flt> <flt>-1.0564434e-03</flt> <flt>3.9598200e-03</flt>
<flt>3.0768864e-03</flt> <flt>-3.4373685e-04</flt> <flt>7.2381995e-04</flt>
<flt>3.6342326e-03</flt> <flt>1.4970273e-05</flt> <flt>-2.1253268e-04</flt>
<flt>3.5148129e-03</flt> <flt>-4.0621126e-04</flt> <flt>-2.2497817e-04</flt>
<flt>3.5145653e-03</flt> <flt>-3.7763150e-04</flt> <flt>2.5922483e-03</flt>
<flt>3.2859024e-03</flt> <flt>2.2620478e-04</flt> <flt>-7.5004369e-03</flt>
<flt>-7.5027424e-03</flt> <flt>5.4650903e-03</flt> <flt>1.2988742e-02</flt>
<flt>-4.7547139e-03</flt> <flt>-2.4798898e-05</flt> <flt>4.3464409e-03</flt>
<flt>-2.8955142e-03</flt> <flt>1.6042482e-04</flt> <flt>3.6720116e-03</flt>
<flt>-2.0768028e-04</flt> <flt>-3.4463923e-04</flt> <flt>3.6017636e-03</flt>
<flt>1.2435744e-04</flt> <flt>-2.8798754e-04</flt> <flt>3.7905734e-03</flt>
<flt>1.2657823e-04</flt> <flt>-2.8804908e-04</flt> <flt>3.7883044e-03</flt>
<flt>-2.4820166e-03</flt> <flt>1.2888621e-04</flt> <flt>3.3844309e-03</flt>
<flt>5.9091760e-03</flt> <flt>5.9110450e-03</flt> <flt>-5.4769886e-03</flt>
<flt>2.0467299e-01</flt> <flt>5.2523582e-03</flt> <flt>-4.9087886e-02</flt>
<flt>7.0179917e-02</flt> <flt>-1.4589431e-03</flt> <flt>-4.5214987e-03</flt>
<flt>5.6496782e-02</flt> <flt>2.6470535e-04</flt> <flt>1.9749383e-04</flt>
<flt>3.6128151e-02</flt> <flt>6.3244628e-04</flt> <flt>-2.8886306e-03</flt>
<flt>3.6060942e-02</flt> <flt>6.3113331e-04</flt> <flt>-2.7356368e-03</flt>
<flt>5.5350290e-02</flt> <flt>1.2634869e-03</flt> <flt>4.0379317e-04</flt>
<flt>4.2854027e-03</flt> <flt>4.2756972e-03</flt> <flt>5.1073571e-03</flt>
<flt>4.5919995e-03</flt> <flt>-1.3492070e-03</flt> <flt>1.9670606e-03</flt>
<flt>3.2852944e-03</flt> <flt>-2.1297672e-04</flt> <flt>1.8372759e-03</flt>
<flt>3.2575294e-03</flt> <flt>5.8149768e-05</flt> <flt>6.5213295e-04</flt>
<flt>3.2243290e-03</flt> <flt>-7.7881638e-05</flt> <flt>6.4957104e-04</flt>
<flt>3.2242716e-03</flt> <flt>-7.1964641e-05</flt> <flt>1.1685996e-03</flt>
<flt>3.4539645e-03</flt> <flt>1.3201919e-05</flt> <flt>-1.2311889e-03</flt>
<flt>-1.2314820e-03</flt> <flt>-3.6635944e-04</flt> <flt>1.9641610e-02</flt>
<flt>-6.4067285e-03</flt> <flt>5.1397733e-04</flt> <flt>4.3352511e-03</flt>
<flt>-2.9279988e-03</flt> <flt>4.3833722e-05</flt> <flt>3.2733971e-03</flt>
<flt>3.7994028e-04</flt> <flt>3.4794203e-05</flt> <flt>4.0971842e-03</flt>
<flt>3.9850351e-04</flt> <flt>3.5106820e-05</flt> <flt>4.0569390e-03</flt>
<flt>-2.8866960e-03</flt> <flt>-8.7723476e-05</flt> <flt>3.1784086e-03</flt>
<flt>-1.9752661e-04</flt> <flt>-1.9480588e-04</flt> <flt>-1.5474154e-04</flt>
<flt>2.2017517e-01</flt> <flt>-2.2687799e-02</flt> <flt>-3.9494490e-02</flt>
<flt>6.4928562e-02</flt> <flt>-1.2401425e-03</flt> <flt>7.5089038e-04</flt>
<flt>3.6559902e-02</flt> <flt>-5.1112740e-04</flt> <flt>-2.5317845e-03</flt>
<flt>3.6499135e-02</flt> <flt>-5.1230019e-04</flt> <flt>-2.3928452e-03</flt>
<flt>5.4592795e-02</flt> <flt>1.9583619e-03</flt> <flt>1.5766753e-04</flt>
<flt>2.5237050e-02</flt> <flt>2.5228723e-02</flt> <flt>-1.6366170e-02</flt>
<flt>7.7823056e-03</flt> <flt>5.3008721e-03</flt> <flt>-3.7460264e-04</flt>
<flt>3.4976475e-03</flt> <flt>-1.9105839e-04</flt> <flt>1.2116646e-03</flt>
<flt>3.4162366e-03</flt> <flt>2.2973668e-04</flt> <flt>1.2231542e-03</flt>
<flt>3.4164817e-03</flt> <flt>2.0303739e-04</flt> <flt>2.5959593e-04</flt>
<flt>3.3138290e-03</flt> <flt>-1.8833428e-04</flt> <flt>-4.6099926e-03</flt>
<flt>-4.6088759e-03</flt> <flt>2.3592824e-03</flt> <flt>1.3431561e-02</flt>
<flt>-4.3780565e-03</flt> <flt>3.8409876e-04</flt> <flt>3.2323008e-03</flt>
<flt>-5.3788986e-05</flt> <flt>2.7920172e-04</flt> <flt>3.8259286e-03</flt>
<flt>-4.4546245e-05</flt> <flt>2.7931269e-04</flt> <flt>3.8070397e-03</flt>
<flt>-2.1730222e-03</flt> <flt>-2.3842630e-04</flt> <flt>3.3599861e-03</flt>
<flt>-5.3325082e-03</flt> <flt>-5.3309412e-03</flt> <flt>4.3994849e-03</flt>
<flt>2.5414557e-01</flt> <flt>-3.9798037e-02</flt> <flt>1.4769566e-02</flt>
<flt>3.7561055e-02</flt> <flt>-1.2075038e-03</flt> <flt>-6.6801132e-04</flt>
<flt>3.7400663e-02</flt> <flt>-1.2110870e-03</flt> <flt>-2.9567800e-04</flt>
<flt>5.3114052e-02</flt> <flt>2.3811373e-03</flt> <flt>-1.2731521e-03</flt>
<flt>3.8916474e-02</flt> <flt>3.8906078e-02</flt> <flt>-2.9601018e-02</flt>
<flt>1.2674702e-02</flt> <flt>-3.1583915e-03</flt> <flt>1.2062018e-03</flt>
<flt>3.6351396e-03</flt> <flt>-4.9712320e-05</flt> <flt>1.2430812e-03</flt>
<flt>3.6359857e-03</flt> <flt>-1.3579709e-04</flt> <flt>2.3429746e-04</flt>
<flt>3.1652670e-03</flt> <flt>3.8377782e-05</flt> <flt>-9.0522417e-03</flt>
<flt>-9.0502119e-03</flt> <flt>5.9491284e-03</flt> <flt>6.1943523e-03</flt>
<flt>-9.0593594e-04</flt> <flt>-1.7529787e-04</flt> <flt>3.3082287e-03</flt>
<flt>-9.8113586e-04</flt> <flt>-1.7714429e-04</flt> <flt>3.4856336e-03</flt>
<flt>-7.4490145e-04</flt> <flt>7.8838608e-05</flt> <flt>3.6504053e-03</flt>
<flt>2.8140013e-03</flt> <flt>2.8110588e-03</flt> <flt>-2.6255493e-03</flt>
<flt>5.3907442e-02</flt> <flt>1.3338022e-03</flt> <flt>-7.0044149e-04</flt>
<flt>3.8737714e-02</flt> <flt>7.6339173e-04</flt> <flt>-1.0549184e-03</flt>
<flt>3.8633618e-02</flt> <flt>7.5917182e-04</flt> <flt>-7.7969342e-04</flt>
<flt>3.8909240e-03</flt> <flt>3.6659459e-03</flt> <flt>3.4676867e-03</flt>
<flt>4.3480200e-03</flt> <flt>-1.5395241e-05</flt> <flt>7.6523431e-04</flt>
<flt>3.5586378e-03</flt> <flt>-3.4065920e-05</flt> <flt>7.5772073e-04</flt>
<flt>3.2853148e-03</flt> <flt>-2.0057756e-05</flt> <flt>1.2042244e-02</flt>
<flt>1.3198408e-02</flt> <flt>1.4836904e-02</flt> <flt>4.3357015e-03</flt>
<flt>-1.0611155e-03</flt> <flt>-2.9893315e-05</flt> <flt>3.4688069e-03</flt>
<flt>-7.9657216e-04</flt> <flt>-2.2045014e-05</flt> <flt>3.2676800e-03</flt>
<flt>-1.1984762e-04</flt> <flt>-1.2364159e-04</flt> <flt>-5.9456889e-05</flt>
<flt>5.3888336e-02</flt> <flt>1.3352147e-03</flt> <flt>-6.6620955e-04</flt>
<flt>3.8658007e-02</flt> <flt>7.5849348e-04</flt> <flt>-7.9677702e-04</flt>
<flt>3.6276190e-03</flt> <flt>3.8557204e-03</flt> <flt>3.5020408e-03</flt>
<flt>4.3481232e-03</flt> <flt>-1.9047999e-05</flt> <flt>7.5840867e-04</flt>
<flt>3.2853041e-03</flt> <flt>-2.0528630e-05</flt> <flt>1.3197975e-02</flt>
<flt>1.2041461e-02</flt> <flt>1.4838118e-02</flt> <flt>4.2764701e-03</flt>
<flt>-8.5528622e-04</flt> <flt>-2.0485884e-05</flt> <flt>3.3098308e-03</flt>
<flt>-3.6473533e-05</flt> <flt>-3.1103895e-05</flt> <flt>-1.4101495e-04</flt>
<flt>5.1277395e-02</flt> <flt>1.1214472e-03</flt> <flt>-1.0001556e-03</flt>
<flt>3.7113144e-03</flt> <flt>3.7106012e-03</flt> <flt>4.8691899e-03</flt>
<flt>3.6518370e-03</flt> <flt>-2.6942473e-05</flt> <flt>5.5666246e-03</flt>
<flt>5.5665348e-03</flt> <flt>9.5499526e-03</flt> <flt>3.7318105e-03</flt>
<flt>-8.9160850e-05</flt> <flt>-8.9796671e-05</flt> <flt>-1.0497923e-04</flt>
<flt>1.4733428e+00</flt> <flt>4.3392715e-01</flt> <flt>3.5728458e-01</flt>
<flt>1.4733460e+00</flt> <flt>3.5728288e-01</flt> <flt>9.6905072e-01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>4</ind>
<ind>5</ind>
<ind>25</ind>
<ind>6</ind>
<ind>7</ind>
<ind>26</ind>
<ind>8</ind>
<ind>9</ind>
<ind>27</ind>
<ind>10</ind>
<ind>11</ind>
<ind>28</ind>
<ind>12</ind>
<ind>13</ind>
<ind>29</ind>
<ind>14</ind>
<ind>15</ind>
<ind>30</ind>
<ind>16</ind>
<ind>17</ind>
<ind>31</ind>
<ind>18</ind>
<ind>19</ind>
<ind>32</ind>
<ind>20</ind>
<ind>21</ind>
<ind>33</ind>
<ind>22</ind>
<ind>23</ind>
<ind>34</ind>
<ind>2</ind>
<ind>3</ind>
<ind>24</ind>
<ind>36</ind>
<ind>37</ind>
<ind>38</ind>
<ind>40</ind>
<ind>41</ind>
<ind>42</ind>
<ind>1</ind>
<ind>35</ind>
<ind>39</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>4903</from> <to>11</to>
   <obs>390.5285200000000145</obs> <adj>390.5279465638651573</adj> <stdev>2.9868739225009766</stdev>
   <qrr>8.719</qrr> <f>28.884</f> <std-residual>1.942</std-residual>
   <err-obs>-11.602</err-obs> <err-adj>-5.868</err-adj>
   </direction>
<direction> <from>4903</from> <to>12</to>
   <obs>393.4631800000000226</obs> <adj>393.4632529293641028</adj> <stdev>2.9411108943787108</stdev>
   <qrr>8.990</qrr> <f>29.974</f> <std-residual>0.243</std-residual>
   <err-obs>1.431</err-obs> <err-adj>0.702</err-adj>
   </direction>
<direction> <from>4903</from> <to>13</to>
   <obs>3.0467300000000002</obs> <adj>3.0465644528691036</adj> <stdev>2.8554543702389887</stdev>
   <qrr>9.486</qrr> <f>32.013</f> <std-residual>0.537</std-residual>
   <err-obs>-3.078</err-obs> <err-adj>-1.423</err-adj>
   </direction>
<direction> <from>4903</from> <to>14</to>
   <obs>11.6384500000000006</obs> <adj>11.6384759072230626</adj> <stdev>2.9428044041044013</stdev>
   <qrr>8.980</qrr> <f>29.933</f> <std-residual>0.086</std-residual>
   <err-obs>0.509</err-obs> <err-adj>0.250</err-adj>
   </direction>
<direction> <from>4903</from> <to>15</to>
   <obs>13.9989599999999985</obs> <adj>13.9993441896471573</adj> <stdev>2.9906001798255288</stdev>
   <qrr>8.696</qrr> <f>28.795</f> <std-residual>1.303</std-residual>
   <err-obs>7.793</err-obs> <err-adj>3.951</err-adj>
   </direction>
<direction> <from>4903</from> <to>21</to>
   <obs>213.0078399999999590</obs> <adj>213.0081416213123475</adj> <stdev>2.7708858573856356</stdev>
   <qrr>9.962</qrr> <f>34.027</f> <std-residual>0.956</std-residual>
   <err-obs>5.341</err-obs> <err-adj>2.325</err-adj>
   </direction>
<direction> <from>4903</from> <to>22</to>
   <obs>210.5623099999999681</obs> <adj>210.5621329219557651</adj> <stdev>2.5243266667901927</stdev>
   <qrr>11.268</qrr> <f>39.897</f> <std-residual>0.528</std-residual>
   <err-obs>-2.772</err-obs> <err-adj>-1.001</err-adj>
   </direction>
<direction> <from>4903</from> <to>23</to>
   <obs>201.9953999999999894</obs> <adj>201.9954472547891271</adj> <stdev>2.1774148621602523</stdev>
   <qrr>12.899</qrr> <f>48.157</f> <std-residual>0.132</std-residual>
   <err-obs>0.646</err-obs> <err-adj>0.174</err-adj>
   </direction>
<direction> <from>4903</from> <to>24</to>
   <obs>195.3574800000000096</obs> <adj>195.3572066695791705</adj> <stdev>2.4390698862766622</stdev>
   <qrr>11.691</qrr> <f>41.927</f> <std-residual>0.799</std-residual>
   <err-obs>-4.124</err-obs> <err-adj>-1.391</err-adj>
   </direction>
<direction> <from>4903</from> <to>25</to>
   <obs>192.9524199999999610</obs> <adj>192.9526261588157752</adj> <stdev>2.6881367257100588</stdev>
   <qrr>10.414</qrr> <f>35.997</f> <std-residual>0.639</std-residual>
   <err-obs>3.492</err-obs> <err-adj>1.431</err-adj>
   </direction>
<direction> <from>4903</from> <to>101</to>
   <obs>0.0000000000000000</obs> <adj>399.9993565102557795</adj> <stdev>1.4318586341856403</stdev>
   <qrr>15.590</qrr> <f>65.908</f> <std-residual>1.630</std-residual>
   <err-obs>-7.281</err-obs> <err-adj>-0.846</err-adj>
   </direction>
<direction> <from>4903</from> <to>102</to>
   <obs>1.1718799999999998</obs> <adj>1.1720354012365568</adj> <stdev>1.4313471813929513</stdev>
   <qrr>15.591</qrr> <f>65.920</f> <std-residual>0.394</std-residual>
   <err-obs>1.758</err-obs> <err-adj>0.204</err-adj>
   </direction>
<direction> <from>4903</from> <to>103</to>
   <obs>3.7163199999999996</obs> <adj>3.7167889073634930</adj> <stdev>1.4317376383062017</stdev>
   <qrr>15.590</qrr> <f>65.911</f> <std-residual>1.188</std-residual>
   <err-obs>5.306</err-obs> <err-adj>0.617</err-adj>
   </direction>
<direction> <from>4903</from> <to>104</to>
   <obs>4.5106200000000003</obs> <adj>4.5113669760729707</adj> <stdev>1.4318883939723575</stdev>
   <qrr>15.590</qrr> <f>65.907</f> <std-residual>1.892</std-residual>
   <err-obs>8.452</err-obs> <err-adj>0.982</err-adj>
   </direction>
<direction> <from>4903</from> <to>112</to>
   <obs>204.7800400000000138</obs> <adj>204.7798261511503597</adj> <stdev>1.5213306199788501</stdev>
   <qrr>15.326</qrr> <f>63.778</f> <std-residual>0.546</std-residual>
   <err-obs>-2.461</err-obs> <err-adj>-0.323</err-adj>
   </direction>
<direction> <from>4903</from> <to>113</to>
   <obs>200.5840499999999622</obs> <adj>200.5838922012430885</adj> <stdev>1.5112767666512097</stdev>
   <qrr>15.356</qrr> <f>64.017</f> <std-residual>0.403</std-residual>
   <err-obs>-1.813</err-obs> <err-adj>-0.235</err-adj>
   </direction>
<direction> <from>4903</from> <to>114</to>
   <obs>198.7856999999999630</obs> <adj>198.7854951832568702</adj> <stdev>1.5131118507885646</stdev>
   <qrr>15.350</qrr> <f>63.974</f> <std-residual>0.523</std-residual>
   <err-obs>-2.354</err-obs> <err-adj>-0.305</err-adj>
   </direction>
<slope-distance> <from>4903</from> <to>11</to>
   <obs>12.7690999999999999</obs> <adj>12.7693924754021690</adj> <stdev>0.5578588131504465</stdev>
   <qrr>0.689</qrr> <f>44.214</f> <std-residual>0.352</std-residual>
   <err-obs>0.425</err-obs> <err-adj>0.132</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>12</to>
   <obs>12.6204499999999999</obs> <adj>12.6202679156058828</adj> <stdev>0.5442432332354162</stdev>
   <qrr>0.704</qrr> <f>45.576</f> <std-residual>0.217</std-residual>
   <err-obs>-0.259</err-obs> <err-adj>-0.077</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>13</to>
   <obs>12.6576000000000004</obs> <adj>12.6573027450015072</adj> <stdev>0.5402835558268289</stdev>
   <qrr>0.708</qrr> <f>45.972</f> <std-residual>0.353</std-residual>
   <err-obs>-0.420</err-obs> <err-adj>-0.123</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>14</to>
   <obs>12.5782000000000007</obs> <adj>12.5776588835337311</adj> <stdev>0.5423913657529698</stdev>
   <qrr>0.706</qrr> <f>45.761</f> <std-residual>0.644</std-residual>
   <err-obs>-0.767</err-obs> <err-adj>-0.226</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>15</to>
   <obs>12.4992999999999999</obs> <adj>12.4998237002653223</adj> <stdev>0.5540279332329232</stdev>
   <qrr>0.693</qrr> <f>44.597</f> <std-residual>0.629</std-residual>
   <err-obs>0.756</err-obs> <err-adj>0.232</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>21</to>
   <obs>14.9947900000000001</obs> <adj>14.9945352310755595</adj> <stdev>0.4720000691167779</stdev>
   <qrr>0.777</qrr> <f>52.800</f> <std-residual>0.289</std-residual>
   <err-obs>-0.328</err-obs> <err-adj>-0.073</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>22</to>
   <obs>14.8635900000000003</obs> <adj>14.8637421009999464</adj> <stdev>0.4456605371978162</stdev>
   <qrr>0.801</qrr> <f>55.434</f> <std-residual>0.170</std-residual>
   <err-obs>0.190</err-obs> <err-adj>0.038</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>23</to>
   <obs>14.9108900000000002</obs> <adj>14.9107579023079531</adj> <stdev>0.4449285946187944</stdev>
   <qrr>0.802</qrr> <f>55.507</f> <std-residual>0.148</std-residual>
   <err-obs>-0.165</err-obs> <err-adj>-0.033</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>24</to>
   <obs>14.9009900000000002</obs> <adj>14.9010544706663559</adj> <stdev>0.4580787601474569</stdev>
   <qrr>0.790</qrr> <f>54.192</f> <std-residual>0.073</std-residual>
   <err-obs>0.082</err-obs> <err-adj>0.017</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>25</to>
   <obs>14.9778900000000004</obs> <adj>14.9782842434773560</adj> <stdev>0.4895831579701853</stdev>
   <qrr>0.760</qrr> <f>51.042</f> <std-residual>0.452</std-residual>
   <err-obs>0.519</err-obs> <err-adj>0.124</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>101</to>
   <obs>70.1803199999999947</obs> <adj>70.1804398293836584</adj> <stdev>0.2321704343377931</stdev>
   <qrr>0.946</qrr> <f>76.783</f> <std-residual>0.123</std-residual>
   <err-obs>0.127</err-obs> <err-adj>0.007</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>102</to>
   <obs>70.0300199999999933</obs> <adj>70.0303686711058901</adj> <stdev>0.2319230480412450</stdev>
   <qrr>0.946</qrr> <f>76.808</f> <std-residual>0.358</std-residual>
   <err-obs>0.368</err-obs> <err-adj>0.020</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>103</to>
   <obs>69.9436199999999957</obs> <adj>69.9434185568571394</adj> <stdev>0.2318433203016771</stdev>
   <qrr>0.946</qrr> <f>76.816</f> <std-residual>0.207</std-residual>
   <err-obs>-0.213</err-obs> <err-adj>-0.011</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>104</to>
   <obs>70.0420199999999937</obs> <adj>70.0424482332066560</adj> <stdev>0.2320783933433761</stdev>
   <qrr>0.946</qrr> <f>76.792</f> <std-residual>0.440</std-residual>
   <err-obs>0.453</err-obs> <err-adj>0.024</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>112</to>
   <obs>38.1596499999999992</obs> <adj>38.1588712276596240</adj> <stdev>0.2318987560572400</stdev>
   <qrr>0.946</qrr> <f>76.810</f> <std-residual>0.801</std-residual>
   <err-obs>-0.823</err-obs> <err-adj>-0.044</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>113</to>
   <obs>38.1006000000000000</obs> <adj>38.1008476862233820</adj> <stdev>0.2320781561622789</stdev>
   <qrr>0.946</qrr> <f>76.792</f> <std-residual>0.255</std-residual>
   <err-obs>0.262</err-obs> <err-adj>0.014</err-adj>
   </slope-distance>
<slope-distance> <from>4903</from> <to>114</to>
   <obs>38.3920999999999992</obs> <adj>38.3918755170950448</adj> <stdev>0.2318098690915919</stdev>
   <qrr>0.946</qrr> <f>76.819</f> <std-residual>0.231</std-residual>
   <err-obs>-0.237</err-obs> <err-adj>-0.013</err-adj>
   </slope-distance>
<zenith-angle> <from>4903</from> <to>11</to>
   <obs>101.8744200000000006</obs><adj>101.8745751950914098</adj> <stdev>2.7513704311064870</stdev>
   <qrr>10.070</qrr> <f>34.491</f> <std-residual>0.489</std-residual>
   <err-obs>2.719</err-obs> <err-adj>1.167</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>12</to>
   <obs>88.2487200000000058</obs><adj>88.2486850660142750</adj> <stdev>2.8768624536006260</stdev>
   <qrr>9.364</qrr> <f>31.503</f> <std-residual>0.114</std-residual>
   <err-obs>-0.658</err-obs> <err-adj>-0.309</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>13</to>
   <obs>84.6500599999999821</obs><adj>84.6500110381214768</adj> <stdev>2.9727234939229583</stdev>
   <qrr>8.803</qrr> <f>29.221</f> <std-residual>0.165</std-residual>
   <err-obs>-0.981</err-obs> <err-adj>-0.492</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>14</to>
   <obs>88.4481899999999825</obs><adj>88.4485434163501196</adj> <stdev>2.8746736771812076</stdev>
   <qrr>9.376</qrr> <f>31.555</f> <std-residual>1.154</std-residual>
   <err-obs>6.649</err-obs> <err-adj>3.115</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>15</to>
   <obs>103.2168499999999796</obs><adj>103.2169135156841122</adj> <stdev>2.7774504703491427</stdev>
   <qrr>9.926</qrr> <f>33.870</f> <std-residual>0.202</std-residual>
   <err-obs>1.129</err-obs> <err-adj>0.494</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>21</to>
   <obs>102.2962799999999817</obs><adj>102.2965656590973254</adj> <stdev>2.0430003545621154</stdev>
   <qrr>13.466</qrr> <f>51.357</f> <std-residual>0.778</std-residual>
   <err-obs>3.742</err-obs> <err-adj>0.885</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>22</to>
   <obs>91.0265899999999988</obs><adj>91.0269082003080996</adj> <stdev>2.4852751951128953</stdev>
   <qrr>11.463</qrr> <f>40.827</f> <std-residual>0.940</std-residual>
   <err-obs>4.896</err-obs> <err-adj>1.714</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>23</to>
   <obs>87.8281800000000032</obs><adj>87.8277832094420887</adj> <stdev>2.7991738278358715</stdev>
   <qrr>9.805</qrr> <f>33.353</f> <std-residual>1.267</std-residual>
   <err-obs>-7.139</err-obs> <err-adj>-3.171</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>24</to>
   <obs>91.1776299999999935</obs><adj>91.1771792229393867</adj> <stdev>2.5056851402562668</stdev>
   <qrr>11.362</qrr> <f>40.341</f> <std-residual>1.337</std-residual>
   <err-obs>-6.999</err-obs> <err-adj>-2.491</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>25</to>
   <obs>103.0855499999999836</obs><adj>103.0834936631222831</adj> <stdev>2.3000267873704243</stdev>
   <qrr>2494.710</qrr> <f>95.400</f> <std-residual>0.412</std-residual>
   <err-obs>-20.607</err-obs> <err-adj>-0.044</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>101</to>
   <obs>100.0671399999999807</obs><adj>100.0665020344309397</adj> <stdev>0.5972058049561343</stdev>
   <qrr>17.283</qrr> <f>85.781</f> <std-residual>1.535</std-residual>
   <err-obs>-6.511</err-obs> <err-adj>-0.132</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>102</to>
   <obs>97.2904000000000053</obs><adj>97.2893397995273972</adj> <stdev>0.6088146524027919</stdev>
   <qrr>99.629</qrr> <f>93.912</f> <std-residual>1.062</std-residual>
   <err-obs>-10.641</err-obs> <err-adj>-0.039</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>103</to>
   <obs>97.2940499999999844</obs><adj>97.2939849593016532</adj> <stdev>0.6095366019917259</stdev>
   <qrr>17.268</qrr> <f>85.487</f> <std-residual>0.157</std-residual>
   <err-obs>-0.664</err-obs> <err-adj>-0.014</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>104</to>
   <obs>100.2189800000000020</obs><adj>100.2192932660551463</adj> <stdev>0.5981869928261380</stdev>
   <qrr>17.282</qrr> <f>85.757</f> <std-residual>0.754</std-residual>
   <err-obs>3.198</err-obs> <err-adj>0.065</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>112</to>
   <obs>96.6950899999999791</obs><adj>96.6955386413532523</adj> <stdev>1.1062093619271780</stdev>
   <qrr>16.416</qrr> <f>73.662</f> <std-residual>1.107</std-residual>
   <err-obs>4.821</err-obs> <err-adj>0.334</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>113</to>
   <obs>96.6511099999999885</obs><adj>96.6506970838806296</adj> <stdev>1.1082469932678398</stdev>
   <qrr>16.412</qrr> <f>73.613</f> <std-residual>1.019</std-residual>
   <err-obs>-4.438</err-obs> <err-adj>-0.309</err-adj>
   </zenith-angle>
<zenith-angle> <from>4903</from> <to>114</to>
   <obs>102.0051100000000019</obs><adj>102.0045346883461121</adj> <stdev>1.1035206000159021</stdev>
   <qrr>16.422</qrr> <f>73.726</f> <std-residual>1.420</std-residual>
   <err-obs>-6.180</err-obs> <err-adj>-0.427</err-adj>
   </zenith-angle>
<direction> <from>4904</from> <to>11</to>
   <obs>390.5286100000000147</obs> <adj>390.5289218003234737</adj> <stdev>2.9867589507209975</stdev>
   <qrr>8.719</qrr> <f>28.887</f> <std-residual>1.056</std-residual>
   <err-obs>6.308</err-obs> <err-adj>3.190</err-adj>
   </direction>
<direction> <from>4904</from> <to>12</to>
   <obs>393.4642599999999675</obs> <adj>393.4642538828662168</adj> <stdev>2.9411642957591093</stdev>
   <qrr>8.990</qrr> <f>29.972</f> <std-residual>0.020</std-residual>
   <err-obs>-0.120</err-obs> <err-adj>-0.059</err-adj>
   </direction>
<direction> <from>4904</from> <to>13</to>
   <obs>3.0472999999999995</obs> <adj>3.0475597678976540</adj> <stdev>2.8555032976788080</stdev>
   <qrr>9.486</qrr> <f>32.012</f> <std-residual>0.843</std-residual>
   <err-obs>4.831</err-obs> <err-adj>2.233</err-adj>
   </direction>
<direction> <from>4904</from> <to>14</to>
   <obs>11.6392799999999994</obs> <adj>11.6394350754841458</adj> <stdev>2.9427894870477367</stdev>
   <qrr>8.980</qrr> <f>29.934</f> <std-residual>0.517</std-residual>
   <err-obs>3.046</err-obs> <err-adj>1.495</err-adj>
   </direction>
<direction> <from>4904</from> <to>15</to>
   <obs>14.0000300000000006</obs> <adj>14.0002843321538748</adj> <stdev>2.9903767301592605</stdev>
   <qrr>8.698</qrr> <f>28.801</f> <std-residual>0.862</std-residual>
   <err-obs>5.158</err-obs> <err-adj>2.615</err-adj>
   </direction>
<direction> <from>4904</from> <to>21</to>
   <obs>213.0072999999999581</obs> <adj>213.0074981464675545</adj> <stdev>2.7705819307708719</stdev>
   <qrr>9.964</qrr> <f>34.034</f> <std-residual>0.628</std-residual>
   <err-obs>3.508</err-obs> <err-adj>1.527</err-adj>
   </direction>
<direction> <from>4904</from> <to>22</to>
   <obs>210.5609799999999723</obs> <adj>210.5614670234071468</adj> <stdev>2.5231446344933937</stdev>
   <qrr>11.274</qrr> <f>39.925</f> <std-residual>1.450</std-residual>
   <err-obs>7.620</err-obs> <err-adj>2.750</err-adj>
   </direction>
<direction> <from>4904</from> <to>23</to>
   <obs>201.9951199999999858</obs> <adj>201.9947536600052160</adj> <stdev>2.1773715177723525</stdev>
   <qrr>12.899</qrr> <f>48.158</f> <std-residual>1.020</std-residual>
   <err-obs>-5.010</err-obs> <err-adj>-1.346</err-adj>
   </direction>
<direction> <from>4904</from> <to>24</to>
   <obs>195.3560200000000009</obs> <adj>195.3565105497572461</adj> <stdev>2.4386180306671443</stdev>
   <qrr>11.693</qrr> <f>41.938</f> <std-residual>1.435</std-residual>
   <err-obs>7.400</err-obs> <err-adj>2.495</err-adj>
   </direction>
<direction> <from>4904</from> <to>25</to>
   <obs>192.9521100000000047</obs> <adj>192.9519394514120449</adj> <stdev>2.6864766736725394</stdev>
   <qrr>10.423</qrr> <f>36.036</f> <std-residual>0.528</std-residual>
   <err-obs>-2.886</err-obs> <err-adj>-1.181</err-adj>
   </direction>
<direction> <from>4904</from> <to>101</to>
   <obs>0.0000000000000000</obs> <adj>399.9995967057988651</adj> <stdev>1.4318588849029421</stdev>
   <qrr>15.590</qrr> <f>65.908</f> <std-residual>1.021</std-residual>
   <err-obs>-4.563</err-obs> <err-adj>-0.530</err-adj>
   </direction>
<direction> <from>4904</from> <to>102</to>
   <obs>1.1729000000000001</obs> <adj>1.1722756740690246</adj> <stdev>1.4313499846383639</stdev>
   <qrr>15.591</qrr> <f>65.920</f> <std-residual>1.581</std-residual>
   <err-obs>-7.064</err-obs> <err-adj>-0.820</err-adj>
   </direction>
<direction> <from>4904</from> <to>103</to>
   <obs>3.7175699999999998</obs> <adj>3.7170282873911096</adj> <stdev>1.4317447307786793</stdev>
   <qrr>15.590</qrr> <f>65.911</f> <std-residual>1.372</std-residual>
   <err-obs>-6.129</err-obs> <err-adj>-0.712</err-adj>
   </direction>
<direction> <from>4904</from> <to>104</to>
   <obs>4.5119699999999998</obs> <adj>4.5116055910210759</adj> <stdev>1.4318964689024518</stdev>
   <qrr>15.590</qrr> <f>65.907</f> <std-residual>0.923</std-residual>
   <err-obs>-4.123</err-obs> <err-adj>-0.479</err-adj>
   </direction>
<direction> <from>4904</from> <to>112</to>
   <obs>204.7799200000000042</obs> <adj>204.7796103922932502</adj> <stdev>1.5212853382506362</stdev>
   <qrr>15.326</qrr> <f>63.779</f> <std-residual>0.791</std-residual>
   <err-obs>-3.564</err-obs> <err-adj>-0.468</err-adj>
   </direction>
<direction> <from>4904</from> <to>113</to>
   <obs>200.5839100000000030</obs> <adj>200.5836726005488799</adj> <stdev>1.5112857201997947</stdev>
   <qrr>15.356</qrr> <f>64.017</f> <std-residual>0.606</std-residual>
   <err-obs>-2.727</err-obs> <err-adj>-0.353</err-adj>
   </direction>
<direction> <from>4904</from> <to>114</to>
   <obs>198.7844100000000367</obs> <adj>198.7852770591032083</adj> <stdev>1.5131388117388223</stdev>
   <qrr>15.350</qrr> <f>63.973</f> <std-residual>2.213</std-residual>
   <err-obs>9.964</err-obs> <err-adj>1.293</err-adj>
   </direction>
<slope-distance> <from>4904</from> <to>11</to>
   <obs>12.7692499999999995</obs> <adj>12.7693879958827683</adj> <stdev>0.5578300653137093</stdev>
   <qrr>0.689</qrr> <f>44.217</f> <std-residual>0.166</std-residual>
   <err-obs>0.200</err-obs> <err-adj>0.062</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>12</to>
   <obs>12.6204999999999998</obs> <adj>12.6202787893055444</adj> <stdev>0.5442893914769976</stdev>
   <qrr>0.704</qrr> <f>45.571</f> <std-residual>0.264</std-residual>
   <err-obs>-0.314</err-obs> <err-adj>-0.093</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>13</to>
   <obs>12.6576500000000003</obs> <adj>12.6573415412264811</adj> <stdev>0.5403296268856193</stdev>
   <qrr>0.708</qrr> <f>45.967</f> <std-residual>0.367</std-residual>
   <err-obs>-0.436</err-obs> <err-adj>-0.127</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>14</to>
   <obs>12.5782500000000006</obs> <adj>12.5777192658764516</adj> <stdev>0.5424378533933597</stdev>
   <qrr>0.706</qrr> <f>45.756</f> <std-residual>0.632</std-residual>
   <err-obs>-0.752</err-obs> <err-adj>-0.221</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>15</to>
   <obs>12.4995499999999993</obs> <adj>12.4998834686718130</adj> <stdev>0.5539927644466879</stdev>
   <qrr>0.693</qrr> <f>44.601</f> <std-residual>0.401</std-residual>
   <err-obs>0.481</err-obs> <err-adj>0.148</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>21</to>
   <obs>14.9947900000000001</obs> <adj>14.9944751587280152</adj> <stdev>0.4718523725663603</stdev>
   <qrr>0.777</qrr> <f>52.815</f> <std-residual>0.357</std-residual>
   <err-obs>-0.405</err-obs> <err-adj>-0.090</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>22</to>
   <obs>14.8634400000000007</obs> <adj>14.8636950013871001</adj> <stdev>0.4457165780048676</stdev>
   <qrr>0.801</qrr> <f>55.428</f> <std-residual>0.285</std-residual>
   <err-obs>0.318</err-obs> <err-adj>0.063</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>23</to>
   <obs>14.9108400000000003</obs> <adj>14.9107360268639724</adj> <stdev>0.4451121771885938</stdev>
   <qrr>0.802</qrr> <f>55.489</f> <std-residual>0.116</std-residual>
   <err-obs>-0.130</err-obs> <err-adj>-0.026</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>24</to>
   <obs>14.9009400000000003</obs> <adj>14.9010490602080630</adj> <stdev>0.4582233045385081</stdev>
   <qrr>0.790</qrr> <f>54.178</f> <std-residual>0.123</std-residual>
   <err-obs>0.138</err-obs> <err-adj>0.029</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>25</to>
   <obs>14.9779400000000003</obs> <adj>14.9782792707991987</adj> <stdev>0.4898661886861898</stdev>
   <qrr>0.760</qrr> <f>51.013</f> <std-residual>0.389</std-residual>
   <err-obs>0.446</err-obs> <err-adj>0.107</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>101</to>
   <obs>70.1802200000000056</obs> <adj>70.1804629910373023</adj> <stdev>0.2321291286908725</stdev>
   <qrr>0.946</qrr> <f>76.787</f> <std-residual>0.250</std-residual>
   <err-obs>0.257</err-obs> <err-adj>0.014</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>102</to>
   <obs>70.0301199999999966</obs> <adj>70.0303965523651897</adj> <stdev>0.2318880709827066</stdev>
   <qrr>0.946</qrr> <f>76.811</f> <std-residual>0.284</std-residual>
   <err-obs>0.292</err-obs> <err-adj>0.016</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>103</to>
   <obs>69.9433700000000016</obs> <adj>69.9434535165049169</adj> <stdev>0.2318086298726083</stdev>
   <qrr>0.946</qrr> <f>76.819</f> <std-residual>0.086</std-residual>
   <err-obs>0.088</err-obs> <err-adj>0.005</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>104</to>
   <obs>70.0423700000000053</obs> <adj>70.0424838846074920</adj> <stdev>0.2320373160423327</stdev>
   <qrr>0.946</qrr> <f>76.796</f> <std-residual>0.117</std-residual>
   <err-obs>0.120</err-obs> <err-adj>0.006</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>112</to>
   <obs>38.1595500000000030</obs> <adj>38.1588365084099479</adj> <stdev>0.2318504508458920</stdev>
   <qrr>0.946</qrr> <f>76.815</f> <std-residual>0.733</std-residual>
   <err-obs>-0.754</err-obs> <err-adj>-0.041</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>113</to>
   <obs>38.1005499999999984</obs> <adj>38.1008246530596182</adj> <stdev>0.2320290339758329</stdev>
   <qrr>0.946</qrr> <f>76.797</f> <std-residual>0.282</std-residual>
   <err-obs>0.290</err-obs> <err-adj>0.016</err-adj>
   </slope-distance>
<slope-distance> <from>4904</from> <to>114</to>
   <obs>38.3920000000000030</obs> <adj>38.3918546799100611</adj> <stdev>0.2317730920540356</stdev>
   <qrr>0.946</qrr> <f>76.823</f> <std-residual>0.149</std-residual>
   <err-obs>-0.154</err-obs> <err-adj>-0.008</err-adj>
   </slope-distance>
<zenith-angle> <from>4904</from> <to>11</to>
   <obs>101.8744899999999802</obs><adj>101.8744085451543242</adj> <stdev>2.7328464248645923</stdev>
   <qrr>10.172</qrr> <f>34.932</f> <std-residual>0.255</std-residual>
   <err-obs>-1.413</err-obs> <err-adj>-0.598</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>12</to>
   <obs>88.2484199999999959</obs><adj>88.2485231325627382</adj> <stdev>2.8561928205752705</stdev>
   <qrr>9.482</qrr> <f>31.995</f> <std-residual>0.335</std-residual>
   <err-obs>1.919</err-obs> <err-adj>0.887</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>13</to>
   <obs>84.6497899999999959</obs><adj>84.6498852725867295</adj> <stdev>2.9533329775313404</stdev>
   <qrr>8.918</qrr> <f>29.683</f> <std-residual>0.319</std-residual>
   <err-obs>1.885</err-obs> <err-adj>0.932</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>14</to>
   <obs>88.4479699999999980</obs><adj>88.4484268297634628</adj> <stdev>2.8541132020100752</stdev>
   <qrr>9.494</qrr> <f>32.045</f> <std-residual>1.483</std-residual>
   <err-obs>8.488</err-obs> <err-adj>3.920</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>15</to>
   <obs>103.2168899999999923</obs><adj>103.2167270376523476</adj> <stdev>2.7590108775881603</stdev>
   <qrr>10.028</qrr> <f>34.309</f> <std-residual>0.515</std-residual>
   <err-obs>-2.867</err-obs> <err-adj>-1.237</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>21</to>
   <obs>102.2969700000000017</obs><adj>102.2964323531122375</adj> <stdev>1.9936351290172736</stdev>
   <qrr>13.665</qrr> <f>52.532</f> <std-residual>1.454</std-residual>
   <err-obs>-6.940</err-obs> <err-adj>-1.564</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>22</to>
   <obs>91.0265200000000050</obs><adj>91.0267344741864832</adj> <stdev>2.4619233609697480</stdev>
   <qrr>11.579</qrr> <f>41.383</f> <std-residual>0.630</std-residual>
   <err-obs>3.267</err-obs> <err-adj>1.123</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>23</to>
   <obs>87.8273999999999830</obs><adj>87.8276192745345128</adj> <stdev>2.7904309640895626</stdev>
   <qrr>9.853</qrr> <f>33.561</f> <std-residual>0.699</std-residual>
   <err-obs>3.926</err-obs> <err-adj>1.733</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>24</to>
   <obs>91.1767099999999999</obs><adj>91.1770313117187214</adj> <stdev>2.4871184989587203</stdev>
   <qrr>11.454</qrr> <f>40.783</f> <std-residual>0.949</std-residual>
   <err-obs>4.948</err-obs> <err-adj>1.735</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>25</to>
   <obs>103.0840699999999828</obs><adj>103.0833519704361976</adj> <stdev>2.1429769601021422</stdev>
   <qrr>13.048</qrr> <f>48.977</f> <std-residual>1.988</std-residual>
   <err-obs>-9.708</err-obs> <err-adj>-2.527</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>101</to>
   <obs>100.0670299999999884</obs><adj>100.0664715867820149</adj> <stdev>0.5931190533851242</stdev>
   <qrr>17.288</qrr> <f>85.878</f> <std-residual>1.343</std-residual>
   <err-obs>-5.698</err-obs> <err-adj>-0.114</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>102</to>
   <obs>97.2903199999999799</obs><adj>97.2893103609402061</adj> <stdev>0.6045908926795180</stdev>
   <qrr>99.634</qrr> <f>93.954</f> <std-residual>1.011</std-residual>
   <err-obs>-10.133</err-obs> <err-adj>-0.037</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>103</to>
   <obs>97.2950199999999938</obs><adj>97.2939557563848325</adj> <stdev>0.6053087813752888</stdev>
   <qrr>99.634</qrr> <f>93.947</f> <std-residual>1.066</std-residual>
   <err-obs>-10.682</err-obs> <err-adj>-0.039</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>104</to>
   <obs>100.2192200000000071</obs><adj>100.2192626686499750</adj> <stdev>0.5941020520197036</stdev>
   <qrr>17.287</qrr> <f>85.855</f> <std-residual>0.103</std-residual>
   <err-obs>0.435</err-obs> <err-adj>0.009</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>112</to>
   <obs>96.6950199999999995</obs><adj>96.6954795860006300</adj> <stdev>1.0991813213414157</stdev>
   <qrr>16.432</qrr> <f>73.829</f> <std-residual>1.134</std-residual>
   <err-obs>4.934</err-obs> <err-adj>0.338</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>113</to>
   <obs>96.6499099999999913</obs><adj>96.6506389238862056</adj> <stdev>1.1012209069897110</stdev>
   <qrr>16.427</qrr> <f>73.780</f> <std-residual>1.798</std-residual>
   <err-obs>7.827</err-obs> <err-adj>0.538</err-adj>
   </zenith-angle>
<zenith-angle> <from>4904</from> <to>114</to>
   <obs>102.0051399999999973</obs><adj>102.0044801177097469</adj> <stdev>1.0958400237975858</stdev>
   <qrr>16.439</qrr> <f>73.909</f> <std-residual>1.628</std-residual>
   <err-obs>-7.081</err-obs> <err-adj>-0.482</err-adj>
   </zenith-angle>
<direction> <from>4905</from> <to>11</to>
   <obs>394.3616299999999910</obs> <adj>394.3618336060312117</adj> <stdev>2.0628842269101200</stdev>
   <qrr>4.745</qrr> <f>31.237</f> <std-residual>0.935</std-residual>
   <err-obs>3.862</err-obs> <err-adj>1.826</err-adj>
   </direction>
<direction> <from>4905</from> <to>12</to>
   <obs>396.3401700000000005</obs> <adj>396.3401174707035466</adj> <stdev>1.9893774950782568</stdev>
   <qrr>5.042</qrr> <f>33.687</f> <std-residual>0.234</std-residual>
   <err-obs>-0.938</err-obs> <err-adj>-0.412</err-adj>
   </direction>
<direction> <from>4905</from> <to>13</to>
   <obs>2.5444000000000000</obs> <adj>2.5443255359267094</adj> <stdev>1.9003770769583754</stdev>
   <qrr>5.389</qrr> <f>36.654</f> <std-residual>0.321</std-residual>
   <err-obs>-1.244</err-obs> <err-adj>-0.499</err-adj>
   </direction>
<direction> <from>4905</from> <to>14</to>
   <obs>8.1050399999999989</obs> <adj>8.1048933372141256</adj> <stdev>2.0009821358294824</stdev>
   <qrr>4.996</qrr> <f>33.301</f> <std-residual>0.656</std-residual>
   <err-obs>-2.642</err-obs> <err-adj>-1.175</err-adj>
   </direction>
<direction> <from>4905</from> <to>15</to>
   <obs>9.6590799999999994</obs> <adj>9.6585791618291150</adj> <stdev>2.0668245332938437</stdev>
   <qrr>4.728</qrr> <f>31.106</f> <std-residual>2.303</std-residual>
   <err-obs>-9.533</err-obs> <err-adj>-4.525</err-adj>
   </direction>
<direction> <from>4905</from> <to>21</to>
   <obs>221.5188599999999894</obs> <adj>221.5187177542983648</adj> <stdev>2.8457423439759610</stdev>
   <qrr>0.902</qrr> <f>5.142</f> <std-residual>1.498</std-residual>
   <err-obs>-14.197</err-obs> <err-adj>-12.774</err-adj>
   </direction>
<direction> <from>4905</from> <to>22</to>
   <obs>217.3969500000000039</obs> <adj>217.3968666326368577</adj> <stdev>2.7900715263062343</stdev>
   <qrr>1.216</qrr> <f>6.998</f> <std-residual>0.756</std-residual>
   <err-obs>-6.173</err-obs> <err-adj>-5.339</err-adj>
   </direction>
<direction> <from>4905</from> <to>23</to>
   <obs>201.6579299999999648</obs> <adj>201.6580176840460865</adj> <stdev>2.7160954789476994</stdev>
   <qrr>1.623</qrr> <f>9.463</f> <std-residual>0.688</std-residual>
   <err-obs>4.863</err-obs> <err-adj>3.986</err-adj>
   </direction>
<direction> <from>4905</from> <to>24</to>
   <obs>189.4702699999999993</obs> <adj>189.4702098961505499</adj> <stdev>2.7685592738705855</stdev>
   <qrr>1.335</qrr> <f>7.715</f> <std-residual>0.520</std-residual>
   <err-obs>-4.052</err-obs> <err-adj>-3.451</err-adj>
   </direction>
<direction> <from>4905</from> <to>25</to>
   <obs>185.2988699999999653</obs> <adj>185.2988577631204237</adj> <stdev>2.8244662185699663</stdev>
   <qrr>1.022</qrr> <f>5.851</f> <std-residual>0.121</std-residual>
   <err-obs>-1.077</err-obs> <err-adj>-0.955</err-adj>
   </direction>
<direction> <from>4905</from> <to>101</to>
   <obs>0.0000000000000000</obs> <adj>399.9994242202599821</adj> <stdev>1.1734339281398727</stdev>
   <qrr>7.623</qrr> <f>60.886</f> <std-residual>2.085</std-residual>
   <err-obs>-6.798</err-obs> <err-adj>-1.040</err-adj>
   </direction>
<direction> <from>4905</from> <to>102</to>
   <obs>1.0692299999999999</obs> <adj>1.0693852924070484</adj> <stdev>1.1729472107162926</stdev>
   <qrr>7.624</qrr> <f>60.902</f> <std-residual>0.562</std-residual>
   <err-obs>1.833</err-obs> <err-adj>0.280</err-adj>
   </direction>
<direction> <from>4905</from> <to>103</to>
   <obs>3.3896099999999998</obs> <adj>3.3898922695110207</adj> <stdev>1.1731925574394226</stdev>
   <qrr>7.624</qrr> <f>60.894</f> <std-residual>1.022</std-residual>
   <err-obs>3.332</err-obs> <err-adj>0.510</err-adj>
   </direction>
<direction> <from>4905</from> <to>104</to>
   <obs>4.1140699999999999</obs> <adj>4.1148765951166233</adj> <stdev>1.1733261667866119</stdev>
   <qrr>7.623</qrr> <f>60.889</f> <std-residual>2.921</std-residual>
   <err-obs>9.523</err-obs> <err-adj>1.457</err-adj>
   </direction>
<direction> <from>4905</from> <to>111</to>
   <obs>207.3667499999999961</obs> <adj>207.3643640970839215</adj> <stdev>1.5010586411194007</stdev>
   <qrr>2497.747</qrr> <f>96.998</f> <std-residual>0.477</std-residual>
   <err-obs>-23.881</err-obs> <err-adj>-0.022</err-adj>
   </direction>
<direction> <from>4905</from> <to>112</to>
   <obs>205.1528399999999976</obs> <adj>205.1523625568978559</adj> <stdev>1.4696201949514949</stdev>
   <qrr>6.840</qrr> <f>51.013</f> <std-residual>1.826</std-residual>
   <err-obs>-6.282</err-obs> <err-adj>-1.508</err-adj>
   </direction>
<direction> <from>4905</from> <to>113</to>
   <obs>200.0514799999999980</obs> <adj>200.0518120316161230</adj> <stdev>1.4458858822980103</stdev>
   <qrr>6.909</qrr> <f>51.804</f> <std-residual>1.263</std-residual>
   <err-obs>4.325</err-obs> <err-adj>1.005</err-adj>
   </direction>
<direction> <from>4905</from> <to>114</to>
   <obs>197.8728499999999713</obs> <adj>197.8731167814847538</adj> <stdev>1.4518508739363374</stdev>
   <qrr>6.892</qrr> <f>51.605</f> <std-residual>1.016</std-residual>
   <err-obs>3.484</err-obs> <err-adj>0.816</err-adj>
   </direction>
<slope-distance> <from>4905</from> <to>11</to>
   <obs>19.4495700000000014</obs> <adj>19.4496332483576140</adj> <stdev>0.5646924312282247</stdev>
   <qrr>0.681</qrr> <f>43.531</f> <std-residual>0.077</std-residual>
   <err-obs>0.093</err-obs> <err-adj>0.030</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>12</to>
   <obs>19.2665700000000015</obs> <adj>19.2667591242490701</adj> <stdev>0.5554314154459294</stdev>
   <qrr>0.691</qrr> <f>44.457</f> <std-residual>0.227</std-residual>
   <err-obs>0.274</err-obs> <err-adj>0.084</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>13</to>
   <obs>19.2920699999999989</obs> <adj>19.2925796159694194</adj> <stdev>0.5523735220306863</stdev>
   <qrr>0.695</qrr> <f>44.763</f> <std-residual>0.611</std-residual>
   <err-obs>0.733</err-obs> <err-adj>0.224</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>14</to>
   <obs>19.2193000000000005</obs> <adj>19.2192366274470139</adj> <stdev>0.5537221455338029</stdev>
   <qrr>0.693</qrr> <f>44.628</f> <std-residual>0.076</std-residual>
   <err-obs>-0.091</err-obs> <err-adj>-0.028</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>15</to>
   <obs>19.1736499999999985</obs> <adj>19.1739403972639053</adj> <stdev>0.5611895385951492</stdev>
   <qrr>0.685</qrr> <f>43.881</f> <std-residual>0.351</std-residual>
   <err-obs>0.424</err-obs> <err-adj>0.133</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>21</to>
   <obs>8.4198199999999996</obs> <adj>8.4188890077642249</adj> <stdev>0.4324128726305604</stdev>
   <qrr>0.813</qrr> <f>56.759</f> <std-residual>1.033</std-residual>
   <err-obs>-1.145</err-obs> <err-adj>-0.214</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>22</to>
   <obs>8.3438700000000008</obs> <adj>8.3441835971428873</adj> <stdev>0.4005983310205173</stdev>
   <qrr>0.840</qrr> <f>59.940</f> <std-residual>0.342</std-residual>
   <err-obs>0.374</err-obs> <err-adj>0.060</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>23</to>
   <obs>8.3914500000000007</obs> <adj>8.3909868781450321</adj> <stdev>0.4011826913354158</stdev>
   <qrr>0.839</qrr> <f>59.882</f> <std-residual>0.506</std-residual>
   <err-obs>-0.552</err-obs> <err-adj>-0.089</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>24</to>
   <obs>8.3416200000000007</obs> <adj>8.3415425757505179</adj> <stdev>0.4181360901917673</stdev>
   <qrr>0.825</qrr> <f>58.186</f> <std-residual>0.085</std-residual>
   <err-obs>-0.094</err-obs> <err-adj>-0.016</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>25</to>
   <obs>8.3597500000000000</obs> <adj>8.3597144935529677</adj> <stdev>0.4571107499226604</stdev>
   <qrr>0.791</qrr> <f>54.289</f> <std-residual>0.040</std-residual>
   <err-obs>-0.045</err-obs> <err-adj>-0.009</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>101</to>
   <obs>76.9339700000000022</obs> <adj>76.9335380473857100</adj> <stdev>0.2264512663741174</stdev>
   <qrr>0.949</qrr> <f>77.355</f> <std-residual>0.443</std-residual>
   <err-obs>-0.455</err-obs> <err-adj>-0.023</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>102</to>
   <obs>76.7823999999999955</obs> <adj>76.7824292814983806</adj> <stdev>0.2261627628770901</stdev>
   <qrr>0.949</qrr> <f>77.384</f> <std-residual>0.030</std-residual>
   <err-obs>0.031</err-obs> <err-adj>0.002</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>103</to>
   <obs>76.6946499999999958</obs> <adj>76.6944240972675431</adj> <stdev>0.2260684110419387</stdev>
   <qrr>0.949</qrr> <f>77.393</f> <std-residual>0.232</std-residual>
   <err-obs>-0.238</err-obs> <err-adj>-0.012</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>104</to>
   <obs>76.7947000000000060</obs> <adj>76.7948137437342382</adj> <stdev>0.2263281247254535</stdev>
   <qrr>0.949</qrr> <f>77.367</f> <std-residual>0.117</std-residual>
   <err-obs>0.120</err-obs> <err-adj>0.006</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>111</to>
   <obs>31.5632300000000008</obs> <adj>31.5626209641093318</adj> <stdev>0.2253489081614742</stdev>
   <qrr>0.949</qrr> <f>77.465</f> <std-residual>0.625</std-residual>
   <err-obs>-0.642</err-obs> <err-adj>-0.033</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>112</to>
   <obs>31.4237099999999998</obs> <adj>31.4228851209179005</adj> <stdev>0.2259947017724179</stdev>
   <qrr>0.949</qrr> <f>77.401</f> <std-residual>0.847</std-residual>
   <err-obs>-0.869</err-obs> <err-adj>-0.044</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>113</to>
   <obs>31.3613800000000005</obs> <adj>31.3608396989489187</adj> <stdev>0.2262935786223014</stdev>
   <qrr>0.949</qrr> <f>77.371</f> <std-residual>0.555</std-residual>
   <err-obs>-0.569</err-obs> <err-adj>-0.029</err-adj>
   </slope-distance>
<slope-distance> <from>4905</from> <to>114</to>
   <obs>31.6493000000000002</obs> <adj>31.6491672357023646</adj> <stdev>0.2258685189016321</stdev>
   <qrr>0.949</qrr> <f>77.413</f> <std-residual>0.136</std-residual>
   <err-obs>-0.140</err-obs> <err-adj>-0.007</err-adj>
   </slope-distance>
<zenith-angle> <from>4905</from> <to>11</to>
   <obs>101.0888300000000015</obs><adj>101.0887723356253076</adj> <stdev>1.8008718237760473</stdev>
   <qrr>5.757</qrr> <f>39.971</f> <std-residual>0.240</std-residual>
   <err-obs>-0.901</err-obs> <err-adj>-0.325</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>12</to>
   <obs>92.1834499999999792</obs><adj>92.1833959890845449</adj> <stdev>1.9759552386366588</stdev>
   <qrr>5.096</qrr> <f>34.135</f> <std-residual>0.239</std-residual>
   <err-obs>-0.954</err-obs> <err-adj>-0.414</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>13</to>
   <obs>89.8405999999999949</obs><adj>89.8405628176802225</adj> <stdev>2.0875193551681233</stdev>
   <qrr>4.642</qrr> <f>30.416</f> <std-residual>0.173</std-residual>
   <err-obs>-0.721</err-obs> <err-adj>-0.349</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>14</to>
   <obs>92.3202699999999936</obs><adj>92.3196386300470522</adj> <stdev>1.9704579621649718</stdev>
   <qrr>5.117</qrr> <f>34.318</f> <std-residual>2.791</std-residual>
   <err-obs>-11.104</err-obs> <err-adj>-4.790</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>15</to>
   <obs>101.9526299999999992</obs><adj>101.9527063542490595</adj> <stdev>1.8094568322292806</stdev>
   <qrr>5.726</qrr> <f>39.685</f> <std-residual>0.319</std-residual>
   <err-obs>1.200</err-obs> <err-adj>0.437</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>21</to>
   <obs>103.7638899999999893</obs><adj>103.7639631649252721</adj> <stdev>2.6822949262052171</stdev>
   <qrr>1.805</qrr> <f>10.590</f> <std-residual>0.545</std-residual>
   <err-obs>3.648</err-obs> <err-adj>2.916</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>22</to>
   <obs>83.5561500000000024</obs><adj>83.5559954432187055</adj> <stdev>2.7786102836847864</stdev>
   <qrr>1.279</qrr> <f>7.380</f> <std-residual>1.366</std-residual>
   <err-obs>-10.873</err-obs> <err-adj>-9.327</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>23</to>
   <obs>77.7207699999999875</obs><adj>77.7208206974959808</adj> <stdev>2.8657139337139377</stdev>
   <qrr>0.788</qrr> <f>4.476</f> <std-residual>0.571</std-residual>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>24</to>
   <obs>83.7840899999999920</obs><adj>83.7841278975262043</adj> <stdev>2.7885617575284916</stdev>
   <qrr>1.224</qrr> <f>7.048</f> <std-residual>0.343</std-residual>
   <err-obs>2.787</err-obs> <err-adj>2.408</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>25</to>
   <obs>105.1981899999999968</obs><adj>105.1983986563365789</adj> <stdev>2.8166758633671600</stdev>
   <qrr>1.066</qrr> <f>6.111</f> <std-residual>2.021</std-residual>
   <err-obs>17.611</err-obs> <err-adj>15.524</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>101</to>
   <obs>100.0261899999999997</obs><adj>100.0248084799912931</adj> <stdev>0.5054527243587584</stdev>
   <qrr>99.745</qrr> <f>94.945</f> <std-residual>1.383</std-residual>
   <err-obs>-13.851</err-obs> <err-adj>-0.035</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>102</to>
   <obs>97.4927699999999930</obs><adj>97.4918801917688427</adj> <stdev>0.5167499740160350</stdev>
   <qrr>8.733</qrr> <f>82.775</f> <std-residual>3.011</std-residual>
   <err-obs>-9.170</err-obs> <err-adj>-0.272</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>103</to>
   <obs>97.4970999999999890</obs><adj>97.4963109985172025</adj> <stdev>0.5173101018131154</stdev>
   <qrr>8.732</qrr> <f>82.756</f> <std-residual>2.670</std-residual>
   <err-obs>-8.132</err-obs> <err-adj>-0.242</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>104</to>
   <obs>100.1642499999999814</obs><adj>100.1640902961854351</adj> <stdev>0.5060895810797985</stdev>
   <qrr>8.744</qrr> <f>83.130</f> <std-residual>0.540</std-residual>
   <err-obs>-1.644</err-obs> <err-adj>-0.047</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>111</to>
   <obs>102.0105199999999854</obs><adj>102.0114711554359701</adj> <stdev>1.2501719703020877</stdev>
   <qrr>98.437</qrr> <f>87.498</f> <std-residual>0.959</std-residual>
   <err-obs>9.663</err-obs> <err-adj>0.151</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>112</to>
   <obs>95.8977299999999957</obs><adj>95.8983528340670972</adj> <stdev>1.2488952814068204</stdev>
   <qrr>7.440</qrr> <f>58.370</f> <std-residual>2.283</std-residual>
   <err-obs>7.534</err-obs> <err-adj>1.306</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>113</to>
   <obs>95.8419200000000018</obs><adj>95.8418314054120515</adj> <stdev>1.2520443859652468</stdev>
   <qrr>7.432</qrr> <f>58.265</f> <std-residual>0.325</std-residual>
   <err-obs>-1.073</err-obs> <err-adj>-0.187</err-adj>
   </zenith-angle>
<zenith-angle> <from>4905</from> <to>114</to>
   <obs>102.3440399999999926</obs><adj>102.3445598244701245</adj> <stdev>1.2512522366571028</stdev>
   <qrr>7.434</qrr> <f>58.292</f> <std-residual>1.906</std-residual>
   <err-obs>6.293</err-obs> <err-adj>1.095</err-adj>
   </zenith-angle>

</observations>

</gama-local-adjustment>
