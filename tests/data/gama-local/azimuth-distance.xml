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
   <distances>22</distances>
   <directions>42</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>2</azimuths>
</observations-summary>

<project-equations>
   <equations>66</equations>
   <unknowns>33</unknowns>
   <degrees-of-freedom>33</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>3.2423952e+03</sum-of-squares>
   <disconnected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>9.9123357e+00</aposteriori>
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
   <point> <id>2</id> <x>1054933.801073</x> <y>643654.102322</y> </point>
   <point> <id>403</id> <x>1054612.601383</x> <y>644373.599586</y> </point>
   <point> <id>407</id> <x>1054821.171891</x> <y>644025.969227</y> </point>
   <point> <id>409</id> <x>1054703.678618</x> <y>643769.614710</y> </point>
   <point> <id>411</id> <x>1054614.598743</x> <y>643487.051187</y> </point>
   <point> <id>413</id> <x>1054700.755423</x> <y>643249.953820</y> </point>
   <point> <id>416</id> <x>1054931.439274</x> <y>643315.197527</y> </point>
   <point> <id>418</id> <x>1055216.477372</x> <y>643580.481891</y> </point>
   <point> <id>420</id> <x>1055139.906965</x> <y>643814.895342</y> </point>
   <point> <id>422</id> <x>1055167.226707</x> <y>644041.461205</y> </point>
   <point> <id>424</id> <x>1055205.411451</x> <y>644318.244816</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>2</id> <x>1054933.8009709082543850</x> <y>643654.1004737337352708</y> </point>
   <point> <id>403</id> <x>1054612.6013832422904670</x> <y>644373.5995860336115584</y> </point>
   <point> <id>407</id> <x>1054821.1620770872104913</x> <y>644025.9751760658109561</y> </point>
   <point> <id>409</id> <x>1054703.6698777135461569</x> <y>643769.6174154678592458</y> </point>
   <point> <id>411</id> <x>1054614.5888405763544142</x> <y>643487.0445616845972836</y> </point>
   <point> <id>413</id> <x>1054700.7440103271510452</x> <y>643249.9464398412965238</y> </point>
   <point> <id>416</id> <x>1054931.4340777513571084</x> <y>643315.1930009077768773</y> </point>
   <point> <id>418</id> <x>1055216.4724488384090364</x> <y>643580.4868119544116780</y> </point>
   <point> <id>420</id> <x>1055139.8987640626728535</x> <y>643814.8943486643256620</y> </point>
   <point> <id>422</id> <x>1055167.2222077115438879</x> <y>644041.4614964112406597</y> </point>
   <point> <id>424</id> <x>1055205.4113862267695367</x> <y>644318.2433399192523211</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>1</id> <approx>296.484371</approx> <adj>296.483630</adj> </orientation>
   <orientation> <id>2</id> <approx>96.484371</approx> <adj>96.485155</adj> </orientation>
   <orientation> <id>407</id> <approx>79.302131</approx> <adj>79.301804</adj> </orientation>
   <orientation> <id>409</id> <approx>370.383506</approx> <adj>370.383594</adj> </orientation>
   <orientation> <id>411</id> <approx>30.693792</approx> <adj>30.694012</adj> </orientation>
   <orientation> <id>413</id> <approx>122.189092</approx> <adj>122.188905</adj> </orientation>
   <orientation> <id>416</id> <approx>99.554861</approx> <adj>99.555467</adj> </orientation>
   <orientation> <id>418</id> <approx>183.780645</approx> <adj>183.781745</adj> </orientation>
   <orientation> <id>420</id> <approx>242.177256</approx> <adj>242.178729</adj> </orientation>
   <orientation> <id>422</id> <approx>265.476341</approx> <adj>265.475347</adj> </orientation>
   <orientation> <id>424</id> <approx>156.975995</approx> <adj>156.975335</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>33</dim> <band>32</band>
