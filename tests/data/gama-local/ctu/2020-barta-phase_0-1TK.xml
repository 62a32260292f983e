<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Ales Barta,
Geodetic measurement of the displacement of metro tunnels
on route B in Krizikova station,
https://dspace.cvut.cz/handle/10467/88808

Appendix A.1
Free network configuration, phase 0, tunnel 1
(Konfigurace volne site na 1TK v zakladni etape)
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
   <sum-of-squares>4.8255077e+01</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>1.0132639e+00</aposteriori>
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
   <point> <id>31</id> <X>1012.471828</X> <Y>5002.501396</Y> <Z>100.182879</Z> </point>
   <point> <id>32</id> <X>1012.449499</X> <Y>5001.742137</Y> <Z>102.431377</Z> </point>
   <point> <id>33</id> <X>1012.354889</X> <Y>4999.542387</Y> <Z>103.215447</Z> </point>
   <point> <id>34</id> <X>1012.317306</X> <Y>4998.149406</Y> <Z>102.741973</Z> </point>
   <point> <id>35</id> <X>1012.308673</X> <Y>4997.238017</Y> <Z>99.410234</Z> </point>
   <point> <id>41</id> <X>987.680016</X> <Y>5002.787678</Y> <Z>99.218271</Z> </point>
   <point> <id>42</id> <X>987.693474</X> <Y>5002.070116</Y> <Z>102.141089</Z> </point>
   <point> <id>43</id> <X>987.609582</X> <Y>5000.311001</Y> <Z>102.663497</Z> </point>
   <point> <id>44</id> <X>987.560277</X> <Y>4998.922964</Y> <Z>102.200285</Z> </point>
   <point> <id>45</id> <X>987.558358</X> <Y>4998.280292</Y> <Z>98.953330</Z> </point>
   <point> <id>201</id> <X>1051.159407</X> <Y>4999.089932</Y> <Z>103.081180</Z> </point>
   <point> <id>202</id> <X>1051.090307</X> <Y>4996.911617</Y> <Z>102.584778</Z> </point>
   <point> <id>203</id> <X>1050.558587</X> <Y>4996.214241</Y> <Z>99.507551</Z> </point>
   <point> <id>204</id> <X>1048.231301</X> <Y>5000.910371</Y> <Z>99.772451</Z> </point>
   <point> <id>211</id> <X>961.513108</X> <Y>5003.657393</Y> <Z>98.673283</Z> </point>
   <point> <id>212</id> <X>961.488206</X> <Y>5002.632328</Y> <Z>101.692442</Z> </point>
   <point> <id>213</id> <X>961.321545</X> <Y>4999.754766</Y> <Z>101.558222</Z> </point>
   <point> <id>214</id> <X>961.493939</X> <Y>4999.017412</Y> <Z>98.487197</Z> </point>
   <point> <id>4901</id> <X>999.999917</X> <Y>5000.000009</Y> <Z>99.996044</Z> </point>
   <point> <id>4902</id> <X>1005.604740</X> <Y>4999.778076</Y> <Z>100.042470</Z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>31</id> <X>1012.4718327470096710</X> <Y>5002.5013972664773974</Y> <Z>100.1828794553081110</Z> </point>
   <point> <id>32</id> <X>1012.4494938899820227</X> <Y>5001.7421351936654901</Y> <Z>102.4313775498097385</Z> </point>
   <point> <id>33</id> <X>1012.3548801219714051</X> <Y>4999.5423874139423788</Y> <Z>103.2154458454638473</Z> </point>
   <point> <id>34</id> <X>1012.3173023481521113</X> <Y>4998.1494068996917122</Y> <Z>102.7419727243234888</Z> </point>
   <point> <id>35</id> <X>1012.3086723501379538</X> <Y>4997.2380178717421586</Y> <Z>99.4102335943552760</Z> </point>
   <point> <id>41</id> <X>987.6800177374879013</X> <Y>5002.7876777261699317</Y> <Z>99.2182713016281923</Z> </point>
   <point> <id>42</id> <X>987.6934756852682540</X> <Y>5002.0701159972277310</Y> <Z>102.1410888514141817</Z> </point>
   <point> <id>43</id> <X>987.6095827311781932</X> <Y>5000.3110010027439785</Y> <Z>102.6634974046242377</Z> </point>
   <point> <id>44</id> <X>987.5602782560655442</X> <Y>4998.9229643832841248</Y> <Z>102.2002850102150120</Z> </point>
   <point> <id>45</id> <X>987.5583578661709225</X> <Y>4998.2802917314293154</Y> <Z>98.9533304318933773</Z> </point>
   <point> <id>201</id> <X>1051.1594073422859310</X> <Y>4999.0899316203667695</Y> <Z>103.0811800913439811</Z> </point>
   <point> <id>202</id> <X>1051.0903057030816399</X> <Y>4996.9116174787413911</Y> <Z>102.5847779806832420</Z> </point>
   <point> <id>203</id> <X>1050.5585871085984309</X> <Y>4996.2142409004118235</Y> <Z>99.5075508659773078</Z> </point>
   <point> <id>204</id> <X>1048.2313007242448748</X> <Y>5000.9103704639319403</Y> <Z>99.7724508347796188</Z> </point>
   <point> <id>211</id> <X>961.5131084436485480</X> <Y>5003.6573931638076829</Y> <Z>98.6732828796815937</Z> </point>
   <point> <id>212</id> <X>961.4882084973139627</X> <Y>5002.6323275698468933</Y> <Z>101.6924417456748699</Z> </point>
   <point> <id>213</id> <X>961.3215479197573359</X> <Y>4999.7547660984291724</Y> <Z>101.5582224454048941</Z> </point>
   <point> <id>214</id> <X>961.4939418473488786</X> <Y>4999.0174116695916382</Y> <Z>98.4871971016138872</Z> </point>
   <point> <id>4901</id> <X>999.9999166688959349</X> <Y>5000.0000091869005701</Y> <Z>99.9960444722963047</Z> </point>
   <point> <id>4902</id> <X>1005.6047420114007309</X> <Y>4999.7780763615946853</Y> <Z>100.0424694135088970</Z> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>4901</id> <approx>398.867564</approx> <adj>398.867564</adj> </orientation>
   <orientation> <id>4902</id> <approx>1.690464</approx> <adj>1.690464</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>62</dim> <band>61</band>
