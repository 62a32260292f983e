<?xml version="1.0" ?>

<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Frantisek Charamza: GEODET/PC, User's Guide, Zdiby 1990
-------------------------------------------------------
example: page 238, Appendix B

variant: one fixed point and one azimuth, all other points adjusted
</description>

<network-general-parameters
   gama-local-version="1.14c"
   gama-local-algorithm="gso"
   gama-local-compiler="GNU g++"
   epoch="0.0000000"
   axes-xy="sw"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>11</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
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
   <azimuths>3</azimuths>
</observations-summary>

<project-equations>
   <equations>66</equations>
   <unknowns>33</unknowns>
   <degrees-of-freedom>33</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>3.2423920e+03</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>9.9123308e+00</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.991</ratio>
   <lower>0.760</lower>
   <upper>1.240</upper>
   <passed/>

   <confidence-scale>2.0345154e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>1</id> <x>1054980.484000</x> <y>644498.590000</y> </point>
</fixed>

<approximate>
   <point> <id>2</id> <x>1054933.801000</x> <y>643654.101000</y> </point>
   <point> <id>403</id> <x>1054612.602036</x> <y>644373.599808</y> </point>
   <point> <id>407</id> <x>1054821.171642</x> <y>644025.968526</y> </point>
   <point> <id>409</id> <x>1054703.677913</x> <y>643769.614217</y> </point>
   <point> <id>411</id> <x>1054614.597536</x> <y>643487.049865</y> </point>
   <point> <id>413</id> <x>1054700.753951</x> <y>643249.952402</y> </point>
   <point> <id>416</id> <x>1054931.438107</x> <y>643315.195851</y> </point>
   <point> <id>418</id> <x>1055216.477357</x> <y>643580.480569</y> </point>
   <point> <id>420</id> <x>1055139.906835</x> <y>643814.894020</y> </point>
   <point> <id>422</id> <x>1055167.226729</x> <y>644041.459858</y> </point>
   <point> <id>424</id> <x>1055205.411979</x> <y>644318.243470</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>2</id> <x>1054933.8009709084872156</x> <y>643654.1004737382754683</y> </point>
   <point> <id>403</id> <x>1054612.5974053021054715</x> <y>644373.5982345036463812</y> </point>
   <point> <id>407</id> <x>1054821.1620770767331123</x> <y>644025.9751760808285326</y> </point>
   <point> <id>409</id> <x>1054703.6698777091223747</x> <y>643769.6174154859036207</y> </point>
   <point> <id>411</id> <x>1054614.5888405661098659</x> <y>643487.0445616996148601</y> </point>
   <point> <id>413</id> <x>1054700.7440103127155453</x> <y>643249.9464398572454229</y> </point>
   <point> <id>416</id> <x>1054931.4340777411125600</x> <y>643315.1930009125499055</y> </point>
   <point> <id>418</id> <x>1055216.4724488295614719</x> <y>643580.4868119651218876</y> </point>
   <point> <id>420</id> <x>1055139.8987640591803938</x> <y>643814.8943486697971821</y> </point>
   <point> <id>422</id> <x>1055167.2222077068872750</x> <y>644041.4614964136853814</y> </point>
   <point> <id>424</id> <x>1055205.4113862214144319</x> <y>644318.2433399177389219</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>1</id> <approx>296.484371</approx> <adj>296.483630</adj> </orientation>
   <orientation> <id>2</id> <approx>96.484371</approx> <adj>96.485155</adj> </orientation>
   <orientation> <id>407</id> <approx>79.302129</approx> <adj>79.301804</adj> </orientation>
   <orientation> <id>409</id> <approx>370.383393</approx> <adj>370.383594</adj> </orientation>
   <orientation> <id>411</id> <approx>30.693721</approx> <adj>30.694012</adj> </orientation>
   <orientation> <id>413</id> <approx>122.189021</approx> <adj>122.188905</adj> </orientation>
   <orientation> <id>416</id> <approx>99.554773</approx> <adj>99.555467</adj> </orientation>
   <orientation> <id>418</id> <approx>183.780604</approx> <adj>183.781745</adj> </orientation>
   <orientation> <id>420</id> <approx>242.177274</approx> <adj>242.178729</adj> </orientation>
   <orientation> <id>422</id> <approx>265.476259</approx> <adj>265.475347</adj> </orientation>
   <orientation> <id>424</id> <approx>156.975858</approx> <adj>156.975335</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>33</dim> <band>32</band>