<flt>3.8904069e+02</flt> <flt>-2.0951503e+01</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.1775006e+02</flt> <flt>-7.3036162e+01</flt>
<flt>3.3585505e+02</flt> <flt>-1.2699497e+02</flt> <flt>4.6598861e+02</flt>
<flt>-1.6798869e+02</flt> <flt>5.7518697e+02</flt> <flt>-1.2830207e+02</flt>
<flt>5.4513192e+02</flt> <flt>-2.2053629e+01</flt> <flt>4.2293553e+02</flt>
<flt>1.0921944e+02</flt> <flt>3.1497842e+02</flt> <flt>7.3912625e+01</flt>
<flt>2.1061534e+02</flt> <flt>8.6326385e+01</flt> <flt>8.3069702e+01</flt>
<flt>1.0375555e+02</flt> <flt>2.9334171e+02</flt> <flt>2.9321114e+02</flt>
<flt>2.9320181e+02</flt> <flt>2.9320731e+02</flt> <flt>2.9321135e+02</flt>
<flt>2.9321355e+02</flt> <flt>2.9321487e+02</flt> <flt>2.9319871e+02</flt>
<flt>2.9317037e+02</flt> <flt>2.9323774e+02</flt> <flt>2.9340356e+02</flt>
<flt>1.1189089e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-1.1328595e+01</flt> <flt>1.0394958e+01</flt> <flt>-1.7562824e+01</flt>
<flt>1.6354209e+01</flt> <flt>-2.5269752e+01</flt> <flt>1.9356933e+01</flt>
<flt>-3.1663192e+01</flt> <flt>1.7142414e+01</flt> <flt>-3.0015703e+01</flt>
<flt>1.0992865e+01</flt> <flt>-2.3154230e+01</flt> <flt>3.2157490e+00</flt>
<flt>-1.6740400e+01</flt> <flt>4.5335417e+00</flt> <flt>-1.0905129e+01</flt>
<flt>7.4489354e-01</flt> <flt>-4.6943977e+00</flt> <flt>-3.1307227e+00</flt>
<flt>-1.4670490e+01</flt> <flt>-1.7032436e+01</flt> <flt>-1.7201265e+01</flt>
<flt>-1.7101819e+01</flt> <flt>-1.7028717e+01</flt> <flt>-1.6988827e+01</flt>
<flt>-1.6965057e+01</flt> <flt>-1.7257363e+01</flt> <flt>-1.7770019e+01</flt>
<flt>-1.6551271e+01</flt> <flt>-1.3551590e+01</flt> <flt>3.0543285e+01</flt>
<flt>-1.7599928e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>7.6365233e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.3069286e+02</flt> <flt>-3.9939326e+01</flt> <flt>1.9198274e+02</flt>
<flt>-6.8677964e+01</flt> <flt>2.5999338e+02</flt> <flt>-9.0066892e+01</flt>
<flt>3.1816023e+02</flt> <flt>-6.8828604e+01</flt> <flt>3.0195668e+02</flt>
<flt>-1.1924725e+01</flt> <flt>2.3640959e+02</flt> <flt>5.8826449e+01</flt>
<flt>1.7824149e+02</flt> <flt>4.0183127e+01</flt> <flt>1.2130105e+02</flt>
<flt>4.7989829e+01</flt> <flt>4.8891761e+01</flt> <flt>5.8543834e+01</flt>
<flt>1.6876245e+02</flt> <flt>1.5766015e+02</flt> <flt>1.5987260e+02</flt>
<flt>1.5377125e+02</flt> <flt>1.5600113e+02</flt> <flt>1.5669301e+02</flt>
<flt>1.5740885e+02</flt> <flt>1.5786053e+02</flt> <flt>1.5869642e+02</flt>
<flt>1.6335773e+02</flt> <flt>1.6755815e+02</flt> <flt>2.4606417e+01</flt>
<flt>-6.3601221e+01</flt> <flt>3.2472023e+01</flt> <flt>-8.8709867e+01</flt>
<flt>3.9737091e+01</flt> <flt>-1.1013805e+02</flt> <flt>3.1794466e+01</flt>
<flt>-1.0408034e+02</flt> <flt>1.0780045e+01</flt> <flt>-7.9959409e+01</flt>
<flt>-1.5221230e+01</flt> <flt>-5.8897225e+01</flt> <flt>-8.4210211e+00</flt>
<flt>-3.8768427e+01</flt> <flt>-1.1232692e+01</flt> <flt>-1.5366065e+01</flt>
<flt>-1.7352230e+01</flt> <flt>-5.4132522e+01</flt> <flt>-5.7810655e+01</flt>
<flt>-5.9711310e+01</flt> <flt>-5.7118908e+01</flt> <flt>-5.7625175e+01</flt>
<flt>-5.7873285e+01</flt> <flt>-5.8069754e+01</flt> <flt>-5.7650346e+01</flt>
<flt>-5.7044611e+01</flt> <flt>-5.7217049e+01</flt> <flt>-5.2923518e+01</flt>
<flt>2.9757522e+02</flt> <flt>-1.0873176e+02</flt> <flt>4.0459962e+02</flt>
<flt>-1.4273142e+02</flt> <flt>4.9650784e+02</flt> <flt>-1.0885700e+02</flt>
<flt>4.7017555e+02</flt> <flt>-1.8622454e+01</flt> <flt>3.6534917e+02</flt>
<flt>9.3604386e+01</flt> <flt>2.7296129e+02</flt> <flt>6.3630949e+01</flt>
<flt>1.8340920e+02</flt> <flt>7.4606874e+01</flt> <flt>7.2718205e+01</flt>
<flt>8.9957576e+01</flt> <flt>2.5549658e+02</flt> <flt>2.5008495e+02</flt>
<flt>2.5480581e+02</flt> <flt>2.4812034e+02</flt> <flt>2.4716982e+02</flt>
<flt>2.4839848e+02</flt> <flt>2.5022548e+02</flt> <flt>2.5082511e+02</flt>
<flt>2.5084986e+02</flt> <flt>2.5335886e+02</flt> <flt>2.5502366e+02</flt>
<flt>5.9946383e+01</flt> <flt>-1.5604390e+02</flt> <flt>7.1611210e+01</flt>
<flt>-1.9571410e+02</flt> <flt>5.6532055e+01</flt> <flt>-1.8419586e+02</flt>
<flt>1.7567223e+01</flt> <flt>-1.3975266e+02</flt> <flt>-3.0182450e+01</flt>
<flt>-1.0173318e+02</flt> <flt>-1.7924499e+01</flt> <flt>-6.6607031e+01</flt>
<flt>-2.3466332e+01</flt> <flt>-2.6000672e+01</flt> <flt>-3.1654230e+01</flt>
<flt>-9.3454383e+01</flt> <flt>-1.0501717e+02</flt> <flt>-1.0158169e+02</flt>
<flt>-1.0970655e+02</flt> <flt>-1.0737676e+02</flt> <flt>-1.0749009e+02</flt>
<flt>-1.0740317e+02</flt> <flt>-1.0497671e+02</flt> <flt>-1.0197409e+02</flt>
<flt>-9.7776798e+01</flt> <flt>-9.2325806e+01</flt> <flt>5.6858005e+02</flt>
<flt>-2.0597243e+02</flt> <flt>7.0199617e+02</flt> <flt>-1.5631202e+02</flt>
<flt>6.6161271e+02</flt> <flt>-2.6009286e+01</flt> <flt>5.0889735e+02</flt>
<flt>1.3420393e+02</flt> <flt>3.7698832e+02</flt> <flt>9.0435200e+01</flt>
<flt>2.5110875e+02</flt> <flt>1.0404959e+02</flt> <flt>9.8533818e+01</flt>
<flt>1.2457865e+02</flt> <flt>3.5076684e+02</flt> <flt>3.5804280e+02</flt>
<flt>3.5463380e+02</flt> <flt>3.6182400e+02</flt> <flt>3.6306567e+02</flt>
<flt>3.6069756e+02</flt> <flt>3.6229931e+02</flt> <flt>3.6017923e+02</flt>
<flt>3.5581953e+02</flt> <flt>3.5240706e+02</flt> <flt>3.5075053e+02</flt>
<flt>1.0118057e+02</flt> <flt>-2.6242089e+02</flt> <flt>7.8718616e+01</flt>
<flt>-2.4616593e+02</flt> <flt>2.3355295e+01</flt> <flt>-1.8516506e+02</flt>
<flt>-4.2871218e+01</flt> <flt>-1.3419512e+02</flt> <flt>-2.6104052e+01</flt>
<flt>-8.7649163e+01</flt> <flt>-3.2702811e+01</flt> <flt>-3.3996300e+01</flt>
<flt>-4.2492636e+01</flt> <flt>-1.2322957e+02</flt> <flt>-1.4022606e+02</flt>
<flt>-1.3206767e+02</flt> <flt>-1.4341593e+02</flt> <flt>-1.5396301e+02</flt>
<flt>-1.5323273e+02</flt> <flt>-1.5049847e+02</flt> <flt>-1.4213394e+02</flt>
<flt>-1.3585003e+02</flt> <flt>-1.2874002e+02</flt> <flt>-1.2215735e+02</flt>
<flt>8.8407627e+02</flt> <flt>-2.0171189e+02</flt> <flt>8.2532859e+02</flt>
<flt>-3.2523579e+01</flt> <flt>6.2976608e+02</flt> <flt>1.6966006e+02</flt>
<flt>4.6430603e+02</flt> <flt>1.1343117e+02</flt> <flt>3.0797298e+02</flt>
<flt>1.2891437e+02</flt> <flt>1.2020305e+02</flt> <flt>1.5379254e+02</flt>
<flt>4.3118647e+02</flt> <flt>4.4960684e+02</flt> <flt>4.3907398e+02</flt>
<flt>4.5349624e+02</flt> <flt>4.6859050e+02</flt> <flt>4.7948926e+02</flt>
<flt>4.6630853e+02</flt> <flt>4.5516252e+02</flt> <flt>4.4465211e+02</flt>
<flt>4.3573858e+02</flt> <flt>4.3127799e+02</flt> <flt>7.1932343e+01</flt>
<flt>-1.8940655e+02</flt> <flt>2.3974253e+01</flt> <flt>-1.4188130e+02</flt>
<flt>-3.0014864e+01</flt> <flt>-1.0243154e+02</flt> <flt>-1.7720204e+01</flt>
<flt>-6.6877513e+01</flt> <flt>-2.3651645e+01</flt> <flt>-2.6059760e+01</flt>
<flt>-3.1851377e+01</flt> <flt>-9.3893256e+01</flt> <flt>-1.0706161e+02</flt>
<flt>-1.0095253e+02</flt> <flt>-1.0853617e+02</flt> <flt>-1.1433290e+02</flt>
<flt>-1.2248599e+02</flt> <flt>-1.1917943e+02</flt> <flt>-1.1037663e+02</flt>
<flt>-1.0426993e+02</flt> <flt>-9.8427335e+01</flt> <flt>-9.2776850e+01</flt>
<flt>7.8280265e+02</flt> <flt>-3.0988128e+01</flt> <flt>5.9735304e+02</flt>
<flt>1.6006928e+02</flt> <flt>4.4044339e+02</flt> <flt>1.0723198e+02</flt>
<flt>2.9228339e+02</flt> <flt>1.2208450e+02</flt> <flt>1.1419833e+02</flt>
<flt>1.4574803e+02</flt> <flt>4.0895291e+02</flt> <flt>4.2460843e+02</flt>
<flt>4.1519630e+02</flt> <flt>4.2558985e+02</flt> <flt>4.3488895e+02</flt>
<flt>4.3638651e+02</flt> <flt>4.3833248e+02</flt> <flt>4.3073635e+02</flt>
<flt>4.2102191e+02</flt> <flt>4.1287412e+02</flt> <flt>4.0908224e+02</flt>
<flt>1.9404437e+01</flt> <flt>-2.4838485e+01</flt> <flt>5.1254212e+00</flt>
<flt>-1.7568866e+01</flt> <flt>4.7877663e+00</flt> <flt>-1.1529290e+01</flt>
<flt>5.7653724e-01</flt> <flt>-4.9617569e+00</flt> <flt>-3.3881555e+00</flt>
<flt>-1.5505001e+01</flt> <flt>-1.7928585e+01</flt> <flt>-1.8374109e+01</flt>
<flt>-1.9113352e+01</flt> <flt>-1.6679348e+01</flt> <flt>-1.3852244e+01</flt>
<flt>-1.5986163e+01</flt> <flt>-1.8470682e+01</flt> <flt>-1.8111715e+01</flt>
<flt>-1.7338645e+01</flt> <flt>-1.4374535e+01</flt> <flt>4.6844580e+02</flt>
<flt>1.1992289e+02</flt> <flt>3.4539967e+02</flt> <flt>8.2672768e+01</flt>
<flt>2.2954924e+02</flt> <flt>9.4626688e+01</flt> <flt>9.0234572e+01</flt>
<flt>1.1336973e+02</flt> <flt>3.1935730e+02</flt> <flt>3.2204669e+02</flt>
<flt>3.1999578e+02</flt> <flt>3.2196508e+02</flt> <flt>3.2374640e+02</flt>
<flt>3.2324751e+02</flt> <flt>3.2259509e+02</flt> <flt>3.2513316e+02</flt>
<flt>3.2533740e+02</flt> <flt>3.2101276e+02</flt> <flt>3.2012023e+02</flt>
<flt>5.2567035e+01</flt> <flt>8.7058051e+01</flt> <flt>3.3335979e+01</flt>
<flt>5.6620008e+01</flt> <flt>3.0633289e+01</flt> <flt>2.0950102e+01</flt>
<flt>3.1851437e+01</flt> <flt>8.1408456e+01</flt> <flt>9.1662198e+01</flt>
<flt>8.3738300e+01</flt> <flt>8.9321625e+01</flt> <flt>9.3875025e+01</flt>
<flt>9.5951646e+01</flt> <flt>9.7501854e+01</flt> <flt>1.0250783e+02</flt>
<flt>9.0165222e+01</flt> <flt>8.2900975e+01</flt> <flt>8.2351246e+01</flt>
<flt>2.6165129e+02</flt> <flt>6.0367724e+01</flt> <flt>1.7491678e+02</flt>
<flt>7.0297050e+01</flt> <flt>6.9576405e+01</flt> <flt>8.4758998e+01</flt>
<flt>2.4054766e+02</flt> <flt>2.3404015e+02</flt> <flt>2.3654987e+02</flt>
<flt>2.3441702e+02</flt> <flt>2.3445945e+02</flt> <flt>2.3428900e+02</flt>
<flt>2.3383956e+02</flt> <flt>2.3120625e+02</flt> <flt>2.3279600e+02</flt>
<flt>2.3968204e+02</flt> <flt>2.4219886e+02</flt> <flt>2.9825128e+01</flt>
<flt>3.8964733e+01</flt> <flt>2.3334461e+01</flt> <flt>1.4152688e+01</flt>
<flt>2.2902367e+01</flt> <flt>5.6071132e+01</flt> <flt>6.1216040e+01</flt>
<flt>5.6635963e+01</flt> <flt>5.9434888e+01</flt> <flt>6.1398452e+01</flt>
<flt>6.1882073e+01</flt> <flt>6.2051043e+01</flt> <flt>6.1543198e+01</flt>
<flt>6.1171225e+01</flt> <flt>5.7011320e+01</flt> <flt>5.7437213e+01</flt>
<flt>1.2180257e+02</flt> <flt>4.6765745e+01</flt> <flt>4.9909275e+01</flt>
<flt>5.6802037e+01</flt> <flt>1.6405979e+02</flt> <flt>1.5288221e+02</flt>
<flt>1.5661497e+02</flt> <flt>1.5308014e+02</flt> <flt>1.5282283e+02</flt>
<flt>1.5277378e+02</flt> <flt>1.5261747e+02</flt> <flt>1.5082341e+02</flt>
<flt>1.4905398e+02</flt> <flt>1.5785029e+02</flt> <flt>1.6609759e+02</flt>
<flt>2.8789911e+01</flt> <flt>1.6764176e+01</flt> <flt>2.7858103e+01</flt>
<flt>6.7118960e+01</flt> <flt>6.6782884e+01</flt> <flt>6.7035999e+01</flt>
<flt>6.6311819e+01</flt> <flt>6.6706019e+01</flt> <flt>6.6811659e+01</flt>
<flt>6.6856355e+01</flt> <flt>6.6568680e+01</flt> <flt>6.6645287e+01</flt>
<flt>6.9184983e+01</flt> <flt>6.9288582e+01</flt> <flt>2.8276073e+01</flt>
<flt>1.9761999e+01</flt> <flt>6.7218194e+01</flt> <flt>5.8358271e+01</flt>
<flt>6.0468338e+01</flt> <flt>5.8511054e+01</flt> <flt>5.8280302e+01</flt>
<flt>5.8244178e+01</flt> <flt>5.8174300e+01</flt> <flt>5.7289231e+01</flt>
<flt>5.5962408e+01</flt> <flt>5.7464125e+01</flt> <flt>6.1433131e+01</flt>
<flt>4.1893784e+01</flt> <flt>8.4210516e+01</flt> <flt>7.8536080e+01</flt>
<flt>7.9152043e+01</flt> <flt>7.8068766e+01</flt> <flt>7.8409910e+01</flt>
<flt>7.8504483e+01</flt> <flt>7.8550842e+01</flt> <flt>7.8227576e+01</flt>
<flt>7.8303881e+01</flt> <flt>8.2141116e+01</flt> <flt>9.3723005e+01</flt>
<flt>2.5299505e+02</flt> <flt>2.1656953e+02</flt> <flt>2.1957085e+02</flt>
<flt>2.1517618e+02</flt> <flt>2.1594060e+02</flt> <flt>2.1620161e+02</flt>
<flt>2.1639274e+02</flt> <flt>2.1547135e+02</flt> <flt>2.1471843e+02</flt>
<flt>2.2125094e+02</flt> <flt>2.3091577e+02</flt> <flt>2.5004706e+02</flt>
<flt>2.2735531e+02</flt> <flt>2.4010792e+02</flt> <flt>2.4541706e+02</flt>
<flt>2.4579499e+02</flt> <flt>2.4599348e+02</flt> <flt>2.4361626e+02</flt>
<flt>2.3529665e+02</flt> <flt>2.2357878e+02</flt> <flt>2.1646185e+02</flt>
<flt>2.5310580e+02</flt> <flt>2.2917647e+02</flt> <flt>2.2726433e+02</flt>
<flt>2.2768397e+02</flt> <flt>2.2829856e+02</flt> <flt>2.2745003e+02</flt>
<flt>2.2600034e+02</flt> <flt>2.2481976e+02</flt> <flt>2.2033757e+02</flt>
<flt>2.8359289e+02</flt> <flt>2.5073791e+02</flt> <flt>2.4808358e+02</flt>
<flt>2.4730936e+02</flt> <flt>2.4141442e+02</flt> <flt>2.3379747e+02</flt>
<flt>2.2318615e+02</flt> <flt>2.1621636e+02</flt> <flt>2.9888706e+02</flt>
<flt>2.7916905e+02</flt> <flt>2.6743378e+02</flt> <flt>2.5064067e+02</flt>
<flt>2.3720468e+02</flt> <flt>2.2369030e+02</flt> <flt>2.1631262e+02</flt>
<flt>3.5762765e+02</flt> <flt>2.7879893e+02</flt> <flt>2.5257963e+02</flt>
<flt>2.3757772e+02</flt> <flt>2.2375386e+02</flt> <flt>2.1635283e+02</flt>
<flt>2.9808302e+02</flt> <flt>2.5617052e+02</flt> <flt>2.3781431e+02</flt>
<flt>2.2365527e+02</flt> <flt>2.1624721e+02</flt> <flt>2.9804336e+02</flt>
<flt>2.4393627e+02</flt> <flt>2.2254292e+02</flt> <flt>2.1432609e+02</flt>
<flt>2.7478914e+02</flt> <flt>2.2417288e+02</flt> <flt>2.1297587e+02</flt>
<flt>2.4794916e+02</flt> <flt>2.2575279e+02</flt> <flt>2.9421323e+02</flt>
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
   <obs>96.4843705724329652</obs> <adj>96.4843705724329652</adj> <stdev>14.8685035090412576</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </azimuth>