<flt>1.5694519e-01</flt> <flt>4.3962047e-02</flt> <flt>1.2564419e-03</flt>
<flt>4.8627318e-02</flt> <flt>3.6492076e-03</flt> <flt>8.6441357e-03</flt>
<flt>3.5242892e-02</flt> <flt>-5.1740814e-03</flt> <flt>6.5645451e-03</flt>
<flt>2.5899713e-02</flt> <flt>-6.5783413e-03</flt> <flt>2.0946446e-03</flt>
<flt>1.2376033e-02</flt> <flt>-3.1220529e-03</flt> <flt>-1.0826410e-03</flt>
<flt>-1.9374034e-02</flt> <flt>1.8392880e-03</flt> <flt>-2.8644500e-03</flt>
<flt>-2.2778818e-02</flt> <flt>1.2957966e-03</flt> <flt>2.0717129e-03</flt>
<flt>-2.5230975e-02</flt> <flt>-1.7267166e-03</flt> <flt>3.4462553e-03</flt>
<flt>-2.6914496e-02</flt> <flt>-4.5251396e-03</flt> <flt>2.8119269e-03</flt>
<flt>-2.5328600e-02</flt> <flt>-5.6535779e-03</flt> <flt>-3.7135065e-03</flt>
<flt>-1.7047434e-02</flt> <flt>-3.0849261e-03</flt> <flt>-3.1580233e-03</flt>
<flt>-1.7248999e-02</flt> <flt>-1.9066636e-03</flt> <flt>-2.9053335e-03</flt>
<flt>-1.7348827e-02</flt> <flt>-1.5038084e-03</flt> <flt>-1.2420803e-03</flt>
<flt>-1.6839511e-02</flt> <flt>-4.1364795e-03</flt> <flt>-1.3793604e-03</flt>
<flt>-5.4531779e-02</flt> <flt>9.9843155e-04</flt> <flt>-3.4885511e-03</flt>
<flt>-1.7294403e-02</flt> <flt>-1.5531693e-03</flt> <flt>-7.2049280e-04</flt>
<flt>-1.7287215e-02</flt> <flt>-3.0766299e-03</flt> <flt>-7.9364757e-04</flt>
<flt>-1.7232809e-02</flt> <flt>-3.4641662e-03</flt> <flt>-2.4148591e-03</flt>
<flt>-4.8114205e-03</flt> <flt>-1.0095474e-03</flt> <flt>-1.8450506e-03</flt>
<flt>2.0178175e-02</flt> <flt>-5.2294705e-03</flt> <flt>-1.2816661e-03</flt>
<flt>3.8709698e-02</flt> <flt>-4.1749875e-02</flt> <flt>1.6279285e-02</flt>
<flt>4.0351519e-04</flt> <flt>8.1662364e-03</flt> <flt>2.0524479e-03</flt>
<flt>2.5195757e-03</flt> <flt>6.1435461e-03</flt> <flt>-6.2805895e-04</flt>
<flt>2.6978361e-03</flt> <flt>4.5727942e-03</flt> <flt>-1.6625449e-03</flt>
<flt>1.6777499e-03</flt> <flt>1.8392016e-03</flt> <flt>-1.4430659e-03</flt>
<flt>-7.2694890e-04</flt> <flt>-1.8343851e-03</flt> <flt>-1.0065801e-03</flt>
<flt>-2.4516889e-04</flt> <flt>-3.7302347e-03</flt> <flt>-5.0785447e-04</flt>
<flt>-7.6930001e-04</flt> <flt>-6.6168204e-03</flt> <flt>-1.7771541e-04</flt>
<flt>-2.7751834e-04</flt> <flt>-8.9772319e-03</flt> <flt>-4.5402116e-04</flt>
<flt>6.7430458e-05</flt> <flt>-9.6862393e-03</flt> <flt>-6.9918714e-04</flt>
<flt>-7.7839147e-04</flt> <flt>-3.4593061e-03</flt> <flt>-1.5398398e-03</flt>
<flt>-4.7552634e-04</flt> <flt>-2.4532578e-03</flt> <flt>-1.5946732e-03</flt>
<flt>-4.1929155e-04</flt> <flt>-2.1130978e-03</flt> <flt>-1.5935497e-03</flt>
<flt>-4.7568340e-04</flt> <flt>-4.3291093e-03</flt> <flt>-1.3397569e-03</flt>
<flt>-4.5685982e-04</flt> <flt>-3.0494624e-03</flt> <flt>-2.0902877e-03</flt>
<flt>-3.0767546e-04</flt> <flt>-2.3367869e-03</flt> <flt>-1.2486892e-03</flt>
<flt>-5.5807614e-04</flt> <flt>-3.9694911e-03</flt> <flt>-1.0990198e-03</flt>
<flt>-4.8798939e-04</flt> <flt>-4.3980920e-03</flt> <flt>-1.0928065e-03</flt>
<flt>-4.5925717e-04</flt> <flt>-7.4286281e-03</flt> <flt>4.4568184e-04</flt>
<flt>-4.5981035e-04</flt> <flt>-3.0168234e-04</flt> <flt>-5.9976407e-04</flt>
<flt>-4.6861007e-04</flt> <flt>2.0195373e-02</flt> <flt>-3.2673189e-03</flt>
<flt>1.7165682e-03</flt> <flt>-2.8507992e-03</flt> <flt>-7.4000498e-04</flt>
<flt>-1.0967179e-04</flt> <flt>-3.8405163e-03</flt> <flt>1.1969355e-04</flt>
<flt>-8.2742028e-04</flt> <flt>-3.5604149e-03</flt> <flt>7.7413546e-04</flt>
<flt>-4.9486121e-04</flt> <flt>2.5216202e-04</flt> <flt>-9.1949000e-05</flt>
<flt>7.7288739e-04</flt> <flt>-4.0436981e-04</flt> <flt>1.5332334e-04</flt>
<flt>5.3010134e-04</flt> <flt>3.0453571e-03</flt> <flt>-4.2620610e-04</flt>
<flt>1.7867330e-04</flt> <flt>3.6394980e-03</flt> <flt>-1.1044869e-04</flt>
<flt>-3.0825046e-05</flt> <flt>3.1014062e-03</flt> <flt>1.6832581e-04</flt>
<flt>1.6262612e-04</flt> <flt>-7.7291001e-04</flt> <flt>-1.7465604e-04</flt>
<flt>4.8650338e-04</flt> <flt>-1.2357335e-03</flt> <flt>6.4000292e-06</flt>
<flt>-6.1158695e-04</flt> <flt>-9.8914348e-04</flt> <flt>5.7664172e-05</flt>
<flt>-5.8262387e-04</flt> <flt>5.4237713e-04</flt> <flt>-4.2162320e-05</flt>
<flt>-4.9165672e-04</flt> <flt>4.2020508e-04</flt> <flt>-1.2765497e-05</flt>
<flt>-3.6094360e-04</flt> <flt>-1.0007699e-03</flt> <flt>1.1391757e-04</flt>
<flt>-1.1218946e-03</flt> <flt>1.2554609e-03</flt> <flt>-8.6477323e-05</flt>
<flt>-2.4421428e-04</flt> <flt>1.1792926e-03</flt> <flt>-2.3191243e-05</flt>
<flt>-2.4144551e-04</flt> <flt>-6.0431279e-04</flt> <flt>-4.7395158e-05</flt>
<flt>-2.3888051e-04</flt> <flt>6.4556469e-04</flt> <flt>-2.3733362e-05</flt>
<flt>5.9608259e-04</flt> <flt>-7.8795821e-05</flt> <flt>-1.7985393e-05</flt>
<flt>9.1258204e-04</flt> <flt>3.0818412e-04</flt> <flt>-2.1338072e-04</flt>
<flt>1.4164329e-01</flt> <flt>2.7942439e-02</flt> <flt>3.5206301e-02</flt>
<flt>4.2938781e-02</flt> <flt>-4.3734151e-03</flt> <flt>7.9992527e-03</flt>
<flt>3.5379852e-02</flt> <flt>-7.7346624e-03</flt> <flt>3.6507416e-03</flt>
<flt>1.5072445e-02</flt> <flt>-3.1943094e-03</flt> <flt>-3.4548540e-03</flt>
<flt>-2.2717645e-02</flt> <flt>2.9900195e-03</flt> <flt>-4.1860921e-03</flt>
<flt>-2.0294202e-02</flt> <flt>1.4170032e-03</flt> <flt>3.2709579e-04</flt>
<flt>-2.1123289e-02</flt> <flt>-1.1909654e-03</flt> <flt>1.2530249e-03</flt>
<flt>-2.3184130e-02</flt> <flt>-3.4923993e-03</flt> <flt>8.5451419e-04</flt>
<flt>-2.7531481e-02</flt> <flt>-5.1132692e-03</flt> <flt>-4.9868484e-03</flt>
<flt>-1.7932600e-02</flt> <flt>-2.2077549e-03</flt> <flt>-4.8359606e-03</flt>
<flt>-1.8076213e-02</flt> <flt>-1.0324537e-03</flt> <flt>-4.5802824e-03</flt>
<flt>-1.8229770e-02</flt> <flt>-6.2412674e-04</flt> <flt>-2.9204698e-03</flt>
<flt>-1.7888775e-02</flt> <flt>-3.2533343e-03</flt> <flt>-3.0633417e-03</flt>
<flt>-5.5707309e-02</flt> <flt>2.0605762e-03</flt> <flt>-3.9902654e-03</flt>
<flt>-1.8111817e-02</flt> <flt>-7.6832319e-04</flt> <flt>-2.1411806e-03</flt>
<flt>-1.8146188e-02</flt> <flt>-2.2800161e-03</flt> <flt>-2.2128815e-03</flt>
<flt>-1.8244835e-02</flt> <flt>-2.6694184e-03</flt> <flt>-3.8297108e-03</flt>
<flt>-6.0469845e-03</flt> <flt>-6.8132074e-04</flt> <flt>-2.3464453e-03</flt>
<flt>1.9573548e-02</flt> <flt>-3.9605053e-03</flt> <flt>-3.8917981e-03</flt>
<flt>2.7560093e-02</flt> <flt>-2.9856988e-02</flt> <flt>8.4789811e-03</flt>
<flt>8.2328338e-03</flt> <flt>6.0591464e-03</flt> <flt>1.9315080e-05</flt>
<flt>2.2770068e-03</flt> <flt>5.8603794e-03</flt> <flt>-1.3051426e-03</flt>
<flt>1.7493862e-03</flt> <flt>2.8242836e-03</flt> <flt>-1.1373585e-03</flt>
<flt>-1.1859178e-03</flt> <flt>-1.2358098e-03</flt> <flt>-5.3558343e-04</flt>
<flt>-4.3234445e-04</flt> <flt>-1.4244439e-03</flt> <flt>-3.3470450e-04</flt>
<flt>-1.0961100e-03</flt> <flt>-3.6876535e-03</flt> <flt>1.2159556e-04</flt>
<flt>-7.6816903e-04</flt> <flt>-5.9473250e-03</flt> <flt>2.9604693e-05</flt>
<flt>-3.8054688e-04</flt> <flt>-8.1914490e-03</flt> <flt>-3.1404904e-04</flt>
<flt>-9.0631305e-04</flt> <flt>-2.7697899e-03</flt> <flt>-1.0338526e-03</flt>
<flt>-7.4073895e-04</flt> <flt>-1.7237857e-03</flt> <flt>-1.0984217e-03</flt>
<flt>-6.8414722e-04</flt> <flt>-1.3867268e-03</flt> <flt>-1.0999148e-03</flt>
<flt>-7.5361856e-04</flt> <flt>-3.7070885e-03</flt> <flt>-8.2672340e-04</flt>
<flt>-7.3486316e-04</flt> <flt>-1.3351669e-03</flt> <flt>-1.5674097e-03</flt>
<flt>-2.9084066e-04</flt> <flt>-1.6048920e-03</flt> <flt>-8.1677857e-04</flt>
<flt>-7.6056048e-04</flt> <flt>-3.2582468e-03</flt> <flt>-6.7831949e-04</flt>
<flt>-6.9054898e-04</flt> <flt>-3.7252472e-03</flt> <flt>-6.7638727e-04</flt>
<flt>-6.7639278e-04</flt> <flt>-5.7533063e-03</flt> <flt>5.6144237e-04</flt>
<flt>-4.4298495e-04</flt> <flt>-5.8452460e-04</flt> <flt>1.6125874e-04</flt>
<flt>-9.7512485e-04</flt> <flt>1.3432018e-02</flt> <flt>3.4864256e-03</flt>
<flt>1.1770124e-02</flt> <flt>4.5550156e-03</flt> <flt>-9.7296199e-04</flt>
<flt>1.9609046e-03</flt> <flt>2.6420563e-03</flt> <flt>-1.5338190e-03</flt>
<flt>9.5547800e-04</flt> <flt>1.4754417e-04</flt> <flt>-1.0941968e-03</flt>
<flt>-3.6967669e-04</flt> <flt>-5.8114336e-03</flt> <flt>-1.3814048e-05</flt>
<flt>-3.0830504e-04</flt> <flt>-1.2402868e-03</flt> <flt>-8.0457154e-04</flt>
<flt>-6.8638745e-04</flt> <flt>-7.4659804e-04</flt> <flt>-4.2859903e-04</flt>
<flt>-8.8988229e-04</flt> <flt>-1.9605341e-03</flt> <flt>-1.6826521e-04</flt>
<flt>-5.7696374e-04</flt> <flt>-7.5525960e-03</flt> <flt>-7.3789953e-04</flt>
<flt>-4.7113708e-04</flt> <flt>-4.2584355e-03</flt> <flt>-5.6501972e-04</flt>
<flt>-1.5934751e-03</flt> <flt>-4.0703318e-03</flt> <flt>-4.8790652e-04</flt>
<flt>-1.5625053e-03</flt> <flt>-2.5871324e-03</flt> <flt>-5.7544885e-04</flt>
<flt>-1.4363095e-03</flt> <flt>-2.5745486e-03</flt> <flt>-6.0622875e-04</flt>
<flt>-1.3113495e-03</flt> <flt>-7.3799903e-03</flt> <flt>-3.6875473e-04</flt>
<flt>-1.6939785e-03</flt> <flt>-1.8230395e-03</flt> <flt>-5.4321875e-04</flt>
<flt>-1.1398351e-03</flt> <flt>-1.8799986e-03</flt> <flt>-4.3408646e-04</flt>
<flt>-1.1353704e-03</flt> <flt>-3.7113574e-03</flt> <flt>-4.4716636e-04</flt>
<flt>-1.0844845e-03</flt> <flt>-5.6882589e-03</flt> <flt>-2.8693915e-05</flt>
<flt>2.3998660e-05</flt> <flt>8.9488836e-05</flt> <flt>-9.4175823e-04</flt>
<flt>-3.4117365e-04</flt> <flt>8.2101316e-03</flt> <flt>-8.6285202e-03</flt>
<flt>1.3991251e-01</flt> <flt>-5.4069683e-03</flt> <flt>4.7385689e-02</flt>
<flt>4.2514542e-02</flt> <flt>-7.0888415e-03</flt> <flt>5.7032446e-03</flt>
<flt>2.5504185e-02</flt> <flt>-4.6374906e-03</flt> <flt>-5.1338042e-03</flt>
<flt>-2.5402010e-02</flt> <flt>4.8459928e-03</flt> <flt>-4.7191983e-03</flt>
<flt>-2.0110313e-02</flt> <flt>2.7005689e-03</flt> <flt>-1.5949245e-04</flt>
<flt>-1.9190449e-02</flt> <flt>1.1706609e-04</flt> <flt>4.0066436e-04</flt>
<flt>-2.0519025e-02</flt> <flt>-1.8892580e-03</flt> <flt>-3.8371555e-05</flt>
<flt>-2.6774511e-02</flt> <flt>-3.5935696e-03</flt> <flt>-5.2934665e-03</flt>
<flt>-1.8547980e-02</flt> <flt>-3.2689254e-04</flt> <flt>-5.4280669e-03</flt>
<flt>-1.8530438e-02</flt> <flt>8.3856303e-04</flt> <flt>-5.1641080e-03</flt>
<flt>-1.8654911e-02</flt> <flt>1.2469861e-03</flt> <flt>-3.5149347e-03</flt>
<flt>-1.8718142e-02</flt> <flt>-1.3498231e-03</flt> <flt>-3.6571933e-03</flt>
<flt>-5.5837383e-02</flt> <flt>4.3686303e-03</flt> <flt>-4.1195810e-03</flt>
<flt>-1.8604861e-02</flt> <flt>8.8845404e-04</flt> <flt>-2.6287155e-03</flt>
<flt>-1.8727740e-02</flt> <flt>-6.2266814e-04</flt> <flt>-2.6980793e-03</flt>
<flt>-1.8904375e-02</flt> <flt>-1.0165897e-03</flt> <flt>-4.3230329e-03</flt>
<flt>-6.3136611e-03</flt> <flt>-1.0677836e-04</flt> <flt>-2.4748345e-03</flt>
<flt>1.8722895e-02</flt> <flt>-1.1700738e-03</flt> <flt>-4.8512181e-03</flt>
<flt>1.7548202e-03</flt> <flt>-1.2217773e-03</flt> <flt>1.9344867e-03</flt>
<flt>-1.8175455e-03</flt> <flt>-2.2625719e-04</flt> <flt>9.1314391e-04</flt>
<flt>3.0500092e-04</flt> <flt>2.7292481e-03</flt> <flt>-1.2958639e-04</flt>
<flt>-5.8731018e-05</flt> <flt>4.0787201e-03</flt> <flt>-4.0539656e-04</flt>
<flt>3.8299830e-04</flt> <flt>2.7990758e-03</flt> <flt>2.3624506e-06</flt>
<flt>-2.6016055e-04</flt> <flt>6.1515937e-04</flt> <flt>4.0378993e-04</flt>
<flt>6.4700234e-05</flt> <flt>-1.0043942e-03</flt> <flt>3.2895200e-04</flt>
<flt>3.3913549e-04</flt> <flt>-1.5968373e-03</flt> <flt>2.0283187e-04</flt>
<flt>2.1159836e-05</flt> <flt>2.0397606e-04</flt> <flt>-5.1290840e-04</flt>
<flt>2.1199616e-04</flt> <flt>1.3037965e-03</flt> <flt>-6.0249085e-04</flt>
<flt>2.6645922e-04</flt> <flt>1.6866171e-03</flt> <flt>-6.1598889e-04</flt>
<flt>1.6283554e-04</flt> <flt>-7.5733833e-04</flt> <flt>-2.8523510e-04</flt>
<flt>1.8711932e-04</flt> <flt>4.8975933e-03</flt> <flt>-1.1472479e-03</flt>
<flt>2.6519146e-04</flt> <flt>1.4209372e-03</flt> <flt>-4.0571619e-04</flt>
<flt>1.0859593e-04</flt> <flt>-2.4921719e-04</flt> <flt>-3.1185901e-04</flt>
<flt>1.7690479e-04</flt> <flt>-6.6952241e-04</flt> <flt>-3.2066499e-04</flt>
<flt>1.4419693e-04</flt> <flt>4.3748012e-04</flt> <flt>5.5264422e-04</flt>
<flt>1.1300733e-04</flt> <flt>-7.1457235e-04</flt> <flt>1.0076270e-03</flt>
<flt>2.4040411e-04</flt> <flt>6.2130847e-03</flt> <flt>1.1094478e-02</flt>
<flt>2.0227184e-02</flt> <flt>7.7929154e-03</flt> <flt>-2.1144466e-03</flt>
<flt>2.3248115e-03</flt> <flt>4.3920815e-03</flt> <flt>-2.0661901e-03</flt>
<flt>-1.4658352e-03</flt> <flt>-8.9215060e-03</flt> <flt>7.0489213e-04</flt>
<flt>-8.2882890e-04</flt> <flt>-2.7772421e-03</flt> <flt>-3.9771463e-04</flt>
<flt>-1.1882100e-03</flt> <flt>-1.5770035e-03</flt> <flt>3.5414575e-06</flt>
<flt>-1.5430769e-03</flt> <flt>-2.7091821e-03</flt> <flt>3.7844010e-04</flt>
<flt>-1.2084959e-03</flt> <flt>-9.6683713e-03</flt> <flt>-3.0247642e-04</flt>
<flt>-9.3624950e-04</flt> <flt>-5.6144963e-03</flt> <flt>4.4875412e-06</flt>
<flt>-2.1861243e-03</flt> <flt>-5.3827776e-03</flt> <flt>8.7012922e-05</flt>
<flt>-2.1511254e-03</flt> <flt>-3.9054408e-03</flt> <flt>2.6338590e-06</flt>
<flt>-2.0164865e-03</flt> <flt>-4.0063746e-03</flt> <flt>-4.2960789e-05</flt>
<flt>-1.8933597e-03</flt> <flt>-9.7574386e-03</flt> <flt>3.5550756e-04</flt>
<flt>-1.9524971e-03</flt> <flt>-3.1507320e-03</flt> <flt>-2.6362068e-05</flt>
<flt>-1.6595176e-03</flt> <flt>-3.2353560e-03</flt> <flt>9.9677977e-05</flt>
<flt>-1.6535460e-03</flt> <flt>-5.1150436e-03</flt> <flt>8.9169158e-05</flt>
<flt>-1.5881062e-03</flt> <flt>-8.1125828e-03</flt> <flt>2.0229567e-04</flt>
<flt>-2.3451988e-04</flt> <flt>-2.0093615e-04</flt> <flt>-1.3480512e-04</flt>
<flt>-1.1795005e-03</flt> <flt>5.0786441e-05</flt> <flt>-9.4826838e-04</flt>
<flt>1.4481685e-01</flt> <flt>-2.7645843e-02</flt> <flt>4.2115448e-02</flt>
<flt>3.5662380e-02</flt> <flt>-6.3222715e-03</flt> <flt>-5.4975026e-03</flt>
<flt>-2.6243296e-02</flt> <flt>6.0711343e-03</flt> <flt>-4.5143796e-03</flt>
<flt>-2.1622048e-02</flt> <flt>3.9657232e-03</flt> <flt>3.9882234e-04</flt>
<flt>-1.9833532e-02</flt> <flt>1.1221347e-03</flt> <flt>8.5377627e-04</flt>
<flt>-2.0127359e-02</flt> <flt>-8.9790741e-04</flt> <flt>2.1482815e-04</flt>
<flt>-2.4597988e-02</flt> <flt>-2.3781414e-03</flt> <flt>-4.8750562e-03</flt>
<flt>-1.8399360e-02</flt> <flt>1.0359685e-03</flt> <flt>-5.0562434e-03</flt>
<flt>-1.8254702e-02</flt> <flt>2.1960096e-03</flt> <flt>-4.7851407e-03</flt>
<flt>-1.8317549e-02</flt> <flt>2.6017162e-03</flt> <flt>-3.1407921e-03</flt>
<flt>-1.8685633e-02</flt> <flt>2.7178080e-05</flt> <flt>-3.2793139e-03</flt>
<flt>-5.5385123e-02</flt> <flt>6.0276229e-03</flt> <flt>-3.9936753e-03</flt>
<flt>-1.8378828e-02</flt> <flt>2.0872420e-03</flt> <flt>-2.3075357e-03</flt>
<flt>-1.8562331e-02</flt> <flt>5.7439441e-04</flt> <flt>-2.3753346e-03</flt>
<flt>-1.8724278e-02</flt> <flt>1.7847255e-04</flt> <flt>-4.0056617e-03</flt>
<flt>-5.9658563e-03</flt> <flt>2.6557257e-04</flt> <flt>-2.3483423e-03</flt>
<flt>1.8824547e-02</flt> <flt>8.8407752e-04</flt> <flt>-4.2784536e-03</flt>
<flt>-1.7710947e-02</flt> <flt>1.9874772e-02</flt> <flt>7.5776430e-03</flt>
<flt>-8.9778833e-03</flt> <flt>-1.2887223e-03</flt> <flt>1.1393550e-03</flt>
<flt>1.0238205e-03</flt> <flt>8.1659648e-03</flt> <flt>-9.1149286e-04</flt>
<flt>9.5227411e-04</flt> <flt>5.8480977e-03</flt> <flt>-2.8138919e-04</flt>
<flt>2.3100965e-04</flt> <flt>3.2090716e-03</flt> <flt>1.4179939e-04</flt>
<flt>6.4179103e-04</flt> <flt>1.6316912e-03</flt> <flt>3.0350876e-05</flt>
<flt>8.9748067e-04</flt> <flt>2.0111067e-03</flt> <flt>5.8672668e-06</flt>
<flt>5.7323279e-04</flt> <flt>2.1897945e-03</flt> <flt>-7.9291202e-04</flt>
<flt>8.4036857e-04</flt> <flt>3.2704793e-03</flt> <flt>-8.9577300e-04</flt>
<flt>8.9060125e-04</flt> <flt>3.6647287e-03</flt> <flt>-9.1537481e-04</flt>
<flt>7.6787547e-04</flt> <flt>1.2729120e-03</flt> <flt>-5.5306582e-04</flt>
<flt>7.9480225e-04</flt> <flt>8.8302784e-03</flt> <flt>-1.5842444e-03</flt>
<flt>6.1616684e-04</flt> <flt>3.4041538e-03</flt> <flt>-6.7915188e-04</flt>
<flt>6.7730385e-04</flt> <flt>1.7497367e-03</flt> <flt>-6.1367942e-04</flt>
<flt>7.4384501e-04</flt> <flt>1.3687142e-03</flt> <flt>-6.2848804e-04</flt>
<flt>6.8330162e-04</flt> <flt>4.3943172e-03</flt> <flt>3.7485862e-04</flt>
<flt>4.6396688e-04</flt> <flt>-6.7463642e-04</flt> <flt>6.4024084e-04</flt>
<flt>1.0541729e-03</flt> <flt>1.0451735e-02</flt> <flt>7.3685159e-03</flt>
<flt>1.5753705e-02</flt> <flt>7.3919975e-03</flt> <flt>-2.3724698e-03</flt>
<flt>-1.2669108e-03</flt> <flt>-7.9688322e-03</flt> <flt>1.0754215e-03</flt>
<flt>-5.5731522e-04</flt> <flt>-2.4393060e-03</flt> <flt>5.9467119e-05</flt>
<flt>-7.8756864e-04</flt> <flt>-9.9643677e-04</flt> <flt>3.5439105e-04</flt>
<flt>-1.1628812e-03</flt> <flt>-1.6569210e-03</flt> <flt>7.1346378e-04</flt>
<flt>-9.2221901e-04</flt> <flt>-7.5294940e-03</flt> <flt>1.6344053e-04</flt>
<flt>-5.7530250e-04</flt> <flt>-4.9039301e-03</flt> <flt>4.9985867e-04</flt>
<flt>-1.8223897e-03</flt> <flt>-4.6249348e-03</flt> <flt>5.7567463e-04</flt>
<flt>-1.7858043e-03</flt> <flt>-3.1178790e-03</flt> <flt>4.8725657e-04</flt>
<flt>-1.6595997e-03</flt> <flt>-3.3299983e-03</flt> <flt>4.5764736e-04</flt>
<flt>-1.5340177e-03</flt> <flt>-8.2702534e-03</flt> <flt>8.9112435e-04</flt>
<flt>-1.7842290e-03</flt> <flt>-2.4087499e-03</flt> <flt>3.9915073e-04</flt>
<flt>-1.3370306e-03</flt> <flt>-2.5130482e-03</flt> <flt>5.1505196e-04</flt>
<flt>-1.3310199e-03</flt> <flt>-4.3733459e-03</flt> <flt>5.0193040e-04</flt>
<flt>-1.2769167e-03</flt> <flt>-6.6668866e-03</flt> <flt>3.0132201e-04</flt>
<flt>-6.6251784e-05</flt> <flt>-1.5606024e-04</flt> <flt>6.2301537e-04</flt>
<flt>-6.6967621e-04</flt> <flt>-7.1709637e-03</flt> <flt>6.2025785e-03</flt>
<flt>1.8796798e-01</flt> <flt>-5.5247664e-02</flt> <flt>-1.3807558e-02</flt>
<flt>-2.3325453e-02</flt> <flt>7.1918267e-03</flt> <flt>-2.1522361e-03</flt>
<flt>-2.8975665e-02</flt> <flt>6.7226493e-03</flt> <flt>4.1999540e-03</flt>
<flt>-2.7595865e-02</flt> <flt>2.6636266e-03</flt> <flt>5.0794152e-03</flt>
<flt>-2.4905800e-02</flt> <flt>-1.2414366e-04</flt> <flt>3.6236218e-03</flt>
<flt>-1.6353937e-02</flt> <flt>-3.4351927e-04</flt> <flt>-2.0867300e-03</flt>
<flt>-1.7028548e-02</flt> <flt>2.8393194e-03</flt> <flt>-1.7712202e-03</flt>
<flt>-1.6699143e-02</flt> <flt>3.9903232e-03</flt> <flt>-1.4897439e-03</flt>
<flt>-1.6546421e-02</flt> <flt>4.3798190e-03</flt> <flt>1.4669785e-04</flt>
<flt>-1.7312687e-02</flt> <flt>1.8467783e-03</flt> <flt>2.5049294e-05</flt>
<flt>-5.2660696e-02</flt> <flt>8.0636674e-03</flt> <flt>-3.0490798e-03</flt>
<flt>-1.6946810e-02</flt> <flt>3.6812319e-03</flt> <flt>4.7244576e-04</flt>
<flt>-1.7186774e-02</flt> <flt>2.1429949e-03</flt> <flt>4.0518192e-04</flt>
<flt>-1.7078523e-02</flt> <flt>1.7452394e-03</flt> <flt>-1.2462685e-03</flt>
<flt>-3.3806250e-03</flt> <flt>7.1420724e-04</flt> <flt>-1.4033629e-03</flt>
<flt>1.9413926e-02</flt> <flt>3.6296330e-03</flt> <flt>8.7004830e-04</flt>
<flt>-4.2779944e-02</flt> <flt>4.5591889e-02</flt> <flt>1.9453513e-02</flt>
<flt>4.5506855e-03</flt> <flt>9.8388026e-03</flt> <flt>-1.6028874e-03</flt>
<flt>5.2671919e-04</flt> <flt>1.0339654e-02</flt> <flt>-1.3852153e-03</flt>
<flt>-7.3304715e-04</flt> <flt>7.5529887e-03</flt> <flt>-5.3578609e-04</flt>
<flt>-4.1229716e-04</flt> <flt>4.9980631e-03</flt> <flt>-4.0902290e-04</flt>
<flt>1.0749190e-04</flt> <flt>1.5907065e-03</flt> <flt>-7.9443567e-04</flt>
<flt>-6.3176481e-06</flt> <flt>3.0186807e-03</flt> <flt>-1.5624401e-03</flt>
<flt>1.4051962e-04</flt> <flt>4.0269862e-03</flt> <flt>-1.6711030e-03</flt>
<flt>1.8462033e-04</flt> <flt>4.3565443e-03</flt> <flt>-1.6887983e-03</flt>
<flt>5.1900296e-05</flt> <flt>2.1269392e-03</flt> <flt>-1.3173018e-03</flt>
<flt>7.4881654e-05</flt> <flt>1.0485872e-02</flt> <flt>-2.5109833e-03</flt>
<flt>5.3017351e-04</flt> <flt>4.2128172e-03</flt> <flt>-1.3746007e-03</flt>
<flt>1.1019696e-04</flt> <flt>2.5860128e-03</flt> <flt>-1.3191777e-03</flt>
<flt>1.7545176e-04</flt> <flt>2.1383962e-03</flt> <flt>-1.3374885e-03</flt>
<flt>1.0356566e-04</flt> <flt>6.1132596e-03</flt> <flt>1.1590659e-04</flt>
<flt>3.7796991e-04</flt> <flt>-8.6193399e-04</flt> <flt>-4.8952368e-04</flt>
<flt>-1.5770866e-04</flt> <flt>2.1486502e-02</flt> <flt>-3.0548435e-03</flt>
<flt>2.8352787e-03</flt> <flt>1.4662144e-03</flt> <flt>-1.1260272e-04</flt>
<flt>6.2351149e-04</flt> <flt>5.3233468e-03</flt> <flt>-7.3233505e-04</flt>
<flt>1.1781160e-04</flt> <flt>5.7983893e-03</flt> <flt>-3.0687414e-04</flt>
<flt>-9.8735051e-05</flt> <flt>5.0870275e-03</flt> <flt>2.9189887e-05</flt>
<flt>1.4707906e-04</flt> <flt>6.0383059e-04</flt> <flt>-3.6302561e-04</flt>
<flt>5.4922928e-04</flt> <flt>-2.7441195e-04</flt> <flt>-1.8952897e-04</flt>
<flt>-5.6243216e-04</flt> <flt>-4.4330261e-05</flt> <flt>-1.4532702e-04</flt>
<flt>-5.3616232e-04</flt> <flt>1.4778085e-03</flt> <flt>-2.4722903e-04</flt>
<flt>-4.5557243e-04</flt> <flt>1.3941120e-03</flt> <flt>-2.0234048e-04</flt>
<flt>-3.2472797e-04</flt> <flt>9.4207922e-04</flt> <flt>-1.6582991e-04</flt>
<flt>-1.0127454e-03</flt> <flt>2.2169893e-03</flt> <flt>-2.7474136e-04</flt>
<flt>-1.8175894e-04</flt> <flt>2.1492918e-03</flt> <flt>-2.2490537e-04</flt>
<flt>-1.7987768e-04</flt> <flt>3.6143944e-04</flt> <flt>-2.5247267e-04</flt>
<flt>-1.9125579e-04</flt> <flt>2.6051651e-03</flt> <flt>-1.2720636e-04</flt>
<flt>7.0523185e-04</flt> <flt>-1.3059210e-04</flt> <flt>-2.8767950e-04</flt>
<flt>8.9466101e-04</flt> <flt>3.2239836e-03</flt> <flt>-2.7842366e-03</flt>
<flt>4.0607051e-01</flt> <flt>-7.9242561e-02</flt> <flt>2.2533287e-02</flt>
<flt>-1.0801843e-02</flt> <flt>5.9134418e-03</flt> <flt>1.6574694e-03</flt>
<flt>-1.7128562e-02</flt> <flt>4.2959509e-03</flt> <flt>3.3848830e-03</flt>
<flt>-2.1192847e-02</flt> <flt>1.9574748e-03</flt> <flt>3.3366871e-03</flt>
<flt>-2.2840097e-02</flt> <flt>6.3111561e-04</flt> <flt>-2.4782364e-03</flt>
<flt>-2.4913668e-02</flt> <flt>4.3477261e-03</flt> <flt>-1.7398796e-03</flt>
<flt>-2.4740130e-02</flt> <flt>5.3704138e-03</flt> <flt>-1.4993254e-03</flt>
<flt>-2.4673732e-02</flt> <flt>5.7054276e-03</flt> <flt>-4.7894419e-05</flt>
<flt>-2.5066882e-02</flt> <flt>3.3976740e-03</flt> <flt>-1.6253081e-04</flt>
<flt>-4.2919669e-02</flt> <flt>1.0405746e-02</flt> <flt>-2.4670865e-03</flt>
<flt>-2.4628258e-02</flt> <flt>5.0784610e-03</flt> <flt>6.2278385e-04</flt>
<flt>-2.5116496e-02</flt> <flt>3.3093754e-03</flt> <flt>5.5502351e-04</flt>
<flt>-2.5126050e-02</flt> <flt>2.8492172e-03</flt> <flt>-1.3633775e-03</flt>
<flt>6.3922996e-03</flt> <flt>4.1387804e-03</flt> <flt>-8.2370660e-04</flt>
<flt>-6.2521349e-03</flt> <flt>2.8284633e-03</flt> <flt>1.3183082e-04</flt>
<flt>-3.2112653e-02</flt> <flt>3.7562998e-02</flt> <flt>1.9195084e-02</flt>
<flt>-4.5164192e-03</flt> <flt>5.3966404e-03</flt> <flt>-6.1712038e-04</flt>
<flt>-1.1343558e-04</flt> <flt>3.9395789e-03</flt> <flt>-2.9626095e-04</flt>
<flt>8.2491299e-05</flt> <flt>2.7017866e-03</flt> <flt>-3.1130582e-04</flt>
<flt>3.0148727e-04</flt> <flt>1.8650983e-03</flt> <flt>-4.3361313e-04</flt>
<flt>1.2717209e-04</flt> <flt>3.8069233e-03</flt> <flt>-1.2115473e-03</flt>
<flt>2.2923667e-04</flt> <flt>4.8702157e-03</flt> <flt>-1.2940858e-03</flt>
<flt>2.8168204e-04</flt> <flt>5.2283435e-03</flt> <flt>-1.3423239e-03</flt>
<flt>1.8596264e-04</flt> <flt>2.8783387e-03</flt> <flt>-1.2038402e-03</flt>
<flt>2.0819235e-04</flt> <flt>7.6524343e-03</flt> <flt>-3.4593623e-03</flt>
<flt>4.1995766e-04</flt> <flt>4.9689091e-03</flt> <flt>-1.4157866e-03</flt>
<flt>1.4762266e-04</flt> <flt>3.3448441e-03</flt> <flt>-1.3096907e-03</flt>
<flt>2.1494342e-04</flt> <flt>2.9197207e-03</flt> <flt>-1.3052715e-03</flt>
<flt>2.0256179e-04</flt> <flt>3.0047846e-03</flt> <flt>-4.1233513e-04</flt>
<flt>2.5738280e-04</flt> <flt>3.7266812e-03</flt> <flt>-1.2060042e-04</flt>
<flt>1.6394184e-04</flt> <flt>-3.6874714e-03</flt> <flt>-1.5039656e-02</flt>
<flt>4.2209290e-03</flt> <flt>3.1649892e-03</flt> <flt>-3.1060205e-04</flt>
<flt>-7.7411648e-05</flt> <flt>3.6195736e-03</flt> <flt>1.5234785e-04</flt>
<flt>-3.0176547e-04</flt> <flt>2.7089211e-03</flt> <flt>5.0136734e-04</flt>
<flt>-1.6023645e-05</flt> <flt>-2.3722908e-03</flt> <flt>4.0335640e-05</flt>
<flt>3.5818339e-04</flt> <flt>-2.4034430e-03</flt> <flt>3.0697766e-04</flt>
<flt>-7.7002337e-04</flt> <flt>-2.1496458e-03</flt> <flt>3.5476229e-04</flt>
<flt>-7.4147501e-04</flt> <flt>-6.2738666e-04</flt> <flt>2.5434144e-04</flt>
<flt>-6.5533362e-04</flt> <flt>-7.7094421e-04</flt> <flt>2.8906235e-04</flt>
<flt>-5.2527000e-04</flt> <flt>-1.7978824e-03</flt> <flt>5.4863727e-04</flt>
<flt>-1.0923005e-03</flt> <flt>1.0847493e-04</flt> <flt>1.9533949e-04</flt>
<flt>-3.6172154e-04</flt> <flt>7.6447415e-06</flt> <flt>2.5532543e-04</flt>
<flt>-3.5824996e-04</flt> <flt>-1.8048521e-03</flt> <flt>2.2921067e-04</flt>
<flt>-3.6190311e-04</flt> <flt>-1.6476493e-04</flt> <flt>2.7190249e-04</flt>
<flt>6.2567675e-04</flt> <flt>-1.6153244e-03</flt> <flt>2.4293307e-04</flt>
<flt>5.9752501e-04</flt> <flt>-1.9924361e-03</flt> <flt>2.4516988e-03</flt>
<flt>3.8878113e-01</flt> <flt>-5.6959074e-02</flt> <flt>-5.5582077e-02</flt>
<flt>-1.0307101e-02</flt> <flt>2.8222442e-03</flt> <flt>6.6166880e-03</flt>
<flt>-1.3928312e-02</flt> <flt>1.1709503e-03</flt> <flt>6.7223194e-03</flt>
<flt>-2.1965987e-02</flt> <flt>-6.0563714e-04</flt> <flt>2.0504071e-03</flt>
<flt>-2.5070503e-02</flt> <flt>3.0581200e-03</flt> <flt>2.2213120e-03</flt>
<flt>-2.4950844e-02</flt> <flt>4.0707568e-03</flt> <flt>2.4564471e-03</flt>
<flt>-2.4984651e-02</flt> <flt>4.4122042e-03</flt> <flt>3.8917565e-03</flt>
<flt>-2.5280871e-02</flt> <flt>2.1324356e-03</flt> <flt>3.7702060e-03</flt>
<flt>-4.2069099e-02</flt> <flt>8.3101801e-03</flt> <flt>2.7838341e-03</flt>
<flt>-2.4811743e-02</flt> <flt>3.9125363e-03</flt> <flt>4.8666576e-03</flt>
<flt>-2.5177115e-02</flt> <flt>2.1322675e-03</flt> <flt>4.7933666e-03</flt>
<flt>-2.5309364e-02</flt> <flt>1.6676146e-03</flt> <flt>2.8671142e-03</flt>
<flt>7.3139253e-03</flt> <flt>2.6943794e-03</flt> <flt>4.4275162e-03</flt>
<flt>-7.6565789e-03</flt> <flt>1.9522329e-03</flt> <flt>3.0375943e-03</flt>
<flt>-2.0405644e-02</flt> <flt>2.4406150e-02</flt> <flt>1.1672259e-02</flt>
<flt>8.6732229e-03</flt> <flt>1.8360267e-03</flt> <flt>1.6772639e-04</flt>
<flt>-4.6173195e-04</flt> <flt>3.0550916e-04</flt> <flt>2.2784055e-05</flt>
<flt>-2.3338655e-04</flt> <flt>3.9689085e-04</flt> <flt>-5.0843692e-05</flt>
<flt>-6.5727449e-04</flt> <flt>2.8073989e-03</flt> <flt>-7.8570393e-04</flt>
<flt>-4.3400907e-04</flt> <flt>3.8842398e-03</flt> <flt>-8.6741237e-04</flt>
<flt>-3.8060313e-04</flt> <flt>4.2607139e-03</flt> <flt>-9.1704510e-04</flt>
<flt>-4.7470388e-04</flt> <flt>1.8838617e-03</flt> <flt>-7.8130613e-04</flt>
<flt>-4.5119368e-04</flt> <flt>6.5869900e-03</flt> <flt>-2.7698997e-03</flt>
<flt>-4.5840019e-04</flt> <flt>3.9841616e-03</flt> <flt>-1.0143441e-03</flt>
<flt>-5.6288684e-04</flt> <flt>2.3208597e-03</flt> <flt>-9.0720043e-04</flt>
<flt>-4.9398088e-04</flt> <flt>1.9113447e-03</flt> <flt>-9.0267755e-04</flt>
<flt>-5.0740923e-04</flt> <flt>1.9200853e-03</flt> <flt>7.2696122e-05</flt>
<flt>-6.2096938e-04</flt> <flt>2.8458088e-03</flt> <flt>1.8488833e-04</flt>
<flt>-3.2471132e-04</flt> <flt>-7.0514671e-03</flt> <flt>-1.1002485e-02</flt>
<flt>1.1606034e-02</flt> <flt>6.8347143e-03</flt> <flt>-5.7610830e-04</flt>
<flt>-6.2527748e-04</flt> <flt>6.7574482e-03</flt> <flt>-2.4162878e-04</flt>
<flt>-4.9762800e-04</flt> <flt>2.9399035e-03</flt> <flt>-5.4630686e-04</flt>
<flt>-1.2519616e-05</flt> <flt>1.8211012e-03</flt> <flt>-4.2351314e-04</flt>
<flt>-1.1848255e-03</flt> <flt>2.0618525e-03</flt> <flt>-3.7120087e-04</flt>
<flt>-1.1558914e-03</flt> <flt>3.5885169e-03</flt> <flt>-4.6998480e-04</flt>
<flt>-1.0636382e-03</flt> <flt>3.4784813e-03</flt> <flt>-4.4127084e-04</flt>
<flt>-9.3331912e-04</flt> <flt>1.9061047e-03</flt> <flt>-5.7038783e-04</flt>
<flt>-1.6504834e-03</flt> <flt>4.2948473e-03</flt> <flt>-5.1052848e-04</flt>
<flt>-8.0728777e-04</flt> <flt>4.2562849e-03</flt> <flt>-4.4608475e-04</flt>
<flt>-8.0590836e-04</flt> <flt>2.4770905e-03</flt> <flt>-4.6936779e-04</flt>
<flt>-7.9935060e-04</flt> <flt>3.5667721e-03</flt> <flt>-5.5721384e-04</flt>
<flt>6.7493812e-05</flt> <flt>3.1033975e-03</flt> <flt>-3.0858297e-04</flt>
<flt>3.0569445e-04</flt> <flt>2.8030163e-03</flt> <flt>-3.2341440e-03</flt>
<flt>3.8967862e-01</flt> <flt>-1.0435305e-02</flt> <flt>-6.9176347e-02</flt>
<flt>-9.8497318e-03</flt> <flt>-1.1748477e-03</flt> <flt>6.7984629e-03</flt>
<flt>-1.7198146e-02</flt> <flt>-2.6559643e-03</flt> <flt>3.2387774e-03</flt>
<flt>-2.5474124e-02</flt> <flt>3.8042267e-04</flt> <flt>2.9290930e-03</flt>
<flt>-2.5432520e-02</flt> <flt>1.3954631e-03</flt> <flt>3.1608848e-03</flt>
<flt>-2.5506215e-02</flt> <flt>1.7461852e-03</flt> <flt>4.5974323e-03</flt>
<flt>-2.5626935e-02</flt> <flt>-5.0789203e-04</flt> <flt>4.4738009e-03</flt>
<flt>-4.2671014e-02</flt> <flt>3.9693155e-03</flt> <flt>3.6972760e-03</flt>
<flt>-2.5348137e-02</flt> <flt>1.5284978e-03</flt> <flt>5.6228836e-03</flt>
<flt>-2.5429541e-02</flt> <flt>-2.5659384e-04</flt> <flt>5.5384199e-03</flt>
<flt>-2.5511956e-02</flt> <flt>-7.1823396e-04</flt> <flt>3.6281323e-03</flt>
<flt>6.8564746e-03</flt> <flt>-3.6302005e-04</flt> <flt>5.3416988e-03</flt>
<flt>-8.0770024e-03</flt> <flt>2.4362099e-04</flt> <flt>3.5773486e-03</flt>
<flt>3.1189113e-03</flt> <flt>-2.7287776e-03</flt> <flt>3.2253256e-03</flt>
<flt>1.8584289e-03</flt> <flt>-2.0039705e-03</flt> <flt>5.0832490e-04</flt>
<flt>1.7320193e-04</flt> <flt>-2.9165385e-03</flt> <flt>3.1644386e-04</flt>
<flt>-3.0895885e-04</flt> <flt>2.6133149e-04</flt> <flt>-3.1698062e-04</flt>
<flt>-6.5487188e-05</flt> <flt>1.3463160e-03</flt> <flt>-4.0180864e-04</flt>
<flt>-1.2405706e-05</flt> <flt>1.7177277e-03</flt> <flt>-4.5253743e-04</flt>
<flt>-1.1075302e-04</flt> <flt>-6.8079160e-04</flt> <flt>-3.1337036e-04</flt>
<flt>-8.7583600e-05</flt> <flt>4.3919008e-03</flt> <flt>-2.0497316e-03</flt>
<flt>3.5979973e-05</flt> <flt>1.4639123e-03</flt> <flt>-5.6361143e-04</flt>
<flt>-1.6729379e-04</flt> <flt>-2.4069138e-04</flt> <flt>-4.5935137e-04</flt>
<flt>-9.7002224e-05</flt> <flt>-6.7600849e-04</flt> <flt>-4.5674430e-04</flt>
<flt>-1.1724156e-04</flt> <flt>-2.9382377e-04</flt> <flt>6.0611109e-04</flt>
<flt>-1.2662454e-04</flt> <flt>-3.7399752e-05</flt> <flt>5.3278155e-04</flt>
<flt>-6.2510548e-05</flt> <flt>-1.0250018e-02</flt> <flt>-7.3260961e-03</flt>
<flt>1.6274660e-02</flt> <flt>6.6011444e-03</flt> <flt>8.4511304e-05</flt>
<flt>-6.2968453e-04</flt> <flt>2.9354602e-03</flt> <flt>-2.4527926e-04</flt>
<flt>-3.5082598e-04</flt> <flt>2.6314041e-03</flt> <flt>-2.7776292e-05</flt>
<flt>-1.4326677e-03</flt> <flt>2.8852283e-03</flt> <flt>2.4986076e-05</flt>
<flt>-1.4029570e-03</flt> <flt>4.4213071e-03</flt> <flt>-7.4801912e-05</flt>
<flt>-1.3096714e-03</flt> <flt>4.2827585e-03</flt> <flt>-4.9888379e-05</flt>
<flt>-1.1788409e-03</flt> <flt>2.6513225e-03</flt> <flt>1.0240585e-04</flt>
<flt>-1.9759104e-03</flt> <flt>5.1242523e-03</flt> <flt>-1.6243734e-04</flt>
<flt>-1.0725598e-03</flt> <flt>5.0411390e-03</flt> <flt>-9.6186663e-05</flt>
<flt>-1.0693582e-03</flt> <flt>3.2595140e-03</flt> <flt>-1.1963604e-04</flt>
<flt>-1.0640493e-03</flt> <flt>4.2917466e-03</flt> <flt>-9.7441363e-05</flt>
<flt>-2.5793318e-04</flt> <flt>4.0163632e-03</flt> <flt>-6.6150994e-05</flt>
<flt>1.2224164e-04</flt> <flt>-7.2062001e-04</flt> <flt>1.3310588e-03</flt>
<flt>3.9324503e-01</flt> <flt>2.6291017e-02</flt> <flt>-5.7262338e-02</flt>
<flt>-1.2252793e-02</flt> <flt>-4.1987507e-03</flt> <flt>2.9339042e-03</flt>
<flt>-2.5291343e-02</flt> <flt>-1.7257459e-03</flt> <flt>2.3531605e-03</flt>
<flt>-2.5304565e-02</flt> <flt>-7.0812533e-04</flt> <flt>2.5829548e-03</flt>
<flt>-2.5383012e-02</flt> <flt>-3.5192633e-04</flt> <flt>4.0217545e-03</flt>
<flt>-2.5372980e-02</flt> <flt>-2.5848282e-03</flt> <flt>3.8986903e-03</flt>
<flt>-4.2616105e-02</flt> <flt>5.4982420e-04</flt> <flt>2.9006689e-03</flt>
<flt>-2.5276694e-02</flt> <flt>-3.5201612e-04</flt> <flt>5.0019327e-03</flt>
<flt>-2.5132841e-02</flt> <flt>-2.1431307e-03</flt> <flt>4.9085835e-03</flt>
<flt>-2.5129274e-02</flt> <flt>-2.6018200e-03</flt> <flt>3.0102553e-03</flt>
<flt>7.0231543e-03</flt> <flt>-2.7931307e-03</flt> <flt>4.5456762e-03</flt>
<flt>-7.8868776e-03</flt> <flt>-1.0854953e-03</flt> <flt>3.1754466e-03</flt>
<flt>2.1294941e-02</flt> <flt>-2.3708324e-02</flt> <flt>4.9764971e-03</flt>
<flt>-4.2333967e-03</flt> <flt>-4.5520458e-03</flt> <flt>2.4269516e-04</flt>
<flt>8.5468639e-05</flt> <flt>-1.7622007e-03</flt> <flt>-4.2680114e-04</flt>
<flt>2.6579055e-04</flt> <flt>-6.8422120e-04</flt> <flt>-5.1360318e-04</flt>
<flt>3.1805073e-04</flt> <flt>-3.2192663e-04</flt> <flt>-5.6415518e-04</flt>
<flt>2.1666571e-04</flt> <flt>-2.7066687e-03</flt> <flt>-4.1982616e-04</flt>
<flt>2.3936072e-04</flt> <flt>2.6109282e-03</flt> <flt>-2.2822135e-03</flt>
<flt>4.7412410e-04</flt> <flt>-5.6406537e-04</flt> <flt>-6.4293025e-04</flt>
<flt>1.8757309e-04</flt> <flt>-2.2497090e-03</flt> <flt>-5.4196283e-04</flt>
<flt>2.5693371e-04</flt> <flt>-2.6927290e-03</flt> <flt>-5.4014858e-04</flt>
<flt>2.3424620e-04</flt> <flt>-2.0664016e-03</flt> <flt>4.6860347e-04</flt>
<flt>3.1149882e-04</flt> <flt>-2.3267062e-03</flt> <flt>4.9817849e-04</flt>
<flt>1.7828018e-04</flt> <flt>-8.7433350e-03</flt> <flt>-9.4927351e-03</flt>
<flt>1.2025418e-02</flt> <flt>1.4730514e-03</flt> <flt>9.5662311e-06</flt>
<flt>-1.6089777e-04</flt> <flt>1.9102706e-03</flt> <flt>3.1674468e-04</flt>
<flt>-1.2145200e-03</flt> <flt>2.1715970e-03</flt> <flt>3.6837055e-04</flt>
<flt>-1.1847151e-03</flt> <flt>3.7054035e-03</flt> <flt>2.6807783e-04</flt>
<flt>-1.0928556e-03</flt> <flt>3.5478635e-03</flt> <flt>2.9283488e-04</flt>
<flt>-9.6229299e-04</flt> <flt>2.0355061e-03</flt> <flt>6.6001008e-04</flt>
<flt>-1.6807610e-03</flt> <flt>4.4220444e-03</flt> <flt>1.5614336e-04</flt>
<flt>-8.3800837e-04</flt> <flt>4.3043618e-03</flt> <flt>2.2235812e-04</flt>
<flt>-8.3350689e-04</flt> <flt>2.5043966e-03</flt> <flt>1.9799317e-04</flt>
<flt>-8.3127183e-04</flt> <flt>3.6609610e-03</flt> <flt>3.0264124e-04</flt>
<flt>3.7216218e-05</flt> <flt>3.2028932e-03</flt> <flt>1.6636226e-04</flt>
<flt>2.7750487e-04</flt> <flt>-3.3262239e-03</flt> <flt>4.6023190e-03</flt>
<flt>4.1443304e-01</flt> <flt>4.5782878e-02</flt> <flt>3.0267891e-02</flt>
<flt>-2.5140662e-02</flt> <flt>-2.8181495e-03</flt> <flt>-2.0568550e-03</flt>
<flt>-2.5160852e-02</flt> <flt>-1.7869988e-03</flt> <flt>-1.8237421e-03</flt>
<flt>-2.5148645e-02</flt> <flt>-1.4308857e-03</flt> <flt>-3.6548344e-04</flt>
<flt>-2.5091791e-02</flt> <flt>-3.6714886e-03</flt> <flt>-4.8144725e-04</flt>
<flt>-4.3721312e-02</flt> <flt>-1.1877540e-03</flt> <flt>-2.9775358e-03</flt>
<flt>-2.5221627e-02</flt> <flt>-1.3207231e-03</flt> <flt>2.7360182e-04</flt>
<flt>-2.4952873e-02</flt> <flt>-3.1054987e-03</flt> <flt>1.7607735e-04</flt>
<flt>-2.4739898e-02</flt> <flt>-3.5561202e-03</flt> <flt>-1.6995928e-03</flt>
<flt>5.9680862e-03</flt> <flt>-4.0895859e-03</flt> <flt>-1.3322579e-03</flt>
<flt>-6.3799270e-03</flt> <flt>-1.7363655e-03</flt> <flt>-3.7239356e-05</flt>
<flt>2.9429913e-02</flt> <flt>-3.3764800e-02</flt> <flt>8.5674210e-03</flt>
<flt>3.5516910e-03</flt> <flt>-2.6745712e-03</flt> <flt>-6.3362852e-04</flt>
<flt>-1.1806753e-04</flt> <flt>-1.6012846e-03</flt> <flt>-7.1969424e-04</flt>
<flt>-6.5815591e-05</flt> <flt>-1.2322733e-03</flt> <flt>-7.7023655e-04</flt>
<flt>-1.6625276e-04</flt> <flt>-3.6034922e-03</flt> <flt>-6.2470151e-04</flt>
<flt>-1.4290816e-04</flt> <flt>1.6596173e-03</flt> <flt>-2.6443262e-03</flt>
<flt>-4.0791661e-05</flt> <flt>-1.4914288e-03</flt> <flt>-8.1975865e-04</flt>
<flt>-2.2449229e-04</flt> <flt>-3.1504874e-03</flt> <flt>-7.1964698e-04</flt>
<flt>-1.5617461e-04</flt> <flt>-3.5706738e-03</flt> <flt>-7.1716523e-04</flt>
<flt>-1.7712507e-04</flt> <flt>-3.0071024e-03</flt> <flt>2.1839898e-04</flt>
<flt>-2.0341775e-04</flt> <flt>-3.1998675e-03</flt> <flt>3.8762840e-04</flt>
<flt>-1.0034425e-04</flt> <flt>-6.8947368e-03</flt> <flt>-1.2009357e-02</flt>
<flt>5.2029095e-03</flt> <flt>-2.7884665e-03</flt> <flt>-1.5166746e-04</flt>
<flt>-8.1087631e-04</flt> <flt>-2.5473358e-03</flt> <flt>-1.0351394e-04</flt>
<flt>-7.8286445e-04</flt> <flt>-1.0281920e-03</flt> <flt>-2.0309766e-04</flt>
<flt>-6.9655237e-04</flt> <flt>-1.1421183e-03</flt> <flt>-1.6551920e-04</flt>
<flt>-5.6651602e-04</flt> <flt>-2.1932635e-03</flt> <flt>-2.1791768e-04</flt>
<flt>-1.1527951e-03</flt> <flt>-3.0067309e-04</flt> <flt>-2.1441399e-04</flt>
<flt>-4.0626617e-04</flt> <flt>-3.5148555e-04</flt> <flt>-1.5583918e-04</flt>
<flt>-4.0478225e-04</flt> <flt>-2.1484171e-03</flt> <flt>-1.8129152e-04</flt>
<flt>-4.0592581e-04</flt> <flt>-5.3814230e-04</flt> <flt>-2.6310687e-04</flt>
<flt>5.6518212e-04</flt> <flt>-2.0190414e-03</flt> <flt>-4.5101320e-05</flt>
<flt>5.7150328e-04</flt> <flt>1.8376163e-03</flt> <flt>-2.4947463e-03</flt>
<flt>4.6679565e-01</flt> <flt>-7.6212534e-03</flt> <flt>2.7518879e-02</flt>
<flt>-3.0986282e-02</flt> <flt>1.1251183e-03</flt> <flt>-2.3969664e-03</flt>
<flt>-3.0978944e-02</flt> <flt>1.4874144e-03</flt> <flt>-8.9854378e-04</flt>
<flt>-3.1109357e-02</flt> <flt>-8.4395777e-04</flt> <flt>-1.0193025e-03</flt>
<flt>-5.3540974e-02</flt> <flt>4.3204659e-03</flt> <flt>-3.0874152e-03</flt>
<flt>-3.0974113e-02</flt> <flt>1.4247470e-03</flt> <flt>-2.1347703e-04</flt>
<flt>-3.1085428e-02</flt> <flt>-2.9364528e-04</flt> <flt>-2.9348050e-04</flt>
<flt>-3.1033411e-02</flt> <flt>-7.3601347e-04</flt> <flt>-2.1302120e-03</flt>
<flt>-4.0284824e-03</flt> <flt>-3.3400348e-04</flt> <flt>-1.4424782e-03</flt>
<flt>-8.2124377e-03</flt> <flt>-1.5110926e-04</flt> <flt>-9.2086268e-04</flt>
<flt>-6.1692124e-04</flt> <flt>7.7702221e-06</flt> <flt>2.0335432e-02</flt>
<flt>-4.1460461e-04</flt> <flt>1.0277606e-03</flt> <flt>-5.5803117e-03</flt>
<flt>1.3427009e-04</flt> <flt>1.3663483e-03</flt> <flt>-5.4960954e-03</flt>
<flt>3.9745969e-05</flt> <flt>-7.9313424e-04</flt> <flt>-4.7464281e-03</flt>
<flt>6.3374736e-05</flt> <flt>4.3367785e-03</flt> <flt>1.8837938e-03</flt>
<flt>1.8716784e-04</flt> <flt>1.5353489e-03</flt> <flt>1.0182614e-03</flt>
<flt>-2.8738853e-06</flt> <flt>-3.2211066e-04</flt> <flt>1.1299713e-03</flt>
<flt>6.5693011e-05</flt> <flt>-7.9886077e-04</flt> <flt>1.0967067e-03</flt>
<flt>3.3297245e-05</flt> <flt>-6.7402934e-06</flt> <flt>-4.1145557e-04</flt>
<flt>5.1324509e-05</flt> <flt>-2.2222473e-04</flt> <flt>-4.1326052e-04</flt>
<flt>6.5642105e-05</flt> <flt>-9.2581548e-03</flt> <flt>-5.1599144e-04</flt>
<flt>2.5799034e-02</flt> <flt>-2.3904256e-03</flt> <flt>1.2507768e-04</flt>
<flt>-1.9151672e-03</flt> <flt>-8.6354577e-04</flt> <flt>2.4831193e-05</flt>
<flt>-1.8278639e-03</flt> <flt>-9.9513571e-04</flt> <flt>5.9838956e-05</flt>
<flt>-1.6973659e-03</flt> <flt>-2.1062646e-03</flt> <flt>1.8995956e-04</flt>
<flt>-2.3623349e-03</flt> <flt>-1.4075952e-04</flt> <flt>-1.0533246e-05</flt>
<flt>-1.5561681e-03</flt> <flt>-2.1948577e-04</flt> <flt>4.9328314e-05</flt>
<flt>-1.5535352e-03</flt> <flt>-2.0145642e-03</flt> <flt>2.3884045e-05</flt>
<flt>-1.5551753e-03</flt> <flt>-4.6406657e-04</flt> <flt>8.7792119e-06</flt>
<flt>-6.4435769e-04</flt> <flt>-1.7819478e-03</flt> <flt>8.9356414e-05</flt>
<flt>-4.9814437e-04</flt> <flt>-4.1184671e-04</flt> <flt>3.2688038e-04</flt>
<flt>4.6584029e-01</flt> <flt>-2.7067056e-02</flt> <flt>2.3095789e-02</flt>
<flt>-3.0917935e-02</flt> <flt>2.4523777e-03</flt> <flt>-6.4858701e-04</flt>
<flt>-3.1054701e-02</flt> <flt>1.4145826e-04</flt> <flt>-7.6920888e-04</flt>
<flt>-5.3471994e-02</flt> <flt>5.6310763e-03</flt> <flt>-2.8430812e-03</flt>
<flt>-3.0902020e-02</flt> <flt>2.5900574e-03</flt> <flt>3.5583429e-05</flt>
<flt>-3.1027285e-02</flt> <flt>8.7209586e-04</flt> <flt>-4.4138207e-05</flt>
<flt>-3.0978299e-02</flt> <flt>4.2839861e-04</flt> <flt>-1.8817552e-03</flt>
<flt>-3.9540441e-03</flt> <flt>7.4090544e-04</flt> <flt>-1.1972269e-03</flt>
<flt>-8.1493260e-03</flt> <flt>9.4344113e-04</flt> <flt>-6.6712796e-04</flt>
<flt>-1.6745069e-03</flt> <flt>1.6885301e-03</flt> <flt>2.1871970e-02</flt>
<flt>-1.3793761e-03</flt> <flt>2.4243915e-03</flt> <flt>-5.5758414e-03</flt>
<flt>8.8923238e-05</flt> <flt>2.6512212e-04</flt> <flt>-4.8276418e-03</flt>
<flt>1.1251898e-04</flt> <flt>5.3522073e-03</flt> <flt>1.7905295e-03</flt>
<flt>2.3519748e-04</flt> <flt>2.5923503e-03</flt> <flt>9.2828182e-04</flt>
<flt>4.5610138e-05</flt> <flt>7.3548637e-04</flt> <flt>1.0405326e-03</flt>
<flt>1.1419502e-04</flt> <flt>2.5893145e-04</flt> <flt>1.0074646e-03</flt>
<flt>8.2429649e-05</flt> <flt>1.0087012e-03</flt> <flt>-4.9528633e-04</flt>
<flt>9.9325049e-05</flt> <flt>8.7745902e-04</flt> <flt>-5.0063152e-04</flt>
<flt>1.1557656e-04</flt> <flt>-9.1922409e-03</flt> <flt>-5.5323044e-04</flt>
<flt>2.5267976e-02</flt> <flt>-6.1993780e-04</flt> <flt>8.2718782e-05</flt>
<flt>-1.7991679e-03</flt> <flt>-7.5260118e-04</flt> <flt>1.1740507e-04</flt>
<flt>-1.6686691e-03</flt> <flt>-1.8723115e-03</flt> <flt>2.4439817e-04</flt>
<flt>-2.3342437e-03</flt> <flt>1.0214801e-04</flt> <flt>4.0341593e-05</flt>
<flt>-1.5277041e-03</flt> <flt>2.3166776e-05</flt> <flt>1.0032260e-04</flt>
<flt>-1.5250483e-03</flt> <flt>-1.7719285e-03</flt> <flt>7.4915722e-05</flt>
<flt>-1.5265823e-03</flt> <flt>-2.3022448e-04</flt> <flt>6.2050506e-05</flt>
<flt>-6.1626652e-04</flt> <flt>-1.5297449e-03</flt> <flt>1.4380319e-04</flt>
<flt>-4.6900236e-04</flt> <flt>-4.3115567e-04</flt> <flt>4.4247070e-04</flt>
<flt>4.6615761e-01</flt> <flt>-3.3704643e-02</flt> <flt>-4.2730201e-03</flt>
<flt>-3.1047617e-02</flt> <flt>4.8756159e-04</flt> <flt>7.5804791e-04</flt>
<flt>-5.3459025e-02</flt> <flt>6.0718317e-03</flt> <flt>-1.3352684e-03</flt>
<flt>-3.0890615e-02</flt> <flt>2.9821538e-03</flt> <flt>1.5585409e-03</flt>
<flt>-3.1020208e-02</flt> <flt>1.2642013e-03</flt> <flt>1.4789158e-03</flt>
<flt>-3.0970050e-02</flt> <flt>8.2011842e-04</flt> <flt>-3.5904242e-04</flt>
<flt>-3.9392039e-03</flt> <flt>1.1075016e-03</flt> <flt>3.1087957e-04</flt>
<flt>-8.1402809e-03</flt> <flt>1.3198843e-03</flt> <flt>8.7504794e-04</flt>
<flt>-1.9915928e-03</flt> <flt>2.3714153e-03</flt> <flt>2.2541955e-02</flt>
<flt>3.8727673e-04</flt> <flt>6.2394265e-04</flt> <flt>-4.7543700e-03</flt>
<flt>1.2329144e-05</flt> <flt>5.6924640e-03</flt> <flt>1.6553743e-03</flt>
<flt>1.3632239e-04</flt> <flt>2.9465090e-03</flt> <flt>8.1533088e-04</flt>
<flt>-5.4513860e-05</flt> <flt>1.0958745e-03</flt> <flt>9.2743492e-04</flt>
<flt>1.4078041e-05</flt> <flt>6.2075024e-04</flt> <flt>8.9498827e-04</flt>
<flt>-1.7369839e-05</flt> <flt>1.3520847e-03</flt> <flt>-5.2598256e-04</flt>
<flt>2.2604970e-07</flt> <flt>1.2516349e-03</flt> <flt>-5.2286902e-04</flt>
<flt>1.4516248e-05</flt> <flt>-8.1578901e-03</flt> <flt>3.4055194e-04</flt>
<flt>2.3560635e-02</flt> <flt>7.4598045e-04</flt> <flt>2.2174972e-05</flt>
<flt>-1.5806694e-03</flt> <flt>-4.3440701e-04</flt> <flt>1.4172478e-04</flt>
<flt>-2.2480853e-03</flt> <flt>1.5993859e-03</flt> <flt>-6.2894998e-05</flt>
<flt>-1.4406851e-03</flt> <flt>1.5209411e-03</flt> <flt>-2.1378935e-06</flt>
<flt>-1.4379979e-03</flt> <flt>-2.7393068e-04</flt> <flt>-2.7314441e-05</flt>
<flt>-1.4386660e-03</flt> <flt>1.2082629e-03</flt> <flt>-3.4489834e-05</flt>
<flt>-5.3010805e-04</flt> <flt>2.7931954e-05</flt> <flt>4.2763425e-05</flt>
<flt>-3.7971550e-04</flt> <flt>-3.2970736e-04</flt> <flt>4.6470401e-04</flt>
<flt>4.6839900e-01</flt> <flt>9.3462979e-03</flt> <flt>-2.0427052e-03</flt>
<flt>-5.3618650e-02</flt> <flt>3.1825379e-03</flt> <flt>-1.4606598e-03</flt>
<flt>-3.1052187e-02</flt> <flt>4.1973724e-04</flt> <flt>1.4268019e-03</flt>
<flt>-3.1150834e-02</flt> <flt>-1.2990865e-03</flt> <flt>1.3464996e-03</flt>
<flt>-3.1093319e-02</flt> <flt>-1.7403154e-03</flt> <flt>-4.8938412e-04</flt>
<flt>-4.1103751e-03</flt> <flt>-1.2713245e-03</flt> <flt>1.8351058e-04</flt>
<flt>-8.2777528e-03</flt> <flt>-1.1113402e-03</flt> <flt>7.3825709e-04</flt>
<flt>3.2693907e-04</flt> <flt>-1.8174828e-03</flt> <flt>1.8872313e-02</flt>
<flt>-1.6185070e-05</flt> <flt>3.4279179e-03</flt> <flt>1.4294317e-03</flt>
<flt>1.7163701e-04</flt> <flt>5.8147604e-04</flt> <flt>6.8225769e-04</flt>
<flt>-2.0111508e-05</flt> <flt>-1.2427865e-03</flt> <flt>7.9150691e-04</flt>
<flt>4.8454343e-05</flt> <flt>-1.7110492e-03</flt> <flt>7.6123671e-04</flt>
<flt>1.5993238e-05</flt> <flt>-8.9934885e-04</flt> <flt>-3.0075040e-04</flt>
<flt>3.4560634e-05</flt> <flt>-1.1877897e-03</flt> <flt>-2.4242866e-04</flt>
<flt>4.7661711e-05</flt> <flt>-3.7304146e-03</flt> <flt>4.6272315e-03</flt>
<flt>2.1232608e-02</flt> <flt>-5.5070965e-04</flt> <flt>1.6559612e-04</flt>
<flt>-2.1191358e-03</flt> <flt>1.4787255e-03</flt> <flt>-3.9826243e-05</flt>
<flt>-1.3105210e-03</flt> <flt>1.4001620e-03</flt> <flt>2.0867677e-05</flt>
<flt>-1.3078321e-03</flt> <flt>-3.9454957e-04</flt> <flt>-4.3226409e-06</flt>
<flt>-1.3085700e-03</flt> <flt>1.0918528e-03</flt> <flt>-1.1748694e-05</flt>
<flt>-4.0115864e-04</flt> <flt>-9.6871642e-05</flt> <flt>6.6448129e-05</flt>
<flt>-2.4804833e-04</flt> <flt>-3.4840217e-04</flt> <flt>4.9040759e-04</flt>
<flt>9.1982974e-01</flt> <flt>-8.2594872e-02</flt> <flt>3.0340625e-02</flt>
<flt>-5.3399218e-02</flt> <flt>5.7226128e-03</flt> <flt>3.2260626e-04</flt>
<flt>-5.3532726e-02</flt> <flt>3.9296436e-03</flt> <flt>2.3954154e-04</flt>
<flt>-5.3481761e-02</flt> <flt>3.4691539e-03</flt> <flt>-1.6772606e-03</flt>
<flt>-2.0944040e-02</flt> <flt>3.6875812e-03</flt> <flt>-9.0764294e-04</flt>
<flt>-3.6261860e-02</flt> <flt>4.2455277e-03</flt> <flt>-4.8959060e-04</flt>
<flt>-6.7371199e-03</flt> <flt>-1.6156685e-03</flt> <flt>3.4852437e-02</flt>
<flt>-2.8007594e-03</flt> <flt>5.3339961e-03</flt> <flt>-5.6113920e-03</flt>
<flt>8.6172614e-05</flt> <flt>3.6762403e-03</flt> <flt>-5.5153361e-03</flt>
<flt>1.6298537e-04</flt> <flt>3.2485396e-03</flt> <flt>-5.4922804e-03</flt>
<flt>1.3865712e-04</flt> <flt>3.6068448e-03</flt> <flt>-1.4369412e-03</flt>
<flt>1.5129027e-04</flt> <flt>3.9570988e-03</flt> <flt>-1.4499106e-03</flt>
<flt>1.7126288e-04</flt> <flt>3.4772484e-03</flt> <flt>3.9494931e-02</flt>
<flt>3.1850437e-02</flt> <flt>-5.8228103e-04</flt> <flt>1.2634756e-04</flt>
<flt>-1.9156641e-03</flt> <flt>-6.6291535e-04</flt> <flt>1.8753644e-04</flt>
<flt>-1.9129832e-03</flt> <flt>-2.4913663e-03</flt> <flt>1.6156097e-04</flt>
<flt>-1.9145038e-03</flt> <flt>-9.0800966e-04</flt> <flt>1.4842771e-04</flt>
<flt>-7.9113024e-04</flt> <flt>-2.2656317e-03</flt> <flt>2.0267648e-04</flt>
<flt>-1.1347607e-03</flt> <flt>-3.3370768e-04</flt> <flt>-9.1959858e-05</flt>
<flt>4.6596729e-01</flt> <flt>-2.9450043e-02</flt> <flt>-1.7405207e-02</flt>
<flt>-3.1026498e-02</flt> <flt>7.5819613e-04</flt> <flt>2.2063747e-03</flt>
<flt>-3.0976224e-02</flt> <flt>3.1741595e-04</flt> <flt>3.6861443e-04</flt>
<flt>-3.9137411e-03</flt> <flt>8.7196797e-04</flt> <flt>1.0611643e-03</flt>
<flt>-8.2094973e-03</flt> <flt>1.0550648e-03</flt> <flt>1.5729596e-03</flt>
<flt>-2.0541104e-03</flt> <flt>1.5550218e-03</flt> <flt>1.7844434e-02</flt>
<flt>1.2024938e-03</flt> <flt>8.8132000e-04</flt> <flt>-2.9674375e-03</flt>
<flt>-4.2265291e-05</flt> <flt>4.7031588e-04</flt> <flt>-2.9489529e-03</flt>
<flt>-6.0751520e-05</flt> <flt>9.3887760e-04</flt> <flt>-4.7166870e-04</flt>
<flt>-4.7256818e-05</flt> <flt>8.3803027e-04</flt> <flt>-3.0774752e-04</flt>
<flt>-3.8109134e-05</flt> <flt>-3.2340833e-03</flt> <flt>-2.9007562e-03</flt>
<flt>1.8462526e-02</flt> <flt>2.2077654e-03</flt> <flt>-5.2528500e-05</flt>
<flt>-1.1531072e-03</flt> <flt>4.0571337e-04</flt> <flt>-7.8042513e-05</flt>
<flt>-1.1547585e-03</flt> <flt>1.9661092e-03</flt> <flt>-8.1275961e-05</flt>
<flt>-1.9768691e-04</flt> <flt>6.3318233e-04</flt> <flt>-2.9133039e-06</flt>
<flt>-1.5803118e-04</flt> <flt>-1.8470609e-04</flt> <flt>4.2698861e-04</flt>
<flt>4.6796244e-01</flt> <flt>1.0054626e-03</flt> <flt>-1.5995017e-02</flt>
<flt>-3.1067334e-02</flt> <flt>-1.2802570e-03</flt> <flt>2.9041389e-04</flt>
<flt>-4.0150001e-03</flt> <flt>-8.3367528e-04</flt> <flt>9.8174170e-04</flt>
<flt>-8.3180072e-03</flt> <flt>-5.9916470e-04</flt> <flt>1.4951011e-03</flt>
<flt>9.0702366e-04</flt> <flt>-4.8248313e-04</flt> <flt>1.5981637e-02</flt>
<flt>-5.1876394e-05</flt> <flt>-1.2496600e-03</flt> <flt>-2.8521474e-03</flt>
<flt>4.4452840e-07</flt> <flt>-8.5539405e-04</flt> <flt>-3.6688990e-04</flt>
<flt>1.3861879e-05</flt> <flt>-8.0630855e-04</flt> <flt>-2.0936428e-04</flt>
<flt>2.2061547e-05</flt> <flt>-3.3071737e-03</flt> <flt>-2.8702202e-03</flt>
<flt>1.8406006e-02</flt> <flt>3.2501292e-04</flt> <flt>-7.6580537e-06</flt>
<flt>-1.1520812e-03</flt> <flt>1.8824362e-03</flt> <flt>-1.0863595e-05</flt>
<flt>-1.9500597e-04</flt> <flt>5.5714540e-04</flt> <flt>6.4874940e-05</flt>
<flt>-1.5535032e-04</flt> <flt>-2.9057660e-04</flt> <flt>5.1157266e-04</flt>
<flt>4.6782345e-01</flt> <flt>8.8520735e-03</flt> <flt>1.6490372e-02</flt>
<flt>-3.9558363e-03</flt> <flt>-1.2743274e-03</flt> <flt>-8.4639876e-04</flt>
<flt>-8.2658506e-03</flt> <flt>-1.0226162e-03</flt> <flt>-2.7347154e-04</flt>
<flt>1.6545352e-03</flt> <flt>-9.8129173e-04</flt> <flt>1.6094234e-02</flt>
<flt>3.7066956e-04</flt> <flt>-1.3160662e-03</flt> <flt>-3.6895390e-04</flt>
<flt>-1.2040995e-05</flt> <flt>-1.2287037e-03</flt> <flt>-2.1445356e-04</flt>
<flt>-2.6255153e-06</flt> <flt>-3.4978300e-03</flt> <flt>-3.1334505e-03</flt>
<flt>1.8244684e-02</flt> <flt>-3.4161665e-05</flt> <flt>-3.3042606e-05</flt>
<flt>-1.9652656e-04</flt> <flt>-1.2005823e-03</flt> <flt>3.9226229e-05</flt>
<flt>-1.5567600e-04</flt> <flt>-2.5502541e-04</flt> <flt>2.7140056e-04</flt>
<flt>2.8573157e-02</flt> <flt>-8.7564254e-04</flt> <flt>7.3654411e-04</flt>
<flt>1.3252174e-02</flt> <flt>-2.7398116e-04</flt> <flt>1.1516832e-03</flt>
<flt>1.0408460e-03</flt> <flt>2.8609795e-03</flt> <flt>8.4056909e-04</flt>
<flt>-8.9591736e-06</flt> <flt>-5.8853957e-04</flt> <flt>5.3335128e-04</flt>
<flt>-1.9643265e-05</flt> <flt>-3.4718827e-04</flt> <flt>9.3058553e-04</flt>
<flt>9.2684697e-04</flt> <flt>-6.2098446e-04</flt> <flt>4.7649821e-05</flt>
<flt>5.8321646e-04</flt> <flt>-6.5623536e-05</flt> <flt>1.7612428e-04</flt>
<flt>2.0122269e-02</flt> <flt>-7.6182368e-04</flt> <flt>6.6110541e-05</flt>
<flt>2.8571913e-04</flt> <flt>2.0079422e-03</flt> <flt>1.1245992e-03</flt>
<flt>7.5867512e-05</flt> <flt>2.0960416e-03</flt> <flt>3.8234201e-03</flt>
<flt>1.1241504e-03</flt> <flt>-5.7272359e-04</flt> <flt>6.9705215e-04</flt>
<flt>7.6709283e-01</flt> <flt>1.9245144e-01</flt> <flt>8.8433665e-01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>12</ind>
<ind>13</ind>
<ind>45</ind>
<ind>14</ind>
<ind>15</ind>
<ind>46</ind>
<ind>16</ind>
<ind>17</ind>
<ind>47</ind>
<ind>18</ind>
<ind>19</ind>
<ind>48</ind>
<ind>20</ind>
<ind>21</ind>
<ind>49</ind>
<ind>22</ind>
<ind>23</ind>
<ind>50</ind>
<ind>24</ind>
<ind>25</ind>
<ind>51</ind>
<ind>26</ind>
<ind>27</ind>
<ind>52</ind>
<ind>28</ind>
<ind>29</ind>
<ind>53</ind>
<ind>30</ind>
<ind>31</ind>
<ind>54</ind>
<ind>4</ind>
<ind>5</ind>
<ind>41</ind>
<ind>6</ind>
<ind>7</ind>
<ind>42</ind>
<ind>8</ind>
<ind>9</ind>
<ind>43</ind>
<ind>10</ind>
<ind>11</ind>
<ind>44</ind>
<ind>32</ind>
<ind>33</ind>
<ind>55</ind>
<ind>34</ind>
<ind>35</ind>
<ind>56</ind>
<ind>36</ind>
<ind>37</ind>
<ind>57</ind>
<ind>38</ind>
<ind>39</ind>
<ind>58</ind>
<ind>2</ind>
<ind>3</ind>
<ind>40</ind>
<ind>60</ind>
<ind>61</ind>
<ind>62</ind>
<ind>1</ind>
<ind>59</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>4901</from> <to>201</to>
   <obs>0.0000000000000000</obs> <adj>0.0000706946664838</adj> <stdev>2.0913218526901738</stdev>
   <qrr>4.626</qrr> <f>30.289</f> <std-residual>0.329</std-residual>
   <err-obs>1.375</err-obs> <err-adj>0.668</err-adj>
   </direction>
