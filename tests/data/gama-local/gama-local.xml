<?xml version="1.0" ?>

<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Frantisek Charamza: GEODET/PC, User's Guide, Zdiby 1990
-------------------------------------------------------
example: page 238, Appendix B

variant: two fixed points, others adjusted
</description>

<network-general-parameters
   gama-local-version="1.13a"
   gama-local-algorithm="gso"
   gama-local-compiler="GNU g++"
   epoch="0.0000000"
   axes-xy="sw"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>10</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>2</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>23</distances>
   <directions>46</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
</observations-summary>

<project-equations>
   <equations>69</equations>
   <unknowns>32</unknowns>
   <degrees-of-freedom>37</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>3.4356008e+03</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>9.6360820e+00</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.964</ratio>
   <lower>0.773</lower>
   <upper>1.227</upper>
   <passed/>

   <confidence-scale>2.0261925e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>1</id> <x>1054980.484000</x> <y>644498.590000</y> </point>
   <point> <id>2</id> <x>1054933.801000</x> <y>643654.101000</y> </point>
</fixed>

<approximate>
   <point> <id>403</id> <x>1054612.601384</x> <y>644373.599583</y> </point>
   <point> <id>407</id> <x>1054821.173985</x> <y>644025.971574</y> </point>
   <point> <id>409</id> <x>1054703.677265</x> <y>643769.617359</y> </point>
   <point> <id>411</id> <x>1054614.594126</x> <y>643487.049865</y> </point>
   <point> <id>413</id> <x>1054700.749344</x> <y>643249.951967</y> </point>
   <point> <id>416</id> <x>1054931.434868</x> <y>643315.194253</y> </point>
   <point> <id>418</id> <x>1055216.478947</x> <y>643580.479925</y> </point>
   <point> <id>420</id> <x>1055139.908201</x> <y>643814.894020</y> </point>
   <point> <id>422</id> <x>1055167.227473</x> <y>644041.461188</y> </point>
   <point> <id>424</id> <x>1055205.411979</x> <y>644318.244252</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>403</id> <x>1054612.5952165836934000</x> <y>644373.6084815649082884</y> </point>
   <point> <id>407</id> <x>1054821.1631435942836106</x> <y>644025.9754207303049043</y> </point>
   <point> <id>409</id> <x>1054703.6703003484290093</x> <y>643769.6181532434420660</y> </point>
   <point> <id>411</id> <x>1054614.5887163816951215</x> <y>643487.0454972716979682</y> </point>
   <point> <id>413</id> <x>1054700.7435438758693635</x> <y>643249.9472561457660049</y> </point>
   <point> <id>416</id> <x>1054931.4336934285238385</x> <y>643315.1935145920142531</y> </point>
   <point> <id>418</id> <x>1055216.4723469212185591</x> <y>643580.4869949516141787</y> </point>
   <point> <id>420</id> <x>1055139.8988612296525389</x> <y>643814.8945506674936041</y> </point>
   <point> <id>422</id> <x>1055167.2223731880076230</x> <y>644041.4614194186870009</y> </point>
   <point> <id>424</id> <x>1055205.4114224002696574</x> <y>644318.2429975247941911</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>1</id> <approx>296.484371</approx> <adj>296.483454</adj> </orientation>
   <orientation> <id>2</id> <approx>96.484371</approx> <adj>96.485079</adj> </orientation>
   <orientation> <id>403</id> <approx>20.850571</approx> <adj>20.848618</adj> </orientation>
   <orientation> <id>407</id> <approx>79.302308</approx> <adj>79.301645</adj> </orientation>
   <orientation> <id>409</id> <approx>370.382771</approx> <adj>370.383463</adj> </orientation>
   <orientation> <id>411</id> <approx>30.693400</approx> <adj>30.693917</adj> </orientation>
   <orientation> <id>413</id> <approx>122.188700</approx> <adj>122.188818</adj> </orientation>
   <orientation> <id>416</id> <approx>99.554377</approx> <adj>99.555387</adj> </orientation>
   <orientation> <id>418</id> <approx>183.780368</approx> <adj>183.781678</adj> </orientation>
   <orientation> <id>420</id> <approx>242.177174</approx> <adj>242.178679</adj> </orientation>
   <orientation> <id>422</id> <approx>265.476216</approx> <adj>265.475326</adj> </orientation>
   <orientation> <id>424</id> <approx>156.976001</approx> <adj>156.975318</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>32</dim> <band>31</band>