<direction> <from>1</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>0.0007401318918409</adj> <stdev>5.6500133439713434</stdev>
   <qrr>0.675</qrr> <f>43.000</f> <std-residual>0.909</std-residual>
   <err-obs>10.963</err-obs> <err-adj>3.562</err-adj>
   </direction>
<direction> <from>1</from> <to>422</to>
   <obs>28.2057000000000002</obs> <adj>28.2054198206922386</adj> <stdev>5.5412816127076336</stdev>
   <qrr>0.687</qrr> <f>44.097</f> <std-residual>0.341</std-residual>
   <err-obs>-4.075</err-obs> <err-adj>-1.274</err-adj>
   </direction>
<direction> <from>1</from> <to>424</to>
   <obs>60.4905999999999935</obs> <adj>60.4912358408888267</adj> <stdev>7.0349696827123500</stdev>
   <qrr>0.496</qrr> <f>29.028</f> <std-residual>0.911</std-residual>
   <err-obs>12.812</err-obs> <err-adj>6.453</err-adj>
   </direction>
<azimuth> <from>1</from> <to>403</to>
   <obs>20.8505700000000047</obs> <adj>20.8505700000000047</adj> <stdev>14.8685035090412594</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </azimuth>
<direction> <from>1</from> <to>407</to>
   <obs>382.8181999999999334</obs> <adj>382.8171042065270058</adj> <stdev>5.9404133006823567</stdev>
   <qrr>0.641</qrr> <f>40.070</f> <std-residual>1.381</std-residual>
   <err-obs>-17.099</err-obs> <err-adj>-6.141</err-adj>
   </direction>
