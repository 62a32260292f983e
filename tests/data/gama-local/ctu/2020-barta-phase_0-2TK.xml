<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Ales Barta,
Geodetic measurement of the displacement of metro tunnels
on route B in Krizikova station,
https://dspace.cvut.cz/handle/10467/88808

Appendix A.2
Free network configuration, phase 0, tunnel 2
(Konfigurace volne site na 2TK v zakladni etape)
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
   <coordinates-summary-adjusted>    <count-xyz>20</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>20</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>35</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>35</z-angles>
   <s-dists>35</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>105</equations>
   <unknowns>62</unknowns>
   <degrees-of-freedom>47</degrees-of-freedom>
   <defect>4</defect>
   <sum-of-squares>3.5830921e+01</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>8.7313231e-01</aposteriori>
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
   <point> <id>11</id> <X>2019.370131</X> <Y>9998.225716</Y> <Z>199.653103</Z> </point>
   <point> <id>12</id> <X>2019.089545</X> <Y>9998.846703</Y> <Z>202.345271</Z> </point>
   <point> <id>13</id> <X>2019.029808</X> <Y>10000.706446</Y> <Z>203.051531</Z> </point>
   <point> <id>14</id> <X>2018.920840</X> <Y>10002.367639</Y> <Z>202.298430</Z> </point>
   <point> <id>15</id> <X>2018.939545</X> <Y>10002.841711</Y> <Z>199.397594</Z> </point>
   <point> <id>21</id> <X>1992.071117</X> <Y>9997.133488</Y> <Z>199.488215</Z> </point>
   <point> <id>22</id> <X>1992.232363</X> <Y>9997.743775</Y> <Z>202.116996</Z> </point>
   <point> <id>23</id> <X>1992.118270</X> <Y>9999.715574</Y> <Z>202.862588</Z> </point>
   <point> <id>24</id> <X>1992.035430</X> <Y>10001.249596</Y> <Z>202.087242</Z> </point>
   <point> <id>25</id> <X>1991.885458</X> <Y>10001.827522</Y> <Z>199.303648</Z> </point>
   <point> <id>101</id> <X>2076.931289</X> <Y>9999.998688</Y> <Z>199.956269</Z> </point>
   <point> <id>102</id> <X>2076.708585</X> <Y>10001.287901</Y> <Z>203.010502</Z> </point>
   <point> <id>103</id> <X>2076.520486</X> <Y>10004.077767</Y> <Z>203.001699</Z> </point>
   <point> <id>104</id> <X>2076.627367</X> <Y>10004.959366</Y> <Z>199.788308</Z> </point>
   <point> <id>111</id> <X>1968.665138</X> <Y>9996.258155</Y> <Z>198.989157</Z> </point>
   <point> <id>112</id> <X>1968.745104</X> <Y>9997.364308</Y> <Z>202.009382</Z> </point>
   <point> <id>113</id> <X>1968.703866</X> <Y>9999.873911</Y> <Z>202.033168</Z> </point>
   <point> <id>114</id> <X>1968.386775</X> <Y>10000.955542</Y> <Z>198.820933</Z> </point>
   <point> <id>4901</id> <X>2006.679851</X> <Y>10000.258695</Y> <Z>200.062471</Z> </point>
   <point> <id>4902</id> <X>2000.018893</X> <Y>10000.000786</Y> <Z>199.999492</Z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>11</id> <X>2019.3701240646976203</X> <Y>9998.2257187436225649</Y> <Z>199.6531030670048210</Z> </point>
   <point> <id>12</id> <X>2019.0895352708500923</X> <Y>9998.8467057998786913</Y> <Z>202.3452686301487802</Z> </point>
   <point> <id>13</id> <X>2019.0297975659248095</X> <Y>10000.7064454626888619</Y> <Z>203.0515278651269853</Z> </point>
   <point> <id>14</id> <X>2018.9208358278690412</X> <Y>10002.3676372603094933</Y> <Z>202.2984283368592173</Z> </point>
   <point> <id>15</id> <X>2018.9395398527572070</X> <Y>10002.8417086391182238</Y> <Z>199.3975939168542766</Z> </point>
   <point> <id>21</id> <X>1992.0710911526589371</X> <Y>9997.1334848007227265</Y> <Z>199.4882144271372511</Z> </point>
   <point> <id>22</id> <X>1992.2323383300092701</X> <Y>9997.7437729776975175</Y> <Z>202.1169986060157271</Z> </point>
   <point> <id>23</id> <X>1992.1182518546067968</X> <Y>9999.7155735863798327</Y> <Z>202.8625901559140061</Z> </point>
   <point> <id>24</id> <X>1992.0354115514617206</X> <Y>10001.2495949426011066</Y> <Z>202.0872436757898072</Z> </point>
   <point> <id>25</id> <X>1991.8854359595745791</X> <Y>10001.8275226242913050</Y> <Z>199.3036485794200701</Z> </point>
   <point> <id>101</id> <X>2076.9313013190071615</X> <Y>9999.9986881524200726</Y> <Z>199.9562691615722088</Z> </point>
   <point> <id>102</id> <X>2076.7085979047842557</X> <Y>10001.2879010355063656</Y> <Z>203.0105019878559460</Z> </point>
   <point> <id>103</id> <X>2076.5204986435383034</X> <Y>10004.0777669338458509</Y> <Z>203.0016984867008034</Z> </point>
   <point> <id>104</id> <X>2076.6273799635582691</X> <Y>10004.9593665409211098</Y> <Z>199.7883078285524618</Z> </point>
   <point> <id>111</id> <X>1968.6651628641059233</X> <Y>9996.2581574888481555</Y> <Z>198.9891586264878640</Z> </point>
   <point> <id>112</id> <X>1968.7451181760848158</X> <Y>9997.3643089682846039</Y> <Z>202.0093818425983443</Z> </point>
   <point> <id>113</id> <X>1968.7038806855193798</X> <Y>9999.8739116175474919</Y> <Z>202.0331680274447876</Z> </point>
   <point> <id>114</id> <X>1968.3867882422969160</X> <Y>10000.9555418984855351</Y> <Z>198.8209334206038363</Z> </point>
   <point> <id>4901</id> <X>2006.6798520921543059</X> <Y>10000.2586953743648337</Y> <Z>200.0624702423596091</Z> </point>
   <point> <id>4902</id> <X>2000.0189186785407855</X> <Y>10000.0007871524667280</Y> <Z>199.9994931155531219</Z> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>4901</id> <approx>399.763513</approx> <adj>399.763512</adj> </orientation>
   <orientation> <id>4902</id> <approx>399.999214</approx> <adj>399.999214</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>62</dim> <band>61</band>