<flt>1.3819516e+01</flt> <flt>1.6969554e+00</flt> <flt>3.6591884e+00</flt>
<flt>6.7284699e-01</flt> <flt>1.2860799e+00</flt> <flt>1.2200017e+00</flt>
<flt>-6.5281468e-01</flt> <flt>1.7278871e+00</flt> <flt>-1.9501234e+00</flt>
<flt>1.2464360e+00</flt> <flt>-1.5959155e+00</flt> <flt>5.1750799e-02</flt>
<flt>-2.1605627e-01</flt> <flt>-1.2667509e+00</flt> <flt>8.3829988e-01</flt>
<flt>-7.6848088e-01</flt> <flt>1.5363523e+00</flt> <flt>-4.2209410e-01</flt>
<flt>1.1789269e+00</flt> <flt>1.3496961e-01</flt> <flt>2.4584278e+00</flt>
<flt>-3.0123595e+00</flt> <flt>-4.9287272e+00</flt> <flt>-4.7271130e+00</flt>
<flt>-4.6028748e+00</flt> <flt>-3.6074910e+00</flt> <flt>-3.4003759e+00</flt>
<flt>-3.2046109e+00</flt> <flt>-2.9639843e+00</flt> <flt>-2.5119112e+00</flt>
<flt>-6.4088867e-01</flt> <flt>1.4206068e+00</flt> <flt>1.8152971e+01</flt>
<flt>-1.4453023e+00</flt> <flt>3.2698018e+00</flt> <flt>-1.6455645e+00</flt>
<flt>1.0925639e+00</flt> <flt>-6.5727954e-01</flt> <flt>1.7380474e-01</flt>
<flt>-3.4722700e-01</flt> <flt>1.0096574e-01</flt> <flt>-2.0665753e-01</flt>
<flt>1.8586269e-01</flt> <flt>-3.4154356e-01</flt> <flt>2.3371670e-01</flt>
<flt>-7.7656380e-01</flt> <flt>9.4254359e-02</flt> <flt>-1.1201833e+00</flt>
<flt>1.2514053e-01</flt> <flt>-8.8815336e-01</flt> <flt>-1.1474347e+00</flt>
<flt>-6.9658266e+00</flt> <flt>2.5179233e-01</flt> <flt>-2.1762048e+01</flt>
<flt>-4.5574053e+00</flt> <flt>1.2222999e+00</flt> <flt>7.1976260e-01</flt>
<flt>3.9398729e-01</flt> <flt>8.2607810e-02</flt> <flt>5.6404585e-01</flt>
<flt>1.1618563e+00</flt> <flt>-1.1185300e+00</flt> <flt>-2.0617988e+00</flt>
<flt>7.0145318e+00</flt> <flt>4.4910254e-03</flt> <flt>3.4799163e+00</flt>
<flt>1.2615682e+00</flt> <flt>-3.9605489e-01</flt> <flt>2.6115181e+00</flt>
<flt>-2.6710816e+00</flt> <flt>1.9039829e+00</flt> <flt>-2.2585514e+00</flt>
<flt>-1.5832893e-02</flt> <flt>-1.4779328e-01</flt> <flt>-2.0112691e+00</flt>
<flt>1.5617636e+00</flt> <flt>-1.1215285e+00</flt> <flt>2.6830889e+00</flt>
<flt>-3.2397917e-01</flt> <flt>1.8513333e+00</flt> <flt>3.9793906e-01</flt>
<flt>3.7881738e+00</flt> <flt>-4.8238338e+00</flt> <flt>4.9302900e+00</flt>
<flt>-1.1025471e+00</flt> <flt>-7.9663274e+00</flt> <flt>-6.2203900e+00</flt>
<flt>-5.6048490e+00</flt> <flt>-4.9581341e+00</flt> <flt>-4.6568509e+00</flt>
<flt>-4.0802072e+00</flt> <flt>-2.8204842e-01</flt> <flt>2.6725071e+00</flt>
<flt>5.4126151e+00</flt> <flt>-8.8238588e-01</flt> <flt>1.8348277e+00</flt>
<flt>-7.7366686e-01</flt> <flt>9.8980957e-01</flt> <flt>-1.0480221e+00</flt>
<flt>7.1132306e-01</flt> <flt>-7.9134724e-01</flt> <flt>2.6893549e-01</flt>
<flt>-2.3589689e-01</flt> <flt>-2.2903344e-01</flt> <flt>-1.1736653e-01</flt>
<flt>1.1983675e-01</flt> <flt>4.9754760e-02</flt> <flt>1.2857993e+00</flt>
<flt>6.6305113e-04</flt> <flt>2.7003009e-01</flt> <flt>-1.1534320e+00</flt>
<flt>-1.0824002e+00</flt> <flt>-1.9434489e+00</flt> <flt>-1.9966006e+00</flt>
<flt>-2.5386527e-01</flt> <flt>-8.5990211e-01</flt> <flt>-1.1033410e+00</flt>
<flt>-1.2886469e+00</flt> <flt>-7.9925701e-01</flt> <flt>-7.9359212e-02</flt>
<flt>-1.2597922e+00</flt> <flt>1.3031484e-01</flt> <flt>7.1093721e+00</flt>
<flt>2.8037138e-01</flt> <flt>2.2598716e+00</flt> <flt>1.5215618e+00</flt>
<flt>1.5153075e-01</flt> <flt>1.1989788e+00</flt> <flt>-2.4491947e-01</flt>
<flt>-9.4216126e-02</flt> <flt>2.6834931e-01</flt> <flt>-9.9642712e-01</flt>
<flt>9.3500584e-01</flt> <flt>-5.1642146e-01</flt> <flt>1.3990215e+00</flt>
<flt>-1.1310618e-01</flt> <flt>9.0404728e-01</flt> <flt>3.1032862e-01</flt>
<flt>2.2395567e+00</flt> <flt>-2.5809460e+00</flt> <flt>3.4008026e+00</flt>
<flt>2.2080274e+00</flt> <flt>-4.2967684e+00</flt> <flt>-5.2917714e+00</flt>
<flt>-4.1483593e+00</flt> <flt>-2.4365098e+00</flt> <flt>-1.8754228e+00</flt>
<flt>-1.8544581e+00</flt> <flt>3.0552827e-01</flt> <flt>1.5162379e+00</flt>
<flt>8.5599764e+00</flt> <flt>-3.3313181e+00</flt> <flt>6.2130919e+00</flt>
<flt>-6.4091031e+00</flt> <flt>4.3941367e+00</flt> <flt>-4.9208437e+00</flt>
<flt>1.0005942e+00</flt> <flt>-1.1975535e+00</flt> <flt>-2.6853532e+00</flt>
<flt>6.6019734e-01</flt> <flt>-1.5944637e+00</flt> <flt>1.3033059e+00</flt>
<flt>-3.5392851e-01</flt> <flt>9.7667938e-01</flt> <flt>-1.9148190e-01</flt>
<flt>4.2560794e-01</flt> <flt>-6.9985498e+00</flt> <flt>-1.9814063e-01</flt>
<flt>-2.7555061e+00</flt> <flt>-1.1150031e+01</flt> <flt>-9.1601717e+00</flt>
<flt>-9.3074321e+00</flt> <flt>-9.2481809e+00</flt> <flt>-6.7710026e+00</flt>
<flt>-3.6168979e+00</flt> <flt>-1.0093138e+00</flt> <flt>9.0352087e-01</flt>
<flt>9.7196607e+00</flt> <flt>-4.0870112e+00</flt> <flt>1.2033935e+01</flt>
<flt>-2.1485193e+00</flt> <flt>7.9478806e+00</flt> <flt>5.6265197e-01</flt>
<flt>2.1391372e+00</flt> <flt>3.1862083e+00</flt> <flt>-1.7419010e-01</flt>
<flt>1.8475030e+00</flt> <flt>-9.0337372e-01</flt> <flt>6.8161174e-01</flt>
<flt>-7.5928416e-01</flt> <flt>3.6892709e-01</flt> <flt>-1.2941426e-01</flt>
<flt>6.0517921e+00</flt> <flt>4.6366251e-01</flt> <flt>2.3293015e+00</flt>
<flt>9.4954523e+00</flt> <flt>1.0756094e+01</flt> <flt>8.5203375e+00</flt>
<flt>1.0034715e+01</flt> <flt>8.0848408e+00</flt> <flt>4.0628209e+00</flt>
<flt>9.5193783e-01</flt> <flt>-4.1791190e-01</flt> <flt>1.6626592e+01</flt>
<flt>-1.2080895e+01</flt> <flt>1.1797942e+01</flt> <flt>-9.1182955e+00</flt>
<flt>3.5436416e+00</flt> <flt>-1.9605282e+00</flt> <flt>-4.4522257e+00</flt>
<flt>1.3233268e+00</flt> <flt>-2.5747729e+00</flt> <flt>2.3434199e+00</flt>
<flt>-8.4385532e-01</flt> <flt>1.7005322e+00</flt> <flt>-2.4375033e-01</flt>
<flt>1.5421653e+00</flt> <flt>-1.0920781e+01</flt> <flt>1.2451404e+00</flt>
<flt>-2.0910617e+00</flt> <flt>-1.3595953e+01</flt> <flt>-2.3817787e+01</flt>
<flt>-2.3177672e+01</flt> <flt>-2.0624337e+01</flt> <flt>-1.2524026e+01</flt>
<flt>-6.2455991e+00</flt> <flt>-1.0013731e+00</flt> <flt>1.7834928e+00</flt>
<flt>3.1153569e+01</flt> <flt>-1.0315533e+01</flt> <flt>1.7754835e+01</flt>
<flt>7.4808366e-01</flt> <flt>4.1088120e+00</flt> <flt>7.9614519e+00</flt>
<flt>-1.0854306e+00</flt> <flt>4.2631934e+00</flt> <flt>-2.7923895e+00</flt>
<flt>1.4861532e+00</flt> <flt>-2.1496160e+00</flt> <flt>5.8304298e-01</flt>
<flt>-1.5731422e+00</flt> <flt>1.4262503e+01</flt> <flt>-1.0131200e+00</flt>
<flt>3.1687485e+00</flt> <flt>1.7614714e+01</flt> <flt>3.2098525e+01</flt>
<flt>4.2412335e+01</flt> <flt>2.9965259e+01</flt> <flt>1.9530356e+01</flt>
<flt>9.7743134e+00</flt> <flt>1.7138301e+00</flt> <flt>-1.8484394e+00</flt>
<flt>1.7920479e+01</flt> <flt>-8.1577410e+00</flt> <flt>6.3349473e+00</flt>
<flt>-1.8526929e+00</flt> <flt>-2.8518098e+00</flt> <flt>1.0265417e+00</flt>
<flt>-1.7661750e+00</flt> <flt>1.7699253e+00</flt> <flt>-5.9068741e-01</flt>
<flt>1.2707028e+00</flt> <flt>-1.6002305e-01</flt> <flt>1.1634557e+00</flt>
<flt>-8.0655806e+00</flt> <flt>9.3946108e-01</flt> <flt>-1.4444645e+00</flt>
<flt>-9.1979048e+00</flt> <flt>-1.4877634e+01</flt> <flt>-2.2629047e+01</flt>
<flt>-1.9532298e+01</flt> <flt>-1.0995109e+01</flt> <flt>-4.8436966e+00</flt>
<flt>-7.0471295e-01</flt> <flt>1.3702337e+00</flt> <flt>1.7467037e+01</flt>
<flt>5.5470017e-01</flt> <flt>4.3731773e+00</flt> <flt>6.9178670e+00</flt>
<flt>-6.8264088e-01</flt> <flt>3.8190755e+00</flt> <flt>-2.3264514e+00</flt>
<flt>1.3318332e+00</flt> <flt>-1.8267257e+00</flt> <flt>5.3477250e-01</flt>
<flt>-1.3318105e+00</flt> <flt>1.2221569e+01</flt> <flt>-9.4263851e-01</flt>
<flt>2.4127973e+00</flt> <flt>1.2887684e+01</flt> <flt>2.1852769e+01</flt>
<flt>2.3279768e+01</flt> <flt>2.5126541e+01</flt> <flt>1.8027526e+01</flt>
<flt>8.9894921e+00</flt> <flt>1.5789857e+00</flt> <flt>-1.4890630e+00</flt>
<flt>8.1224248e+00</flt> <flt>-4.6396139e-01</flt> <flt>2.3358745e+00</flt>
<flt>5.2248670e-02</flt> <flt>6.5244488e-01</flt> <flt>-4.2474738e-02</flt>
<flt>1.9626163e-01</flt> <flt>-5.8356798e-02</flt> <flt>8.0128224e-02</flt>
<flt>-5.7488714e-02</flt> <flt>-4.0115442e-02</flt> <flt>-1.4248056e-01</flt>
<flt>-2.4717975e-01</flt> <flt>-1.0841292e+00</flt> <flt>1.1409348e+00</flt>
<flt>3.7764337e+00</flt> <flt>1.7385008e+00</flt> <flt>-3.4546179e-01</flt>
<flt>4.5572054e-01</flt> <flt>4.3448936e-02</flt> <flt>2.8559895e-02</flt>
<flt>8.1593149e+00</flt> <flt>1.3939787e+00</flt> <flt>2.8494271e+00</flt>
<flt>2.4625975e+00</flt> <flt>6.1968185e-01</flt> <flt>9.0798799e-01</flt>
<flt>-3.5395514e-02</flt> <flt>6.2283184e-01</flt> <flt>5.0795774e-01</flt>
<flt>2.9411609e+00</flt> <flt>2.9663364e-01</flt> <flt>8.4682627e-01</flt>
<flt>2.8112774e+00</flt> <flt>4.5295662e+00</flt> <flt>4.0611580e+00</flt>
<flt>3.4473045e+00</flt> <flt>5.8672825e+00</flt> <flt>6.0966971e+00</flt>
<flt>2.0355983e+00</flt> <flt>1.2069521e+00</flt> <flt>1.2720898e+01</flt>
<flt>-1.3677960e+00</flt> <flt>4.4942858e+00</flt> <flt>-2.5143141e+00</flt>
<flt>1.3820881e+00</flt> <flt>-1.8643820e+00</flt> <flt>4.9196295e-01</flt>
<flt>-1.4848776e+00</flt> <flt>9.3943624e+00</flt> <flt>-1.2033587e+00</flt>
<flt>1.3878633e+00</flt> <flt>7.0483490e+00</flt> <flt>1.1420154e+01</flt>
<flt>1.3357931e+01</flt> <flt>1.4809063e+01</flt> <flt>1.9849178e+01</flt>
<flt>8.7287310e+00</flt> <flt>1.0199706e+00</flt> <flt>-1.7359524e+00</flt>
<flt>6.1932013e+00</flt> <flt>3.8469882e-01</flt> <flt>4.0013411e+00</flt>
<flt>2.8195425e-01</flt> <flt>2.0756979e+00</flt> <flt>6.1821619e-01</flt>
<flt>2.4857596e+00</flt> <flt>-2.8580318e+00</flt> <flt>1.5767116e+00</flt>
<flt>-8.6909532e-02</flt> <flt>-2.4050149e+00</flt> <flt>-2.4336730e+00</flt>
<flt>-2.5989160e+00</flt> <flt>-3.0246938e+00</flt> <flt>-5.5211519e+00</flt>
<flt>-4.0375506e+00</flt> <flt>2.2627081e+00</flt> <flt>4.1916807e+00</flt>
<flt>8.0266069e+00</flt> <flt>-1.2124362e+00</flt> <flt>2.1840730e+00</flt>
<flt>-1.2599693e+00</flt> <flt>1.0354273e+00</flt> <flt>-4.5909752e-01</flt>
<flt>5.9029293e+00</flt> <flt>-5.0301579e-01</flt> <flt>1.2986563e+00</flt>
<flt>4.1426887e+00</flt> <flt>6.0299217e+00</flt> <flt>6.4639287e+00</flt>
<flt>6.6114011e+00</flt> <flt>6.4025705e+00</flt> <flt>6.5252785e+00</flt>
<flt>1.7371367e+00</flt> <flt>-1.0349226e-01</flt> <flt>7.0505303e+00</flt>
<flt>-1.7131523e-01</flt> <flt>4.4345650e+00</flt> <flt>4.0785535e-01</flt>
<flt>4.1864229e+00</flt> <flt>-4.9188004e+00</flt> <flt>2.5185374e+00</flt>
<flt>-6.1912145e-01</flt> <flt>-4.5454082e+00</flt> <flt>-4.9191474e+00</flt>
<flt>-4.9713616e+00</flt> <flt>-5.1198917e+00</flt> <flt>-6.8480613e+00</flt>
<flt>-8.5870958e+00</flt> <flt>-6.1422611e-01</flt> <flt>6.4565408e+00</flt>
<flt>6.2606576e+00</flt> <flt>-1.4560034e+00</flt> <flt>3.2197525e+00</flt>
<flt>1.0101863e+00</flt> <flt>2.1404686e+00</flt> <flt>3.2660957e-01</flt>
<flt>2.2294815e+00</flt> <flt>1.6092577e+00</flt> <flt>2.0283898e+00</flt>
<flt>2.1244391e+00</flt> <flt>2.1687805e+00</flt> <flt>2.0661030e+00</flt>
<flt>2.4271756e+00</flt> <flt>4.2587689e+00</flt> <flt>2.7442680e+00</flt>
<flt>9.7491511e+00</flt> <flt>-2.3001387e+00</flt> <flt>3.6650186e+00</flt>
<flt>-3.5829773e+00</flt> <flt>1.8114265e+00</flt> <flt>-9.5792181e-01</flt>
<flt>-3.2997695e+00</flt> <flt>-3.6146292e+00</flt> <flt>-3.6488161e+00</flt>
<flt>-3.7115573e+00</flt> <flt>-4.5910638e+00</flt> <flt>-5.9307459e+00</flt>
<flt>-4.7130915e+00</flt> <flt>-1.3771943e+00</flt> <flt>1.2704462e+01</flt>
<flt>4.5977988e+00</flt> <flt>6.6291198e-01</flt> <flt>1.6753030e+00</flt>
<flt>1.3574856e+00</flt> <flt>1.6235280e-01</flt> <flt>5.1506113e-01</flt>
<flt>6.1427958e-01</flt> <flt>6.7231668e-01</flt> <flt>4.5005874e-01</flt>
<flt>6.4995340e-01</flt> <flt>3.9393305e+00</flt> <flt>1.3887780e+01</flt>
<flt>2.5696333e+01</flt> <flt>-3.2011958e+00</flt> <flt>9.2946561e+00</flt>
<flt>1.0845469e+00</flt> <flt>-4.5546790e+00</flt> <flt>-3.8358271e+00</flt>
<flt>-3.5225071e+00</flt> <flt>-3.2621595e+00</flt> <flt>-4.0952720e+00</flt>
<flt>-4.8334320e+00</flt> <flt>6.3792486e-01</flt> <flt>7.6388128e+00</flt>
<flt>2.6100297e+01</flt> <flt>-2.7478378e+00</flt> <flt>3.0520685e+00</flt>
<flt>1.6239973e+01</flt> <flt>2.1576149e+01</flt> <flt>2.1958972e+01</flt>
<flt>2.2163811e+01</flt> <flt>2.0028718e+01</flt> <flt>1.2365448e+01</flt>
<flt>1.9118762e+00</flt> <flt>-3.6411899e+00</flt> <flt>7.6652987e+01</flt>
<flt>5.7642231e+00</flt> <flt>-5.0221283e+00</flt> <flt>-3.9064443e+00</flt>
<flt>-3.2909039e+00</flt> <flt>-2.6432225e+00</flt> <flt>-2.9092076e+00</flt>
<flt>-3.1205974e+00</flt> <flt>8.8328116e-01</flt> <flt>3.7021774e+00</flt>
<flt>2.3437714e+01</flt> <flt>3.6555838e+00</flt> <flt>2.6206985e+00</flt>
<flt>3.0770384e+00</flt> <flt>3.6937680e+00</flt> <flt>3.1520306e+00</flt>
<flt>2.2571674e+00</flt> <flt>2.5423304e+00</flt> <flt>7.5432353e-01</flt>
<flt>5.6627381e+01</flt> <flt>2.6060039e+01</flt> <flt>2.3598824e+01</flt>
<flt>2.2902212e+01</flt> <flt>1.7498465e+01</flt> <flt>1.0589612e+01</flt>
<flt>1.3937117e+00</flt> <flt>-3.7702184e+00</flt> <flt>7.1933186e+01</flt>
<flt>5.3331690e+01</flt> <flt>4.2264879e+01</flt> <flt>2.6526319e+01</flt>
<flt>1.4059827e+01</flt> <flt>1.9700466e+00</flt> <flt>-3.7606489e+00</flt>
<flt>1.2750747e+02</flt> <flt>5.3031946e+01</flt> <flt>2.8382033e+01</flt>
<flt>1.4431966e+01</flt> <flt>2.0360087e+00</flt> <flt>-3.7186454e+00</flt>
<flt>7.1273783e+01</flt> <flt>3.1789755e+01</flt> <flt>1.4666009e+01</flt>
<flt>1.9461995e+00</flt> <flt>-3.8066706e+00</flt> <flt>7.1459358e+01</flt>
<flt>2.0505492e+01</flt> <flt>9.3240073e-01</flt> <flt>-5.5819444e+00</flt>
<flt>4.9766241e+01</flt> <flt>2.5412928e+00</flt> <flt>-6.8108081e+00</flt>
<flt>2.5230700e+01</flt> <flt>4.7142315e+00</flt> <flt>6.8014509e+01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>6</ind>
<ind>7</ind>
<ind>8</ind>
<ind>9</ind>
<ind>11</ind>
<ind>12</ind>
<ind>13</ind>
<ind>14</ind>
<ind>25</ind>
<ind>26</ind>
<ind>15</ind>
<ind>16</ind>
<ind>17</ind>
<ind>18</ind>
<ind>19</ind>
<ind>20</ind>
<ind>2</ind>
<ind>3</ind>
<ind>4</ind>
<ind>5</ind>
<ind>1</ind>
<ind>10</ind>
<ind>21</ind>
<ind>22</ind>
<ind>23</ind>
<ind>24</ind>
<ind>27</ind>
<ind>28</ind>
<ind>29</ind>
<ind>30</ind>
<ind>31</ind>
<ind>32</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>1</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>0.0009170368334139</adj> <stdev>5.0691550278733359</stdev>
   <qrr>0.723</qrr> <f>47.394</f> <std-residual>1.119</std-residual>
   <err-obs>12.679</err-obs> <err-adj>3.509</err-adj>
   </direction>