<distance> <from>1</from> <to>2</to>
   <obs>845.7770000000000437</obs> <adj>845.7788512244924277</adj> <stdev>3.1671594306776951</stdev>
   <qrr>0.148</qrr> <f>36.097</f> <std-residual>0.486</std-residual>
   <err-obs>3.129</err-obs> <err-adj>1.278</err-adj>
   </distance>
<distance> <from>1</from> <to>422</to>
   <obs>493.7930000000000064</obs> <adj>493.7991767876604285</adj> <stdev>3.0574251008505158</stdev>
   <qrr>0.155</qrr> <f>38.311</f> <std-residual>1.583</std-residual>
   <err-obs>9.972</err-obs> <err-adj>3.795</err-adj>
   </distance>
<distance> <from>1</from> <to>424</to>
   <obs>288.3009999999999877</obs> <adj>288.3006189304672375</adj> <stdev>3.7835680126999027</stdev>
   <qrr>0.104</qrr> <f>23.659</f> <std-residual>0.119</std-residual>
   <err-obs>-0.913</err-obs> <err-adj>-0.532</err-adj>
   </distance>
<distance> <from>1</from> <to>403</to>
   <obs>388.5360000000000014</obs> <adj>388.5360000000000014</adj> <stdev>4.9561678363470865</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<distance> <from>1</from> <to>407</to>
   <obs>498.7500000000000000</obs> <adj>498.7466759763277082</adj> <stdev>3.3544192121160705</stdev>
   <qrr>0.135</qrr> <f>32.318</f> <std-residual>0.911</std-residual>
   <err-obs>-6.134</err-obs> <err-adj>-2.810</err-adj>
   </distance>