<flt>3.8904152e+02</flt> <flt>-2.0951550e+01</flt> <flt>1.4447929e+02</flt>
<flt>4.9087741e+01</flt> <flt>2.1775051e+02</flt> <flt>-7.3036320e+01</flt>
<flt>3.3585548e+02</flt> <flt>-1.2699537e+02</flt> <flt>4.6598949e+02</flt>
<flt>-1.6798934e+02</flt> <flt>5.7518795e+02</flt> <flt>-1.2830282e+02</flt>
<flt>5.4513301e+02</flt> <flt>-2.2054180e+01</flt> <flt>4.2293639e+02</flt>
<flt>1.0921949e+02</flt> <flt>3.1497921e+02</flt> <flt>7.3912607e+01</flt>
<flt>2.1061608e+02</flt> <flt>8.6326445e+01</flt> <flt>8.3070371e+01</flt>
<flt>1.0375586e+02</flt> <flt>2.9334188e+02</flt> <flt>2.9321131e+02</flt>
<flt>2.9320198e+02</flt> <flt>2.9320748e+02</flt> <flt>2.9321152e+02</flt>
<flt>2.9321372e+02</flt> <flt>2.9321504e+02</flt> <flt>2.9319888e+02</flt>
<flt>2.9317054e+02</flt> <flt>2.9323791e+02</flt> <flt>2.9340373e+02</flt>
<flt>1.1189085e+01</flt> <flt>-4.2297125e+00</flt> <flt>-1.4370712e+00</flt>
<flt>-1.1328622e+01</flt> <flt>1.0394964e+01</flt> <flt>-1.7562848e+01</flt>
<flt>1.6354221e+01</flt> <flt>-2.5269802e+01</flt> <flt>1.9356962e+01</flt>
<flt>-3.1663247e+01</flt> <flt>1.7142449e+01</flt> <flt>-3.0015764e+01</flt>
<flt>1.0992890e+01</flt> <flt>-2.3154278e+01</flt> <flt>3.2157387e+00</flt>
<flt>-1.6740443e+01</flt> <flt>4.5335368e+00</flt> <flt>-1.0905168e+01</flt>
<flt>7.4488671e-01</flt> <flt>-4.6944288e+00</flt> <flt>-3.1307343e+00</flt>
<flt>-1.4670506e+01</flt> <flt>-1.7032446e+01</flt> <flt>-1.7201274e+01</flt>
<flt>-1.7101828e+01</flt> <flt>-1.7028725e+01</flt> <flt>-1.6988834e+01</flt>
<flt>-1.6965065e+01</flt> <flt>-1.7257373e+01</flt> <flt>-1.7770032e+01</flt>
<flt>-1.6551289e+01</flt> <flt>-1.3551614e+01</flt> <flt>1.7016266e+02</flt>
<flt>1.2037543e+01</flt> <flt>8.8658045e+01</flt> <flt>-2.0913157e+01</flt>
<flt>1.2777717e+02</flt> <flt>-4.0865543e+01</flt> <flt>1.7175816e+02</flt>
<flt>-5.5012038e+01</flt> <flt>2.0939636e+02</flt> <flt>-4.1328481e+01</flt>
<flt>1.9895561e+02</flt> <flt>-4.5331564e+00</flt> <flt>1.5652883e+02</flt>
<flt>4.1279512e+01</flt> <flt>1.1870721e+02</flt> <flt>2.9182101e+01</flt>
<flt>8.1440191e+01</flt> <flt>3.4265655e+01</flt> <flt>3.2955107e+01</flt>
<flt>3.9982802e+01</flt> <flt>1.1320764e+02</flt> <flt>1.0215215e+02</flt>
<flt>1.0304273e+02</flt> <flt>9.9266507e+01</flt> <flt>1.0086650e+02</flt>
<flt>1.0131756e+02</flt> <flt>1.0181428e+02</flt> <flt>1.0239850e+02</flt>
<flt>1.0339473e+02</flt> <flt>1.0718081e+02</flt> <flt>1.1280981e+02</flt>
<flt>8.0386983e+01</flt> <flt>3.0122124e+01</flt> <flt>-7.1053754e+00</flt>
<flt>4.3413089e+01</flt> <flt>-1.3884323e+01</flt> <flt>5.8355907e+01</flt>
<flt>-1.8690683e+01</flt> <flt>7.1143720e+01</flt> <flt>-1.4041609e+01</flt>
<flt>6.7596409e+01</flt> <flt>-1.5401682e+00</flt> <flt>5.3181647e+01</flt>
<flt>1.4024972e+01</flt> <flt>4.0331515e+01</flt> <flt>9.9148010e+00</flt>
<flt>2.7669813e+01</flt> <flt>1.1641970e+01</flt> <flt>1.1196703e+01</flt>
<flt>1.3584406e+01</flt> <flt>3.8463001e+01</flt> <flt>3.4706831e+01</flt>
<flt>3.5009410e+01</flt> <flt>3.3726415e+01</flt> <flt>3.4270021e+01</flt>
<flt>3.4423275e+01</flt> <flt>3.4592036e+01</flt> <flt>3.4790530e+01</flt>
<flt>3.5129005e+01</flt> <flt>3.6415348e+01</flt> <flt>3.8327835e+01</flt>
<flt>1.3069312e+02</flt> <flt>-3.9939411e+01</flt> <flt>1.9198298e+02</flt>
<flt>-6.8678177e+01</flt> <flt>2.5999385e+02</flt> <flt>-9.0067239e+01</flt>
<flt>3.1816076e+02</flt> <flt>-6.8829006e+01</flt> <flt>3.0195726e+02</flt>
<flt>-1.1925023e+01</flt> <flt>2.3641005e+02</flt> <flt>5.8826471e+01</flt>
<flt>1.7824193e+02</flt> <flt>4.0183111e+01</flt> <flt>1.2130147e+02</flt>
<flt>4.7989858e+01</flt> <flt>4.8892139e+01</flt> <flt>5.8544000e+01</flt>
<flt>1.6876253e+02</flt> <flt>1.5766023e+02</flt> <flt>1.5987268e+02</flt>
<flt>1.5377132e+02</flt> <flt>1.5600121e+02</flt> <flt>1.5669309e+02</flt>
<flt>1.5740893e+02</flt> <flt>1.5786061e+02</flt> <flt>1.5869649e+02</flt>
<flt>1.6335780e+02</flt> <flt>1.6755824e+02</flt> <flt>2.4606442e+01</flt>
<flt>-6.3601299e+01</flt> <flt>3.2472103e+01</flt> <flt>-8.8710032e+01</flt>
<flt>3.9737218e+01</flt> <flt>-1.1013824e+02</flt> <flt>3.1794613e+01</flt>
<flt>-1.0408055e+02</flt> <flt>1.0780151e+01</flt> <flt>-7.9959569e+01</flt>
<flt>-1.5221245e+01</flt> <flt>-5.8897372e+01</flt> <flt>-8.4210211e+00</flt>
<flt>-3.8768563e+01</flt> <flt>-1.1232706e+01</flt> <flt>-1.5366184e+01</flt>
<flt>-1.7352282e+01</flt> <flt>-5.4132557e+01</flt> <flt>-5.7810687e+01</flt>
<flt>-5.9711336e+01</flt> <flt>-5.7118937e+01</flt> <flt>-5.7625208e+01</flt>
<flt>-5.7873320e+01</flt> <flt>-5.8069789e+01</flt> <flt>-5.7650381e+01</flt>
<flt>-5.7044648e+01</flt> <flt>-5.7217086e+01</flt> <flt>-5.2923560e+01</flt>
<flt>2.9757534e+02</flt> <flt>-1.0873199e+02</flt> <flt>4.0460001e+02</flt>
<flt>-1.4273183e+02</flt> <flt>4.9650822e+02</flt> <flt>-1.0885754e+02</flt>
<flt>4.7017605e+02</flt> <flt>-1.8622907e+01</flt> <flt>3.6534958e+02</flt>
<flt>9.3604341e+01</flt> <flt>2.7296173e+02</flt> <flt>6.3630872e+01</flt>
<flt>1.8340969e+02</flt> <flt>7.4606858e+01</flt> <flt>7.2718726e+01</flt>
<flt>8.9957759e+01</flt> <flt>2.5549650e+02</flt> <flt>2.5008485e+02</flt>
<flt>2.5480572e+02</flt> <flt>2.4812023e+02</flt> <flt>2.4716972e+02</flt>
<flt>2.4839838e+02</flt> <flt>2.5022537e+02</flt> <flt>2.5082501e+02</flt>
<flt>2.5084977e+02</flt> <flt>2.5335877e+02</flt> <flt>2.5502359e+02</flt>
<flt>5.9946576e+01</flt> <flt>-1.5604434e+02</flt> <flt>7.1611503e+01</flt>
<flt>-1.9571462e+02</flt> <flt>5.6532369e+01</flt> <flt>-1.8419640e+02</flt>
<flt>1.7567423e+01</flt> <flt>-1.3975308e+02</flt> <flt>-3.0182517e+01</flt>
<flt>-1.0173354e+02</flt> <flt>-1.7924526e+01</flt> <flt>-6.6607336e+01</flt>
<flt>-2.3466383e+01</flt> <flt>-2.6000909e+01</flt> <flt>-3.1654357e+01</flt>
<flt>-9.3454537e+01</flt> <flt>-1.0501732e+02</flt> <flt>-1.0158185e+02</flt>
<flt>-1.0970671e+02</flt> <flt>-1.0737693e+02</flt> <flt>-1.0749025e+02</flt>
<flt>-1.0740334e+02</flt> <flt>-1.0497687e+02</flt> <flt>-1.0197425e+02</flt>
<flt>-9.7776960e+01</flt> <flt>-9.2325966e+01</flt> <flt>5.6858096e+02</flt>
<flt>-2.0597318e+02</flt> <flt>7.0199718e+02</flt> <flt>-1.5631291e+02</flt>
<flt>6.6161385e+02</flt> <flt>-2.6009959e+01</flt> <flt>5.0889824e+02</flt>
<flt>1.3420396e+02</flt> <flt>3.7698917e+02</flt> <flt>9.0435153e+01</flt>
<flt>2.5110957e+02</flt> <flt>1.0404964e+02</flt> <flt>9.8534592e+01</flt>
<flt>1.2457898e+02</flt> <flt>3.5076695e+02</flt> <flt>3.5804290e+02</flt>
<flt>3.5463390e+02</flt> <flt>3.6182410e+02</flt> <flt>3.6306577e+02</flt>
<flt>3.6069766e+02</flt> <flt>3.6229941e+02</flt> <flt>3.6017933e+02</flt>
<flt>3.5581964e+02</flt> <flt>3.5240717e+02</flt> <flt>3.5075064e+02</flt>
<flt>1.0118104e+02</flt> <flt>-2.6242179e+02</flt> <flt>7.8719094e+01</flt>
<flt>-2.4616685e+02</flt> <flt>2.3355578e+01</flt> <flt>-1.8516575e+02</flt>
<flt>-4.2871346e+01</flt> <flt>-1.3419569e+02</flt> <flt>-2.6104112e+01</flt>
<flt>-8.7649631e+01</flt> <flt>-3.2702907e+01</flt> <flt>-3.3996637e+01</flt>
<flt>-4.2492839e+01</flt> <flt>-1.2322987e+02</flt> <flt>-1.4022638e+02</flt>
<flt>-1.3206798e+02</flt> <flt>-1.4341626e+02</flt> <flt>-1.5396333e+02</flt>
<flt>-1.5323306e+02</flt> <flt>-1.5049881e+02</flt> <flt>-1.4213426e+02</flt>
<flt>-1.3585035e+02</flt> <flt>-1.2874032e+02</flt> <flt>-1.2215765e+02</flt>
<flt>8.8407735e+02</flt> <flt>-2.0171298e+02</flt> <flt>8.2532985e+02</flt>
<flt>-3.2524421e+01</flt> <flt>6.2976707e+02</flt> <flt>1.6966007e+02</flt>
<flt>4.6430700e+02</flt> <flt>1.1343109e+02</flt> <flt>3.0797394e+02</flt>
<flt>1.2891440e+02</flt> <flt>1.2020399e+02</flt> <flt>1.5379292e+02</flt>
<flt>4.3118653e+02</flt> <flt>4.4960689e+02</flt> <flt>4.3907404e+02</flt>
<flt>4.5349629e+02</flt> <flt>4.6859052e+02</flt> <flt>4.7948927e+02</flt>
<flt>4.6630856e+02</flt> <flt>4.5516256e+02</flt> <flt>4.4465217e+02</flt>
<flt>4.3573864e+02</flt> <flt>4.3127805e+02</flt> <flt>7.1932806e+01</flt>
<flt>-1.8940762e+02</flt> <flt>2.3974482e+01</flt> <flt>-1.4188210e+02</flt>
<flt>-3.0015047e+01</flt> <flt>-1.0243218e+02</flt> <flt>-1.7720304e+01</flt>
<flt>-6.6878001e+01</flt> <flt>-2.3651776e+01</flt> <flt>-2.6060067e+01</flt>
<flt>-3.1851600e+01</flt> <flt>-9.3893668e+01</flt> <flt>-1.0706206e+02</flt>
<flt>-1.0095296e+02</flt> <flt>-1.0853664e+02</flt> <flt>-1.1433339e+02</flt>
<flt>-1.2248649e+02</flt> <flt>-1.1917991e+02</flt> <flt>-1.1037709e+02</flt>
<flt>-1.0427037e+02</flt> <flt>-9.8427764e+01</flt> <flt>-9.2777269e+01</flt>
<flt>7.8280407e+02</flt> <flt>-3.0988929e+01</flt> <flt>5.9735415e+02</flt>
<flt>1.6006934e+02</flt> <flt>4.4044443e+02</flt> <flt>1.0723193e+02</flt>
<flt>2.9228439e+02</flt> <flt>1.2208456e+02</flt> <flt>1.1419924e+02</flt>
<flt>1.4574843e+02</flt> <flt>4.0895309e+02</flt> <flt>4.2460860e+02</flt>
<flt>4.1519648e+02</flt> <flt>4.2559002e+02</flt> <flt>4.3488913e+02</flt>
<flt>4.3638669e+02</flt> <flt>4.3833265e+02</flt> <flt>4.3073652e+02</flt>
<flt>4.2102208e+02</flt> <flt>4.1287429e+02</flt> <flt>4.0908241e+02</flt>
<flt>1.9404492e+01</flt> <flt>-2.4839080e+01</flt> <flt>5.1252452e+00</flt>
<flt>-1.7569309e+01</flt> <flt>4.7876562e+00</flt> <flt>-1.1529592e+01</flt>
<flt>5.7641607e-01</flt> <flt>-4.9618895e+00</flt> <flt>-3.3883022e+00</flt>
<flt>-1.5505387e+01</flt> <flt>-1.7929016e+01</flt> <flt>-1.8374511e+01</flt>
<flt>-1.9113786e+01</flt> <flt>-1.6679801e+01</flt> <flt>-1.3852703e+01</flt>
<flt>-1.5986631e+01</flt> <flt>-1.8471120e+01</flt> <flt>-1.8112130e+01</flt>
<flt>-1.7339045e+01</flt> <flt>-1.4374930e+01</flt> <flt>4.6844667e+02</flt>
<flt>1.1992293e+02</flt> <flt>3.4540048e+02</flt> <flt>8.2672737e+01</flt>
<flt>2.2955002e+02</flt> <flt>9.4626740e+01</flt> <flt>9.0235289e+01</flt>
<flt>1.1337004e+02</flt> <flt>3.1935744e+02</flt> <flt>3.2204683e+02</flt>
<flt>3.1999593e+02</flt> <flt>3.2196522e+02</flt> <flt>3.2374654e+02</flt>
<flt>3.2324766e+02</flt> <flt>3.2259524e+02</flt> <flt>3.2513330e+02</flt>
<flt>3.2533754e+02</flt> <flt>3.2101290e+02</flt> <flt>3.2012037e+02</flt>
<flt>5.2566987e+01</flt> <flt>8.7058130e+01</flt> <flt>3.3335930e+01</flt>
<flt>5.6620121e+01</flt> <flt>3.0633262e+01</flt> <flt>2.0950255e+01</flt>
<flt>3.1851478e+01</flt> <flt>8.1408364e+01</flt> <flt>9.1662101e+01</flt>
<flt>8.3738212e+01</flt> <flt>8.9321529e+01</flt> <flt>9.3874924e+01</flt>
<flt>9.5951540e+01</flt> <flt>9.7501746e+01</flt> <flt>1.0250773e+02</flt>
<flt>9.0165127e+01</flt> <flt>8.2900880e+01</flt> <flt>8.2351143e+01</flt>
<flt>2.6165202e+02</flt> <flt>6.0367734e+01</flt> <flt>1.7491745e+02</flt>
<flt>7.0297124e+01</flt> <flt>6.9576976e+01</flt> <flt>8.4759278e+01</flt>
<flt>2.4054788e+02</flt> <flt>2.3404037e+02</flt> <flt>2.3655009e+02</flt>
<flt>2.3441725e+02</flt> <flt>2.3445968e+02</flt> <flt>2.3428923e+02</flt>
<flt>2.3383979e+02</flt> <flt>2.3120648e+02</flt> <flt>2.3279622e+02</flt>
<flt>2.3968226e+02</flt> <flt>2.4219909e+02</flt> <flt>2.9825076e+01</flt>
<flt>3.8964781e+01</flt> <flt>2.3334428e+01</flt> <flt>1.4152784e+01</flt>
<flt>2.2902382e+01</flt> <flt>5.6071025e+01</flt> <flt>6.1215930e+01</flt>
<flt>5.6635859e+01</flt> <flt>5.9434780e+01</flt> <flt>6.1398343e+01</flt>
<flt>6.1881964e+01</flt> <flt>6.2050934e+01</flt> <flt>6.1543087e+01</flt>
<flt>6.1171109e+01</flt> <flt>5.7011208e+01</flt> <flt>5.7437094e+01</flt>
<flt>1.2180313e+02</flt> <flt>4.6765846e+01</flt> <flt>4.9909706e+01</flt>
<flt>5.6802287e+01</flt> <flt>1.6406010e+02</flt> <flt>1.5288252e+02</flt>
<flt>1.5661528e+02</flt> <flt>1.5308045e+02</flt> <flt>1.5282314e+02</flt>
<flt>1.5277410e+02</flt> <flt>1.5261778e+02</flt> <flt>1.5082372e+02</flt>
<flt>1.4905429e+02</flt> <flt>1.5785060e+02</flt> <flt>1.6609791e+02</flt>
<flt>2.8789889e+01</flt> <flt>1.6764308e+01</flt> <flt>2.7858144e+01</flt>
<flt>6.7118893e+01</flt> <flt>6.6782824e+01</flt> <flt>6.7035940e+01</flt>
<flt>6.6311760e+01</flt> <flt>6.6705959e+01</flt> <flt>6.6811599e+01</flt>
<flt>6.6856295e+01</flt> <flt>6.6568620e+01</flt> <flt>6.6645226e+01</flt>
<flt>6.9184911e+01</flt> <flt>6.9288498e+01</flt> <flt>2.8276321e+01</flt>
<flt>1.9762230e+01</flt> <flt>6.7218619e+01</flt> <flt>5.8358673e+01</flt>
<flt>6.0468746e+01</flt> <flt>5.8511456e+01</flt> <flt>5.8280704e+01</flt>
<flt>5.8244581e+01</flt> <flt>5.8174704e+01</flt> <flt>5.7289632e+01</flt>
<flt>5.5962807e+01</flt> <flt>5.7464539e+01</flt> <flt>6.1433585e+01</flt>
<flt>4.1893921e+01</flt> <flt>8.4210611e+01</flt> <flt>7.8536183e+01</flt>
<flt>7.9152149e+01</flt> <flt>7.8068870e+01</flt> <flt>7.8410014e+01</flt>
<flt>7.8504587e+01</flt> <flt>7.8550946e+01</flt> <flt>7.8227679e+01</flt>
<flt>7.8303981e+01</flt> <flt>8.2141215e+01</flt> <flt>9.3723079e+01</flt>
<flt>2.5299478e+02</flt> <flt>2.1656931e+02</flt> <flt>2.1957063e+02</flt>
<flt>2.1517596e+02</flt> <flt>2.1594038e+02</flt> <flt>2.1620139e+02</flt>
<flt>2.1639253e+02</flt> <flt>2.1547113e+02</flt> <flt>2.1471822e+02</flt>
<flt>2.2125070e+02</flt> <flt>2.3091550e+02</flt> <flt>2.5004681e+02</flt>
<flt>2.2735508e+02</flt> <flt>2.4010767e+02</flt> <flt>2.4541680e+02</flt>
<flt>2.4579473e+02</flt> <flt>2.4599322e+02</flt> <flt>2.4361601e+02</flt>
<flt>2.3529642e+02</flt> <flt>2.2357856e+02</flt> <flt>2.1646162e+02</flt>
<flt>2.5310555e+02</flt> <flt>2.2917624e+02</flt> <flt>2.2726411e+02</flt>
<flt>2.2768374e+02</flt> <flt>2.2829834e+02</flt> <flt>2.2744981e+02</flt>
<flt>2.2600012e+02</flt> <flt>2.2481953e+02</flt> <flt>2.2033735e+02</flt>
<flt>2.8359260e+02</flt> <flt>2.5073764e+02</flt> <flt>2.4808333e+02</flt>
<flt>2.4730911e+02</flt> <flt>2.4141417e+02</flt> <flt>2.3379724e+02</flt>
<flt>2.2318594e+02</flt> <flt>2.1621614e+02</flt> <flt>2.9888673e+02</flt>
<flt>2.7916875e+02</flt> <flt>2.6743349e+02</flt> <flt>2.5064041e+02</flt>
<flt>2.3720445e+02</flt> <flt>2.2369009e+02</flt> <flt>2.1631240e+02</flt>
<flt>3.5762726e+02</flt> <flt>2.7879862e+02</flt> <flt>2.5257937e+02</flt>
<flt>2.3757749e+02</flt> <flt>2.2375365e+02</flt> <flt>2.1635261e+02</flt>
<flt>2.9808270e+02</flt> <flt>2.5617026e+02</flt> <flt>2.3781408e+02</flt>
<flt>2.2365505e+02</flt> <flt>2.1624700e+02</flt> <flt>2.9804306e+02</flt>
<flt>2.4393604e+02</flt> <flt>2.2254270e+02</flt> <flt>2.1432587e+02</flt>
<flt>2.7478888e+02</flt> <flt>2.2417267e+02</flt> <flt>2.1297565e+02</flt>
<flt>2.4794890e+02</flt> <flt>2.2575254e+02</flt> <flt>2.9421285e+02</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
<ind>8</ind>
<ind>9</ind>
<ind>10</ind>
<ind>11</ind>
<ind>13</ind>
<ind>14</ind>
<ind>15</ind>
<ind>16</ind>
<ind>26</ind>
<ind>27</ind>
<ind>17</ind>
<ind>18</ind>
<ind>19</ind>
<ind>20</ind>
<ind>21</ind>
<ind>22</ind>
<ind>4</ind>
<ind>5</ind>
<ind>6</ind>
<ind>7</ind>
<ind>3</ind>
<ind>12</ind>
<ind>23</ind>
<ind>24</ind>
<ind>25</ind>
<ind>28</ind>
<ind>29</ind>
<ind>30</ind>
<ind>31</ind>
<ind>32</ind>
<ind>33</ind>
</original-index>