<direction> <from>1</from> <to>422</to>
   <obs>28.2057000000000002</obs> <adj>28.2056127218121127</adj> <stdev>5.1039213023854657</stdev>
   <qrr>0.719</qrr> <f>47.033</f> <std-residual>0.107</std-residual>
   <err-obs>-1.213</err-obs> <err-adj>-0.340</err-adj>
   </direction>
<direction> <from>1</from> <to>424</to>
   <obs>60.4905999999999935</obs> <adj>60.4913587558103245</adj> <stdev>6.7149491929689091</stdev>
   <qrr>0.514</qrr> <f>30.315</f> <std-residual>1.098</std-residual>
   <err-obs>14.750</err-obs> <err-adj>7.163</err-adj>
   </direction>
<direction> <from>1</from> <to>403</to>
   <obs>324.3661999999999352</obs> <adj>324.3654113563725900</adj> <stdev>6.8005195098650786</stdev>
   <qrr>0.502</qrr> <f>29.427</f> <std-residual>1.155</std-residual>
   <err-obs>-15.712</err-obs> <err-adj>-7.826</err-adj>
   </direction>
<direction> <from>1</from> <to>407</to>
   <obs>382.8181999999999334</obs> <adj>382.8174001291714603</adj> <stdev>5.1720100104555815</stdev>
   <qrr>0.712</qrr> <f>46.327</f> <std-residual>0.984</std-residual>
   <err-obs>-11.235</err-obs> <err-adj>-3.237</err-adj>
   </direction>