<direction> <from>4901</from> <to>202</to>
   <obs>397.2885099999999738</obs> <adj>397.2887743908323728</adj> <stdev>2.0914076070869432</stdev>
   <qrr>4.626</qrr> <f>30.286</f> <std-residual>1.229</std-residual>
   <err-obs>5.144</err-obs> <err-adj>2.500</err-adj>
   </direction>
<direction> <from>4901</from> <to>203</to>
   <obs>396.3747899999999618</obs> <adj>396.3743880857544468</adj> <stdev>2.0908245788339705</stdev>
   <qrr>4.628</qrr> <f>30.306</f> <std-residual>1.868</std-residual>
   <err-obs>-7.815</err-obs> <err-adj>-3.796</err-adj>
   </direction>
<direction> <from>4901</from> <to>204</to>
   <obs>2.3341299999999996</obs> <adj>2.3339050057092603</adj> <stdev>2.0866455944179680</stdev>
   <qrr>4.646</qrr> <f>30.445</f> <std-residual>1.044</std-residual>
   <err-obs>-4.359</err-obs> <err-adj>-2.109</err-adj>
   </direction>
<direction> <from>4901</from> <to>31</to>
   <obs>13.7334899999999980</obs> <adj>13.7334044083509852</adj> <stdev>2.7756499781025767</stdev>
   <qrr>1.296</qrr> <f>7.478</f> <std-residual>0.752</std-residual>
   <err-obs>-5.945</err-obs> <err-adj>-5.089</err-adj>
   </direction>