</coordinates>

<observations>

<azimuth> <from>1</from> <to>2</to>
   <obs>96.4843705724329652</obs> <adj>96.4843705724329652</adj> <stdev>14.8684961779156382</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </azimuth>
<direction> <from>1</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>0.0007401317304540</adj> <stdev>5.6500090066308841</stdev>
   <qrr>0.675</qrr> <f>43.000</f> <std-residual>0.909</std-residual>
   <err-obs>10.963</err-obs> <err-adj>3.562</err-adj>
   </direction>
<direction> <from>1</from> <to>422</to>
   <obs>28.2057000000000002</obs> <adj>28.2054198210127929</adj> <stdev>5.5412762287605748</stdev>
   <qrr>0.687</qrr> <f>44.097</f> <std-residual>0.341</std-residual>
   <err-obs>-4.075</err-obs> <err-adj>-1.274</err-adj>
   </direction>
<direction> <from>1</from> <to>424</to>
   <obs>60.4905999999999935</obs> <adj>60.4912358406509014</adj> <stdev>7.0349593568214992</stdev>
   <qrr>0.496</qrr> <f>29.028</f> <std-residual>0.911</std-residual>
   <err-obs>12.812</err-obs> <err-adj>6.453</err-adj>
   </direction>
<azimuth> <from>1</from> <to>403</to>
   <obs>20.8505700000000047</obs> <adj>20.8505700000000047</adj> <stdev>14.8684961779156311</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </azimuth>