<flt>4.0768705e-01</flt> <flt>-5.1095135e-02</flt> <flt>-1.0571375e-02</flt>
<flt>-4.8573291e-03</flt> <flt>5.6404161e-03</flt> <flt>-1.0690598e-03</flt>
<flt>-1.3115766e-02</flt> <flt>4.0037707e-03</flt> <flt>-3.3766533e-03</flt>
<flt>-2.0458989e-02</flt> <flt>6.0914032e-04</flt> <flt>-3.6154077e-03</flt>
<flt>-2.3044154e-02</flt> <flt>-7.7028159e-04</flt> <flt>1.9241796e-03</flt>
<flt>-2.0082552e-02</flt> <flt>-1.5585389e-03</flt> <flt>-9.0506620e-04</flt>
<flt>-2.4470256e-02</flt> <flt>-1.7314223e-03</flt> <flt>4.8624348e-03</flt>
<flt>-2.7485976e-02</flt> <flt>2.7020439e-03</flt> <flt>7.5027635e-03</flt>
<flt>-2.8618435e-02</flt> <flt>6.8777245e-03</flt> <flt>5.7010199e-03</flt>
<flt>-2.5224969e-02</flt> <flt>7.7268258e-03</flt> <flt>-1.6281963e-03</flt>
<flt>-2.3887176e-02</flt> <flt>1.3115074e-04</flt> <flt>4.1696297e-04</flt>
<flt>-2.3775784e-02</flt> <flt>2.8127465e-03</flt> <flt>-5.4293653e-04</flt>
<flt>-2.3758573e-02</flt> <flt>1.9347767e-03</flt> <flt>-5.4348229e-04</flt>
<flt>-2.3766960e-02</flt> <flt>1.6546849e-03</flt> <flt>4.7013606e-04</flt>
<flt>-5.5799507e-02</flt> <flt>-4.3448978e-04</flt> <flt>-1.8143224e-03</flt>
<flt>-2.3977411e-02</flt> <flt>3.6041483e-03</flt> <flt>1.5283230e-03</flt>
<flt>-2.4009213e-02</flt> <flt>4.8003109e-03</flt> <flt>1.5525673e-03</flt>
<flt>-2.3588797e-02</flt> <flt>5.0198566e-03</flt> <flt>-5.6197277e-04</flt>
<flt>8.5419806e-03</flt> <flt>5.4244080e-03</flt> <flt>9.3544178e-04</flt>
<flt>-6.3071865e-03</flt> <flt>2.6478632e-03</flt> <flt>-2.6535650e-04</flt>
<flt>3.6063694e-02</flt> <flt>-5.2417772e-02</flt> <flt>1.4081857e-02</flt>
<flt>1.4448747e-03</flt> <flt>5.0216501e-03</flt> <flt>3.7238595e-03</flt>
<flt>1.1823772e-04</flt> <flt>3.0237043e-03</flt> <flt>3.8198984e-03</flt>
<flt>-2.0469607e-04</flt> <flt>1.1401049e-03</flt> <flt>3.4734635e-03</flt>
<flt>-4.5392989e-04</flt> <flt>2.9194038e-04</flt> <flt>3.2450190e-03</flt>
<flt>5.6207004e-05</flt> <flt>6.1309880e-04</flt> <flt>-2.1563029e-04</flt>
<flt>-2.6001978e-04</flt> <flt>1.7279859e-03</flt> <flt>3.2270306e-04</flt>
<flt>4.2302990e-04</flt> <flt>3.2739128e-03</flt> <flt>8.4145666e-04</flt>
<flt>1.7474127e-05</flt> <flt>4.6278506e-03</flt> <flt>6.6796093e-04</flt>
<flt>-3.6324260e-04</flt> <flt>5.4922528e-03</flt> <flt>3.8735921e-04</flt>
<flt>9.8814274e-05</flt> <flt>3.5357162e-03</flt> <flt>-3.3949220e-02</flt>
<flt>-8.2006660e-05</flt> <flt>3.1066008e-03</flt> <flt>6.7501462e-03</flt>
<flt>-9.6696042e-05</flt> <flt>2.0277434e-03</flt> <flt>6.6840874e-03</flt>
<flt>-1.2923632e-04</flt> <flt>1.6893263e-03</flt> <flt>6.6470268e-03</flt>
<flt>-7.7169533e-05</flt> <flt>-1.5251109e-03</flt> <flt>-3.4657356e-03</flt>
<flt>-2.3746896e-04</flt> <flt>2.4213374e-03</flt> <flt>-7.5314686e-03</flt>
<flt>3.2214812e-05</flt> <flt>3.4659123e-03</flt> <flt>-7.4039102e-03</flt>
<flt>-6.8646549e-05</flt> <flt>4.0123910e-03</flt> <flt>-2.4394596e-03</flt>
<flt>-5.7077351e-05</flt> <flt>3.6634048e-03</flt> <flt>2.4749373e-03</flt>
<flt>-9.8692949e-05</flt> <flt>3.4853126e-03</flt> <flt>1.8856494e-03</flt>
<flt>-6.1969885e-05</flt> <flt>7.1057843e-02</flt> <flt>7.8228645e-02</flt>
<flt>3.6411559e-03</flt> <flt>-3.2961190e-03</flt> <flt>2.6979219e-04</flt>
<flt>1.4226655e-04</flt> <flt>-4.1126690e-03</flt> <flt>-2.7782822e-04</flt>
<flt>-2.3521907e-04</flt> <flt>-2.8320931e-03</flt> <flt>-6.4305358e-04</flt>
<flt>2.2494843e-04</flt> <flt>1.8784980e-03</flt> <flt>1.4780524e-04</flt>
<flt>7.2006528e-04</flt> <flt>1.1508796e-03</flt> <flt>-5.0041205e-05</flt>
<flt>7.8271950e-04</flt> <flt>3.0286464e-03</flt> <flt>4.3658199e-04</flt>
<flt>3.1350874e-04</flt> <flt>3.5868953e-03</flt> <flt>1.8973098e-05</flt>
<flt>-2.3249950e-05</flt> <flt>3.2287489e-03</flt> <flt>-3.6321738e-04</flt>
<flt>2.8194010e-04</flt> <flt>8.9415947e-04</flt> <flt>-3.7799605e-05</flt>
<flt>7.6554559e-04</flt> <flt>8.1183752e-04</flt> <flt>-5.6405400e-05</flt>
<flt>-2.1047190e-03</flt> <flt>-1.1312458e-04</flt> <flt>-7.0510978e-05</flt>
<flt>-2.1266696e-03</flt> <flt>-1.0926731e-04</flt> <flt>-1.0287098e-04</flt>
<flt>-2.1190121e-03</flt> <flt>8.6221445e-04</flt> <flt>-4.8676576e-05</flt>
<flt>-2.0932332e-03</flt> <flt>-3.3911592e-04</flt> <flt>-3.1423896e-04</flt>
<flt>-3.5595371e-04</flt> <flt>2.2000491e-03</flt> <flt>7.1756107e-07</flt>
<flt>1.3306264e-04</flt> <flt>2.2213340e-03</flt> <flt>-9.7051904e-05</flt>
<flt>1.3339388e-04</flt> <flt>-6.5141439e-05</flt> <flt>-8.0828514e-05</flt>
<flt>1.6691542e-04</flt> <flt>3.7334206e-04</flt> <flt>-1.3381201e-04</flt>
<flt>9.5027966e-04</flt> <flt>1.2023007e-03</flt> <flt>-4.2409506e-05</flt>
<flt>8.0225496e-04</flt> <flt>-1.0120844e-03</flt> <flt>1.7583611e-03</flt>
<flt>3.8211029e-01</flt> <flt>-3.3005474e-02</flt> <flt>5.8137256e-02</flt>
<flt>-5.0702566e-03</flt> <flt>3.0827820e-03</flt> <flt>-6.0652122e-03</flt>
<flt>-1.2172799e-02</flt> <flt>5.6584757e-04</flt> <flt>-6.6372344e-03</flt>
<flt>-2.1177150e-02</flt> <flt>-1.8074634e-03</flt> <flt>-2.3042363e-03</flt>
<flt>-2.5011779e-02</flt> <flt>-3.9849497e-03</flt> <flt>-4.2400014e-03</flt>
<flt>-2.0949683e-02</flt> <flt>-1.6615892e-03</flt> <flt>7.4182586e-04</flt>
<flt>-2.1093657e-02</flt> <flt>1.9034462e-03</flt> <flt>2.1021438e-03</flt>
<flt>-2.3234973e-02</flt> <flt>4.9690063e-03</flt> <flt>1.1745430e-03</flt>
<flt>-3.0112784e-02</flt> <flt>7.4624672e-03</flt> <flt>-5.0266906e-03</flt>
<flt>-2.3583343e-02</flt> <flt>1.9191535e-04</flt> <flt>-3.4055530e-03</flt>
<flt>-2.3469075e-02</flt> <flt>1.9646067e-03</flt> <flt>-4.3738883e-03</flt>
<flt>-2.3440992e-02</flt> <flt>1.0792054e-03</flt> <flt>-4.3738181e-03</flt>
<flt>-2.3469226e-02</flt> <flt>7.9685723e-04</flt> <flt>-3.3522103e-03</flt>
<flt>-5.6998656e-02</flt> <flt>-2.0115051e-03</flt> <flt>-4.3126423e-03</flt>
<flt>-2.3384591e-02</flt> <flt>2.3007403e-03</flt> <flt>-1.9973888e-03</flt>
<flt>-2.3430423e-02</flt> <flt>3.4432789e-03</flt> <flt>-1.9739432e-03</flt>
<flt>-2.3500410e-02</flt> <flt>3.7842417e-03</flt> <flt>-4.0399579e-03</flt>
<flt>1.0410206e-02</flt> <flt>4.1295037e-03</flt> <flt>-3.9940376e-03</flt>
<flt>-7.5633734e-03</flt> <flt>1.7754325e-03</flt> <flt>-2.7628355e-03</flt>
<flt>2.6249236e-02</flt> <flt>-3.8628577e-02</flt> <flt>1.0009189e-02</flt>
<flt>-5.5924115e-03</flt> <flt>1.4496107e-03</flt> <flt>4.0221439e-03</flt>
<flt>7.7135128e-05</flt> <flt>-7.6103850e-04</flt> <flt>3.5391438e-03</flt>
<flt>-1.8898869e-04</flt> <flt>-1.0532391e-03</flt> <flt>3.3824626e-03</flt>
<flt>5.1110318e-04</flt> <flt>2.7608790e-04</flt> <flt>1.7386937e-04</flt>
<flt>8.1741370e-05</flt> <flt>4.3624110e-04</flt> <flt>4.2938588e-04</flt>
<flt>8.5695570e-04</flt> <flt>1.5987185e-03</flt> <flt>1.0464697e-03</flt>
<flt>6.1890942e-04</flt> <flt>2.9950771e-03</flt> <flt>1.0232393e-03</flt>
<flt>1.5051399e-04</flt> <flt>4.9207620e-03</flt> <flt>5.8752007e-04</flt>
<flt>4.2819909e-04</flt> <flt>2.6971266e-03</flt> <flt>-3.3473859e-02</flt>
<flt>3.1096331e-04</flt> <flt>2.2701955e-03</flt> <flt>6.8160068e-03</flt>
<flt>2.9680111e-04</flt> <flt>1.1899056e-03</flt> <flt>6.7503564e-03</flt>
<flt>2.6398124e-04</flt> <flt>8.5350546e-04</flt> <flt>6.7132326e-03</flt>
<flt>3.1582637e-04</flt> <flt>-2.3226904e-03</flt> <flt>-3.0675699e-03</flt>
<flt>1.3743621e-05</flt> <flt>1.5429028e-03</flt> <flt>-7.2625637e-03</flt>
<flt>3.9232859e-04</flt> <flt>2.5961009e-03</flt> <flt>-7.1301318e-03</flt>
<flt>2.9125211e-04</flt> <flt>3.2086251e-03</flt> <flt>-2.1051213e-03</flt>
<flt>3.0022092e-04</flt> <flt>2.7393236e-03</flt> <flt>2.7721161e-03</flt>
<flt>4.1231023e-04</flt> <flt>2.7278429e-03</flt> <flt>2.0502507e-03</flt>
<flt>1.8962263e-04</flt> <flt>7.2079346e-02</flt> <flt>7.3252662e-02</flt>
<flt>1.2784959e-02</flt> <flt>-6.4926754e-03</flt> <flt>2.4436935e-04</flt>
<flt>-5.8675365e-04</flt> <flt>-6.5314532e-03</flt> <flt>-2.0118041e-04</flt>
<flt>-4.0090690e-04</flt> <flt>-3.2073690e-03</flt> <flt>3.1233439e-04</flt>
<flt>2.1313420e-04</flt> <flt>-3.4647793e-03</flt> <flt>1.6284639e-04</flt>
<flt>3.1058983e-04</flt> <flt>-7.3192814e-04</flt> <flt>9.0123894e-04</flt>
<flt>-2.2491083e-04</flt> <flt>-1.3533295e-04</flt> <flt>3.9519270e-04</flt>
<flt>-5.9865408e-04</flt> <flt>-8.9887865e-04</flt> <flt>7.2696157e-07</flt>
<flt>-1.5913760e-04</flt> <flt>-4.6890988e-03</flt> <flt>6.1788616e-04</flt>
<flt>2.0701343e-04</flt> <flt>-2.9342068e-03</flt> <flt>1.9007984e-04</flt>
<flt>-2.6424192e-03</flt> <flt>-3.8460493e-03</flt> <flt>1.7682999e-04</flt>
<flt>-2.6669368e-03</flt> <flt>-3.8491146e-03</flt> <flt>1.4196567e-04</flt>
<flt>-2.6598241e-03</flt> <flt>-2.8827917e-03</flt> <flt>1.9438881e-04</flt>
<flt>-2.6307633e-03</flt> <flt>-4.6740294e-03</flt> <flt>3.2416899e-04</flt>
<flt>-7.2469511e-04</flt> <flt>-1.5287432e-03</flt> <flt>5.2419142e-04</flt>
<flt>-3.7261284e-04</flt> <flt>-1.4933101e-03</flt> <flt>4.1374446e-04</flt>
<flt>-3.7244589e-04</flt> <flt>-3.7917712e-03</flt> <flt>4.2578562e-04</flt>
<flt>-3.2252817e-04</flt> <flt>-2.8339665e-03</flt> <flt>4.7176348e-04</flt>
<flt>2.7111230e-04</flt> <flt>-3.0826982e-03</flt> <flt>1.7784103e-04</flt>
<flt>4.3351356e-04</flt> <flt>3.6912218e-03</flt> <flt>-6.7320818e-03</flt>
<flt>3.7578057e-01</flt> <flt>1.3764471e-02</flt> <flt>7.5086616e-02</flt>
<flt>-5.9879534e-03</flt> <flt>-1.5666116e-03</flt> <flt>-6.6377970e-03</flt>
<flt>-1.4757316e-02</flt> <flt>-3.6728810e-03</flt> <flt>-3.6608147e-03</flt>
<flt>-2.7604685e-02</flt> <flt>-7.2854529e-03</flt> <flt>-5.1525962e-03</flt>
<flt>-2.0754943e-02</flt> <flt>-4.0563251e-03</flt> <flt>-1.0343208e-04</flt>
<flt>-1.8953771e-02</flt> <flt>-4.9097963e-04</flt> <flt>5.7780494e-04</flt>
<flt>-2.0235463e-02</flt> <flt>2.0363774e-03</flt> <flt>-3.5323301e-04</flt>
<flt>-2.8943054e-02</flt> <flt>4.6778149e-03</flt> <flt>-5.6785965e-03</flt>
<flt>-2.3772836e-02</flt> <flt>6.5350403e-04</flt> <flt>-4.3561758e-03</flt>
<flt>-2.3706414e-02</flt> <flt>-2.9536269e-04</flt> <flt>-5.3259911e-03</flt>
<flt>-2.3641944e-02</flt> <flt>-1.1815512e-03</flt> <flt>-5.3237851e-03</flt>
<flt>-2.3664816e-02</flt> <flt>-1.4601866e-03</flt> <flt>-4.3030318e-03</flt>
<flt>-5.7091037e-02</flt> <flt>-5.7882240e-03</flt> <flt>-4.9356423e-03</flt>
<flt>-2.3459235e-02</flt> <flt>-1.0845461e-03</flt> <flt>-2.8667505e-03</flt>
<flt>-2.3554697e-02</flt> <flt>5.2555668e-05</flt> <flt>-2.8446174e-03</flt>
<flt>-2.3923386e-02</flt> <flt>7.8997529e-04</flt> <flt>-4.9131474e-03</flt>
<flt>1.0256591e-02</flt> <flt>5.5137043e-04</flt> <flt>-5.2201483e-03</flt>
<flt>-7.7995863e-03</flt> <flt>-1.1726320e-04</flt> <flt>-3.3833173e-03</flt>
<flt>-2.4960105e-03</flt> <flt>-1.9228627e-03</flt> <flt>7.1470396e-03</flt>
<flt>2.7420944e-03</flt> <flt>-2.9600543e-03</flt> <flt>3.7710469e-03</flt>
<flt>-6.8559485e-04</flt> <flt>-4.3361525e-03</flt> <flt>3.4109733e-03</flt>
<flt>2.6149077e-05</flt> <flt>-3.1095023e-03</flt> <flt>1.5831731e-04</flt>
<flt>-3.4492499e-04</flt> <flt>-2.0856663e-03</flt> <flt>6.7061123e-04</flt>
<flt>3.6734490e-04</flt> <flt>-7.7106261e-04</flt> <flt>1.2060922e-03</flt>
<flt>5.3165567e-05</flt> <flt>3.5200195e-04</flt> <flt>1.1313128e-03</flt>
<flt>-3.0309053e-04</flt> <flt>9.9230950e-04</flt> <flt>9.3653202e-04</flt>
<flt>-5.0666332e-05</flt> <flt>8.9868438e-05</flt> <flt>-3.3305422e-02</flt>
<flt>-1.7309065e-04</flt> <flt>-3.2957617e-04</flt> <flt>6.8975665e-03</flt>
<flt>-1.8921858e-04</flt> <flt>-1.4133661e-03</flt> <flt>6.8300286e-03</flt>
<flt>-2.2232700e-04</flt> <flt>-1.7536199e-03</flt> <flt>6.7917703e-03</flt>
<flt>-1.6811550e-04</flt> <flt>-5.3575705e-03</flt> <flt>-2.7919565e-03</flt>
<flt>-3.1460381e-04</flt> <flt>-1.0420932e-03</flt> <flt>-7.0448468e-03</flt>
<flt>-6.0506981e-05</flt> <flt>1.8673027e-05</flt> <flt>-6.9224000e-03</flt>
<flt>-1.6174385e-04</flt> <flt>6.0240768e-04</flt> <flt>-1.8877384e-03</flt>
<flt>-1.4067512e-04</flt> <flt>5.3200666e-04</flt> <flt>3.0409798e-03</flt>
<flt>-2.0209295e-04</flt> <flt>-2.7962716e-04</flt> <flt>2.1180503e-03</flt>
<flt>-1.3864391e-04</flt> <flt>7.4238520e-02</flt> <flt>6.8983391e-02</flt>
<flt>1.9423992e-02</flt> <flt>-6.1187328e-03</flt> <flt>-4.9952536e-04</flt>
<flt>-5.9182178e-04</flt> <flt>-3.1673044e-03</flt> <flt>-1.0145622e-05</flt>
<flt>-2.5033632e-04</flt> <flt>-5.3143148e-03</flt> <flt>-5.3583934e-04</flt>
<flt>-4.0821642e-05</flt> <flt>-1.6752322e-03</flt> <flt>4.8949919e-04</flt>
<flt>-5.8235295e-04</flt> <flt>-6.1595089e-04</flt> <flt>-4.4603897e-05</flt>
<flt>-1.1265454e-03</flt> <flt>-1.3026020e-03</flt> <flt>-5.6991243e-04</flt>
<flt>-6.4708266e-04</flt> <flt>-5.9569103e-03</flt> <flt>1.6833289e-04</flt>
<flt>-1.0911856e-04</flt> <flt>-3.9800757e-03</flt> <flt>-1.1703265e-04</flt>
<flt>-3.0226468e-03</flt> <flt>-4.8984255e-03</flt> <flt>-1.3107914e-04</flt>
<flt>-3.0482381e-03</flt> <flt>-4.8973746e-03</flt> <flt>-1.6685705e-04</flt>
<flt>-3.0407207e-03</flt> <flt>-3.9320530e-03</flt> <flt>-1.1415775e-04</flt>
<flt>-3.0109968e-03</flt> <flt>-5.8420833e-03</flt> <flt>-3.8463065e-04</flt>
<flt>-9.7734223e-04</flt> <flt>-2.5375196e-03</flt> <flt>-5.4407580e-05</flt>
<flt>-7.2449106e-04</flt> <flt>-2.5133004e-03</flt> <flt>-1.7051198e-04</flt>
<flt>-7.2434233e-04</flt> <flt>-4.8862486e-03</flt> <flt>-1.6000163e-04</flt>
<flt>-6.7031348e-04</flt> <flt>-3.7136488e-03</flt> <flt>-1.3641208e-04</flt>
<flt>-2.1571469e-04</flt> <flt>-4.2929738e-03</flt> <flt>-1.7724838e-04</flt>
<flt>1.8086644e-04</flt> <flt>2.2335439e-04</flt> <flt>4.4979865e-04</flt>
<flt>3.8300456e-01</flt> <flt>5.6740028e-02</flt> <flt>5.7926321e-02</flt>
<flt>-8.1031567e-03</flt> <flt>-5.2077699e-03</flt> <flt>-2.9040297e-03</flt>
<flt>-2.8084707e-02</flt> <flt>-9.8336655e-03</flt> <flt>-4.3949005e-03</flt>
<flt>-2.2629845e-02</flt> <flt>-6.9003043e-03</flt> <flt>1.2607088e-03</flt>
<flt>-2.0177936e-02</flt> <flt>-2.7868104e-03</flt> <flt>1.8932942e-03</flt>
<flt>-1.9949790e-02</flt> <flt>-2.0782933e-04</flt> <flt>4.5659822e-04</flt>
<flt>-2.5226768e-02</flt> <flt>1.7444687e-03</flt> <flt>-4.6015389e-03</flt>
<flt>-2.3786447e-02</flt> <flt>1.0319320e-03</flt> <flt>-3.3625103e-03</flt>
<flt>-2.3774506e-02</flt> <flt>-2.3481035e-03</flt> <flt>-4.3310110e-03</flt>
<flt>-2.3676594e-02</flt> <flt>-3.2326703e-03</flt> <flt>-4.3267543e-03</flt>
<flt>-2.3683547e-02</flt> <flt>-3.5064233e-03</flt> <flt>-3.3095945e-03</flt>
<flt>-5.6476020e-02</flt> <flt>-9.2037579e-03</flt> <flt>-4.2749448e-03</flt>
<flt>-2.3500200e-02</flt> <flt>-4.1857308e-03</flt> <flt>-1.9436830e-03</flt>
<flt>-2.3644367e-02</flt> <flt>-3.0314006e-03</flt> <flt>-1.9225964e-03</flt>
<flt>-2.4087072e-02</flt> <flt>-1.9367137e-03</flt> <flt>-4.0126112e-03</flt>
<flt>9.7347739e-03</flt> <flt>-2.7511940e-03</flt> <flt>-3.9500979e-03</flt>
<flt>-7.3186390e-03</flt> <flt>-1.8030677e-03</flt> <flt>-2.7203705e-03</flt>
<flt>-2.8679957e-02</flt> <flt>3.1815305e-02</flt> <flt>1.5458236e-02</flt>
<flt>9.0788324e-03</flt> <flt>-5.6778347e-03</flt> <flt>3.0702931e-03</flt>
<flt>-4.1449297e-04</flt> <flt>-6.4952198e-03</flt> <flt>-5.7288963e-04</flt>
<flt>-6.9349020e-04</flt> <flt>-4.6563903e-03</flt> <flt>2.0903359e-04</flt>
<flt>6.7578736e-05</flt> <flt>-2.9176140e-03</flt> <flt>7.6032889e-04</flt>
<flt>-3.8738499e-04</flt> <flt>-1.7165657e-03</flt> <flt>5.9664387e-04</flt>
<flt>-7.2522599e-04</flt> <flt>-1.8521766e-03</flt> <flt>5.2102412e-04</flt>
<flt>-3.6973138e-04</flt> <flt>-2.2944957e-03</flt> <flt>-3.3488104e-02</flt>
<flt>-5.3855853e-04</flt> <flt>-2.7197734e-03</flt> <flt>6.5549477e-03</flt>
<flt>-5.5638121e-04</flt> <flt>-3.7998688e-03</flt> <flt>6.4858909e-03</flt>
<flt>-5.8915647e-04</flt> <flt>-4.1411295e-03</flt> <flt>6.4476797e-03</flt>
<flt>-5.3354543e-04</flt> <flt>-7.9948230e-03</flt> <flt>-3.4645787e-03</flt>
<flt>-5.6217885e-04</flt> <flt>-3.3956287e-03</flt> <flt>-7.6168232e-03</flt>
<flt>-4.0186940e-04</flt> <flt>-2.3439116e-03</flt> <flt>-7.5017393e-03</flt>
<flt>-5.0324409e-04</flt> <flt>-1.8270752e-03</flt> <flt>-2.4464161e-03</flt>
<flt>-4.7500879e-04</flt> <flt>-1.5676613e-03</flt> <flt>2.4549128e-03</flt>
<flt>-6.6631209e-04</flt> <flt>-2.9482363e-03</flt> <flt>1.7479061e-03</flt>
<flt>-3.8607140e-04</flt> <flt>7.0878622e-02</flt> <flt>7.5034313e-02</flt>
<flt>1.2671525e-02</flt> <flt>-1.0366557e-03</flt> <flt>-1.8088773e-04</flt>
<flt>1.2020018e-04</flt> <flt>-3.9461355e-03</flt> <flt>-8.2500659e-04</flt>
<flt>2.8888299e-04</flt> <flt>-9.8993511e-04</flt> <flt>1.4071328e-05</flt>
<flt>-1.3096254e-04</flt> <flt>4.0725334e-05</flt> <flt>-3.9774904e-04</flt>
<flt>-6.2732936e-04</flt> <flt>-3.2059179e-04</flt> <flt>-8.7427672e-04</flt>
<flt>-2.7590037e-04</flt> <flt>-3.8236395e-03</flt> <flt>-3.5254681e-04</flt>
<flt>2.8452674e-04</flt> <flt>-2.9477168e-03</flt> <flt>-3.4386059e-04</flt>
<flt>-2.6296925e-03</flt> <flt>-3.8759796e-03</flt> <flt>-3.5859308e-04</flt>
<flt>-2.6541999e-03</flt> <flt>-3.8703887e-03</flt> <flt>-3.9330659e-04</flt>
<flt>-2.6462803e-03</flt> <flt>-2.9014045e-03</flt> <flt>-3.3950755e-04</flt>
<flt>-2.6181224e-03</flt> <flt>-4.5239105e-03</flt> <flt>-9.2769577e-04</flt>
<flt>-7.1409363e-04</flt> <flt>-1.5207815e-03</flt> <flt>-5.0681557e-04</flt>
<flt>-3.5888082e-04</flt> <flt>-1.5074161e-03</flt> <flt>-6.1609076e-04</flt>
<flt>-3.5865075e-04</flt> <flt>-3.8702210e-03</flt> <flt>-6.0393792e-04</flt>
<flt>-3.1304222e-04</flt> <flt>-2.9294815e-03</flt> <flt>-6.3836137e-04</flt>
<flt>2.8568533e-04</flt> <flt>-3.0123493e-03</flt> <flt>-4.0575420e-04</flt>
<flt>4.4411505e-04</flt> <flt>-3.1064183e-03</flt> <flt>6.8367420e-03</flt>
<flt>4.0789779e-01</flt> <flt>7.3472375e-02</flt> <flt>-1.7903525e-02</flt>
<flt>-2.3817505e-02</flt> <flt>-9.6253782e-03</flt> <flt>-8.0209079e-04</flt>
<flt>-2.7525345e-02</flt> <flt>-9.2948696e-03</flt> <flt>6.1390178e-03</flt>
<flt>-2.7369203e-02</flt> <flt>-3.8802615e-03</flt> <flt>7.9930466e-03</flt>
<flt>-2.5069926e-02</flt> <flt>-1.4473101e-04</flt> <flt>5.3192921e-03</flt>
<flt>-1.7962662e-02</flt> <flt>-2.5899235e-04</flt> <flt>-7.2125177e-04</flt>
<flt>-2.3779426e-02</flt> <flt>1.0005552e-03</flt> <flt>8.8582310e-04</flt>
<flt>-2.3810552e-02</flt> <flt>-3.0737691e-03</flt> <flt>-7.4821525e-05</flt>
<flt>-2.3702250e-02</flt> <flt>-3.9513105e-03</flt> <flt>-6.9650996e-05</flt>
<flt>-2.3679763e-02</flt> <flt>-4.2196273e-03</flt> <flt>9.3847441e-04</flt>
<flt>-5.4780515e-02</flt> <flt>-1.0383515e-02</flt> <flt>-1.5387965e-03</flt>
<flt>-2.3789630e-02</flt> <flt>-5.3649103e-03</flt> <flt>1.9648097e-03</flt>
<flt>-2.3959173e-02</flt> <flt>-4.1507651e-03</flt> <flt>1.9859596e-03</flt>
<flt>-2.3987250e-02</flt> <flt>-2.9446117e-03</flt> <flt>-1.6074639e-04</flt>
<flt>8.0935960e-03</flt> <flt>-4.0414602e-03</flt> <flt>1.5608711e-03</flt>
<flt>-5.6764048e-03</flt> <flt>-2.3634421e-03</flt> <flt>1.6419757e-05</flt>
<flt>-3.7060565e-02</flt> <flt>4.3996838e-02</flt> <flt>2.0586734e-02</flt>
<flt>-3.4337874e-03</flt> <flt>-6.6278043e-03</flt> <flt>-7.2069138e-04</flt>
<flt>-1.0920839e-04</flt> <flt>-6.3144639e-03</flt> <flt>-3.6158803e-04</flt>
<flt>9.1030292e-04</flt> <flt>-4.9038674e-03</flt> <flt>4.4186245e-04</flt>
<flt>6.5158224e-04</flt> <flt>-3.2934020e-03</flt> <flt>4.7621525e-04</flt>
<flt>8.3827503e-05</flt> <flt>-1.2874127e-03</flt> <flt>4.1287496e-05</flt>
<flt>2.7588296e-04</flt> <flt>-2.9637738e-03</flt> <flt>-3.3694847e-02</flt>
<flt>1.6576018e-04</flt> <flt>-3.3983566e-03</flt> <flt>6.3750351e-03</flt>
<flt>1.4894716e-04</flt> <flt>-4.4762882e-03</flt> <flt>6.3068746e-03</flt>
<flt>1.1644764e-04</flt> <flt>-4.8124761e-03</flt> <flt>6.2696609e-03</flt>
<flt>1.7073313e-04</flt> <flt>-8.4106360e-03</flt> <flt>-3.8624664e-03</flt>
<flt>-1.1323243e-04</flt> <flt>-4.1116942e-03</flt> <flt>-7.9664078e-03</flt>
<flt>2.4417295e-04</flt> <flt>-3.0681731e-03</flt> <flt>-7.8422716e-03</flt>
<flt>1.4287813e-04</flt> <flt>-2.4902048e-03</flt> <flt>-2.7898025e-03</flt>
<flt>1.6243624e-04</flt> <flt>-2.4662920e-03</flt> <flt>2.0783227e-03</flt>
<flt>2.5130122e-04</flt> <flt>-3.3891340e-03</flt> <flt>1.5533344e-03</flt>
<flt>6.2849691e-05</flt> <flt>6.9038383e-02</flt> <flt>7.9178098e-02</flt>
<flt>4.0933192e-03</flt> <flt>1.7200643e-03</flt> <flt>2.8093633e-04</flt>
<flt>7.7467583e-04</flt> <flt>3.6040993e-03</flt> <flt>7.5480307e-04</flt>
<flt>2.4508806e-04</flt> <flt>4.0478271e-03</flt> <flt>2.8686073e-04</flt>
<flt>-6.7939630e-05</flt> <flt>3.5494197e-03</flt> <flt>-8.7849035e-05</flt>
<flt>2.7866819e-04</flt> <flt>1.0284706e-03</flt> <flt>2.8013885e-04</flt>
<flt>7.2585672e-04</flt> <flt>1.1969606e-03</flt> <flt>1.2064952e-04</flt>
<flt>-2.1309380e-03</flt> <flt>2.7728232e-04</flt> <flt>1.0701828e-04</flt>
<flt>-2.1527522e-03</flt> <flt>2.7872636e-04</flt> <flt>7.4758132e-05</flt>
<flt>-2.1453424e-03</flt> <flt>1.2492855e-03</flt> <flt>1.2855138e-04</flt>
<flt>-2.1194356e-03</flt> <flt>2.0781054e-05</flt> <flt>9.1421409e-05</flt>
<flt>-3.7031613e-04</flt> <flt>2.5812865e-03</flt> <flt>3.3850605e-04</flt>
<flt>1.0967895e-04</flt> <flt>2.6095398e-03</flt> <flt>2.4059317e-04</flt>
<flt>1.0999802e-04</flt> <flt>3.3926412e-04</flt> <flt>2.5706874e-04</flt>
<flt>1.4431331e-04</flt> <flt>7.5857182e-04</flt> <flt>2.2461332e-04</flt>
<flt>9.1416970e-04</flt> <flt>1.5868471e-03</flt> <flt>1.5675119e-04</flt>
<flt>7.8789254e-04</flt> <flt>1.0069827e-03</flt> <flt>-2.4344946e-03</flt>
<flt>2.3171966e-01</flt> <flt>6.5997151e-02</flt> <flt>1.2674790e-02</flt>
<flt>3.6384892e-02</flt> <flt>1.5653228e-03</flt> <flt>-5.2891687e-03</flt>
<flt>1.7651179e-02</flt> <flt>-4.1967041e-03</flt> <flt>-1.1361811e-03</flt>
<flt>7.7442637e-04</flt> <flt>-2.5224962e-03</flt> <flt>3.0955935e-03</flt>
<flt>-9.3001543e-03</flt> <flt>2.4113604e-04</flt> <flt>-1.6950856e-03</flt>
<flt>-1.9018009e-02</flt> <flt>-5.9222988e-03</flt> <flt>4.5522538e-04</flt>
<flt>-1.9038449e-02</flt> <flt>-1.6537365e-03</flt> <flt>-4.0681072e-04</flt>
<flt>-1.8953096e-02</flt> <flt>-2.4401833e-03</flt> <flt>-4.0158352e-04</flt>
<flt>-1.8934657e-02</flt> <flt>-2.6828709e-03</flt> <flt>5.0245375e-04</flt>
<flt>-3.1369261e-02</flt> <flt>-1.4098086e-02</flt> <flt>-1.7726410e-03</flt>
<flt>-1.8556046e-02</flt> <flt>-5.4422025e-03</flt> <flt>1.8725582e-03</flt>
<flt>-1.8897746e-02</flt> <flt>-3.9312533e-03</flt> <flt>1.9121241e-03</flt>
<flt>-1.9870983e-02</flt> <flt>-3.7476718e-03</flt> <flt>-7.2147567e-04</flt>
<flt>-5.3075057e-03</flt> <flt>-1.1611841e-03</flt> <flt>9.8964082e-04</flt>
<flt>1.7316973e-02</flt> <flt>-4.6615831e-03</flt> <flt>-2.2515407e-04</flt>
<flt>-3.9283827e-02</flt> <flt>7.7508845e-02</flt> <flt>2.3899714e-02</flt>
<flt>3.8530802e-03</flt> <flt>4.7162380e-03</flt> <flt>2.4287230e-03</flt>
<flt>-1.4458093e-03</flt> <flt>1.9795513e-03</flt> <flt>1.0140763e-03</flt>
<flt>-1.0218187e-03</flt> <flt>-4.5589864e-04</flt> <flt>8.4330696e-04</flt>
<flt>-1.7650534e-04</flt> <flt>-1.6769266e-03</flt> <flt>1.0575981e-03</flt>
<flt>-1.0266286e-04</flt> <flt>-2.9618882e-03</flt> <flt>-2.7784017e-03</flt>
<flt>9.6331788e-06</flt> <flt>-3.4214504e-03</flt> <flt>-1.9603181e-03</flt>
<flt>1.0977266e-05</flt> <flt>-4.3703535e-03</flt> <flt>-2.0110082e-03</flt>
<flt>-2.7078277e-05</flt> <flt>-4.6652634e-03</flt> <flt>-2.0406186e-03</flt>
<flt>1.4265502e-05</flt> <flt>-6.7331367e-03</flt> <flt>-1.7293869e-03</flt>
<flt>-3.1849836e-04</flt> <flt>-4.3831870e-03</flt> <flt>-1.0179683e-02</flt>
<flt>1.5697505e-04</flt> <flt>-3.0962492e-03</flt> <flt>-9.9548629e-03</flt>
<flt>3.7477390e-05</flt> <flt>-2.5171279e-03</flt> <flt>8.8308086e-04</flt>
<flt>-2.5945939e-05</flt> <flt>-5.9579859e-03</flt> <flt>1.1603697e-03</flt>
<flt>1.0904934e-04</flt> <flt>-1.6548790e-04</flt> <flt>5.4443456e-04</flt>
<flt>-1.0603483e-04</flt> <flt>-3.9390056e-02</flt> <flt>-6.9865693e-03</flt>
<flt>2.9337555e-03</flt> <flt>4.8152265e-03</flt> <flt>9.9181719e-04</flt>
<flt>-1.9792871e-04</flt> <flt>4.7407062e-03</flt> <flt>-1.2612938e-04</flt>
<flt>-5.7435620e-04</flt> <flt>3.1236994e-03</flt> <flt>-7.4058689e-04</flt>
<flt>2.3386689e-04</flt> <flt>-1.8275613e-03</flt> <flt>3.4232943e-05</flt>
<flt>8.5573144e-04</flt> <flt>-7.5557746e-04</flt> <flt>-1.7571755e-04</flt>
<flt>-2.0249374e-03</flt> <flt>-1.6782839e-03</flt> <flt>-1.8980899e-04</flt>
<flt>-2.0440142e-03</flt> <flt>-1.6739365e-03</flt> <flt>-2.1947612e-04</flt>
<flt>-2.0363648e-03</flt> <flt>-7.0599363e-04</flt> <flt>-1.6466347e-04</flt>
<flt>-2.0136448e-03</flt> <flt>-1.3691487e-03</flt> <flt>-7.1525711e-04</flt>
<flt>-4.9541671e-05</flt> <flt>6.9839766e-04</flt> <flt>-1.9695523e-04</flt>
<flt>2.7627795e-04</flt> <flt>7.1152929e-04</flt> <flt>-2.9072204e-04</flt>
<flt>2.7728169e-04</flt> <flt>-1.7022053e-03</flt> <flt>-2.6739965e-04</flt>
<flt>2.9768967e-04</flt> <flt>-1.7153966e-03</flt> <flt>-1.3918484e-04</flt>
<flt>8.4147119e-04</flt> <flt>1.5840923e-04</flt> <flt>-3.2732713e-04</flt>
<flt>1.1086670e-03</flt> <flt>-2.9496311e-03</flt> <flt>4.1157149e-03</flt>
<flt>1.9237832e-01</flt> <flt>4.3822264e-02</flt> <flt>-3.9049625e-02</flt>
<flt>3.2919990e-02</flt> <flt>-2.0029702e-03</flt> <flt>-2.7086887e-03</flt>
<flt>1.8811364e-02</flt> <flt>-3.3746088e-03</flt> <flt>2.2821659e-03</flt>
<flt>-3.8601779e-03</flt> <flt>7.5772022e-04</flt> <flt>2.1549755e-03</flt>
<flt>-1.9997890e-02</flt> <flt>-4.4717640e-03</flt> <flt>2.7880392e-03</flt>
<flt>-1.9971816e-02</flt> <flt>-1.0932668e-03</flt> <flt>1.9332883e-03</flt>
<flt>-1.9895429e-02</flt> <flt>-1.8729582e-03</flt> <flt>1.9374767e-03</flt>
<flt>-1.9912264e-02</flt> <flt>-2.1167480e-03</flt> <flt>2.8346036e-03</flt>
<flt>-3.1411454e-02</flt> <flt>-1.1101061e-02</flt> <flt>2.4920502e-03</flt>
<flt>-1.9151219e-02</flt> <flt>-3.9881462e-03</flt> <flt>4.6966257e-03</flt>
<flt>-1.9413704e-02</flt> <flt>-2.4922594e-03</flt> <flt>4.7327722e-03</flt>
<flt>-2.0600921e-02</flt> <flt>-2.1729472e-03</flt> <flt>2.1040545e-03</flt>
<flt>-7.3939185e-03</flt> <flt>-8.5533302e-04</flt> <flt>1.7110213e-03</flt>
<flt>1.7444300e-02</flt> <flt>-2.8618660e-03</flt> <flt>4.0403635e-03</flt>
<flt>-2.5174798e-02</flt> <flt>5.2690125e-02</flt> <flt>1.4451946e-02</flt>
<flt>-9.8519764e-03</flt> <flt>5.6381881e-03</flt> <flt>1.8719271e-03</flt>
<flt>-1.2072776e-03</flt> <flt>4.9362961e-03</flt> <flt>8.8095815e-04</flt>
<flt>-4.5739382e-04</flt> <flt>1.0385602e-03</flt> <flt>1.3107280e-03</flt>
<flt>9.8652140e-04</flt> <flt>-2.4728186e-03</flt> <flt>-2.5986124e-03</flt>
<flt>6.1780727e-04</flt> <flt>-2.9161650e-03</flt> <flt>-1.5443779e-03</flt>
<flt>6.1801981e-04</flt> <flt>-3.8706342e-03</flt> <flt>-1.5961293e-03</flt>
<flt>5.7963827e-04</flt> <flt>-4.1763098e-03</flt> <flt>-1.6271626e-03</flt>
<flt>6.2242985e-04</flt> <flt>-6.5834942e-03</flt> <flt>-4.2754324e-04</flt>
<flt>8.1659056e-04</flt> <flt>-3.8038192e-03</flt> <flt>-9.4605862e-03</flt>
<flt>8.8933055e-04</flt> <flt>-2.4868445e-03</flt> <flt>-9.2501671e-03</flt>
<flt>7.6844757e-04</flt> <flt>-1.9032816e-03</flt> <flt>1.5475730e-03</flt>
<flt>7.2349283e-04</flt> <flt>-5.1767208e-03</flt> <flt>1.3724804e-03</flt>
<flt>2.7752224e-04</flt> <flt>3.3967193e-05</flt> <flt>1.3700971e-03</flt>
<flt>1.0288358e-03</flt> <flt>-3.1552714e-02</flt> <flt>-1.6520908e-02</flt>
<flt>1.1131431e-02</flt> <flt>-4.5225485e-04</flt> <flt>7.2917366e-04</flt>
<flt>8.6989994e-04</flt> <flt>1.9925400e-03</flt> <flt>7.4638537e-04</flt>
<flt>1.1900599e-04</flt> <flt>3.0507166e-03</flt> <flt>5.1351551e-04</flt>
<flt>3.1318804e-04</flt> <flt>3.0409440e-03</flt> <flt>4.5884050e-04</flt>
<flt>-2.5917636e-03</flt> <flt>2.1249021e-03</flt> <flt>4.4530046e-04</flt>
<flt>-2.6265876e-03</flt> <flt>2.1228563e-03</flt> <flt>4.0094926e-04</flt>
<flt>-2.6193196e-03</flt> <flt>3.0943239e-03</flt> <flt>4.5090768e-04</flt>
<flt>-2.5795107e-03</flt> <flt>-6.0718444e-04</flt> <flt>1.2019959e-03</flt>
<flt>-9.9478757e-04</flt> <flt>4.3302349e-03</flt> <flt>9.2920579e-04</flt>
<flt>-4.3027999e-04</flt> <flt>4.3851996e-03</flt> <flt>7.9368900e-04</flt>
<flt>-4.3204937e-04</flt> <flt>2.3259117e-03</flt> <flt>7.8292918e-04</flt>
<flt>-3.3269036e-04</flt> <flt>5.0244864e-03</flt> <flt>3.4342138e-04</flt>
<flt>5.8760140e-04</flt> <flt>1.0055623e-03</flt> <flt>8.7625984e-04</flt>
<flt>1.6342110e-04</flt> <flt>7.3824203e-03</flt> <flt>-1.0374859e-02</flt>
<flt>1.9150095e-01</flt> <flt>6.7912332e-03</flt> <flt>-5.2472096e-02</flt>
<flt>3.1069749e-02</flt> <flt>-2.1680714e-03</flt> <flt>1.5744574e-04</flt>
<flt>1.0918590e-02</flt> <flt>6.5466702e-04</flt> <flt>4.3233335e-03</flt>
<flt>-2.0893257e-02</flt> <flt>-7.5936483e-04</flt> <flt>3.4329496e-03</flt>
<flt>-2.0828997e-02</flt> <flt>-2.5946920e-04</flt> <flt>2.5782952e-03</flt>
<flt>-2.0771015e-02</flt> <flt>-1.0398640e-03</flt> <flt>2.5806551e-03</flt>
<flt>-2.0802813e-02</flt> <flt>-1.2860942e-03</flt> <flt>3.4795500e-03</flt>
<flt>-3.2920245e-02</flt> <flt>-5.3413942e-03</flt> <flt>3.6796727e-03</flt>
<flt>-2.0058461e-02</flt> <flt>-1.4206925e-03</flt> <flt>5.4762368e-03</flt>
<flt>-2.0173382e-02</flt> <flt>7.0488055e-05</flt> <flt>5.5044507e-03</flt>
<flt>-2.0763010e-02</flt> <flt>7.9073820e-04</flt> <flt>2.9155204e-03</flt>
<flt>-8.0803545e-03</flt> <flt>-3.9690982e-04</flt> <flt>1.9007154e-03</flt>
<flt>1.6311622e-02</flt> <flt>4.6690685e-04</flt> <flt>5.2306559e-03</flt>
<flt>1.1820057e-03</flt> <flt>1.6906764e-03</flt> <flt>3.8250960e-03</flt>
<flt>-1.8615332e-03</flt> <flt>3.7881751e-03</flt> <flt>2.0910080e-03</flt>
<flt>-5.9745269e-04</flt> <flt>5.1087677e-03</flt> <flt>1.6427275e-03</flt>
<flt>4.8990330e-04</flt> <flt>4.0997515e-04</flt> <flt>-1.9647643e-03</flt>
<flt>1.0911655e-04</flt> <flt>-2.8953353e-05</flt> <flt>-1.0767776e-03</flt>
<flt>9.7176804e-05</flt> <flt>-9.8832962e-04</flt> <flt>-1.1398922e-03</flt>
<flt>5.8466360e-05</flt> <flt>-1.2902477e-03</flt> <flt>-1.1746159e-03</flt>
<flt>1.1449397e-04</flt> <flt>-6.0517100e-03</flt> <flt>1.1252971e-03</flt>
<flt>-4.4614166e-05</flt> <flt>-1.0641975e-03</flt> <flt>-8.5775739e-03</flt>
<flt>2.5828859e-04</flt> <flt>2.8742087e-04</flt> <flt>-8.3978551e-03</flt>
<flt>1.3509802e-04</flt> <flt>1.1736298e-03</flt> <flt>2.3975762e-03</flt>
<flt>1.5087467e-04</flt> <flt>-2.4960899e-05</flt> <flt>1.7369820e-03</flt>
<flt>6.0678348e-05</flt> <flt>6.4143283e-04</flt> <flt>2.3305789e-03</flt>
<flt>1.6778552e-04</flt> <flt>-2.3536598e-02</flt> <flt>-2.8643391e-02</flt>
<flt>1.8405296e-02</flt> <flt>-2.5140456e-03</flt> <flt>8.0158660e-04</flt>
<flt>7.7914028e-04</flt> <flt>-4.1781287e-04</flt> <flt>6.9049550e-04</flt>
<flt>-5.8777126e-04</flt> <flt>4.3750596e-03</flt> <flt>1.6318865e-04</flt>
<flt>-2.9887634e-03</flt> <flt>3.4476501e-03</flt> <flt>1.4914994e-04</flt>
<flt>-3.0279934e-03</flt> <flt>3.4524527e-03</flt> <flt>1.0094001e-04</flt>
<flt>-3.0203785e-03</flt> <flt>4.4310249e-03</flt> <flt>1.5041823e-04</flt>
<flt>-2.9762345e-03</flt> <flt>4.1892046e-05</flt> <flt>-7.5475749e-05</flt>
<flt>-1.7002748e-03</flt> <flt>5.6085275e-03</flt> <flt>3.5220151e-04</flt>
<flt>-9.1581553e-04</flt> <flt>5.6334644e-03</flt> <flt>2.0817596e-04</flt>
<flt>-9.1626487e-04</flt> <flt>3.4906130e-03</flt> <flt>1.9470742e-04</flt>
<flt>-8.0797376e-04</flt> <flt>7.1046207e-03</flt> <flt>2.9861343e-04</flt>
<flt>4.4727499e-04</flt> <flt>1.5944662e-03</flt> <flt>1.0288151e-04</flt>
<flt>-5.4206614e-04</flt> <flt>-6.2242206e-04</flt> <flt>-1.3953747e-04</flt>
<flt>2.1420448e-01</flt> <flt>-2.4195528e-02</flt> <flt>-4.2836891e-02</flt>
<flt>2.5615051e-02</flt> <flt>3.2307083e-04</flt> <flt>4.8297147e-03</flt>
<flt>-2.1260237e-02</flt> <flt>2.3401670e-03</flt> <flt>2.9394095e-03</flt>
<flt>-2.1174576e-02</flt> <flt>6.0067440e-04</flt> <flt>2.0811880e-03</flt>
<flt>-2.1133952e-02</flt> <flt>-1.8386134e-04</flt> <flt>2.0820532e-03</flt>
<flt>-2.1165127e-02</flt> <flt>-4.3242837e-04</flt> <flt>2.9863786e-03</flt>
<flt>-3.4443337e-02</flt> <flt>-1.2326021e-04</flt> <flt>2.8217242e-03</flt>
<flt>-2.0633429e-02</flt> <flt>9.4962194e-04</flt> <flt>4.8860163e-03</flt>
<flt>-2.0620372e-02</flt> <flt>2.4426890e-03</flt> <flt>4.9070854e-03</flt>
<flt>-2.0404053e-02</flt> <flt>3.4643317e-03</flt> <flt>2.3615305e-03</flt>
<flt>-7.6460237e-03</flt> <flt>6.7627450e-05</flt> <flt>1.7087167e-03</flt>
<flt>1.5114622e-02</flt> <flt>3.5133608e-03</flt> <flt>4.3747846e-03</flt>
<flt>2.5976533e-02</flt> <flt>-4.3681133e-02</flt> <flt>6.8871969e-03</flt>
<flt>5.5491155e-03</flt> <flt>3.2350132e-03</flt> <flt>1.9854490e-03</flt>
<flt>-3.9249341e-04</flt> <flt>2.8366195e-03</flt> <flt>-1.9522408e-03</flt>
<flt>-3.3987517e-04</flt> <flt>2.3902401e-03</flt> <flt>-1.1855634e-03</flt>
<flt>-3.6057921e-04</flt> <flt>1.4356007e-03</flt> <flt>-1.2566082e-03</flt>
<flt>-3.9910977e-04</flt> <flt>1.1402021e-03</flt> <flt>-1.2932931e-03</flt>
<flt>-3.3396573e-04</flt> <flt>-5.1725759e-03</flt> <flt>5.2180935e-04</flt>
<flt>-8.2166301e-04</flt> <flt>1.2762941e-03</flt> <flt>-8.7808227e-03</flt>
<flt>-2.9719154e-04</flt> <flt>2.6137015e-03</flt> <flt>-8.6227821e-03</flt>
<flt>-4.2005096e-04</flt> <flt>3.5067348e-03</flt> <flt>2.1778613e-03</flt>
<flt>-3.7171083e-04</flt> <flt>3.9731482e-03</flt> <flt>1.8383141e-03</flt>
<flt>-1.1618119e-04</flt> <flt>1.4951780e-03</flt> <flt>1.9700345e-03</flt>
<flt>-6.0915115e-04</flt> <flt>-2.8162556e-02</flt> <flt>-2.3779533e-02</flt>
<flt>1.1729417e-02</flt> <flt>-3.8532830e-03</flt> <flt>6.2929141e-04</flt>
<flt>-2.8070441e-04</flt> <flt>3.2284674e-03</flt> <flt>-1.9206451e-04</flt>
<flt>-2.6066885e-03</flt> <flt>2.2982965e-03</flt> <flt>-2.0644382e-04</flt>
<flt>-2.6402205e-03</flt> <flt>2.3078977e-03</flt> <flt>-2.4922471e-04</flt>
<flt>-2.6323669e-03</flt> <flt>3.2835058e-03</flt> <flt>-1.9797570e-04</flt>
<flt>-2.5945376e-03</flt> <flt>2.4972319e-05</flt> <flt>-1.2656820e-03</flt>
<flt>-1.0374137e-03</flt> <flt>4.5630568e-03</flt> <flt>-2.8872263e-04</flt>
<flt>-4.4846802e-04</flt> <flt>4.5622877e-03</flt> <flt>-4.2105480e-04</flt>
<flt>-4.4733772e-04</flt> <flt>2.1781768e-03</flt> <flt>-4.1988038e-04</flt>
<flt>-3.6906904e-04</flt> <flt>4.8865057e-03</flt> <flt>8.6454546e-05</flt>
<flt>5.9609321e-04</flt> <flt>1.5235825e-03</flt> <flt>-6.3524338e-04</flt>
<flt>1.2079499e-04</flt> <flt>-7.4167011e-03</flt> <flt>9.0397124e-03</flt>
<flt>2.6836512e-01</flt> <flt>-4.4998702e-02</flt> <flt>1.9108601e-02</flt>
<flt>-2.0093205e-02</flt> <flt>4.0326850e-03</flt> <flt>-4.8010069e-05</flt>
<flt>-2.0026791e-02</flt> <flt>1.4498367e-03</flt> <flt>-9.1580881e-04</flt>
<flt>-1.9997601e-02</flt> <flt>6.5563433e-04</flt> <flt>-9.1560114e-04</flt>
<flt>-1.9990382e-02</flt> <flt>4.0576429e-04</flt> <flt>-3.7169845e-08</flt>
<flt>-3.5207892e-02</flt> <flt>3.6033611e-03</flt> <flt>-2.6560937e-03</flt>
<flt>-2.0122394e-02</flt> <flt>2.7874329e-03</flt> <flt>1.2675209e-03</flt>
<flt>-2.0033291e-02</flt> <flt>4.3060522e-03</flt> <flt>1.2837875e-03</flt>
<flt>-1.8569983e-02</flt> <flt>5.4167464e-03</flt> <flt>-1.2239546e-03</flt>
<flt>-4.7764606e-03</flt> <flt>5.9238472e-04</flt> <flt>7.9680619e-04</flt>
<flt>1.4549812e-02</flt> <flt>5.7776550e-03</flt> <flt>-1.1022508e-03</flt>
<flt>4.4387863e-02</flt> <flt>-7.3853973e-02</flt> <flt>1.2182695e-02</flt>
<flt>-3.5113307e-03</flt> <flt>3.4707712e-03</flt> <flt>-2.0256113e-03</flt>
<flt>9.2936180e-05</flt> <flt>3.0251609e-03</flt> <flt>-1.4783342e-03</flt>
<flt>7.0994377e-05</flt> <flt>2.0756805e-03</flt> <flt>-1.5502940e-03</flt>
<flt>3.2617517e-05</flt> <flt>1.7753180e-03</flt> <flt>-1.5873897e-03</flt>
<flt>9.8841863e-05</flt> <flt>-4.7210624e-03</flt> <flt>-4.6023122e-04</flt>
<flt>-9.6320041e-06</flt> <flt>2.0083923e-03</flt> <flt>-9.2619119e-03</flt>
<flt>2.2353029e-04</flt> <flt>3.3268541e-03</flt> <flt>-9.1164296e-03</flt>
<flt>1.0162001e-04</flt> <flt>3.9687664e-03</flt> <flt>1.7188894e-03</flt>
<flt>1.5392749e-04</flt> <flt>4.8299557e-03</flt> <flt>1.7556353e-03</flt>
<flt>-1.3477279e-07</flt> <flt>1.9096872e-03</flt> <flt>1.3527571e-03</flt>
<flt>2.0308293e-04</flt> <flt>-3.4617365e-02</flt> <flt>-1.6498084e-02</flt>
<flt>3.6205425e-03</flt> <flt>-1.0710541e-03</flt> <flt>1.2014409e-04</flt>
<flt>-2.0622195e-03</flt> <flt>-1.9880561e-03</flt> <flt>1.0645705e-04</flt>
<flt>-2.0808618e-03</flt> <flt>-1.9889048e-03</flt> <flt>7.7014629e-05</flt>
<flt>-2.0734765e-03</flt> <flt>-1.0219732e-03</flt> <flt>1.3157511e-04</flt>
<flt>-2.0509294e-03</flt> <flt>-1.6961950e-03</flt> <flt>4.3056962e-04</flt>
<flt>-1.1968431e-04</flt> <flt>3.5473522e-04</flt> <flt>3.6450677e-04</flt>
<flt>2.3262483e-04</flt> <flt>3.9331430e-04</flt> <flt>2.7358838e-04</flt>
<flt>2.3234683e-04</flt> <flt>-1.8566099e-03</flt> <flt>2.9308616e-04</flt>
<flt>2.5721912e-04</flt> <flt>-2.0746276e-03</flt> <flt>-2.6020013e-05</flt>
<flt>8.3164612e-04</flt> <flt>-1.1589351e-04</flt> <flt>3.7664188e-04</flt>
<flt>1.0385244e-03</flt> <flt>3.8149815e-03</flt> <flt>-4.8559492e-03</flt>
<flt>4.6961396e-01</flt> <flt>8.4448071e-05</flt> <flt>-2.9737675e-04</flt>
<flt>-3.0335645e-02</flt> <flt>-5.1048960e-05</flt> <flt>-7.5343954e-04</flt>
<flt>-3.0251872e-02</flt> <flt>-9.0310025e-04</flt> <flt>-7.5088985e-04</flt>
<flt>-3.0242821e-02</flt> <flt>-1.1707128e-03</flt> <flt>2.3190875e-04</flt>
<flt>-5.6969801e-02</flt> <flt>-4.6784461e-03</flt> <flt>-1.7792011e-03</flt>
<flt>-3.0288880e-02</flt> <flt>-2.0069719e-04</flt> <flt>1.4455944e-03</flt>
<flt>-3.0381558e-02</flt> <flt>1.0814418e-03</flt> <flt>1.4699817e-03</flt>
<flt>-3.0303685e-02</flt> <flt>1.7273828e-03</flt> <flt>-7.7864171e-04</flt>
<flt>-3.0771939e-03</flt> <flt>9.2626688e-04</flt> <flt>4.7526028e-04</flt>
<flt>-7.6906795e-03</flt> <flt>8.3736489e-04</flt> <flt>-2.2783446e-04</flt>
<flt>-5.0915981e-03</flt> <flt>-4.4838628e-03</flt> <flt>4.2667115e-01</flt>
<flt>-7.4867915e-06</flt> <flt>1.5407563e-03</flt> <flt>-1.1205392e-01</flt>
<flt>-2.4190590e-05</flt> <flt>4.6603482e-03</flt> <flt>-1.1182050e-01</flt>
<flt>-4.4813777e-05</flt> <flt>5.6509830e-03</flt> <flt>-1.1203391e-01</flt>
<flt>-5.5887254e-06</flt> <flt>-7.5065593e-03</flt> <flt>2.6204861e-02</flt>
<flt>-1.2061577e-04</flt> <flt>-4.7316746e-03</flt> <flt>3.2955254e-02</flt>
<flt>5.8281664e-05</flt> <flt>-2.6640742e-04</flt> <flt>3.3054918e-02</flt>
<flt>3.1921320e-06</flt> <flt>1.5303254e-03</flt> <flt>2.6214375e-02</flt>
<flt>-5.9575077e-06</flt> <flt>7.2728676e-04</flt> <flt>-1.8901028e-02</flt>
<flt>2.4153104e-06</flt> <flt>8.2011788e-05</flt> <flt>-1.1060131e-02</flt>
<flt>-2.3057859e-05</flt> <flt>-7.3333245e-01</flt> <flt>-7.3915108e-01</flt>
<flt>5.4797003e-02</flt> <flt>-7.4129964e-04</flt> <flt>-2.3013768e-05</flt>
<flt>-4.9742161e-03</flt> <flt>-7.3866725e-04</flt> <flt>-5.5454080e-05</flt>
<flt>-4.9666642e-03</flt> <flt>2.3113866e-04</flt> <flt>-1.5221105e-06</flt>
<flt>-4.9407064e-03</flt> <flt>-1.0078484e-03</flt> <flt>-1.9032113e-04</flt>
<flt>-3.1273953e-03</flt> <flt>1.5829688e-03</flt> <flt>1.0169782e-04</flt>
<flt>-2.6964056e-03</flt> <flt>1.6070677e-03</flt> <flt>1.9309853e-06</flt>
<flt>-2.6960872e-03</flt> <flt>-6.9545723e-04</flt> <flt>1.8154900e-05</flt>
<flt>-2.6608973e-03</flt> <flt>-2.2951686e-04</flt> <flt>-2.0586748e-05</flt>
<flt>-1.9606567e-03</flt> <flt>5.4283034e-04</flt> <flt>3.9152442e-06</flt>
<flt>-1.9691866e-03</flt> <flt>-1.6249396e-04</flt> <flt>1.8287874e-04</flt>
<flt>4.6885181e-01</flt> <flt>6.6171798e-03</flt> <flt>1.6273622e-02</flt>
<flt>-3.0229653e-02</flt> <flt>-1.1109183e-03</flt> <flt>-1.6730365e-03</flt>
<flt>-3.0226031e-02</flt> <flt>-1.3776096e-03</flt> <flt>-6.8990122e-04</flt>
<flt>-5.6982136e-02</flt> <flt>-5.1714799e-03</flt> <flt>-2.6980280e-03</flt>
<flt>-3.0234630e-02</flt> <flt>-9.5387865e-04</flt> <flt>5.2567595e-04</flt>
<flt>-3.0333057e-02</flt> <flt>3.2986970e-04</flt> <flt>5.4901419e-04</flt>
<flt>-3.0249947e-02</flt> <flt>1.2489298e-03</flt> <flt>-1.6987860e-03</flt>
<flt>-3.0302732e-03</flt> <flt>4.9911672e-04</flt> <flt>-4.5055740e-04</flt>
<flt>-7.6534811e-03</flt> <flt>4.0011145e-04</flt> <flt>-1.1449158e-03</flt>
<flt>-4.4641725e-03</flt> <flt>-4.4245754e-03</flt> <flt>7.1949135e-02</flt>
<flt>2.4239678e-04</flt> <flt>-1.2159824e-03</flt> <flt>1.2400607e-02</flt>
<flt>-5.8791852e-05</flt> <flt>-1.5140711e-03</flt> <flt>1.2343494e-02</flt>
<flt>-1.9515979e-05</flt> <flt>-1.9647693e-03</flt> <flt>-7.1780755e-03</flt>
<flt>-1.3481752e-04</flt> <flt>-7.9571716e-04</flt> <flt>-3.5414374e-04</flt>
<flt>4.4506670e-05</flt> <flt>2.5051063e-06</flt> <flt>-3.1440828e-04</flt>
<flt>-1.0761129e-05</flt> <flt>2.1990815e-04</flt> <flt>-7.5709531e-03</flt>
<flt>-1.9821251e-05</flt> <flt>4.3289763e-04</flt> <flt>3.2602717e-03</flt>
<flt>-1.1543607e-05</flt> <flt>1.6494168e-04</flt> <flt>1.3696584e-03</flt>
<flt>-3.6958055e-05</flt> <flt>1.9669604e-01</flt> <flt>1.9086428e-01</flt>
<flt>5.5235242e-02</flt> <flt>-1.6726817e-03</flt> <flt>-7.0382487e-05</flt>
<flt>-4.9884923e-03</flt> <flt>-7.0287525e-04</flt> <flt>-1.6395469e-05</flt>
<flt>-4.9627393e-03</flt> <flt>-1.9059990e-03</flt> <flt>-2.0319524e-04</flt>
<flt>-3.1491648e-03</flt> <flt>6.4956820e-04</flt> <flt>8.6627374e-05</flt>
<flt>-2.7177670e-03</flt> <flt>6.7367354e-04</flt> <flt>-1.2513317e-05</flt>
<flt>-2.7174402e-03</flt> <flt>-1.6287165e-03</flt> <flt>4.0349103e-06</flt>
<flt>-2.6831361e-03</flt> <flt>-1.1994302e-03</flt> <flt>-3.6670150e-05</flt>
<flt>-1.9828560e-03</flt> <flt>-3.5522550e-04</flt> <flt>-9.7532903e-06</flt>
<flt>-1.9909561e-03</flt> <flt>-1.5008756e-04</flt> <flt>1.6674847e-04</flt>
<flt>4.6779822e-01</flt> <flt>2.1645667e-02</flt> <flt>1.6229552e-02</flt>
<flt>-3.0181949e-02</flt> <flt>-2.3367865e-03</flt> <flt>-6.8720319e-04</flt>
<flt>-5.7038017e-02</flt> <flt>-6.1636193e-03</flt> <flt>-2.6992916e-03</flt>
<flt>-3.0157263e-02</flt> <flt>-2.4574015e-03</flt> <flt>5.3004400e-04</flt>
<flt>-3.0255361e-02</flt> <flt>-1.1696506e-03</flt> <flt>5.5119229e-04</flt>
<flt>-3.0165130e-02</flt> <flt>3.4272206e-04</flt> <flt>-1.6956678e-03</flt>
<flt>-2.9595912e-03</flt> <flt>-5.2482742e-04</flt> <flt>-4.4782195e-04</flt>
<flt>-7.5879371e-03</flt> <flt>-5.9055925e-04</flt> <flt>-1.1424017e-03</flt>
<flt>-8.1908738e-03</flt> <flt>-6.7173845e-03</flt> <flt>7.2892527e-02</flt>
<flt>8.7664598e-04</flt> <flt>-2.3702767e-03</flt> <flt>1.2302039e-02</flt>
<flt>-5.1961708e-05</flt> <flt>-2.7923144e-03</flt> <flt>-7.2504575e-03</flt>
<flt>-1.6722959e-04</flt> <flt>-1.6469100e-03</flt> <flt>-4.6352001e-04</flt>
<flt>1.2805257e-05</flt> <flt>-8.4936137e-04</flt> <flt>-4.2295151e-04</flt>
<flt>-4.2603332e-05</flt> <flt>-6.3154641e-04</flt> <flt>-7.6392904e-03</flt>
<flt>-5.2408179e-05</flt> <flt>-4.5312942e-04</flt> <flt>3.1932315e-03</flt>
<flt>-4.4188683e-05</flt> <flt>-6.5532765e-04</flt> <flt>1.3050074e-03</flt>
<flt>-6.9115433e-05</flt> <flt>1.9665247e-01</flt> <flt>1.9086465e-01</flt>
<flt>5.5099512e-02</flt> <flt>-7.0134929e-04</flt> <flt>-3.7081802e-05</flt>
<flt>-4.9551876e-03</flt> <flt>-1.9025137e-03</flt> <flt>-2.4787648e-04</flt>
<flt>-3.1416471e-03</flt> <flt>6.5270129e-04</flt> <flt>4.2828545e-05</flt>
<flt>-2.7102242e-03</flt> <flt>6.7623526e-04</flt> <flt>-5.6321769e-05</flt>
<flt>-2.7098962e-03</flt> <flt>-1.6266037e-03</flt> <flt>-3.9835960e-05</flt>
<flt>-2.6756009e-03</flt> <flt>-1.1969271e-03</flt> <flt>-7.2418834e-05</flt>
<flt>-1.9752758e-03</flt> <flt>-3.5267810e-04</flt> <flt>-4.6577244e-05</flt>
<flt>-1.9834384e-03</flt> <flt>-3.6257423e-05</flt> <flt>3.2628597e-04</flt>
<flt>4.6788687e-01</flt> <flt>2.6350211e-02</flt> <flt>-1.2075251e-03</flt>
<flt>-5.7071232e-02</flt> <flt>-6.4750560e-03</flt> <flt>-1.7358562e-03</flt>
<flt>-3.0151285e-02</flt> <flt>-2.9308867e-03</flt> <flt>1.4991784e-03</flt>
<flt>-3.0249367e-02</flt> <flt>-1.6417363e-03</flt> <flt>1.5196349e-03</flt>
<flt>-3.0155259e-02</flt> <flt>5.8115903e-05</flt> <flt>-7.2701824e-04</flt>
<flt>-2.9565074e-03</flt> <flt>-8.4570034e-04</flt> <flt>5.2630610e-04</flt>
<flt>-7.5828591e-03</flt> <flt>-9.0088821e-04</flt> <flt>-1.7777256e-04</flt>
<flt>-9.3449950e-03</flt> <flt>-7.4288451e-03</flt> <flt>7.3672161e-02</flt>
<flt>-9.6559183e-05</flt> <flt>-3.0449100e-03</flt> <flt>-7.2802566e-03</flt>
<flt>-1.1340798e-04</flt> <flt>-1.9147904e-03</flt> <flt>-4.7250071e-04</flt>
<flt>6.6778742e-05</flt> <flt>-1.1166936e-03</flt> <flt>-4.3189130e-04</flt>
<flt>1.1459140e-05</flt> <flt>-8.9923320e-04</flt> <flt>-7.6707754e-03</flt>
<flt>1.3414140e-06</flt> <flt>-7.3050727e-04</flt> <flt>3.1558839e-03</flt>
<flt>9.9656244e-06</flt> <flt>-9.1189580e-04</flt> <flt>1.2694613e-03</flt>
<flt>-1.5438542e-05</flt> <flt>1.9658958e-01</flt> <flt>1.9083694e-01</flt>
<flt>5.4587919e-02</flt> <flt>-9.5857729e-04</flt> <flt>-1.8421421e-04</flt>
<flt>-3.1159715e-03</flt> <flt>1.6342234e-03</flt> <flt>1.0784742e-04</flt>
<flt>-2.6849669e-03</flt> <flt>1.6583865e-03</flt> <flt>8.0479635e-06</flt>
<flt>-2.6846489e-03</flt> <flt>-6.4408394e-04</flt> <flt>2.4261078e-05</flt>
<flt>-2.6494096e-03</flt> <flt>-1.7615174e-04</flt> <flt>-1.5297140e-05</flt>
<flt>-1.9491179e-03</flt> <flt>5.9220122e-04</flt> <flt>9.1859872e-06</flt>
<flt>-1.9577629e-03</flt> <flt>-1.7670286e-04</flt> <flt>1.6590067e-04</flt>
<flt>9.0878907e-01</flt> <flt>1.0202390e-01</flt> <flt>2.8099576e-02</flt>
<flt>-5.6594196e-02</flt> <flt>-7.9366204e-03</flt> <flt>3.7187953e-04</flt>
<flt>-5.6847919e-02</flt> <flt>-6.5467515e-03</flt> <flt>4.0112085e-04</flt>
<flt>-5.6878460e-02</flt> <flt>-6.6540341e-03</flt> <flt>-2.0149577e-03</flt>
<flt>-3.6294002e-02</flt> <flt>-5.3217293e-03</flt> <flt>-7.2946034e-04</flt>
<flt>-2.7615386e-02</flt> <flt>-5.3834023e-03</flt> <flt>-1.3891985e-03</flt>
<flt>3.5084870e-02</flt> <flt>4.0137670e-02</flt> <flt>3.7708433e-02</flt>
<flt>3.2433882e-03</flt> <flt>-6.4078664e-03</flt> <flt>-1.3251573e-02</flt>
<flt>-5.0640749e-05</flt> <flt>-4.8737725e-03</flt> <flt>-1.3037071e-02</flt>
<flt>-1.9422309e-04</flt> <flt>-3.5541822e-03</flt> <flt>2.7529046e-03</flt>
<flt>-1.5331137e-04</flt> <flt>-4.9320478e-03</flt> <flt>-1.2252048e-03</flt>
<flt>-1.6773589e-04</flt> <flt>-4.8854987e-03</flt> <flt>1.7880132e-04</flt>
<flt>-2.1704574e-04</flt> <flt>-6.6937647e-02</flt> <flt>-1.0644368e-01</flt>
<flt>2.2163626e-02</flt> <flt>-3.0529221e-04</flt> <flt>-1.5799825e-04</flt>
<flt>-7.9771008e-04</flt> <flt>-2.8351084e-04</flt> <flt>-2.6348590e-04</flt>
<flt>-7.9738457e-04</flt> <flt>-2.6822102e-03</flt> <flt>-2.4666137e-04</flt>
<flt>-7.6007341e-04</flt> <flt>-2.2140747e-03</flt> <flt>-2.2801566e-04</flt>
<flt>-3.8783749e-04</flt> <flt>-1.3904756e-03</flt> <flt>-2.1959879e-04</flt>
<flt>1.5766117e-04</flt> <flt>6.7433409e-04</flt> <flt>1.1446417e-03</flt>
<flt>4.6510265e-01</flt> <flt>2.7128212e-02</flt> <flt>-2.5557296e-02</flt>
<flt>-3.0261656e-02</flt> <flt>-1.1640738e-04</flt> <flt>2.8911693e-03</flt>
<flt>-3.0235335e-02</flt> <flt>-3.2004833e-05</flt> <flt>6.3908898e-04</flt>
<flt>-3.0766814e-03</flt> <flt>-3.7595353e-04</flt> <flt>1.8211175e-03</flt>
<flt>-7.4701076e-03</flt> <flt>-5.5519485e-04</flt> <flt>1.2425073e-03</flt>
<flt>2.9253039e-03</flt> <flt>4.5490772e-03</flt> <flt>1.1957013e-01</flt>
<flt>-2.0754754e-03</flt> <flt>-3.8071441e-04</flt> <flt>-2.7174060e-02</flt>
<flt>9.6024507e-05</flt> <flt>4.8223065e-04</flt> <flt>-1.1458202e-02</flt>
<flt>1.3521601e-04</flt> <flt>-1.9889621e-04</flt> <flt>-7.6631487e-03</flt>
<flt>1.1475383e-04</flt> <flt>-7.0706292e-04</flt> <flt>-8.0055446e-03</flt>
<flt>8.6050067e-05</flt> <flt>3.9394683e-02</flt> <flt>3.3942901e-02</flt>
<flt>1.4319616e-02</flt> <flt>2.8905501e-03</flt> <flt>1.3865509e-04</flt>
<flt>-4.2034739e-04</flt> <flt>5.6604486e-04</flt> <flt>1.5633180e-04</flt>
<flt>-3.8737772e-04</flt> <flt>9.1912650e-04</flt> <flt>8.7791997e-05</flt>
<flt>2.3358805e-04</flt> <flt>1.9249341e-03</flt> <flt>1.2369203e-04</flt>
<flt>3.6049859e-04</flt> <flt>-5.6219005e-04</flt> <flt>-2.2125205e-04</flt>
<flt>4.6712921e-01</flt> <flt>3.1264336e-03</flt> <flt>-2.6001554e-02</flt>
<flt>-3.0304890e-02</flt> <flt>1.5212982e-03</flt> <flt>6.6450653e-04</flt>
<flt>-3.1763529e-03</flt> <flt>8.1047534e-04</flt> <flt>1.8443160e-03</flt>
<flt>-7.5826773e-03</flt> <flt>7.1275270e-04</flt> <flt>1.2676868e-03</flt>
<flt>-3.3108468e-03</flt> <flt>-2.9441743e-03</flt> <flt>1.1707668e-01</flt>
<flt>-1.8424052e-04</flt> <flt>1.7688948e-03</flt> <flt>-1.1246680e-02</flt>
<flt>3.3127511e-05</flt> <flt>9.6752374e-04</flt> <flt>-7.5199852e-03</flt>
<flt>1.9822209e-05</flt> <flt>6.9068584e-04</flt> <flt>-7.8419988e-03</flt>
<flt>-1.9381743e-05</flt> <flt>3.8392682e-02</flt> <flt>3.2873942e-02</flt>
<flt>1.4316236e-02</flt> <flt>5.8921552e-04</flt> <flt>1.4285663e-05</flt>
<flt>-3.8708759e-04</flt> <flt>9.4161875e-04</flt> <flt>-2.2792610e-05</flt>
<flt>2.3390222e-04</flt> <flt>1.9510167e-03</flt> <flt>6.5714538e-06</flt>
<flt>3.6082410e-04</flt> <flt>-8.1086762e-05</flt> <flt>3.1603856e-04</flt>
<flt>4.6820420e-01</flt> <flt>-9.6788312e-03</flt> <flt>1.5468776e-02</flt>
<flt>-3.1066994e-03</flt> <flt>1.4739365e-03</flt> <flt>-3.7918492e-04</flt>
<flt>-7.5089308e-03</flt> <flt>1.5536322e-03</flt> <flt>-1.1295479e-03</flt>
<flt>-4.9760443e-03</flt> <flt>-1.3564601e-02</flt> <flt>1.8143698e-02</flt>
<flt>-3.8521627e-04</flt> <flt>1.6069625e-03</flt> <flt>1.5814425e-04</flt>
<flt>3.5244083e-05</flt> <flt>1.3955135e-03</flt> <flt>1.2603352e-03</flt>
<flt>-2.1278508e-06</flt> <flt>-9.7901546e-02</flt> <flt>-1.0317872e-01</flt>
<flt>1.3487759e-02</flt> <flt>-1.1420735e-03</flt> <flt>7.5857297e-07</flt>
<flt>2.6716754e-04</flt> <flt>-4.6246601e-04</flt> <flt>2.5736970e-05</flt>
<flt>3.9813526e-04</flt> <flt>-1.8700103e-04</flt> <flt>-1.2550543e-04</flt>
<flt>3.0865123e-02</flt> <flt>1.3081813e-03</flt> <flt>7.9379275e-05</flt>
<flt>1.2979293e-02</flt> <flt>7.2751076e-04</flt> <flt>-6.6235608e-04</flt>
<flt>-2.6958960e-03</flt> <flt>-1.7816150e-03</flt> <flt>2.8183036e-03</flt>
<flt>-8.5120719e-06</flt> <flt>4.9102077e-04</flt> <flt>2.0384811e-03</flt>
<flt>-3.5333203e-05</flt> <flt>2.6670652e-02</flt> <flt>2.5274170e-02</flt>
<flt>1.2410957e-03</flt> <flt>8.2171596e-04</flt> <flt>2.2331774e-05</flt>
<flt>7.7037118e-04</flt> <flt>-1.4253186e-04</flt> <flt>9.8235489e-05</flt>
<flt>2.1640626e-02</flt> <flt>8.2467626e-04</flt> <flt>1.6089384e-04</flt>
<flt>-1.0999228e-03</flt> <flt>-5.3916234e-04</flt> <flt>2.5628368e-03</flt>
<flt>-1.7897003e-05</flt> <flt>3.7421116e-03</flt> <flt>1.8679752e-03</flt>
<flt>1.3158698e-03</flt> <flt>-1.8768625e-04</flt> <flt>2.8262135e-04</flt>
<flt>2.7329357e+00</flt> <flt>1.9651125e+00</flt> <flt>2.7292063e+00</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>4</ind>
<ind>5</ind>
<ind>39</ind>
<ind>6</ind>
<ind>7</ind>
<ind>40</ind>
<ind>8</ind>
<ind>9</ind>
<ind>41</ind>
<ind>10</ind>
<ind>11</ind>
<ind>42</ind>
<ind>12</ind>
<ind>13</ind>
<ind>43</ind>
<ind>14</ind>
<ind>15</ind>
<ind>44</ind>
<ind>16</ind>
<ind>17</ind>
<ind>45</ind>
<ind>18</ind>
<ind>19</ind>
<ind>46</ind>
<ind>20</ind>
<ind>21</ind>
<ind>47</ind>
<ind>22</ind>
<ind>23</ind>
<ind>48</ind>
<ind>24</ind>
<ind>25</ind>
<ind>49</ind>
<ind>26</ind>
<ind>27</ind>
<ind>50</ind>
<ind>28</ind>
<ind>29</ind>
<ind>51</ind>
<ind>30</ind>
<ind>31</ind>
<ind>52</ind>
<ind>59</ind>
<ind>60</ind>
<ind>62</ind>
<ind>32</ind>
<ind>33</ind>
<ind>53</ind>
<ind>34</ind>
<ind>35</ind>
<ind>54</ind>
<ind>36</ind>
<ind>37</ind>
<ind>55</ind>
<ind>2</ind>
<ind>3</ind>
<ind>38</ind>
<ind>57</ind>
<ind>58</ind>
<ind>61</ind>
<ind>1</ind>
<ind>56</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>4901</from> <to>11</to>
   <obs>390.1239199999999983</obs> <adj>390.1237898024796209</adj> <stdev>2.6685970353986033</stdev>
   <qrr>1.879</qrr> <f>11.047</f> <std-residual>0.950</std-residual>
   <err-obs>-6.238</err-obs> <err-adj>-4.936</err-adj>
   </direction>