<direction> <from>4901</from> <to>32</to>
   <obs>9.9838900000000006</obs> <adj>9.9834720459510464</adj> <stdev>2.4021800552010619</stdev>
   <qrr>3.230</qrr> <f>19.927</f> <std-residual>2.326</std-residual>
   <err-obs>-11.647</err-obs> <err-adj>-7.468</err-adj>
   </direction>
<direction> <from>4901</from> <to>33</to>
   <obs>398.7747299999999200</obs> <adj>398.7755050060227404</adj> <stdev>1.9675303803530815</stdev>
   <qrr>5.129</qrr> <f>34.416</f> <std-residual>3.422</std-residual>
   <err-obs>13.600</err-obs> <err-adj>5.850</err-adj>
   </direction>
<direction> <from>4901</from> <to>34</to>
   <obs>391.6386899999999969</obs> <adj>391.6386719101831204</adj> <stdev>2.1831464816102613</stdev>
   <qrr>4.234</qrr> <f>27.228</f> <std-residual>0.088</std-residual>
   <err-obs>-0.385</err-obs> <err-adj>-0.204</err-adj>
   </direction>
<direction> <from>4901</from> <to>35</to>
   <obs>387.0799400000000219</obs> <adj>387.0799424162101445</adj> <stdev>2.6442130068773619</stdev>
   <qrr>2.008</qrr> <f>11.860</f> <std-residual>0.017</std-residual>
   <err-obs>0.108</err-obs> <err-adj>0.084</err-adj>
   </direction>