<direction> <from>2</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9992157902295276</adj> <stdev>5.3828122744633298</stdev>
   <qrr>0.705</qrr> <f>45.696</f> <std-residual>0.942</std-residual>
   <err-obs>-11.122</err-obs> <err-adj>-3.280</err-adj>
   </direction>
<direction> <from>2</from> <to>407</to>
   <obs>22.2376000000000005</obs> <adj>22.2384951636015273</adj> <stdev>5.6277760684233176</stdev>
   <qrr>0.678</qrr> <f>43.225</f> <std-residual>1.097</std-residual>
   <err-obs>13.210</err-obs> <err-adj>4.258</err-adj>
   </direction>
<direction> <from>2</from> <to>409</to>
   <obs>73.8983999999999810</obs> <adj>73.8983032590815867</adj> <stdev>6.6648183729702382</stdev>
   <qrr>0.548</qrr> <f>32.762</f> <std-residual>0.132</std-residual>
   <err-obs>-1.766</err-obs> <err-adj>-0.798</err-adj>
   </direction>
<direction> <from>2</from> <to>411</to>
   <obs>134.2090000000000032</obs> <adj>134.2090475113081425</adj> <stdev>6.4952106303193222</stdev>
   <qrr>0.571</qrr> <f>34.473</f> <std-residual>0.063</std-residual>
   <err-obs>0.833</err-obs> <err-adj>0.358</err-adj>
   </direction>
<direction> <from>2</from> <to>416</to>
   <obs>203.0706000000000131</obs> <adj>203.0702440708631684</adj> <stdev>6.6504166313326785</stdev>
   <qrr>0.550</qrr> <f>32.908</f> <std-residual>0.484</std-residual>
   <err-obs>-6.473</err-obs> <err-adj>-2.914</err-adj>
   </direction>