<direction> <from>4901</from> <to>12</to>
   <obs>393.0241599999999949</obs> <adj>393.0239647283735849</adj> <stdev>2.6443048793104516</stdev>
   <qrr>2.008</qrr> <f>11.857</f> <std-residual>1.378</std-residual>
   <err-obs>-8.754</err-obs> <err-adj>-6.801</err-adj>
   </direction>
<direction> <from>4901</from> <to>13</to>
   <obs>2.5435099999999995</obs> <adj>2.5435565434168503</adj> <stdev>2.6047648369207059</stdev>
   <qrr>2.215</qrr> <f>13.175</f> <std-residual>0.313</std-residual>
   <err-obs>1.891</err-obs> <err-adj>1.426</err-adj>
   </direction>
<direction> <from>4901</from> <to>14</to>
   <obs>11.0979399999999995</obs> <adj>11.0978861965213174</adj> <stdev>2.6375768600294789</stdev>
   <qrr>2.043</qrr> <f>12.081</f> <std-residual>0.376</std-residual>
   <err-obs>-2.370</err-obs> <err-adj>-1.832</err-adj>
   </direction>
<direction> <from>4901</from> <to>15</to>
   <obs>13.4563799999999976</obs> <adj>13.4561831598305233</adj> <stdev>2.6606040993250137</stdev>
   <qrr>1.921</qrr> <f>11.313</f> <std-residual>1.420</std-residual>
   <err-obs>-9.221</err-obs> <err-adj>-7.253</err-adj>
   </direction>