<direction> <from>4901</from> <to>41</to>
   <obs>186.9657200000000046</obs> <adj>186.9659657510981674</adj> <stdev>2.6222816798494222</stdev>
   <qrr>2.124</qrr> <f>12.591</f> <std-residual>1.686</std-residual>
   <err-obs>10.415</err-obs> <err-adj>7.957</err-adj>
   </direction>
<direction> <from>4901</from> <to>42</to>
   <obs>190.5228999999999928</obs> <adj>190.5229692427284931</adj> <stdev>2.5879821512966079</stdev>
   <qrr>2.302</qrr> <f>13.734</f> <std-residual>0.456</std-residual>
   <err-obs>2.707</err-obs> <err-adj>2.014</err-adj>
   </direction>
<direction> <from>4901</from> <to>43</to>
   <obs>199.5347500000000025</obs> <adj>199.5348842906789457</adj> <stdev>2.5576028431813373</stdev>
   <qrr>2.459</qrr> <f>14.747</f> <std-residual>0.856</std-residual>
   <err-obs>4.916</err-obs> <err-adj>3.573</err-adj>
   </direction>
<direction> <from>4901</from> <to>44</to>
   <obs>206.6306700000000092</obs> <adj>206.6306852519725794</adj> <stdev>2.5860249819098078</stdev>
   <qrr>2.312</qrr> <f>13.799</f> <std-residual>0.100</std-residual>
   <err-obs>0.594</err-obs> <err-adj>0.441</err-adj>
   </direction>