<direction> <from>2</from> <to>418</to>
   <obs>287.2950999999999908</obs> <adj>287.2961542342646908</adj> <stdev>6.9481866435666815</stdev>
   <qrr>0.509</qrr> <f>29.904</f> <std-residual>1.491</std-residual>
   <err-obs>20.726</err-obs> <err-adj>10.184</err-adj>
   </direction>
<direction> <from>2</from> <to>420</to>
   <obs>345.6927999999999201</obs> <adj>345.6934325244004071</adj> <stdev>6.2239182411227789</stdev>
   <qrr>0.606</qrr> <f>37.210</f> <std-residual>0.820</std-residual>
   <err-obs>10.442</err-obs> <err-adj>4.117</err-adj>
   </direction>
<direction> <from>2</from> <to>422</to>
   <obs>368.9907999999999788</obs> <adj>368.9894074462508229</adj> <stdev>5.2312100814681886</stdev>
   <qrr>0.721</qrr> <f>47.225</f> <std-residual>1.654</std-residual>
   <err-obs>-19.301</err-obs> <err-adj>-5.376</err-adj>
   </direction>
<distance> <from>2</from> <to>407</to>
   <obs>388.5620000000000118</obs> <adj>388.5592806590898931</adj> <stdev>2.7924784006972896</stdev>
   <qrr>0.171</qrr> <f>43.657</f> <std-residual>0.664</std-residual>
   <err-obs>-3.984</err-obs> <err-adj>-1.265</err-adj>
   </distance>
<distance> <from>2</from> <to>409</to>
   <obs>257.4979999999999905</obs> <adj>257.4965706227738451</adj> <stdev>2.7770539845347479</stdev>
   <qrr>0.172</qrr> <f>43.968</f> <std-residual>0.348</std-residual>
   <err-obs>-2.084</err-obs> <err-adj>-0.654</err-adj>
   </distance>
<distance> <from>2</from> <to>411</to>
   <obs>360.2819999999999823</obs> <adj>360.2833078307826895</adj> <stdev>2.8818533253560523</stdev>
   <qrr>0.165</qrr> <f>41.853</f> <std-residual>0.324</std-residual>
   <err-obs>1.976</err-obs> <err-adj>0.668</err-adj>
   </distance>
<distance> <from>2</from> <to>416</to>
   <obs>338.9189999999999827</obs> <adj>338.9157377501407495</adj> <stdev>2.9348162391354116</stdev>
   <qrr>0.162</qrr> <f>40.785</f> <std-residual>0.817</std-residual>
   <err-obs>-5.024</err-obs> <err-adj>-1.762</err-adj>
   </distance>
<distance> <from>2</from> <to>418</to>
   <obs>292.0939999999999941</obs> <adj>292.0995303099053331</adj> <stdev>2.8676366151134278</stdev>
   <qrr>0.166</qrr> <f>42.140</f> <std-residual>1.368</std-residual>
   <err-obs>8.313</err-obs> <err-adj>2.783</err-adj>
   </distance>
<distance> <from>2</from> <to>420</to>
   <obs>261.4080000000000155</obs> <adj>261.4019329047451379</adj> <stdev>2.7847338912761059</stdev>
   <qrr>0.171</qrr> <f>43.813</f> <std-residual>1.480</std-residual>
   <err-obs>-8.866</err-obs> <err-adj>-2.799</err-adj>
   </distance>
<distance> <from>2</from> <to>422</to>
   <obs>452.2490000000000236</obs> <adj>452.2543926341563179</adj> <stdev>2.8719951168673030</stdev>
   <qrr>0.166</qrr> <f>42.052</f> <std-residual>1.335</std-residual>
   <err-obs>8.119</err-obs> <err-adj>2.726</err-adj>
   </distance>
<direction> <from>407</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9989310969504004</adj> <stdev>7.2357262834506901</stdev>
   <qrr>0.467</qrr> <f>27.003</f> <std-residual>1.578</std-residual>
   <err-obs>-22.882</err-obs> <err-adj>-12.193</err-adj>
   </direction>
<direction> <from>407</from> <to>409</to>
   <obs>193.3409999999999798</obs> <adj>193.3397282171684992</adj> <stdev>7.2048011998212758</stdev>
   <qrr>0.472</qrr> <f>27.315</f> <std-residual>1.868</std-residual>
   <err-obs>-26.962</err-obs> <err-adj>-14.245</err-adj>
   </direction>
<direction> <from>407</from> <to>2</to>
   <obs>239.4204000000000008</obs> <adj>239.4218463956871403</adj> <stdev>6.3287898045836819</stdev>
   <qrr>0.592</qrr> <f>36.152</f> <std-residual>1.896</std-residual>
   <err-obs>24.418</err-obs> <err-adj>9.954</err-adj>
   </direction>
<direction> <from>407</from> <to>422</to>
   <obs>323.5442999999999643</obs> <adj>323.5451942901939333</adj> <stdev>6.6079519726320468</stdev>
   <qrr>0.556</qrr> <f>33.336</f> <std-residual>1.210</std-residual>
   <err-obs>16.096</err-obs> <err-adj>7.153</err-adj>
   </direction>
<distance> <from>407</from> <to>409</to>
   <obs>281.9970000000000141</obs> <adj>281.9995005794695544</adj> <stdev>3.3879583807612295</stdev>
   <qrr>0.133</qrr> <f>31.642</f> <std-residual>0.691</std-residual>
   <err-obs>4.694</err-obs> <err-adj>2.193</err-adj>
   </distance>
<distance> <from>407</from> <to>422</to>
   <obs>346.4150000000000205</obs> <adj>346.4064665834363268</adj> <stdev>3.1322935829599050</stdev>
   <qrr>0.150</qrr> <f>36.800</f> <std-residual>2.222</std-residual>
   <err-obs>-14.209</err-obs> <err-adj>-5.675</err-adj>
   </distance>
<direction> <from>409</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9998640980643358</adj> <stdev>7.2937307262128703</stdev>
   <qrr>0.459</qrr> <f>26.418</f> <std-residual>0.202</std-residual>
   <err-obs>-2.964</err-obs> <err-adj>-1.605</err-adj>
   </direction>