<direction> <from>4901</from> <to>21</to>
   <obs>213.6533200000000363</obs> <adj>213.6532800663305238</adj> <stdev>2.5810089181127127</stdev>
   <qrr>2.338</qrr> <f>13.966</f> <std-residual>0.261</std-residual>
   <err-obs>-1.537</err-obs> <err-adj>-1.138</err-adj>
   </direction>
<direction> <from>4901</from> <to>22</to>
   <obs>211.2083800000000053</obs> <adj>211.2083805963803798</adj> <stdev>2.2953222282641863</stdev>
   <qrr>3.731</qrr> <f>23.489</f> <std-residual>0.003</std-residual>
   <err-obs>0.014</err-obs> <err-adj>0.008</err-adj>
   </direction>
<direction> <from>4901</from> <to>23</to>
   <obs>202.6101999999999919</obs> <adj>202.6098658704500508</adj> <stdev>1.9489422607786424</stdev>
   <qrr>5.202</qrr> <f>35.035</f> <std-residual>1.465</std-residual>
   <err-obs>-5.781</err-obs> <err-adj>-2.440</err-adj>
   </direction>
<direction> <from>4901</from> <to>24</to>
   <obs>195.9353999999999871</obs> <adj>195.9354275672366157</adj> <stdev>2.2029784060525408</stdev>
   <qrr>4.147</qrr> <f>26.567</f> <std-residual>0.135</std-residual>
   <err-obs>0.598</err-obs> <err-adj>0.323</err-adj>
   </direction>