<direction> <from>4901</from> <to>45</to>
   <obs>209.8767899999999997</obs> <adj>209.8766184612026962</adj> <stdev>2.6176171017420122</stdev>
   <qrr>2.148</qrr> <f>12.746</f> <std-residual>1.170</std-residual>
   <err-obs>-7.187</err-obs> <err-adj>-5.472</err-adj>
   </direction>
<direction> <from>4901</from> <to>211</to>
   <obs>195.1007799999999861</obs> <adj>195.1007799999999861</adj> <stdev>3.0000000000000000</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<direction> <from>4901</from> <to>212</to>
   <obs>196.7879800000000046</obs> <adj>196.7878258761096220</adj> <stdev>2.3291736109521408</stdev>
   <qrr>3.575</qrr> <f>22.361</f> <std-residual>0.815</std-residual>
   <err-obs>-3.880</err-obs> <err-adj>-2.339</err-adj>
   </direction>
<direction> <from>4901</from> <to>213</to>
   <obs>201.5362299999999607</obs> <adj>201.5360840147685053</adj> <stdev>2.3290835161667509</stdev>
   <qrr>3.575</qrr> <f>22.364</f> <std-residual>0.772</std-residual>
   <err-obs>-3.675</err-obs> <err-adj>-2.215</err-adj>
   </direction>