<distance> <from>1</from> <to>2</to>
   <obs>845.7770000000000437</obs> <adj>845.7783241546808313</adj> <stdev>0.0000000000000000</stdev>
   <qrr>0.250</qrr> <f>100.000</f> <std-residual>0.275</std-residual>
   <err-obs>1.324</err-obs> <err-adj>0.000</err-adj>
   </distance>
<distance> <from>1</from> <to>422</to>
   <obs>493.7930000000000064</obs> <adj>493.7993106350820653</adj> <stdev>2.5482491630039670</stdev>
   <qrr>0.180</qrr> <f>47.110</f> <std-residual>1.543</std-residual>
   <err-obs>8.762</err-obs> <err-adj>2.451</err-adj>
   </distance>
<distance> <from>1</from> <to>424</to>
   <obs>288.3009999999999877</obs> <adj>288.3008613369208888</adj> <stdev>3.6263934562279099</stdev>
   <qrr>0.108</qrr> <f>24.733</f> <std-residual>0.044</std-residual>
   <err-obs>-0.320</err-obs> <err-adj>-0.181</err-adj>
   </distance>
<distance> <from>1</from> <to>403</to>
   <obs>388.5360000000000014</obs> <adj>388.5389772024190620</adj> <stdev>3.9117447936555534</stdev>
   <qrr>0.085</qrr> <f>18.810</f> <std-residual>1.058</std-residual>
   <err-obs>8.735</err-obs> <err-adj>5.758</err-adj>
   </distance>