<direction> <from>4901</from> <to>25</to>
   <obs>193.5106700000000046</obs> <adj>193.5107884416966044</adj> <stdev>2.4846191512162767</stdev>
   <qrr>2.827</qrr> <f>17.179</f> <std-residual>0.704</std-residual>
   <err-obs>3.771</err-obs> <err-adj>2.587</err-adj>
   </direction>
<direction> <from>4901</from> <to>101</to>
   <obs>0.0000000000000000</obs> <adj>0.0008696382368209</adj> <stdev>7.4081473288489743</stdev>
   <qrr>45.119</qrr> <f>25.919</f> <std-residual>1.295</std-residual>
   <err-obs>19.274</err-obs> <err-adj>10.578</err-adj>
   </direction>
<direction> <from>4901</from> <to>102</to>
   <obs>1.1715700000000000</obs> <adj>1.1720540551507357</adj> <stdev>2.2959838988226928</stdev>
   <qrr>3.728</qrr> <f>23.467</f> <std-residual>2.507</std-residual>
   <err-obs>11.684</err-obs> <err-adj>6.844</err-adj>
   </direction>
<direction> <from>4901</from> <to>103</to>
   <obs>3.7137099999999998</obs> <adj>3.7142294704322909</adj> <stdev>2.2961014466068108</stdev>
   <qrr>3.728</qrr> <f>23.463</f> <std-residual>2.690</std-residual>
   <err-obs>12.541</err-obs> <err-adj>7.346</err-adj>
   </direction>