<direction> <from>1</from> <to>407</to>
   <obs>382.8181999999999334</obs> <adj>382.8171042066057908</adj> <stdev>5.9404082461274674</stdev>
   <qrr>0.641</qrr> <f>40.071</f> <std-residual>1.381</std-residual>
   <err-obs>-17.099</err-obs> <err-adj>-6.141</err-adj>
   </direction>
<distance> <from>1</from> <to>2</to>
   <obs>845.7770000000000437</obs> <adj>845.7788512198839044</adj> <stdev>3.1671583922288709</stdev>
   <qrr>0.148</qrr> <f>36.097</f> <std-residual>0.486</std-residual>
   <err-obs>3.129</err-obs> <err-adj>1.278</err-adj>
   </distance>
<distance> <from>1</from> <to>422</to>
   <obs>493.7930000000000064</obs> <adj>493.7991767874761422</adj> <stdev>3.0574240068320973</stdev>
   <qrr>0.155</qrr> <f>38.311</f> <std-residual>1.583</std-residual>
   <err-obs>9.972</err-obs> <err-adj>3.795</err-adj>
   </distance>
<distance> <from>1</from> <to>424</to>
   <obs>288.3009999999999877</obs> <adj>288.3006189293470243</adj> <stdev>3.7835667208934423</stdev>
   <qrr>0.104</qrr> <f>23.659</f> <std-residual>0.119</std-residual>
   <err-obs>-0.913</err-obs> <err-adj>-0.532</err-adj>
   </distance>