<distance> <from>1</from> <to>407</to>
   <obs>498.7500000000000000</obs> <adj>498.7461034352031675</adj> <stdev>2.3619434759620099</stdev>
   <qrr>0.190</qrr> <f>50.977</f> <std-residual>0.928</std-residual>
   <err-obs>-5.129</err-obs> <err-adj>-1.233</err-adj>
   </distance>
<direction> <from>2</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9992915754417027</adj> <stdev>5.1088450232372953</stdev>
   <qrr>0.719</qrr> <f>46.982</f> <std-residual>0.867</std-residual>
   <err-obs>-9.854</err-obs> <err-adj>-2.770</err-adj>
   </direction>
<direction> <from>2</from> <to>407</to>
   <obs>22.2376000000000005</obs> <adj>22.2384216468703748</adj> <stdev>5.3309940966256955</stdev>
   <qrr>0.694</qrr> <f>44.677</f> <std-residual>1.024</std-residual>
   <err-obs>11.840</err-obs> <err-adj>3.624</err-adj>
   </direction>
<direction> <from>2</from> <to>409</to>
   <obs>73.8983999999999810</obs> <adj>73.8982886772411263</adj> <stdev>6.4312793317781214</stdev>
   <qrr>0.555</qrr> <f>33.258</f> <std-residual>0.155</std-residual>
   <err-obs>-2.007</err-obs> <err-adj>-0.894</err-adj>
   </direction>
<direction> <from>2</from> <to>411</to>
   <obs>134.2090000000000032</obs> <adj>134.2090466618194853</adj> <stdev>6.3048992201213423</stdev>
   <qrr>0.572</qrr> <f>34.570</f> <std-residual>0.064</std-residual>
   <err-obs>0.816</err-obs> <err-adj>0.349</err-adj>
   </direction>
<direction> <from>2</from> <to>416</to>
   <obs>203.0706000000000131</obs> <adj>203.0702422257760134</adj> <stdev>6.4643730807300104</stdev>
   <qrr>0.550</qrr> <f>32.915</f> <std-residual>0.501</std-residual>
   <err-obs>-6.505</err-obs> <err-adj>-2.928</err-adj>
   </direction>