<direction> <from>4901</from> <to>104</to>
   <obs>4.5082899999999997</obs> <adj>4.5083288330606708</adj> <stdev>2.2959544497427484</stdev>
   <qrr>3.729</qrr> <f>23.468</f> <std-residual>0.201</std-residual>
   <err-obs>0.937</err-obs> <err-adj>0.549</err-adj>
   </direction>
<direction> <from>4901</from> <to>112</to>
   <obs>205.0853999999999928</obs> <adj>205.0844466905749641</adj> <stdev>6.4079715870159850</stdev>
   <qrr>58.938</qrr> <f>35.920</f> <std-residual>1.242</std-residual>
   <err-obs>-16.175</err-obs> <err-adj>-6.642</err-adj>
   </direction>
<direction> <from>4901</from> <to>113</to>
   <obs>200.8825099999999964</obs> <adj>200.8815074090622659</adj> <stdev>6.4060598056552385</stdev>
   <qrr>58.962</qrr> <f>35.939</f> <std-residual>1.306</std-residual>
   <err-obs>-17.004</err-obs> <err-adj>-6.978</err-adj>
   </direction>
<direction> <from>4901</from> <to>114</to>
   <obs>199.0783000000000129</obs> <adj>199.0781124322315918</adj> <stdev>2.0553528184524001</stdev>
   <qrr>4.776</qrr> <f>31.488</f> <std-residual>0.858</std-residual>
   <err-obs>-3.535</err-obs> <err-adj>-1.659</err-adj>
   </direction>