<distance> <from>1</from> <to>407</to>
   <obs>498.7500000000000000</obs> <adj>498.7466759657821740</adj> <stdev>3.3544187849742140</stdev>
   <qrr>0.135</qrr> <f>32.318</f> <std-residual>0.911</std-residual>
   <err-obs>-6.134</err-obs> <err-adj>-2.810</err-adj>
   </distance>
<direction> <from>2</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9992157897518155</adj> <stdev>5.3828091578679080</stdev>
   <qrr>0.705</qrr> <f>45.696</f> <std-residual>0.942</std-residual>
   <err-obs>-11.122</err-obs> <err-adj>-3.280</err-adj>
   </direction>
<direction> <from>2</from> <to>407</to>
   <obs>22.2376000000000005</obs> <adj>22.2384951624547753</adj> <stdev>5.6277707636402221</stdev>
   <qrr>0.678</qrr> <f>43.225</f> <std-residual>1.097</std-residual>
   <err-obs>13.210</err-obs> <err-adj>4.258</err-adj>
   </direction>
<direction> <from>2</from> <to>409</to>
   <obs>73.8983999999999810</obs> <adj>73.8983032602164087</adj> <stdev>6.6648094035638348</stdev>
   <qrr>0.548</qrr> <f>32.762</f> <std-residual>0.132</std-residual>
   <err-obs>-1.766</err-obs> <err-adj>-0.798</err-adj>
   </direction>