<direction> <from>2</from> <to>418</to>
   <obs>287.2950999999999908</obs> <adj>287.2961504180519228</adj> <stdev>6.7467021698814733</stdev>
   <qrr>0.510</qrr> <f>29.985</f> <std-residual>1.527</std-residual>
   <err-obs>20.605</err-obs> <err-adj>10.101</err-adj>
   </direction>
<direction> <from>2</from> <to>420</to>
   <obs>345.6927999999999201</obs> <adj>345.6934358383950325</adj> <stdev>6.0122063285878138</stdev>
   <qrr>0.611</qrr> <f>37.607</f> <std-residual>0.844</std-residual>
   <err-obs>10.411</err-obs> <err-adj>4.053</err-adj>
   </direction>
<direction> <from>2</from> <to>422</to>
   <obs>368.9907999999999788</obs> <adj>368.9894229564042121</adj> <stdev>4.9982896982654825</stdev>
   <qrr>0.731</qrr> <f>48.129</f> <std-residual>1.671</std-residual>
   <err-obs>-18.839</err-obs> <err-adj>-5.069</err-adj>
   </direction>
<distance> <from>2</from> <to>407</to>
   <obs>388.5620000000000118</obs> <adj>388.5587103686383443</adj> <stdev>2.3547224243149296</stdev>
   <qrr>0.190</qrr> <f>51.127</f> <std-residual>0.783</std-residual>
   <err-obs>-4.322</err-obs> <err-adj>-1.032</err-adj>
   </distance>
<distance> <from>2</from> <to>409</to>
   <obs>257.4979999999999905</obs> <adj>257.4963137790070959</adj> <stdev>2.6788990467041733</stdev>
   <qrr>0.173</qrr> <f>44.399</f> <std-residual>0.421</std-residual>
   <err-obs>-2.441</err-obs> <err-adj>-0.755</err-adj>
   </distance>
<distance> <from>2</from> <to>411</to>
   <obs>360.2819999999999823</obs> <adj>360.2832538472917463</adj> <stdev>2.8011734971289792</stdev>
   <qrr>0.165</qrr> <f>41.861</f> <std-residual>0.320</std-residual>
   <err-obs>1.894</err-obs> <err-adj>0.640</err-adj>
   </distance>
<distance> <from>2</from> <to>416</to>
   <obs>338.9189999999999827</obs> <adj>338.9157532552932253</adj> <stdev>2.8514251450680734</stdev>
   <qrr>0.162</qrr> <f>40.818</f> <std-residual>0.836</std-residual>
   <err-obs>-4.997</err-obs> <err-adj>-1.750</err-adj>
   </distance>
<distance> <from>2</from> <to>418</to>
   <obs>292.0939999999999941</obs> <adj>292.0994900418432394</adj> <stdev>2.7873096006926885</stdev>
   <qrr>0.166</qrr> <f>42.148</f> <std-residual>1.397</std-residual>
   <err-obs>8.252</err-obs> <err-adj>2.762</err-adj>
   </distance>
<distance> <from>2</from> <to>420</to>
   <obs>261.4080000000000155</obs> <adj>261.4017871050666031</adj> <stdev>2.6944404993499376</stdev>
   <qrr>0.172</qrr> <f>44.076</f> <std-residual>1.555</std-residual>
   <err-obs>-9.040</err-obs> <err-adj>-2.827</err-adj>
   </distance>
<distance> <from>2</from> <to>422</to>
   <obs>452.2490000000000236</obs> <adj>452.2539463321688231</adj> <stdev>2.5138834028707686</stdev>
   <qrr>0.182</qrr> <f>47.824</f> <std-residual>1.203</std-residual>
   <err-obs>6.797</err-obs> <err-adj>1.850</err-adj>
   </distance>
<direction> <from>403</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>0.0002473301756452</adj> <stdev>7.6864323746765120</stdev>
   <qrr>0.364</qrr> <f>20.233</f> <std-residual>0.426</std-residual>
   <err-obs>6.800</err-obs> <err-adj>4.327</err-adj>
   </direction>
<direction> <from>403</from> <to>407</to>
   <obs>313.5541999999999234</obs> <adj>313.5539526698242980</adj> <stdev>7.6864323746765120</stdev>
   <qrr>0.364</qrr> <f>20.233</f> <std-residual>0.426</std-residual>
   <err-obs>-6.800</err-obs> <err-adj>-4.327</err-adj>
   </direction>
<distance> <from>403</from> <to>407</to>
   <obs>405.4030000000000200</obs> <adj>405.4002036496064534</adj> <stdev>3.7301442119989003</stdev>
   <qrr>0.100</qrr> <f>22.580</f> <std-residual>0.917</std-residual>
   <err-obs>-6.980</err-obs> <err-adj>-4.184</err-adj>
   </distance>
<direction> <from>407</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9992088686107650</adj> <stdev>5.9694943303980299</stdev>
   <qrr>0.616</qrr> <f>38.051</f> <std-residual>1.046</std-residual>
   <err-obs>-12.838</err-obs> <err-adj>-4.927</err-adj>
   </direction>
<direction> <from>407</from> <to>403</to>
   <obs>55.1013000000000019</obs> <adj>55.1009254354605531</adj> <stdev>7.1093229326546421</stdev>
   <qrr>0.456</qrr> <f>26.222</f> <std-residual>0.576</std-residual>
   <err-obs>-8.220</err-obs> <err-adj>-4.474</err-adj>
   </direction>
<direction> <from>407</from> <to>409</to>
   <obs>193.3409999999999798</obs> <adj>193.3397084515119957</adj> <stdev>6.9335755869139524</stdev>
   <qrr>0.482</qrr> <f>28.046</f> <std-residual>1.930</std-residual>
   <err-obs>-26.781</err-obs> <err-adj>-13.866</err-adj>
   </direction>
<direction> <from>407</from> <to>2</to>
   <obs>239.4204000000000008</obs> <adj>239.4218558477013232</adj> <stdev>6.0464258456948317</stdev>
   <qrr>0.606</qrr> <f>37.252</f> <std-residual>1.940</std-residual>
   <err-obs>24.013</err-obs> <err-adj>9.455</err-adj>
   </direction>
<direction> <from>407</from> <to>422</to>
   <obs>323.5442999999999643</obs> <adj>323.5453013967153311</adj> <stdev>6.2213825213046015</stdev>
   <qrr>0.583</qrr> <f>35.437</f> <std-residual>1.361</std-residual>
   <err-obs>17.172</err-obs> <err-adj>7.158</err-adj>
   </direction>