<slope-distance> <from>4901</from> <to>11</to>
   <obs>12.8583700000000007</obs> <adj>12.8585993872782485</adj> <stdev>0.6556971306775319</stdev>
   <qrr>0.570</qrr> <f>34.430</f> <std-residual>0.304</std-residual>
   <err-obs>0.402</err-obs> <err-adj>0.173</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>12</to>
   <obs>12.6962799999999998</obs> <adj>12.6966578135094359</adj> <stdev>0.6376974995116576</stdev>
   <qrr>0.593</qrr> <f>36.230</f> <std-residual>0.490</std-residual>
   <err-obs>0.637</err-obs> <err-adj>0.259</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>13</to>
   <obs>12.7141500000000001</obs> <adj>12.7144051696854028</adj> <stdev>0.6363178144186722</stdev>
   <qrr>0.595</qrr> <f>36.368</f> <std-residual>0.331</std-residual>
   <err-obs>0.429</err-obs> <err-adj>0.174</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>14</to>
   <obs>12.6212999999999997</obs> <adj>12.6209677638713842</adj> <stdev>0.6441496439588149</stdev>
   <qrr>0.585</qrr> <f>35.585</f> <std-residual>0.434</std-residual>
   <err-obs>-0.568</err-obs> <err-adj>-0.236</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>15</to>
   <obs>12.5469500000000007</obs> <adj>12.5464720954372595</adj> <stdev>0.6627073670178545</stdev>
   <qrr>0.561</qrr> <f>33.729</f> <std-residual>0.638</std-residual>
   <err-obs>-0.852</err-obs> <err-adj>-0.374</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>21</to>
   <obs>14.9503199999999996</obs> <adj>14.9503380248821180</adj> <stdev>0.5416704541958063</stdev>
   <qrr>0.707</qrr> <f>45.833</f> <std-residual>0.021</std-residual>
   <err-obs>0.026</err-obs> <err-adj>0.007</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>22</to>
   <obs>14.8079900000000002</obs> <adj>14.8079902541056843</adj> <stdev>0.5069924334834802</stdev>
   <qrr>0.743</qrr> <f>49.301</f> <std-residual>0.000</std-residual>
   <err-obs>0.000</err-obs> <err-adj>0.000</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>23</to>
   <obs>14.8382199999999997</obs> <adj>14.8383238367750465</adj> <stdev>0.5037544704858253</stdev>
   <qrr>0.746</qrr> <f>49.625</f> <std-residual>0.120</std-residual>
   <err-obs>0.139</err-obs> <err-adj>0.035</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>24</to>
   <obs>14.8175600000000003</obs> <adj>14.8169237077381197</adj> <stdev>0.5211286531151282</stdev>
   <qrr>0.728</qrr> <f>47.887</f> <std-residual>0.746</std-residual>
   <err-obs>-0.874</err-obs> <err-adj>-0.237</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>25</to>
   <obs>14.8963199999999993</obs> <adj>14.8967035937547383</adj> <stdev>0.5630938044596828</stdev>
   <qrr>0.683</qrr> <f>43.691</f> <std-residual>0.464</std-residual>
   <err-obs>0.562</err-obs> <err-adj>0.178</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>101</to>
   <obs>70.2519599999999969</obs> <adj>70.2520106537749172</adj> <stdev>0.7117831455206541</stdev>
   <qrr>0.493</qrr> <f>28.822</f> <std-residual>0.072</std-residual>
   <err-obs>0.103</err-obs> <err-adj>0.052</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>102</to>
   <obs>70.0980600000000038</obs> <adj>70.0983266245016381</adj> <stdev>0.7117680545733805</stdev>
   <qrr>0.493</qrr> <f>28.823</f> <std-residual>0.380</std-residual>
   <err-obs>0.540</err-obs> <err-adj>0.274</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>103</to>
   <obs>70.0071899999999943</obs> <adj>70.0067159704274928</adj> <stdev>0.7117706284079630</stdev>
   <qrr>0.493</qrr> <f>28.823</f> <std-residual>0.675</std-residual>
   <err-obs>-0.961</err-obs> <err-adj>-0.487</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>104</to>
   <obs>70.1056099999999986</obs> <adj>70.1058352048251407</adj> <stdev>0.7117780371106159</stdev>
   <qrr>0.493</qrr> <f>28.822</f> <std-residual>0.321</std-residual>
   <err-obs>0.456</err-obs> <err-adj>0.231</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>112</to>
   <obs>38.0947400000000016</obs> <adj>38.0947762131481653</adj> <stdev>0.7113545585824632</stdev>
   <qrr>0.494</qrr> <f>28.865</f> <std-residual>0.052</std-residual>
   <err-obs>0.073</err-obs> <err-adj>0.037</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>113</to>
   <obs>38.0287900000000008</obs> <adj>38.0290167185162815</adj> <stdev>0.7113511491904659</stdev>
   <qrr>0.494</qrr> <f>28.865</f> <std-residual>0.323</std-residual>
   <err-obs>0.459</err-obs> <err-adj>0.232</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>114</to>
   <obs>38.3194400000000002</obs> <adj>38.3195217580700103</adj> <stdev>0.7114274228957856</stdev>
   <qrr>0.494</qrr> <f>28.857</f> <std-residual>0.116</std-residual>
   <err-obs>0.166</err-obs> <err-adj>0.084</err-adj>
   </slope-distance>
<zenith-angle> <from>4901</from> <to>11</to>
   <obs>102.0271399999999886</obs><adj>102.0270892134234373</adj> <stdev>2.5514086425871016</stdev>
   <qrr>2.490</qrr> <f>14.953</f> <std-residual>0.322</std-residual>
   <err-obs>-1.835</err-obs> <err-adj>-1.328</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>12</to>
   <obs>88.4914299999999940</obs><adj>88.4912975621137434</adj> <stdev>2.6178206955892769</stdev>
   <qrr>2.147</qrr> <f>12.739</f> <std-residual>0.904</std-residual>
   <err-obs>-5.552</err-obs> <err-adj>-4.227</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>13</to>
   <obs>84.8922500000000042</obs><adj>84.8921573815657666</adj> <stdev>2.6683107327229054</stdev>
   <qrr>1.880</qrr> <f>11.056</f> <std-residual>0.675</std-residual>
   <err-obs>-4.434</err-obs> <err-adj>-3.507</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>14</to>
   <obs>88.6615199999999817</obs><adj>88.6616578516220386</adj> <stdev>2.6205789463721691</stdev>
   <qrr>2.133</qrr> <f>12.647</f> <std-residual>0.944</std-residual>
   <err-obs>5.818</err-obs> <err-adj>4.439</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>15</to>
   <obs>103.3752399999999909</obs><adj>103.3752259072234807</adj> <stdev>2.5649318700180466</stdev>
   <qrr>2.421</qrr> <f>14.502</f> <std-residual>0.091</std-residual>
   <err-obs>-0.524</err-obs> <err-adj>-0.383</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>21</to>
   <obs>102.4455200000000019</obs><adj>102.4459150157684348</adj> <stdev>1.8295833667575652</stdev>
   <qrr>5.653</qrr> <f>39.014</f> <std-residual>1.661</std-residual>
   <err-obs>6.289</err-obs> <err-adj>2.339</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>22</to>
   <obs>91.1387000000000000</obs><adj>91.1386589745642226</adj> <stdev>2.3160046418413538</stdev>
   <qrr>3.636</qrr> <f>22.800</f> <std-residual>0.215</std-residual>
   <err-obs>-1.015</err-obs> <err-adj>-0.605</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>23</to>
   <obs>87.9139899999999983</obs><adj>87.9139649935377747</adj> <stdev>2.6509785434868061</stdev>
   <qrr>1.972</qrr> <f>11.634</f> <std-residual>0.178</std-residual>
   <err-obs>-1.141</err-obs> <err-adj>-0.891</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>24</to>
   <obs>91.2733800000000031</obs><adj>91.2731094129332092</adj> <stdev>2.3663538422970229</stdev>
   <qrr>3.400</qrr> <f>21.122</f> <std-residual>1.467</std-residual>
   <err-obs>-7.162</err-obs> <err-adj>-4.456</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>25</to>
   <obs>103.2442000000000064</obs><adj>103.2442750147035611</adj> <stdev>1.8634115188371903</stdev>
   <qrr>5.528</qrr> <f>37.886</f> <std-residual>0.319</std-residual>
   <err-obs>1.221</err-obs> <err-adj>0.471</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>101</to>
   <obs>100.0964100000000059</obs><adj>100.0962388592127468</adj> <stdev>2.2189562461167220</stdev>
   <qrr>4.076</qrr> <f>26.035</f> <std-residual>0.848</std-residual>
   <err-obs>-3.779</err-obs> <err-adj>-2.067</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>102</to>
   <obs>97.3220299999999980</obs><adj>97.3218633518995091</adj> <stdev>2.2193245195904709</stdev>
   <qrr>4.075</qrr> <f>26.023</f> <std-residual>0.826</std-residual>
   <err-obs>-3.681</err-obs> <err-adj>-2.014</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>103</to>
   <obs>97.3264099999999956</obs><adj>97.3263693970288983</adj> <stdev>2.2194609082660830</stdev>
   <qrr>4.074</qrr> <f>26.018</f> <std-residual>0.201</std-residual>
   <err-obs>-0.897</err-obs> <err-adj>-0.491</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>104</to>
   <obs>100.2486699999999900</obs><adj>100.2489630967865679</adj> <stdev>2.2191926649309184</stdev>
   <qrr>4.075</qrr> <f>26.027</f> <std-residual>1.452</std-residual>
   <err-obs>6.473</err-obs> <err-adj>3.542</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>112</to>
   <obs>96.7448799999999807</obs><adj>96.7450061808259676</adj> <stdev>1.9403783604613158</stdev>
   <qrr>5.235</qrr> <f>35.321</f> <std-residual>0.551</std-residual>
   <err-obs>2.169</err-obs> <err-adj>0.908</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>113</to>
   <obs>96.6995099999999894</obs><adj>96.6995008682084887</adj> <stdev>1.9401507870473018</stdev>
   <qrr>5.236</qrr> <f>35.328</f> <std-residual>0.040</std-residual>
   <err-obs>-0.157</err-obs> <err-adj>-0.066</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>114</to>
   <obs>102.0629500000000007</obs><adj>102.0629830450460105</adj> <stdev>1.9377635177100956</stdev>
   <qrr>5.245</qrr> <f>35.408</f> <std-residual>0.144</std-residual>
   <err-obs>0.567</err-obs> <err-adj>0.237</err-adj>
   </zenith-angle>
<direction> <from>4902</from> <to>11</to>
   <obs>394.1772300000000087</obs> <adj>394.1774270017609751</adj> <stdev>2.1686829338098699</stdev>
   <qrr>4.297</qrr> <f>27.711</f> <std-residual>0.950</std-residual>
   <err-obs>4.126</err-obs> <err-adj>2.156</err-adj>
   </direction>
<direction> <from>4902</from> <to>12</to>
   <obs>396.1526000000000067</obs> <adj>396.1528969265343108</adj> <stdev>2.0714517589474841</stdev>
   <qrr>4.709</qrr> <f>30.952</f> <std-residual>1.368</std-residual>
   <err-obs>5.675</err-obs> <err-adj>2.706</err-adj>
   </direction>
<direction> <from>4902</from> <to>13</to>
   <obs>2.3628200000000001</obs> <adj>2.3627483287788023</adj> <stdev>1.9366270387227562</stdev>
   <qrr>5.249</qrr> <f>35.446</f> <std-residual>0.313</std-residual>
   <err-obs>-1.229</err-obs> <err-adj>-0.512</err-adj>
   </direction>
<direction> <from>4902</from> <to>14</to>
   <obs>7.9310200000000002</obs> <adj>7.9311011351785332</adj> <stdev>2.0459350070359870</stdev>
   <qrr>4.814</qrr> <f>31.802</f> <std-residual>0.370</std-residual>
   <err-obs>1.517</err-obs> <err-adj>0.705</err-adj>
   </direction>
<direction> <from>4902</from> <to>15</to>
   <obs>9.4884199999999996</obs> <adj>9.4887207668818281</adj> <stdev>2.1253725712903924</stdev>
   <qrr>4.483</qrr> <f>29.154</f> <std-residual>1.421</std-residual>
   <err-obs>6.038</err-obs> <err-adj>3.031</err-adj>
   </direction>