<direction> <from>2</from> <to>411</to>
   <obs>134.2090000000000032</obs> <adj>134.2090475110530008</adj> <stdev>6.4952024738195258</stdev>
   <qrr>0.571</qrr> <f>34.474</f> <std-residual>0.063</std-residual>
   <err-obs>0.833</err-obs> <err-adj>0.357</err-adj>
   </direction>
<direction> <from>2</from> <to>416</to>
   <obs>203.0706000000000131</obs> <adj>203.0702440708697054</adj> <stdev>6.6504116750659961</stdev>
   <qrr>0.550</qrr> <f>32.908</f> <std-residual>0.484</std-residual>
   <err-obs>-6.473</err-obs> <err-adj>-2.914</err-adj>
   </direction>
<direction> <from>2</from> <to>418</to>
   <obs>287.2950999999999908</obs> <adj>287.2961542344149848</adj> <stdev>6.9481839355787942</stdev>
   <qrr>0.509</qrr> <f>29.904</f> <std-residual>1.491</std-residual>
   <err-obs>20.726</err-obs> <err-adj>10.184</err-adj>
   </direction>
<direction> <from>2</from> <to>420</to>
   <obs>345.6927999999999201</obs> <adj>345.6934325250960001</adj> <stdev>6.2239151372932859</stdev>
   <qrr>0.606</qrr> <f>37.210</f> <std-residual>0.820</std-residual>
   <err-obs>10.442</err-obs> <err-adj>4.117</err-adj>
   </direction>
<direction> <from>2</from> <to>422</to>
   <obs>368.9907999999999788</obs> <adj>368.9894074461432183</adj> <stdev>5.2312069473292331</stdev>
   <qrr>0.721</qrr> <f>47.225</f> <std-residual>1.654</std-residual>
   <err-obs>-19.301</err-obs> <err-adj>-5.376</err-adj>
   </direction>
<distance> <from>2</from> <to>407</to>
   <obs>388.5620000000000118</obs> <adj>388.5592806719370174</adj> <stdev>2.7924776908064697</stdev>
   <qrr>0.171</qrr> <f>43.656</f> <std-residual>0.664</std-residual>
   <err-obs>-3.984</err-obs> <err-adj>-1.265</err-adj>
   </distance>
<distance> <from>2</from> <to>409</to>
   <obs>257.4979999999999905</obs> <adj>257.4965706330680746</adj> <stdev>2.7770552313716341</stdev>
   <qrr>0.172</qrr> <f>43.968</f> <std-residual>0.348</std-residual>
   <err-obs>-2.084</err-obs> <err-adj>-0.654</err-adj>
   </distance>
<distance> <from>2</from> <to>411</to>
   <obs>360.2819999999999823</obs> <adj>360.2833078351698646</adj> <stdev>2.8818533583979900</stdev>
   <qrr>0.165</qrr> <f>41.853</f> <std-residual>0.324</std-residual>
   <err-obs>1.976</err-obs> <err-adj>0.668</err-adj>
   </distance>
<distance> <from>2</from> <to>416</to>
   <obs>338.9189999999999827</obs> <adj>338.9157377646045006</adj> <stdev>2.9348168184898213</stdev>
   <qrr>0.162</qrr> <f>40.785</f> <std-residual>0.817</std-residual>
   <err-obs>-5.024</err-obs> <err-adj>-1.762</err-adj>
   </distance>
<distance> <from>2</from> <to>418</to>
   <obs>292.0939999999999941</obs> <adj>292.0995302999771184</adj> <stdev>2.8676366811853256</stdev>
   <qrr>0.166</qrr> <f>42.140</f> <std-residual>1.368</std-residual>
   <err-obs>8.313</err-obs> <err-adj>2.783</err-adj>
   </distance>
<distance> <from>2</from> <to>420</to>
   <obs>261.4080000000000155</obs> <adj>261.4019329031524990</adj> <stdev>2.7847330155459300</stdev>
   <qrr>0.171</qrr> <f>43.813</f> <std-residual>1.480</std-residual>
   <err-obs>-8.866</err-obs> <err-adj>-2.799</err-adj>
   </distance>
<distance> <from>2</from> <to>422</to>
   <obs>452.2490000000000236</obs> <adj>452.2543926287197564</adj> <stdev>2.8719946331634731</stdev>
   <qrr>0.166</qrr> <f>42.052</f> <std-residual>1.335</std-residual>
   <err-obs>8.119</err-obs> <err-adj>2.726</err-adj>
   </distance>
<direction> <from>407</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9989310967951042</adj> <stdev>7.2357227120678145</stdev>
   <qrr>0.467</qrr> <f>27.003</f> <std-residual>1.578</std-residual>
   <err-obs>-22.882</err-obs> <err-adj>-12.193</err-adj>
   </direction>
<azimuth> <from>407</from> <to>403</to>
   <obs>334.4029399999999441</obs> <adj>334.4029399999999441</adj> <stdev>14.8684961779156311</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </azimuth>
<direction> <from>407</from> <to>409</to>
   <obs>193.3409999999999798</obs> <adj>193.3397282187079611</adj> <stdev>7.2047989281354505</stdev>
   <qrr>0.472</qrr> <f>27.315</f> <std-residual>1.868</std-residual>
   <err-obs>-26.962</err-obs> <err-adj>-14.245</err-adj>
   </direction>
<direction> <from>407</from> <to>2</to>
   <obs>239.4204000000000008</obs> <adj>239.4218463946227473</adj> <stdev>6.3287851190478426</stdev>
   <qrr>0.592</qrr> <f>36.152</f> <std-residual>1.896</std-residual>
   <err-obs>24.418</err-obs> <err-adj>9.954</err-adj>
   </direction>
<direction> <from>407</from> <to>422</to>
   <obs>323.5442999999999643</obs> <adj>323.5451942898741322</adj> <stdev>6.6079475597130521</stdev>
   <qrr>0.556</qrr> <f>33.336</f> <std-residual>1.210</std-residual>
   <err-obs>16.096</err-obs> <err-adj>7.153</err-adj>
   </direction>