<direction> <from>4901</from> <to>214</to>
   <obs>202.7565700000000106</obs> <adj>202.7566131477601630</adj> <stdev>2.3300802678976069</stdev>
   <qrr>3.571</qrr> <f>22.331</f> <std-residual>0.228</std-residual>
   <err-obs>1.088</err-obs> <err-adj>0.656</err-adj>
   </direction>
<slope-distance> <from>4901</from> <to>201</to>
   <obs>51.2604899999999972</obs> <adj>51.2605090583942200</adj> <stdev>0.7109609605651849</stdev>
   <qrr>0.495</qrr> <f>28.904</f> <std-residual>0.027</std-residual>
   <err-obs>0.039</err-obs> <err-adj>0.019</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>202</to>
   <obs>51.2489199999999983</obs> <adj>51.2490737105065008</adj> <stdev>0.7109800916681563</stdev>
   <qrr>0.495</qrr> <f>28.902</f> <std-residual>0.219</std-residual>
   <err-obs>0.311</err-obs> <err-adj>0.157</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>203</to>
   <obs>50.7025700000000015</obs> <adj>50.7025623036236794</adj> <stdev>0.7109939098772178</stdev>
   <qrr>0.494</qrr> <f>28.901</f> <std-residual>0.011</std-residual>
   <err-obs>-0.016</err-obs> <err-adj>-0.008</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>204</to>
   <obs>48.2403800000000018</obs> <adj>48.2404929459061762</adj> <stdev>0.7109397726431461</stdev>
   <qrr>0.495</qrr> <f>28.906</f> <std-residual>0.161</std-residual>
   <err-obs>0.228</err-obs> <err-adj>0.115</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>31</to>
   <obs>12.7209800000000008</obs> <adj>12.7216563502964295</adj> <stdev>0.4562276370530214</stdev>
   <qrr>0.792</qrr> <f>54.377</f> <std-residual>0.760</std-residual>
   <err-obs>0.854</err-obs> <err-adj>0.178</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>32</to>
   <obs>12.8036999999999992</obs> <adj>12.8046016418184880</adj> <stdev>0.4455649417690062</stdev>
   <qrr>0.801</qrr> <f>55.444</f> <std-residual>1.007</std-residual>
   <err-obs>1.125</err-obs> <err-adj>0.223</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>33</to>
   <obs>12.7752999999999997</obs> <adj>12.7757224772405653</adj> <stdev>0.4470640632266805</stdev>
   <qrr>0.800</qrr> <f>55.294</f> <std-residual>0.472</std-residual>
   <err-obs>0.528</err-obs> <err-adj>0.106</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>34</to>
   <obs>12.7550299999999996</obs> <adj>12.7547183725181110</adj> <stdev>0.4530413129539683</stdev>
   <qrr>0.795</qrr> <f>54.696</f> <std-residual>0.350</std-residual>
   <err-obs>-0.392</err-obs> <err-adj>-0.080</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>35</to>
   <obs>12.6284299999999998</obs> <adj>12.6284297056375916</adj> <stdev>0.4912451729057589</stdev>
   <qrr>0.759</qrr> <f>50.875</f> <std-residual>0.000</std-residual>
   <err-obs>-0.000</err-obs> <err-adj>-0.000</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>41</to>
   <obs>12.6558299999999999</obs> <adj>12.6552730776522537</adj> <stdev>0.6642947013938819</stdev>
   <qrr>0.559</qrr> <f>33.571</f> <std-residual>0.745</std-residual>
   <err-obs>-0.997</err-obs> <err-adj>-0.440</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>42</to>
   <obs>12.6625499999999995</obs> <adj>12.6623476211190180</adj> <stdev>0.6497492663026000</stdev>
   <qrr>0.578</qrr> <f>35.025</f> <std-residual>0.266</std-residual>
   <err-obs>-0.350</err-obs> <err-adj>-0.148</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>43</to>
   <obs>12.6786799999999999</obs> <adj>12.6780280857815821</adj> <stdev>0.6479299298416442</stdev>
   <qrr>0.580</qrr> <f>35.207</f> <std-residual>0.856</std-residual>
   <err-obs>-1.124</err-obs> <err-adj>-0.472</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>44</to>
   <obs>12.6793800000000001</obs> <adj>12.6792470478323107</adj> <stdev>0.6482293921946115</stdev>
   <qrr>0.580</qrr> <f>35.177</f> <std-residual>0.175</std-residual>
   <err-obs>-0.229</err-obs> <err-adj>-0.096</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>45</to>
   <obs>12.6034000000000006</obs> <adj>12.6030578090543699</adj> <stdev>0.6631479806962901</stdev>
   <qrr>0.560</qrr> <f>33.685</f> <std-residual>0.457</std-residual>
   <err-obs>-0.611</err-obs> <err-adj>-0.269</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>211</to>
   <obs>38.6828199999999995</obs> <adj>38.6828199999999995</adj> <stdev>1.0000000000000000</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </slope-distance>
<slope-distance> <from>4901</from> <to>212</to>
   <obs>38.6390200000000021</obs> <adj>38.6388215409245177</adj> <stdev>0.7108397817931950</stdev>
   <qrr>0.495</qrr> <f>28.916</f> <std-residual>0.282</std-residual>
   <err-obs>-0.401</err-obs> <err-adj>-0.203</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>213</to>
   <obs>38.7108399999999975</obs> <adj>38.7106800933081630</adj> <stdev>0.7108030557419597</stdev>
   <qrr>0.495</qrr> <f>28.920</f> <std-residual>0.227</std-residual>
   <err-obs>-0.323</err-obs> <err-adj>-0.163</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>214</to>
   <obs>38.5481699999999989</obs> <adj>38.5480507318677255</adj> <stdev>0.7107772612812685</stdev>
   <qrr>0.495</qrr> <f>28.922</f> <std-residual>0.170</std-residual>
   <err-obs>-0.241</err-obs> <err-adj>-0.122</err-adj>
   </slope-distance>
<zenith-angle> <from>4901</from> <to>201</to>
   <obs>96.1656099999999867</obs><adj>96.1661598009611680</adj> <stdev>2.0068866507686574</stdev>
   <qrr>4.972</qrr> <f>33.104</f> <std-residual>2.466</std-residual>
   <err-obs>9.951</err-obs> <err-adj>4.453</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>202</to>
   <obs>96.7834200000000067</obs><adj>96.7828870585134382</adj> <stdev>2.0064755873752649</stdev>
   <qrr>4.974</qrr> <f>33.117</f> <std-residual>2.390</std-residual>
   <err-obs>-9.643</err-obs> <err-adj>-4.314</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>203</to>
   <obs>100.6130200000000059</obs><adj>100.6133605199499783</adj> <stdev>2.0048115683533472</stdev>
   <qrr>4.981</qrr> <f>33.173</f> <std-residual>1.526</std-residual>
   <err-obs>6.153</err-obs> <err-adj>2.748</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>204</to>
   <obs>100.2949599999999890</obs><adj>100.2950729389249318</adj> <stdev>1.9991377337449601</stdev>
   <qrr>5.003</qrr> <f>33.362</f> <std-residual>0.505</std-residual>
   <err-obs>2.031</err-obs> <err-adj>0.902</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>31</to>
   <obs>99.0647600000000068</obs><adj>99.0650028794766655</adj> <stdev>1.8716179299482723</stdev>
   <qrr>5.497</qrr> <f>37.613</f> <std-residual>1.036</std-residual>
   <err-obs>3.977</err-obs> <err-adj>1.548</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>32</to>
   <obs>87.8179899999999805</obs><adj>87.8177882293285279</adj> <stdev>2.3756999725838019</stdev>
   <qrr>3.356</qrr> <f>20.810</f> <std-residual>1.101</std-residual>
   <err-obs>-5.411</err-obs> <err-adj>-3.393</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>33</to>
   <obs>83.7826999999999913</obs><adj>83.7827560514239309</adj> <stdev>2.7803255314275459</stdev>
   <qrr>1.270</qrr> <f>7.322</f> <std-residual>0.497</std-residual>
   <err-obs>3.973</err-obs> <err-adj>3.412</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>34</to>
   <obs>86.1863199999999807</obs><adj>86.1862442080166460</adj> <stdev>2.6017521985785454</stdev>
   <qrr>2.231</qrr> <f>13.275</f> <std-residual>0.507</std-residual>
   <err-obs>-3.058</err-obs> <err-adj>-2.300</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>35</to>
   <obs>102.9543799999999862</obs><adj>102.9542285051865775</adj> <stdev>1.9434986503987841</stdev>
   <qrr>5.223</qrr> <f>35.217</f> <std-residual>0.663</std-residual>
   <err-obs>-2.611</err-obs> <err-adj>-1.096</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>41</to>
   <obs>103.9152200000000050</obs><adj>103.9150321964632866</adj> <stdev>2.5170721323006151</stdev>
   <qrr>2.664</qrr> <f>16.098</f> <std-residual>1.151</std-residual>
   <err-obs>-6.344</err-obs> <err-adj>-4.466</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>42</to>
   <obs>89.1631100000000032</obs><adj>89.1631870652289820</adj> <stdev>2.5833169115638515</stdev>
   <qrr>2.326</qrr> <f>13.889</f> <std-residual>0.505</std-residual>
   <err-obs>2.981</err-obs> <err-adj>2.211</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>43</to>
   <obs>86.5044599999999804</obs><adj>86.5046944661817321</adj> <stdev>2.6210769496002637</stdev>
   <qrr>2.130</qrr> <f>12.631</f> <std-residual>1.607</std-residual>
   <err-obs>9.907</err-obs> <err-adj>7.563</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>44</to>
   <obs>88.8761200000000002</obs><adj>88.8760794344599532</adj> <stdev>2.5866961787540497</stdev>
   <qrr>2.309</qrr> <f>13.777</f> <std-residual>0.267</std-residual>
   <err-obs>-1.581</err-obs> <err-adj>-1.176</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>45</to>
   <obs>105.2730299999999914</obs><adj>105.2731014617763918</adj> <stdev>2.5244730427185642</stdev>
   <qrr>2.627</qrr> <f>15.851</f> <std-residual>0.441</std-residual>
   <err-obs>2.448</err-obs> <err-adj>1.734</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>211</to>
   <obs>102.1773499999999899</obs><adj>102.1773499999999899</adj> <stdev>2.9999999999999996</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>212</to>
   <obs>97.2040899999999937</obs><adj>97.2040883966461848</adj> <stdev>2.2703286040751931</stdev>
   <qrr>3.846</qrr> <f>24.322</f> <std-residual>0.008</std-residual>
   <err-obs>-0.038</err-obs> <err-adj>-0.021</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>213</to>
   <obs>97.4304699999999855</obs><adj>97.4302091412393310</adj> <stdev>2.2699052223570360</stdev>
   <qrr>3.848</qrr> <f>24.336</f> <std-residual>1.330</std-residual>
   <err-obs>-6.102</err-obs> <err-adj>-3.493</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>214</to>
   <obs>102.4926599999999866</obs><adj>102.4924931337636735</adj> <stdev>2.2698802522882424</stdev>
   <qrr>3.848</qrr> <f>24.337</f> <std-residual>0.851</std-residual>
   <err-obs>-3.903</err-obs> <err-adj>-2.234</err-adj>
   </zenith-angle>
<direction> <from>4902</from> <to>201</to>
   <obs>397.3480000000000132</obs> <adj>397.3479371355301737</adj> <stdev>2.3091387660526550</stdev>
   <qrr>3.668</qrr> <f>23.029</f> <std-residual>0.328</std-residual>
   <err-obs>-1.543</err-obs> <err-adj>-0.914</err-adj>
   </direction>
<direction> <from>4902</from> <to>202</to>
   <obs>394.3031500000000165</obs> <adj>394.3029146134507528</adj> <stdev>2.3091431864761867</stdev>
   <qrr>3.668</qrr> <f>23.029</f> <std-residual>1.229</std-residual>
   <err-obs>-5.776</err-obs> <err-adj>-3.422</err-adj>
   </direction>
<direction> <from>4902</from> <to>203</to>
   <obs>393.2727399999999989</obs> <adj>393.2730974908703843</adj> <stdev>2.3105008395581299</stdev>
   <qrr>3.662</qrr> <f>22.983</f> <std-residual>1.868</std-residual>
   <err-obs>8.787</err-obs> <err-adj>5.212</err-adj>
   </direction>