<distance> <from>407</from> <to>409</to>
   <obs>281.9970000000000141</obs> <adj>281.9993205387626176</adj> <stdev>3.1123249718694392</stdev>
   <qrr>0.146</qrr> <f>35.403</f> <std-residual>0.631</std-residual>
   <err-obs>3.982</err-obs> <err-adj>1.662</err-adj>
   </distance>
<distance> <from>407</from> <to>422</to>
   <obs>346.4150000000000205</obs> <adj>346.4055521023204847</adj> <stdev>2.9511498101458153</stdev>
   <qrr>0.156</qrr> <f>38.748</f> <std-residual>2.481</std-residual>
   <err-obs>-15.121</err-obs> <err-adj>-5.673</err-adj>
   </distance>
<direction> <from>409</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9999049737088512</adj> <stdev>7.0523431028306280</stdev>
   <qrr>0.464</qrr> <f>26.813</f> <std-residual>0.145</std-residual>
   <err-obs>-2.046</err-obs> <err-adj>-1.096</err-adj>
   </direction>
<direction> <from>409</from> <to>407</to>
   <obs>102.2574999999999932</obs> <adj>102.2578905471488753</adj> <stdev>7.7923110850548882</stdev>
   <qrr>0.346</qrr> <f>19.134</f> <std-residual>0.689</std-residual>
   <err-obs>11.285</err-obs> <err-adj>7.380</err-adj>
   </direction>
<direction> <from>409</from> <to>411</to>
   <obs>310.1750999999999863</obs> <adj>310.1748044791422103</adj> <stdev>7.6971797133767890</stdev>
   <qrr>0.362</qrr> <f>20.121</f> <std-residual>0.510</std-residual>
   <err-obs>-8.165</err-obs> <err-adj>-5.210</err-adj>
   </direction>
<distance> <from>409</from> <to>411</to>
   <obs>296.2810000000000059</obs> <adj>296.2816809992826279</adj> <stdev>3.4021086941789909</stdev>
   <qrr>0.125</qrr> <f>29.388</f> <std-residual>0.200</std-residual>
   <err-obs>1.358</err-obs> <err-adj>0.677</err-adj>
   </distance>
<direction> <from>411</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>0.0002087888483752</adj> <stdev>6.1231379550749239</stdev>
   <qrr>0.596</qrr> <f>36.456</f> <std-residual>0.281</std-residual>
   <err-obs>3.502</err-obs> <err-adj>1.414</err-adj>
   </direction>
<direction> <from>411</from> <to>409</to>
   <obs>49.8646999999999991</obs> <adj>49.8643503097033118</adj> <stdev>7.0376264864764790</stdev>
   <qrr>0.467</qrr> <f>26.966</f> <std-residual>0.531</std-residual>
   <err-obs>-7.494</err-obs> <err-adj>-3.998</err-adj>
   </direction>
<direction> <from>411</from> <to>413</to>
   <obs>291.4952999999999861</obs> <adj>291.4946609824182246</adj> <stdev>7.5663469055317867</stdev>
   <qrr>0.383</qrr> <f>21.479</f> <std-residual>1.071</std-residual>
   <err-obs>-16.665</err-obs> <err-adj>-10.275</err-adj>
   </direction>
<direction> <from>411</from> <to>416</to>
   <obs>337.6666999999999916</obs> <adj>337.6674799190300860</adj> <stdev>6.2815750727288657</stdev>
   <qrr>0.575</qrr> <f>34.812</f> <std-residual>1.067</std-residual>
   <err-obs>13.563</err-obs> <err-adj>5.763</err-adj>
   </direction>
<distance> <from>411</from> <to>413</to>
   <obs>252.2659999999999911</obs> <adj>252.2661892630149509</adj> <stdev>3.4271213555526159</stdev>
   <qrr>0.124</qrr> <f>28.869</f> <std-residual>0.056</std-residual>
   <err-obs>0.383</err-obs> <err-adj>0.194</err-adj>
   </distance>
<distance> <from>411</from> <to>416</to>
   <obs>360.4490000000000123</obs> <adj>360.4495018773076254</adj> <stdev>2.9203730700619368</stdev>
   <qrr>0.158</qrr> <f>39.387</f> <std-residual>0.131</std-residual>
   <err-obs>0.793</err-obs> <err-adj>0.291</err-adj>
   </distance>
<direction> <from>413</from> <to>411</to>
   <obs>0.0000000000000000</obs> <adj>399.9997599091079223</adj> <stdev>8.2314623547106969</stdev>
   <qrr>0.270</qrr> <f>14.577</f> <std-residual>0.479</std-residual>
   <err-obs>-8.883</err-obs> <err-adj>-6.482</err-adj>
   </direction>
<direction> <from>413</from> <to>416</to>
   <obs>295.3582000000000107</obs> <adj>295.3584400908920884</adj> <stdev>8.2314623547106969</stdev>
   <qrr>0.270</qrr> <f>14.577</f> <std-residual>0.479</std-residual>
   <err-obs>8.883</err-obs> <err-adj>6.482</err-adj>
   </direction>
<distance> <from>413</from> <to>416</to>
   <obs>239.7450000000000045</obs> <adj>239.7394822204072113</adj> <stdev>3.4494821357123473</stdev>
   <qrr>0.122</qrr> <f>28.405</f> <std-residual>1.640</std-residual>
   <err-obs>-11.321</err-obs> <err-adj>-5.803</err-adj>
   </distance>
<direction> <from>416</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9999338003034950</adj> <stdev>6.2070846932761086</stdev>
   <qrr>0.585</qrr> <f>35.585</f> <std-residual>0.090</std-residual>
   <err-obs>-1.131</err-obs> <err-adj>-0.469</err-adj>
   </direction>
<direction> <from>416</from> <to>411</to>
   <obs>68.8064999999999998</obs> <adj>68.8060093665287127</adj> <stdev>6.3348663063972355</stdev>
   <qrr>0.568</qrr> <f>34.259</f> <std-residual>0.676</std-residual>
   <err-obs>-8.641</err-obs> <err-adj>-3.734</err-adj>
   </direction>
<direction> <from>416</from> <to>413</to>
   <obs>117.9921999999999969</obs> <adj>117.9918706117010174</adj> <stdev>7.6435931621038229</stdev>
   <qrr>0.371</qrr> <f>20.677</f> <std-residual>0.561</std-residual>
   <err-obs>-8.883</err-obs> <err-adj>-5.589</err-adj>
   </direction>