<distance> <from>407</from> <to>409</to>
   <obs>281.9970000000000141</obs> <adj>281.9995005695833470</adj> <stdev>3.3879597930194056</stdev>
   <qrr>0.133</qrr> <f>31.642</f> <std-residual>0.691</std-residual>
   <err-obs>4.694</err-obs> <err-adj>2.193</err-adj>
   </distance>
<distance> <from>407</from> <to>422</to>
   <obs>346.4150000000000205</obs> <adj>346.4064665993185486</adj> <stdev>3.1322939307152282</stdev>
   <qrr>0.150</qrr> <f>36.800</f> <std-residual>2.222</std-residual>
   <err-obs>-14.209</err-obs> <err-adj>-5.675</err-adj>
   </distance>
<direction> <from>409</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9998640987312228</adj> <stdev>7.2937236743129610</stdev>
   <qrr>0.459</qrr> <f>26.418</f> <std-residual>0.202</std-residual>
   <err-obs>-2.964</err-obs> <err-adj>-1.605</err-adj>
   </direction>
<direction> <from>409</from> <to>407</to>
   <obs>102.2574999999999932</obs> <adj>102.2579378250548245</adj> <stdev>8.0394270005941983</stdev>
   <qrr>0.342</qrr> <f>18.895</f> <std-residual>0.755</std-residual>
   <err-obs>12.795</err-obs> <err-adj>8.416</err-adj>
   </direction>
<direction> <from>409</from> <to>411</to>
   <obs>310.1750999999999863</obs> <adj>310.1747980762139605</adj> <stdev>7.9282856257593295</stdev>
   <qrr>0.360</qrr> <f>20.016</f> <std-residual>0.507</std-residual>
   <err-obs>-8.381</err-obs> <err-adj>-5.362</err-adj>
   </direction>
<distance> <from>409</from> <to>411</to>
   <obs>296.2810000000000059</obs> <adj>296.2817052597903853</adj> <stdev>3.5070584804134359</stdev>
   <qrr>0.125</qrr> <f>29.238</f> <std-residual>0.201</std-residual>
   <err-obs>1.413</err-obs> <err-adj>0.707</err-adj>
   </distance>
<direction> <from>411</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>0.0001903389353687</adj> <stdev>6.3065022913997311</stdev>
   <qrr>0.595</qrr> <f>36.377</f> <std-residual>0.249</std-residual>
   <err-obs>3.198</err-obs> <err-adj>1.294</err-adj>
   </direction>
<direction> <from>411</from> <to>409</to>
   <obs>49.8646999999999991</obs> <adj>49.8643800655815639</adj> <stdev>7.2476364880061759</stdev>
   <qrr>0.465</qrr> <f>26.883</f> <std-residual>0.473</std-residual>
   <err-obs>-6.875</err-obs> <err-adj>-3.675</err-adj>
   </direction>
<direction> <from>411</from> <to>413</to>
   <obs>291.4952999999999861</obs> <adj>291.4946573558022465</adj> <stdev>7.7833672161894851</stdev>
   <qrr>0.383</qrr> <f>21.478</f> <std-residual>1.047</std-residual>
   <err-obs>-16.760</err-obs> <err-adj>-10.334</err-adj>
   </direction>
<direction> <from>411</from> <to>416</to>
   <obs>337.6666999999999916</obs> <adj>337.6674722396808193</adj> <stdev>6.4619454574035124</stdev>
   <qrr>0.575</qrr> <f>34.809</f> <std-residual>1.027</std-residual>
   <err-obs>13.430</err-obs> <err-adj>5.708</err-adj>
   </direction>
<distance> <from>411</from> <to>413</to>
   <obs>252.2659999999999911</obs> <adj>252.2661940357590993</adj> <stdev>3.5256869555882382</stdev>
   <qrr>0.123</qrr> <f>28.863</f> <std-residual>0.056</std-residual>
   <err-obs>0.393</err-obs> <err-adj>0.199</err-adj>
   </distance>
<distance> <from>411</from> <to>416</to>
   <obs>360.4490000000000123</obs> <adj>360.4495294020974256</adj> <stdev>3.0054464722878356</stdev>
   <qrr>0.158</qrr> <f>39.359</f> <std-residual>0.134</std-residual>
   <err-obs>0.837</err-obs> <err-adj>0.308</err-adj>
   </distance>
<direction> <from>413</from> <to>411</to>
   <obs>0.0000000000000000</obs> <adj>399.9997640117114770</adj> <stdev>8.4675809225534326</stdev>
   <qrr>0.270</qrr> <f>14.575</f> <std-residual>0.458</std-residual>
   <err-obs>-8.732</err-obs> <err-adj>-6.372</err-adj>
   </direction>
<direction> <from>413</from> <to>416</to>
   <obs>295.3582000000000107</obs> <adj>295.3584359882885337</adj> <stdev>8.4675809225534309</stdev>
   <qrr>0.270</qrr> <f>14.575</f> <std-residual>0.458</std-residual>
   <err-obs>8.732</err-obs> <err-adj>6.372</err-adj>
   </direction>
<distance> <from>413</from> <to>416</to>
   <obs>239.7450000000000045</obs> <adj>239.7394855624492322</adj> <stdev>3.5486678675624752</stdev>
   <qrr>0.122</qrr> <f>28.399</f> <std-residual>1.594</std-residual>
   <err-obs>-11.316</err-obs> <err-adj>-5.801</err-adj>
   </distance>
<direction> <from>416</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9999315979783887</adj> <stdev>6.3850858504552317</stdev>
   <qrr>0.585</qrr> <f>35.584</f> <std-residual>0.090</std-residual>
   <err-obs>-1.169</err-obs> <err-adj>-0.485</err-adj>
   </direction>
<direction> <from>416</from> <to>411</to>
   <obs>68.8064999999999998</obs> <adj>68.8060169389071348</adj> <stdev>6.5167253824139273</stdev>
   <qrr>0.568</qrr> <f>34.256</f> <std-residual>0.647</std-residual>
   <err-obs>-8.508</err-obs> <err-adj>-3.677</err-adj>
   </direction>
<direction> <from>416</from> <to>413</to>
   <obs>117.9921999999999969</obs> <adj>117.9918740316056187</adj> <stdev>7.8628175578372819</stdev>
   <qrr>0.371</qrr> <f>20.676</f> <std-residual>0.540</std-residual>
   <err-obs>-8.792</err-obs> <err-adj>-5.532</err-adj>
   </direction>