<direction> <from>4902</from> <to>204</to>
   <obs>0.0000000000000000</obs> <adj>0.0001989259924051</adj> <stdev>2.3173033706331401</stdev>
   <qrr>3.630</qrr> <f>22.757</f> <std-residual>1.044</std-residual>
   <err-obs>4.932</err-obs> <err-adj>2.943</err-adj>
   </direction>
<direction> <from>4902</from> <to>31</to>
   <obs>22.3451200000000014</obs> <adj>22.3451705400174205</adj> <stdev>2.9263937026142228</stdev>
   <qrr>0.436</qrr> <f>2.454</f> <std-residual>0.765</std-residual>
   </direction>
<direction> <from>4902</from> <to>32</to>
   <obs>16.0987499999999990</obs> <adj>16.0989826872667798</adj> <stdev>2.8304546697102873</stdev>
   <qrr>0.989</qrr> <f>5.652</f> <std-residual>2.340</std-residual>
   <err-obs>21.185</err-obs> <err-adj>18.858</err-adj>
   </direction>
<direction> <from>4902</from> <to>33</to>
   <obs>396.0880300000000034</obs> <adj>396.0876066322053362</adj> <stdev>2.7330032333845340</stdev>
   <qrr>1.531</qrr> <f>8.900</f> <std-residual>3.422</std-residual>
   <err-obs>-24.893</err-obs> <err-adj>-20.659</err-adj>
   </direction>
<direction> <from>4902</from> <to>34</to>
   <obs>383.1560400000000186</obs> <adj>383.1560510405608966</adj> <stdev>2.7791473374501532</stdev>
   <qrr>1.276</qrr> <f>7.362</f> <std-residual>0.098</std-residual>
   <err-obs>0.779</err-obs> <err-adj>0.668</err-adj>
   </direction>
<direction> <from>4902</from> <to>35</to>
   <obs>375.2525999999999726</obs> <adj>375.2525980786056721</adj> <stdev>2.8910682910399781</stdev>
   <qrr>0.642</qrr> <f>3.631</f> <std-residual>0.024</std-residual>
   </direction>
<direction> <from>4902</from> <to>41</to>
   <obs>187.7196800000000110</obs> <adj>187.7193270680353976</adj> <stdev>2.1449265518450646</stdev>
   <qrr>4.399</qrr> <f>28.502</f> <std-residual>1.683</std-residual>
   <err-obs>-7.220</err-obs> <err-adj>-3.691</err-adj>
   </direction>
<direction> <from>4902</from> <to>42</to>
   <obs>190.2070799999999906</obs> <adj>190.2069804174790590</adj> <stdev>2.0427860164371632</stdev>
   <qrr>4.827</qrr> <f>31.907</f> <std-residual>0.453</std-residual>
   <err-obs>-1.857</err-obs> <err-adj>-0.861</err-adj>
   </direction>
<direction> <from>4902</from> <to>43</to>
   <obs>196.4249399999999923</obs> <adj>196.4247446973545834</adj> <stdev>1.9525565888444181</stdev>
   <qrr>5.188</qrr> <f>34.915</f> <std-residual>0.857</std-residual>
   <err-obs>-3.388</err-obs> <err-adj>-1.435</err-adj>
   </direction>
<direction> <from>4902</from> <to>44</to>
   <obs>201.3241899999999589</obs> <adj>201.3241684728842813</adj> <stdev>2.0379837384974850</stdev>
   <qrr>4.847</qrr> <f>32.067</f> <std-residual>0.098</std-residual>
   <err-obs>-0.400</err-obs> <err-adj>-0.184</err-adj>
   </direction>
<direction> <from>4902</from> <to>45</to>
   <obs>203.5809199999999919</obs> <adj>203.5811678910001774</adj> <stdev>2.1287123700582082</stdev>
   <qrr>4.469</qrr> <f>29.043</f> <std-residual>1.173</std-residual>
   <err-obs>4.993</err-obs> <err-adj>2.514</err-adj>
   </direction>
<direction> <from>4902</from> <to>212</to>
   <obs>194.1962900000000047</obs> <adj>194.1964664651573287</adj> <stdev>2.0763001757788713</stdev>
   <qrr>4.689</qrr> <f>30.790</f> <std-residual>0.815</std-residual>
   <err-obs>3.387</err-obs> <err-adj>1.622</err-adj>
   </direction>
<direction> <from>4902</from> <to>213</to>
   <obs>198.3428800000000081</obs> <adj>198.3430472617376950</adj> <stdev>2.0768993923664993</stdev>
   <qrr>4.686</qrr> <f>30.770</f> <std-residual>0.773</std-residual>
   <err-obs>3.212</err-obs> <err-adj>1.540</err-adj>
   </direction>
<direction> <from>4902</from> <to>214</to>
   <obs>199.4072899999999606</obs> <adj>199.4072405818515392</adj> <stdev>2.0774353408096298</stdev>
   <qrr>4.684</qrr> <f>30.752</f> <std-residual>0.228</std-residual>
   <err-obs>-0.949</err-obs> <err-adj>-0.455</err-adj>
   </direction>
<slope-distance> <from>4902</from> <to>201</to>
   <obs>45.6610599999999991</obs> <adj>45.6610867060501917</adj> <stdev>0.7109090630572822</stdev>
   <qrr>0.495</qrr> <f>28.909</f> <std-residual>0.038</std-residual>
   <err-obs>0.054</err-obs> <err-adj>0.027</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>202</to>
   <obs>45.6468300000000013</obs> <adj>45.6466474533211510</adj> <stdev>0.7109418859324543</stdev>
   <qrr>0.495</qrr> <f>28.906</f> <std-residual>0.260</std-residual>
   <err-obs>-0.369</err-obs> <err-adj>-0.187</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>203</to>
   <obs>45.0980899999999991</obs> <adj>45.0980625977405012</adj> <stdev>0.7109612561187830</stdev>
   <qrr>0.495</qrr> <f>28.904</f> <std-residual>0.039</std-residual>
   <err-obs>-0.055</err-obs> <err-adj>-0.028</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>204</to>
   <obs>42.6425399999999968</obs> <adj>42.6424495973975866</adj> <stdev>0.7108633482665617</stdev>
   <qrr>0.495</qrr> <f>28.914</f> <std-residual>0.129</std-residual>
   <err-obs>-0.183</err-obs> <err-adj>-0.092</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>31</to>
   <obs>7.3884699999999999</obs> <adj>7.3887161876669776</adj> <stdev>0.3925711268333165</stdev>
   <qrr>0.846</qrr> <f>60.743</f> <std-residual>0.268</std-residual>
   <err-obs>0.291</err-obs> <err-adj>0.045</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>32</to>
   <obs>7.5102500000000001</obs> <adj>7.5109944387445200</adj> <stdev>0.3785634919988810</stdev>
   <qrr>0.857</qrr> <f>62.144</f> <std-residual>0.804</std-residual>
   <err-obs>0.869</err-obs> <err-adj>0.125</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>33</to>
   <obs>7.4623499999999998</obs> <adj>7.4624187251556586</adj> <stdev>0.3811468684215021</stdev>
   <qrr>0.855</qrr> <f>61.885</f> <std-residual>0.074</std-residual>
   <err-obs>0.080</err-obs> <err-adj>0.012</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>34</to>
   <obs>7.4165200000000002</obs> <adj>7.4160871499571730</adj> <stdev>0.3883846435349703</stdev>
   <qrr>0.849</qrr> <f>61.162</f> <std-residual>0.470</std-residual>
   <err-obs>-0.510</err-obs> <err-adj>-0.077</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>35</to>
   <obs>7.1964499999999996</obs> <adj>7.1968257759608294</adj> <stdev>0.4369283311586925</stdev>
   <qrr>0.809</qrr> <f>56.307</f> <std-residual>0.418</std-residual>
   <err-obs>0.464</err-obs> <err-adj>0.089</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>41</to>
   <obs>18.1946900000000014</obs> <adj>18.1943052408459920</adj> <stdev>0.6758687889528301</stdev>
   <qrr>0.543</qrr> <f>32.413</f> <std-residual>0.522</std-residual>
   <err-obs>-0.708</err-obs> <err-adj>-0.324</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>42</to>
   <obs>18.1790500000000002</obs> <adj>18.1788643936333827</adj> <stdev>0.6648388419312390</stdev>
   <qrr>0.558</qrr> <f>33.516</f> <std-residual>0.248</std-residual>
   <err-obs>-0.333</err-obs> <err-adj>-0.147</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>43</to>
   <obs>18.1930399999999999</obs> <adj>18.1928434809936626</adj> <stdev>0.6630585181085842</stdev>
   <qrr>0.560</qrr> <f>33.694</f> <std-residual>0.263</std-residual>
   <err-obs>-0.351</err-obs> <err-adj>-0.154</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>44</to>
   <obs>18.1928400000000003</obs> <adj>18.1931321344743040</adj> <stdev>0.6633630585603895</stdev>
   <qrr>0.560</qrr> <f>33.664</f> <std-residual>0.390</std-residual>
   <err-obs>0.522</err-obs> <err-adj>0.230</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>45</to>
   <obs>18.1412499999999994</obs> <adj>18.1411566124333135</adj> <stdev>0.6744224054995990</stdev>
   <qrr>0.545</qrr> <f>32.558</f> <std-residual>0.126</std-residual>
   <err-obs>-0.171</err-obs> <err-adj>-0.078</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>212</to>
   <obs>44.2393399999999986</obs> <adj>44.2395489122149357</adj> <stdev>0.7109278724527384</stdev>
   <qrr>0.495</qrr> <f>28.907</f> <std-residual>0.297</std-residual>
   <err-obs>0.422</err-obs> <err-adj>0.213</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>213</to>
   <obs>44.3089599999999990</obs> <adj>44.3091337037887314</adj> <stdev>0.7109039314369834</stdev>
   <qrr>0.495</qrr> <f>28.910</f> <std-residual>0.247</std-residual>
   <err-obs>0.351</err-obs> <err-adj>0.177</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>214</to>
   <obs>44.1446499999999986</obs> <adj>44.1447638327664080</adj> <stdev>0.7108848283023120</stdev>
   <qrr>0.495</qrr> <f>28.912</f> <std-residual>0.162</std-residual>
   <err-obs>0.230</err-obs> <err-adj>0.116</err-adj>
   </slope-distance>
<zenith-angle> <from>4902</from> <to>201</to>
   <obs>95.7606999999999857</obs><adj>95.7602102471781222</adj> <stdev>2.2482446874004496</stdev>
   <qrr>3.945</qrr> <f>25.059</f> <std-residual>2.466</std-residual>
   <err-obs>-11.172</err-obs> <err-adj>-6.274</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>202</to>
   <obs>96.4520099999999871</obs><adj>96.4524846573577150</adj> <stdev>2.2481157185570684</stdev>
   <qrr>3.946</qrr> <f>25.063</f> <std-residual>2.389</std-residual>
   <err-obs>10.826</err-obs> <err-adj>6.079</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>203</to>
   <obs>100.7554299999999898</obs><adj>100.7551271382300655</adj> <stdev>2.2493386859543874</stdev>
   <qrr>3.940</qrr> <f>25.022</f> <std-residual>1.526</std-residual>
   <err-obs>-6.917</err-obs> <err-adj>-3.889</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>204</to>
   <obs>100.4032199999999904</obs><adj>100.4031201690319222</adj> <stdev>2.2561962179835664</stdev>
   <qrr>3.910</qrr> <f>24.793</f> <std-residual>0.505</std-residual>
   <err-obs>-2.298</err-obs> <err-adj>-1.300</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>31</to>
   <obs>98.7902799999999814</obs><adj>98.7901390784102205</adj> <stdev>2.6731022757683647</stdev>
   <qrr>1.855</qrr> <f>10.897</f> <std-residual>1.035</std-residual>
   <err-obs>-6.839</err-obs> <err-adj>-5.430</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>32</to>
   <obs>79.3939500000000038</obs><adj>79.3940771321709349</adj> <stdev>2.7915426137392880</stdev>
   <qrr>1.207</qrr> <f>6.949</f> <std-residual>1.157</std-residual>
   <err-obs>9.477</err-obs> <err-adj>8.206</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>33</to>
   <obs>72.0412000000000035</obs><adj>72.0411665759403235</adj> <stdev>2.9270031207019773</stdev>
   <qrr>0.433</qrr> <f>2.433</f> <std-residual>0.508</std-residual>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>34</to>
   <obs>76.2816799999999944</obs><adj>76.2817236760910617</adj> <stdev>2.8664909226905508</stdev>
   <qrr>0.783</qrr> <f>4.450</f> <std-residual>0.494</std-residual>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>35</to>
   <obs>105.5997899999999845</obs><adj>105.5998762402751652</adj> <stdev>2.7013688302346366</stdev>
   <qrr>1.703</qrr> <f>9.954</f> <std-residual>0.661</std-residual>
   <err-obs>4.559</err-obs> <err-adj>3.696</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>41</to>
   <obs>102.8845899999999887</obs><adj>102.8848610990264945</adj> <stdev>1.8692748042926413</stdev>
   <qrr>5.506</qrr> <f>37.691</f> <std-residual>1.155</std-residual>
   <err-obs>4.431</err-obs> <err-adj>1.720</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>42</to>
   <obs>92.6343700000000041</obs><adj>92.6342587840874216</adj> <stdev>2.0518563273202748</stdev>
   <qrr>4.790</qrr> <f>31.605</f> <std-residual>0.508</std-residual>
   <err-obs>-2.090</err-obs> <err-adj>-0.978</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>43</to>
   <obs>90.7965800000000058</obs><adj>90.7962433063903234</adj> <stdev>2.1477397897052524</stdev>
   <qrr>4.387</qrr> <f>28.409</f> <std-residual>1.607</std-residual>
   <err-obs>-6.907</err-obs> <err-adj>-3.540</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>44</to>
   <obs>92.4314299999999918</obs><adj>92.4314880264239918</adj> <stdev>2.0618161923860332</stdev>
   <qrr>4.749</qrr> <f>31.273</f> <std-residual>0.266</std-residual>
   <err-obs>1.100</err-obs> <err-adj>0.519</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>45</to>
   <obs>103.8244699999999909</obs><adj>103.8243681749978151</adj> <stdev>1.8866126624295414</stdev>
   <qrr>5.441</qrr> <f>37.113</f> <std-residual>0.437</std-residual>
   <err-obs>-1.684</err-obs> <err-adj>-0.666</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>212</to>
   <obs>97.6250899999999859</obs><adj>97.6250917775960545</adj> <stdev>1.9896504934691832</stdev>
   <qrr>5.041</qrr> <f>33.678</f> <std-residual>0.008</std-residual>
   <err-obs>0.032</err-obs> <err-adj>0.014</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>213</to>
   <obs>97.8214899999999830</obs><adj>97.8217884843816989</adj> <stdev>1.9897445162521454</stdev>
   <qrr>5.041</qrr> <f>33.675</f> <std-residual>1.329</std-residual>
   <err-obs>5.329</err-obs> <err-adj>2.344</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>214</to>
   <obs>102.2431600000000032</obs><adj>102.2433511064552647</adj> <stdev>1.9884612802550463</stdev>
   <qrr>5.046</qrr> <f>33.718</f> <std-residual>0.851</std-residual>
   <err-obs>3.409</err-obs> <err-adj>1.497</err-adj>
   </zenith-angle>

</observations>

</gama-local-adjustment>