<direction> <from>416</from> <to>418</to>
   <obs>348.1605999999999881</obs> <adj>348.1614862214667596</adj> <stdev>6.9144544504203225</stdev>
   <qrr>0.485</qrr> <f>28.244</f> <std-residual>1.320</std-residual>
   <err-obs>18.268</err-obs> <err-adj>9.406</err-adj>
   </direction>
<distance> <from>416</from> <to>418</to>
   <obs>389.3969999999999914</obs> <adj>389.3939709569351635</adj> <stdev>3.4723997551734991</stdev>
   <qrr>0.120</qrr> <f>27.929</f> <std-residual>0.907</std-residual>
   <err-obs>-6.303</err-obs> <err-adj>-3.274</err-adj>
   </distance>
<direction> <from>418</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9995517923393322</adj> <stdev>6.6002368678664549</stdev>
   <qrr>0.531</qrr> <f>31.505</f> <std-residual>0.638</std-residual>
   <err-obs>-8.443</err-obs> <err-adj>-3.961</err-adj>
   </direction>
<direction> <from>418</from> <to>416</to>
   <obs>63.9346999999999994</obs> <adj>63.9351960212266022</adj> <stdev>7.2213788156353012</stdev>
   <qrr>0.438</qrr> <f>25.059</f> <std-residual>0.777</std-residual>
   <err-obs>11.315</err-obs> <err-adj>6.355</err-adj>
   </direction>
<direction> <from>418</from> <to>420</to>
   <obs>336.3190000000000168</obs> <adj>336.3189521864340463</adj> <stdev>7.5077485681177469</stdev>
   <qrr>0.393</qrr> <f>22.087</f> <std-residual>0.079</std-residual>
   <err-obs>-1.217</err-obs> <err-adj>-0.739</err-adj>
   </direction>
<distance> <from>418</from> <to>420</to>
   <obs>246.5939999999999941</obs> <adj>246.5976497579612214</adj> <stdev>3.3250338934794463</stdev>
   <qrr>0.131</qrr> <f>30.988</f> <std-residual>1.047</std-residual>
   <err-obs>6.969</err-obs> <err-adj>3.319</err-adj>
   </distance>
<direction> <from>420</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9998361371060582</adj> <stdev>7.3408975002903398</stdev>
   <qrr>0.420</qrr> <f>23.819</f> <std-residual>0.263</std-residual>
   <err-obs>-3.905</err-obs> <err-adj>-2.266</err-adj>
   </direction>
<direction> <from>420</from> <to>418</to>
   <obs>77.9221000000000004</obs> <adj>77.9219511108577052</adj> <stdev>7.6715815484676089</stdev>
   <qrr>0.366</qrr> <f>20.387</f> <std-residual>0.255</std-residual>
   <err-obs>-4.066</err-obs> <err-adj>-2.577</err-adj>
   </direction>
<direction> <from>420</from> <to>422</to>
   <obs>250.1803999999999633</obs> <adj>250.1807127520361860</adj> <stdev>8.1544413463547869</stdev>
   <qrr>0.284</qrr> <f>15.376</f> <std-residual>0.609</std-residual>
   <err-obs>11.017</err-obs> <err-adj>7.890</err-adj>
   </direction>
<distance> <from>420</from> <to>422</to>
   <obs>228.2069999999999936</obs> <adj>228.2085018211352292</adj> <stdev>3.1818196901981306</stdev>
   <qrr>0.141</qrr> <f>33.960</f> <std-residual>0.415</std-residual>
   <err-obs>2.663</err-obs> <err-adj>1.162</err-adj>
   </distance>
<direction> <from>422</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9991758572792833</adj> <stdev>5.6049049677656857</stdev>
   <qrr>0.662</qrr> <f>41.834</f> <std-residual>1.051</std-residual>
   <err-obs>-12.455</err-obs> <err-adj>-4.214</err-adj>
   </direction>
<direction> <from>422</from> <to>420</to>
   <obs>26.8834000000000017</obs> <adj>26.8840653542001888</adj> <stdev>6.8412621929464414</stdev>
   <qrr>0.496</qrr> <f>29.004</f> <std-residual>0.980</std-residual>
   <err-obs>13.416</err-obs> <err-adj>6.762</err-adj>
   </direction>
<direction> <from>422</from> <to>424</to>
   <obs>225.7963999999999771</obs> <adj>225.7959985304656527</adj> <stdev>7.1094440363421709</stdev>
   <qrr>0.456</qrr> <f>26.221</f> <std-residual>0.617</std-residual>
   <err-obs>-8.811</err-obs> <err-adj>-4.796</err-adj>
   </direction>
<direction> <from>422</from> <to>1</to>
   <obs>259.2124000000000024</obs> <adj>259.2137401612955045</adj> <stdev>5.8202750294608645</stdev>
   <qrr>0.635</qrr> <f>39.599</f> <std-residual>1.745</std-residual>
   <err-obs>21.099</err-obs> <err-adj>7.698</err-adj>
   </direction>
<direction> <from>422</from> <to>407</to>
   <obs>337.3724000000000274</obs> <adj>337.3716200967594432</adj> <stdev>5.9681325339673865</stdev>
   <qrr>0.616</qrr> <f>38.065</f> <std-residual>1.031</std-residual>
   <err-obs>-12.653</err-obs> <err-adj>-4.853</err-adj>
   </direction>
<distance> <from>422</from> <to>424</to>
   <obs>279.4049999999999727</obs> <adj>279.4037319660105254</adj> <stdev>3.4719466619055379</stdev>
   <qrr>0.120</qrr> <f>27.939</f> <std-residual>0.380</std-residual>
   <err-obs>-2.638</err-obs> <err-adj>-1.370</err-adj>
   </distance>
<direction> <from>424</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9994938324140321</adj> <stdev>8.3264135082908197</stdev>
   <qrr>0.253</qrr> <f>13.591</f> <std-residual>1.044</std-residual>
   <err-obs>-19.979</err-obs> <err-adj>-14.917</err-adj>
   </direction>
<direction> <from>424</from> <to>422</to>
   <obs>134.2955000000000041</obs> <adj>134.2960061675859720</adj> <stdev>8.3264135082908197</stdev>
   <qrr>0.253</qrr> <f>13.591</f> <std-residual>1.044</std-residual>
   <err-obs>19.979</err-obs> <err-adj>14.917</err-adj>
   </direction>

</observations>

</gama-local-adjustment>