<direction> <from>409</from> <to>407</to>
   <obs>102.2574999999999932</obs> <adj>102.2579378240656638</adj> <stdev>8.0394315790749022</stdev>
   <qrr>0.342</qrr> <f>18.895</f> <std-residual>0.755</std-residual>
   <err-obs>12.795</err-obs> <err-adj>8.416</err-adj>
   </direction>
<direction> <from>409</from> <to>411</to>
   <obs>310.1750999999999863</obs> <adj>310.1747980778699798</adj> <stdev>7.9282927099369989</stdev>
   <qrr>0.360</qrr> <f>20.016</f> <std-residual>0.507</std-residual>
   <err-obs>-8.381</err-obs> <err-adj>-5.362</err-adj>
   </direction>
<distance> <from>409</from> <to>411</to>
   <obs>296.2810000000000059</obs> <adj>296.2817052566566645</adj> <stdev>3.5070568809773413</stdev>
   <qrr>0.125</qrr> <f>29.239</f> <std-residual>0.201</std-residual>
   <err-obs>1.413</err-obs> <err-adj>0.707</err-adj>
   </distance>
<direction> <from>411</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>0.0001903379673732</adj> <stdev>6.3065080430876916</stdev>
   <qrr>0.595</qrr> <f>36.377</f> <std-residual>0.249</std-residual>
   <err-obs>3.198</err-obs> <err-adj>1.294</err-adj>
   </direction>
<direction> <from>411</from> <to>409</to>
   <obs>49.8646999999999991</obs> <adj>49.8643800655463849</adj> <stdev>7.2476427997169699</stdev>
   <qrr>0.465</qrr> <f>26.883</f> <std-residual>0.473</std-residual>
   <err-obs>-6.875</err-obs> <err-adj>-3.675</err-adj>
   </direction>
<direction> <from>411</from> <to>413</to>
   <obs>291.4952999999999861</obs> <adj>291.4946573559655008</adj> <stdev>7.7833714706240382</stdev>
   <qrr>0.383</qrr> <f>21.478</f> <std-residual>1.047</std-residual>
   <err-obs>-16.760</err-obs> <err-adj>-10.334</err-adj>
   </direction>
<direction> <from>411</from> <to>416</to>
   <obs>337.6666999999999916</obs> <adj>337.6674722405207376</adj> <stdev>6.4619500610290395</stdev>
   <qrr>0.575</qrr> <f>34.809</f> <std-residual>1.027</std-residual>
   <err-obs>13.430</err-obs> <err-adj>5.708</err-adj>
   </direction>
<distance> <from>411</from> <to>413</to>
   <obs>252.2659999999999911</obs> <adj>252.2661940363640554</adj> <stdev>3.5256873047163606</stdev>
   <qrr>0.123</qrr> <f>28.863</f> <std-residual>0.056</std-residual>
   <err-obs>0.393</err-obs> <err-adj>0.199</err-adj>
   </distance>
<distance> <from>411</from> <to>416</to>
   <obs>360.4490000000000123</obs> <adj>360.4495294007096504</adj> <stdev>3.0054463670828890</stdev>
   <qrr>0.158</qrr> <f>39.359</f> <std-residual>0.134</std-residual>
   <err-obs>0.837</err-obs> <err-adj>0.308</err-adj>
   </distance>
<direction> <from>413</from> <to>411</to>
   <obs>0.0000000000000000</obs> <adj>399.9997640116562820</adj> <stdev>8.4675851658389689</stdev>
   <qrr>0.270</qrr> <f>14.575</f> <std-residual>0.458</std-residual>
   <err-obs>-8.732</err-obs> <err-adj>-6.372</err-adj>
   </direction>
<direction> <from>413</from> <to>416</to>
   <obs>295.3582000000000107</obs> <adj>295.3584359883437287</adj> <stdev>8.4675851658389671</stdev>
   <qrr>0.270</qrr> <f>14.575</f> <std-residual>0.458</std-residual>
   <err-obs>8.732</err-obs> <err-adj>6.372</err-adj>
   </direction>
<distance> <from>413</from> <to>416</to>
   <obs>239.7450000000000045</obs> <adj>239.7394855630162738</adj> <stdev>3.5486691211396599</stdev>
   <qrr>0.122</qrr> <f>28.399</f> <std-residual>1.594</std-residual>
   <err-obs>-11.316</err-obs> <err-adj>-5.801</err-adj>
   </distance>
<direction> <from>416</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9999315966388167</adj> <stdev>6.3850894122207524</stdev>
   <qrr>0.585</qrr> <f>35.584</f> <std-residual>0.090</std-residual>
   <err-obs>-1.169</err-obs> <err-adj>-0.485</err-adj>
   </direction>
<direction> <from>416</from> <to>411</to>
   <obs>68.8064999999999998</obs> <adj>68.8060169396372316</adj> <stdev>6.5167287347876615</stdev>
   <qrr>0.568</qrr> <f>34.256</f> <std-residual>0.647</std-residual>
   <err-obs>-8.508</err-obs> <err-adj>-3.677</err-adj>
   </direction>
<direction> <from>416</from> <to>413</to>
   <obs>117.9921999999999969</obs> <adj>117.9918740317693135</adj> <stdev>7.8628226202943106</stdev>
   <qrr>0.371</qrr> <f>20.676</f> <std-residual>0.540</std-residual>
   <err-obs>-8.792</err-obs> <err-adj>-5.532</err-adj>
   </direction>
<direction> <from>416</from> <to>418</to>
   <obs>348.1605999999999881</obs> <adj>348.1614774319546086</adj> <stdev>7.1129777163128347</stdev>
   <qrr>0.485</qrr> <f>28.241</f> <std-residual>1.271</std-residual>
   <err-obs>18.089</err-obs> <err-adj>9.315</err-adj>
   </direction>