<direction> <from>416</from> <to>418</to>
   <obs>348.1605999999999881</obs> <adj>348.1614774315088425</adj> <stdev>7.1129704884295144</stdev>
   <qrr>0.485</qrr> <f>28.241</f> <std-residual>1.271</std-residual>
   <err-obs>18.089</err-obs> <err-adj>9.315</err-adj>
   </direction>
<distance> <from>416</from> <to>418</to>
   <obs>389.3969999999999914</obs> <adj>389.3939895823775146</adj> <stdev>3.5733684712479130</stdev>
   <qrr>0.120</qrr> <f>27.901</f> <std-residual>0.877</std-residual>
   <err-obs>-6.270</err-obs> <err-adj>-3.259</err-adj>
   </distance>
<direction> <from>418</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9995643858549670</adj> <stdev>6.7950167095769629</stdev>
   <qrr>0.530</qrr> <f>31.449</f> <std-residual>0.604</std-residual>
   <err-obs>-8.218</err-obs> <err-adj>-3.862</err-adj>
   </direction>
<direction> <from>418</from> <to>416</to>
   <obs>63.9346999999999994</obs> <adj>63.9352000558401343</adj> <stdev>7.4297756576548082</stdev>
   <qrr>0.438</qrr> <f>25.045</f> <std-residual>0.762</std-residual>
   <err-obs>11.412</err-obs> <err-adj>6.412</err-adj>
   </direction>
<direction> <from>418</from> <to>420</to>
   <obs>336.3190000000000168</obs> <adj>336.3189355583049291</adj> <stdev>7.7250607260701312</stdev>
   <qrr>0.393</qrr> <f>22.066</f> <std-residual>0.104</std-residual>
   <err-obs>-1.641</err-obs> <err-adj>-0.997</err-adj>
   </direction>
<distance> <from>418</from> <to>420</to>
   <obs>246.5939999999999941</obs> <adj>246.5976935006976873</adj> <stdev>3.4292561135140902</stdev>
   <qrr>0.130</qrr> <f>30.808</f> <std-residual>1.032</std-residual>
   <err-obs>7.086</err-obs> <err-adj>3.392</err-adj>
   </distance>
<direction> <from>420</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9998582480534424</adj> <stdev>7.5639583139042887</stdev>
   <qrr>0.418</qrr> <f>23.691</f> <std-residual>0.221</std-residual>
   <err-obs>-3.394</err-obs> <err-adj>-1.976</err-adj>
   </direction>
<direction> <from>420</from> <to>418</to>
   <obs>77.9221000000000004</obs> <adj>77.9219511298223040</adj> <stdev>7.9002017977027652</stdev>
   <qrr>0.365</qrr> <f>20.299</f> <std-residual>0.249</std-residual>
   <err-obs>-4.081</err-obs> <err-adj>-2.592</err-adj>
   </direction>
<direction> <from>420</from> <to>422</to>
   <obs>250.1803999999999633</obs> <adj>250.1806906221242457</adj> <stdev>8.3922029369448445</stdev>
   <qrr>0.283</qrr> <f>15.336</f> <std-residual>0.551</std-residual>
   <err-obs>10.262</err-obs> <err-adj>7.356</err-adj>
   </direction>
<distance> <from>420</from> <to>422</to>
   <obs>228.2069999999999936</obs> <adj>228.2087706425432430</adj> <stdev>3.4279462901719659</stdev>
   <qrr>0.130</qrr> <f>30.835</f> <std-residual>0.495</std-residual>
   <err-obs>3.395</err-obs> <err-adj>1.624</err-adj>
   </distance>
<direction> <from>422</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9992154847407164</adj> <stdev>5.8644612063237078</stdev>
   <qrr>0.650</qrr> <f>40.837</f> <std-residual>0.982</std-residual>
   <err-obs>-12.070</err-obs> <err-adj>-4.225</err-adj>
   </direction>
<direction> <from>422</from> <to>420</to>
   <obs>26.8834000000000017</obs> <adj>26.8840729377643868</adj> <stdev>7.0495108403213429</stdev>
   <qrr>0.494</qrr> <f>28.881</f> <std-residual>0.966</std-residual>
   <err-obs>13.616</err-obs> <err-adj>6.887</err-adj>
   </direction>
<direction> <from>422</from> <to>424</to>
   <obs>225.7963999999999771</obs> <adj>225.7959569635594903</adj> <stdev>7.3561066734551801</stdev>
   <qrr>0.449</qrr> <f>25.788</f> <std-residual>0.667</std-residual>
   <err-obs>-9.861</err-obs> <err-adj>-5.431</err-adj>
   </direction>
<direction> <from>422</from> <to>1</to>
   <obs>259.2124000000000024</obs> <adj>259.2137035176316999</adj> <stdev>6.2021828339004292</stdev>
   <qrr>0.608</qrr> <f>37.430</f> <std-residual>1.686</std-residual>
   <err-obs>21.422</err-obs> <err-adj>8.387</err-adj>
   </direction>
<direction> <from>422</from> <to>407</to>
   <obs>337.3724000000000274</obs> <adj>337.3716510963037081</adj> <stdev>6.2774476472478629</stdev>
   <qrr>0.599</qrr> <f>36.670</f> <std-residual>0.976</std-residual>
   <err-obs>-12.504</err-obs> <err-adj>-5.015</err-adj>
   </direction>
<distance> <from>422</from> <to>424</to>
   <obs>279.4049999999999727</obs> <adj>279.4040125553862026</adj> <stdev>3.7041732160017093</stdev>
   <qrr>0.110</qrr> <f>25.261</f> <std-residual>0.300</std-residual>
   <err-obs>-2.237</err-obs> <err-adj>-1.250</err-adj>
   </distance>
<direction> <from>424</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9995312868551878</adj> <stdev>8.5973743308533201</stdev>
   <qrr>0.248</qrr> <f>13.266</f> <std-residual>0.950</std-residual>
   <err-obs>-18.921</err-obs> <err-adj>-14.234</err-adj>
   </direction>
<direction> <from>424</from> <to>422</to>
   <obs>134.2955000000000041</obs> <adj>134.2959687131448447</adj> <stdev>8.5973743308533201</stdev>
   <qrr>0.248</qrr> <f>13.266</f> <std-residual>0.950</std-residual>
   <err-obs>18.921</err-obs> <err-adj>14.234</err-adj>
   </direction>

</observations>

</gama-local-adjustment>