<direction> <from>4902</from> <to>21</to>
   <obs>222.0426499999999805</obs> <adj>222.0426712490612431</adj> <stdev>2.8731441019126365</stdev>
   <qrr>0.745</qrr> <f>4.229</f> <std-residual>0.246</std-residual>
   </direction>
<direction> <from>4902</from> <to>22</to>
   <obs>217.9615999999999758</obs> <adj>217.9615993311791442</adj> <stdev>2.8077067517835919</stdev>
   <qrr>1.117</qrr> <f>6.410</f> <std-residual>0.006</std-residual>
   <err-obs>-0.054</err-obs> <err-adj>-0.047</err-adj>
   </direction>
<direction> <from>4902</from> <to>23</to>
   <obs>202.2977999999999952</obs> <adj>202.2979812809936391</adj> <stdev>2.7329273803376060</stdev>
   <qrr>1.531</qrr> <f>8.902</f> <std-residual>1.465</std-residual>
   <err-obs>10.656</err-obs> <err-adj>8.843</err-adj>
   </direction>
<direction> <from>4902</from> <to>24</to>
   <obs>190.1226200000000119</obs> <adj>190.1226072761316459</adj> <stdev>2.7855688308541340</stdev>
   <qrr>1.241</qrr> <f>7.148</f> <std-residual>0.114</std-residual>
   <err-obs>-0.923</err-obs> <err-adj>-0.796</err-adj>
   </direction>
<direction> <from>4902</from> <to>25</to>
   <obs>185.9361099999999851</obs> <adj>185.9360438020792401</adj> <stdev>2.8490090642339458</stdev>
   <qrr>0.883</qrr> <f>5.033</f> <std-residual>0.704</std-residual>
   <err-obs>-6.746</err-obs> <err-adj>-6.084</err-adj>
   </direction>
<direction> <from>4902</from> <to>101</to>
   <obs>0.0000000000000000</obs> <adj>399.9990481555069550</adj> <stdev>6.7763996140802698</stdev>
   <qrr>54.080</qrr> <f>32.236</f> <std-residual>1.294</std-residual>
   <err-obs>-17.601</err-obs> <err-adj>-8.082</err-adj>
   </direction>
<direction> <from>4902</from> <to>102</to>
   <obs>1.0696800000000000</obs> <adj>1.0691499307415859</adj> <stdev>2.1279633124059556</stdev>
   <qrr>4.472</qrr> <f>29.068</f> <std-residual>2.507</std-residual>
   <err-obs>-10.668</err-obs> <err-adj>-5.368</err-adj>
   </direction>
<direction> <from>4902</from> <to>103</to>
   <obs>3.3908699999999996</obs> <adj>3.3903011025558221</adj> <stdev>2.1278504827120992</stdev>
   <qrr>4.472</qrr> <f>29.072</f> <std-residual>2.690</std-residual>
   <err-obs>-11.449</err-obs> <err-adj>-5.760</err-adj>
   </direction>
<direction> <from>4902</from> <to>104</to>
   <obs>4.1156899999999990</obs> <adj>4.1156474188209300</adj> <stdev>2.1281230080747546</stdev>
   <qrr>4.471</qrr> <f>29.063</f> <std-residual>0.201</std-residual>
   <err-obs>-0.857</err-obs> <err-adj>-0.431</err-adj>
   </direction>
<direction> <from>4902</from> <to>111</to>
   <obs>207.5641899999999964</obs> <adj>207.5641899999999964</adj> <stdev>3.0000000000000000</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<direction> <from>4902</from> <to>112</to>
   <obs>205.3542400000000043</obs> <adj>205.3550270063610697</adj> <stdev>7.7389813245566845</stdev>
   <qrr>40.108</qrr> <f>22.610</f> <std-residual>1.243</std-residual>
   <err-obs>19.622</err-obs> <err-adj>11.752</err-adj>
   </direction>
<direction> <from>4902</from> <to>113</to>
   <obs>200.2578899999999749</obs> <adj>200.2587160354841274</adj> <stdev>7.7402280836592858</stdev>
   <qrr>40.089</qrr> <f>22.598</f> <std-residual>1.305</std-residual>
   <err-obs>20.605</err-obs> <err-adj>12.345</err-adj>
   </direction>
<direction> <from>4902</from> <to>114</to>
   <obs>198.0797000000000025</obs> <adj>198.0798549415405319</adj> <stdev>2.3957330035381621</stdev>
   <qrr>3.260</qrr> <f>20.142</f> <std-residual>0.858</std-residual>
   <err-obs>4.277</err-obs> <err-adj>2.728</err-adj>
   </direction>
<slope-distance> <from>4902</from> <to>11</to>
   <obs>19.4353200000000008</obs> <adj>19.4355345647866962</adj> <stdev>0.6699921895527509</stdev>
   <qrr>0.551</qrr> <f>33.001</f> <std-residual>0.289</std-residual>
   <err-obs>0.389</err-obs> <err-adj>0.175</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>12</to>
   <obs>19.2483399999999989</obs> <adj>19.2489735763785887</adj> <stdev>0.6567438178626325</stdev>
   <qrr>0.569</qrr> <f>34.326</f> <std-residual>0.840</std-residual>
   <err-obs>1.114</err-obs> <err-adj>0.481</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>13</to>
   <obs>19.2670899999999996</obs> <adj>19.2672360714807951</adj> <stdev>0.6554856267643374</stdev>
   <qrr>0.570</qrr> <f>34.451</f> <std-residual>0.193</std-residual>
   <err-obs>0.256</err-obs> <err-adj>0.110</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>14</to>
   <obs>19.1879999999999988</obs> <adj>19.1877449041001213</adj> <stdev>0.6616599581527628</stdev>
   <qrr>0.562</qrr> <f>33.834</f> <std-residual>0.340</std-residual>
   <err-obs>-0.454</err-obs> <err-adj>-0.199</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>15</to>
   <obs>19.1423699999999997</obs> <adj>19.1421791642673575</adj> <stdev>0.6752124552182559</stdev>
   <qrr>0.544</qrr> <f>32.479</f> <std-residual>0.259</std-residual>
   <err-obs>-0.351</err-obs> <err-adj>-0.160</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>21</to>
   <obs>8.4648599999999998</obs> <adj>8.4646790284413527</adj> <stdev>0.4929142862536552</stdev>
   <qrr>0.757</qrr> <f>50.709</f> <std-residual>0.208</std-residual>
   <err-obs>-0.239</err-obs> <err-adj>-0.058</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>22</to>
   <obs>8.3793000000000006</obs> <adj>8.3790677292367999</adj> <stdev>0.4500101751630635</stdev>
   <qrr>0.797</qrr> <f>54.999</f> <std-residual>0.260</std-residual>
   <err-obs>-0.291</err-obs> <err-adj>-0.059</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>23</to>
   <obs>8.4085900000000002</obs> <adj>8.4082820899048638</adj> <stdev>0.4473259822302588</stdev>
   <qrr>0.800</qrr> <f>55.267</f> <std-residual>0.344</std-residual>
   <err-obs>-0.385</err-obs> <err-adj>-0.077</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>24</to>
   <obs>8.3466900000000006</obs> <adj>8.3459337012949977</adj> <stdev>0.4700511536076808</stdev>
   <qrr>0.779</qrr> <f>52.995</f> <std-residual>0.857</std-residual>
   <err-obs>-0.971</err-obs> <err-adj>-0.214</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>25</to>
   <obs>8.3649400000000007</obs> <adj>8.3650883582952211</adj> <stdev>0.5222445814663220</stdev>
   <qrr>0.727</qrr> <f>47.776</f> <std-residual>0.174</std-residual>
   <err-obs>0.204</err-obs> <err-adj>0.056</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>101</to>
   <obs>76.9124500000000069</obs> <adj>76.9123948148117904</adj> <stdev>0.7117838956195122</stdev>
   <qrr>0.493</qrr> <f>28.822</f> <std-residual>0.079</std-residual>
   <err-obs>-0.112</err-obs> <err-adj>-0.057</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>102</to>
   <obs>76.7598299999999938</obs> <adj>76.7595579481871084</adj> <stdev>0.7117785780980126</stdev>
   <qrr>0.493</qrr> <f>28.822</f> <std-residual>0.387</std-residual>
   <err-obs>-0.551</err-obs> <err-adj>-0.279</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>103</to>
   <obs>76.6684599999999961</obs> <adj>76.6689424628330443</adj> <stdev>0.7117802568081254</stdev>
   <qrr>0.493</qrr> <f>28.822</f> <std-residual>0.687</std-residual>
   <err-obs>0.978</err-obs> <err-adj>0.495</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>104</to>
   <obs>76.7692799999999949</obs> <adj>76.7690591920669618</adj> <stdev>0.7117841226003498</stdev>
   <qrr>0.493</qrr> <f>28.822</f> <std-residual>0.314</std-residual>
   <err-obs>-0.448</err-obs> <err-adj>-0.227</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>111</to>
   <obs>31.5925000000000011</obs> <adj>31.5925000000000011</adj> <stdev>0.9999999999999999</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </slope-distance>
<slope-distance> <from>4902</from> <to>112</to>
   <obs>31.4490200000000009</obs> <adj>31.4490264996898716</adj> <stdev>0.7111025298501865</stdev>
   <qrr>0.494</qrr> <f>28.890</f> <std-residual>0.009</std-residual>
   <err-obs>0.013</err-obs> <err-adj>0.007</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>113</to>
   <obs>31.3814999999999991</obs> <adj>31.3812608980740109</adj> <stdev>0.7110938783154425</stdev>
   <qrr>0.494</qrr> <f>28.891</f> <std-residual>0.340</std-residual>
   <err-obs>-0.484</err-obs> <err-adj>-0.245</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>114</to>
   <obs>31.6686000000000014</obs> <adj>31.6684738425323040</adj> <stdev>0.7111488614491132</stdev>
   <qrr>0.494</qrr> <f>28.885</f> <std-residual>0.179</std-residual>
   <err-obs>-0.255</err-obs> <err-adj>-0.129</err-adj>
   </slope-distance>
<zenith-angle> <from>4902</from> <to>11</to>
   <obs>101.1346000000000203</obs><adj>101.1346764305486801</adj> <stdev>1.8196925275755871</stdev>
   <qrr>5.689</qrr> <f>39.344</f> <std-residual>0.320</std-residual>
   <err-obs>1.209</err-obs> <err-adj>0.445</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>12</to>
   <obs>92.2222999999999900</obs><adj>92.2225029752960666</adj> <stdev>2.0186030716337786</stdev>
   <qrr>4.925</qrr> <f>32.713</f> <std-residual>0.915</std-residual>
   <err-obs>3.709</err-obs> <err-adj>1.679</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>13</to>
   <obs>89.8727999999999980</obs><adj>89.8729404568222492</adj> <stdev>2.1634842623876160</stdev>
   <qrr>4.319</qrr> <f>27.884</f> <std-residual>0.676</std-residual>
   <err-obs>2.927</err-obs> <err-adj>1.522</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>14</to>
   <obs>92.3543300000000045</obs><adj>92.3541197982513609</adj> <stdev>2.0193996121515863</stdev>
   <qrr>4.922</qrr> <f>32.687</f> <std-residual>0.947</std-residual>
   <err-obs>-3.844</err-obs> <err-adj>-1.742</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>15</to>
   <obs>102.0020700000000033</obs><adj>102.0020923299707221</adj> <stdev>1.8345299707710601</stdev>
   <qrr>5.634</qrr> <f>38.849</f> <std-residual>0.094</std-residual>
   <err-obs>0.357</err-obs> <err-adj>0.133</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>21</to>
   <obs>103.8478400000000050</obs><adj>103.8476162273267818</adj> <stdev>2.6806247836609618</stdev>
   <qrr>1.814</qrr> <f>10.646</f> <std-residual>1.661</std-residual>
   <err-obs>-11.101</err-obs> <err-adj>-8.863</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>22</to>
   <obs>83.7353600000000000</obs><adj>83.7353830425850845</adj> <stdev>2.7948728070550644</stdev>
   <qrr>1.189</qrr> <f>6.838</f> <std-residual>0.211</std-residual>
   <err-obs>1.745</err-obs> <err-adj>1.514</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>23</to>
   <obs>77.8800999999999988</obs><adj>77.8801137221652908</adj> <stdev>2.8926534369628536</stdev>
   <qrr>0.633</qrr> <f>3.578</f> <std-residual>0.173</std-residual>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>24</to>
   <obs>83.9037400000000133</obs><adj>83.9038925761675785</adj> <stdev>2.8115054811254874</stdev>
   <qrr>1.095</qrr> <f>6.283</f> <std-residual>1.458</std-residual>
   <err-obs>12.536</err-obs> <err-adj>11.010</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>25</to>
   <obs>105.3018500000000017</obs><adj>105.3018074064890044</adj> <stdev>2.6931893896438530</stdev>
   <qrr>1.747</qrr> <f>10.227</f> <std-residual>0.322</std-residual>
   <err-obs>-2.195</err-obs> <err-adj>-1.769</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>101</to>
   <obs>100.0355899999999991</obs><adj>100.0357773610596013</adj> <stdev>2.0283523731777207</stdev>
   <qrr>4.886</qrr> <f>32.388</f> <std-residual>0.848</std-residual>
   <err-obs>3.451</err-obs> <err-adj>1.578</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>102</to>
   <obs>97.5019400000000047</obs><adj>97.5021225220078236</adj> <stdev>2.0283484873632407</stdev>
   <qrr>4.886</qrr> <f>32.388</f> <std-residual>0.826</std-residual>
   <err-obs>3.362</err-obs> <err-adj>1.537</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>103</to>
   <obs>97.5064399999999836</obs><adj>97.5064843523471012</adj> <stdev>2.0282226584608267</stdev>
   <qrr>4.886</qrr> <f>32.393</f> <std-residual>0.201</std-residual>
   <err-obs>0.817</err-obs> <err-adj>0.373</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>104</to>
   <obs>100.1754499999999979</obs><adj>100.1751290172400957</adj> <stdev>2.0281383031043805</stdev>
   <qrr>4.887</qrr> <f>32.395</f> <std-residual>1.452</std-residual>
   <err-obs>-5.912</err-obs> <err-adj>-2.702</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>111</to>
   <obs>102.0362699999999876</obs><adj>102.0362699999999876</adj> <stdev>2.9999999999999996</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>112</to>
   <obs>95.9287300000000016</obs><adj>95.9286258558550884</adj> <stdev>2.3307342280222199</stdev>
   <qrr>3.568</qrr> <f>22.309</f> <std-residual>0.551</std-residual>
   <err-obs>-2.627</err-obs> <err-adj>-1.586</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>113</to>
   <obs>95.8714599999999990</obs><adj>95.8714673746539603</adj> <stdev>2.3312627197953355</stdev>
   <qrr>3.565</qrr> <f>22.291</f> <std-residual>0.039</std-residual>
   <err-obs>0.186</err-obs> <err-adj>0.112</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>114</to>
   <obs>102.3697899999999805</obs><adj>102.3697627776235777</adj> <stdev>2.3275916517095223</stdev>
   <qrr>3.582</qrr> <f>22.414</f> <std-residual>0.144</std-residual>
   <err-obs>-0.684</err-obs> <err-adj>-0.412</err-adj>
   </zenith-angle>

</observations>

</gama-local-adjustment>