<distance> <from>416</from> <to>418</to>
   <obs>389.3969999999999914</obs> <adj>389.3939895867862333</adj> <stdev>3.5733694537026710</stdev>
   <qrr>0.120</qrr> <f>27.901</f> <std-residual>0.877</std-residual>
   <err-obs>-6.270</err-obs> <err-adj>-3.259</err-adj>
   </distance>
<direction> <from>418</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9995643848263853</adj> <stdev>6.7950206388777490</stdev>
   <qrr>0.530</qrr> <f>31.449</f> <std-residual>0.604</std-residual>
   <err-obs>-8.218</err-obs> <err-adj>-3.862</err-adj>
   </direction>
<direction> <from>418</from> <to>416</to>
   <obs>63.9346999999999994</obs> <adj>63.9352000567406407</adj> <stdev>7.4297821270878375</stdev>
   <qrr>0.438</qrr> <f>25.045</f> <std-residual>0.762</std-residual>
   <err-obs>11.412</err-obs> <err-adj>6.412</err-adj>
   </direction>
<direction> <from>418</from> <to>420</to>
   <obs>336.3190000000000168</obs> <adj>336.3189355584329974</adj> <stdev>7.7250652534283182</stdev>
   <qrr>0.393</qrr> <f>22.066</f> <std-residual>0.104</std-residual>
   <err-obs>-1.641</err-obs> <err-adj>-0.997</err-adj>
   </direction>
<distance> <from>418</from> <to>420</to>
   <obs>246.5939999999999941</obs> <adj>246.5976935049580447</adj> <stdev>3.4292573641185697</stdev>
   <qrr>0.130</qrr> <f>30.808</f> <std-residual>1.032</std-residual>
   <err-obs>7.086</err-obs> <err-adj>3.392</err-adj>
   </distance>
<direction> <from>420</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9998582472634894</adj> <stdev>7.5639612818152155</stdev>
   <qrr>0.418</qrr> <f>23.691</f> <std-residual>0.221</std-residual>
   <err-obs>-3.394</err-obs> <err-adj>-1.976</err-adj>
   </direction>
<direction> <from>420</from> <to>418</to>
   <obs>77.9221000000000004</obs> <adj>77.9219511307343424</adj> <stdev>7.9002054099282759</stdev>
   <qrr>0.365</qrr> <f>20.299</f> <std-residual>0.249</std-residual>
   <err-obs>-4.081</err-obs> <err-adj>-2.592</err-adj>
   </direction>
<direction> <from>420</from> <to>422</to>
   <obs>250.1803999999999633</obs> <adj>250.1806906220021460</adj> <stdev>8.3922070647319327</stdev>
   <qrr>0.283</qrr> <f>15.336</f> <std-residual>0.551</std-residual>
   <err-obs>10.262</err-obs> <err-adj>7.356</err-adj>
   </direction>
<distance> <from>420</from> <to>422</to>
   <obs>228.2069999999999936</obs> <adj>228.2087706435280268</adj> <stdev>3.4279477799238856</stdev>
   <qrr>0.130</qrr> <f>30.835</f> <std-residual>0.495</std-residual>
   <err-obs>3.395</err-obs> <err-adj>1.624</err-adj>
   </distance>
<direction> <from>422</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9992154846196968</adj> <stdev>5.8644638842450973</stdev>
   <qrr>0.650</qrr> <f>40.837</f> <std-residual>0.982</std-residual>
   <err-obs>-12.070</err-obs> <err-adj>-4.225</err-adj>
   </direction>
<direction> <from>422</from> <to>420</to>
   <obs>26.8834000000000017</obs> <adj>26.8840729375080514</adj> <stdev>7.0495142280773191</stdev>
   <qrr>0.494</qrr> <f>28.881</f> <std-residual>0.966</std-residual>
   <err-obs>13.616</err-obs> <err-adj>6.887</err-adj>
   </direction>
<direction> <from>422</from> <to>424</to>
   <obs>225.7963999999999771</obs> <adj>225.7959569639962467</adj> <stdev>7.3561099498509241</stdev>
   <qrr>0.449</qrr> <f>25.788</f> <std-residual>0.667</std-residual>
   <err-obs>-9.861</err-obs> <err-adj>-5.431</err-adj>
   </direction>
<direction> <from>422</from> <to>1</to>
   <obs>259.2124000000000024</obs> <adj>259.2137035173988124</adj> <stdev>6.2021877947426134</stdev>
   <qrr>0.608</qrr> <f>37.430</f> <std-residual>1.686</std-residual>
   <err-obs>21.422</err-obs> <err-adj>8.387</err-adj>
   </direction>
<direction> <from>422</from> <to>407</to>
   <obs>337.3724000000000274</obs> <adj>337.3716510964771942</adj> <stdev>6.2774511386786704</stdev>
   <qrr>0.599</qrr> <f>36.670</f> <std-residual>0.976</std-residual>
   <err-obs>-12.504</err-obs> <err-adj>-5.015</err-adj>
   </direction>
<distance> <from>422</from> <to>424</to>
   <obs>279.4049999999999727</obs> <adj>279.4040125515505224</adj> <stdev>3.7041718304663052</stdev>
   <qrr>0.110</qrr> <f>25.261</f> <std-residual>0.300</std-residual>
   <err-obs>-2.237</err-obs> <err-adj>-1.250</err-adj>
   </distance>
<direction> <from>424</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9995312867995381</adj> <stdev>8.5973789766042099</stdev>
   <qrr>0.248</qrr> <f>13.266</f> <std-residual>0.950</std-residual>
   <err-obs>-18.921</err-obs> <err-adj>-14.234</err-adj>
   </direction>
<direction> <from>424</from> <to>422</to>
   <obs>134.2955000000000041</obs> <adj>134.2959687132004376</adj> <stdev>8.5973789766042099</stdev>
   <qrr>0.248</qrr> <f>13.266</f> <std-residual>0.950</std-residual>
   <err-obs>18.921</err-obs> <err-adj>14.234</err-adj>
   </direction>

</observations>

</gama-local-adjustment>
