<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Free Distance-Direction-Angle network

Wolf W (1979): Ausgleichungsrechnung II. Dümmlers, pp. 66
</description>

<network-general-parameters
   gama-local-version="2.18.5"
   gama-local-algorithm="gso"
   gama-local-compiler="GNU C/C++ 11.2"
   axes-xy="en"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>9</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>9</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>1</distances>
   <directions>36</directions>
   <angles>1</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>38</equations>
   <unknowns>27</unknowns>
   <degrees-of-freedom>14</degrees-of-freedom>
   <defect>3</defect>
   <sum-of-squares>1.4571587e+07</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>2.5000000e+03</apriori>
   <aposteriori>1.0202096e+03</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.408</ratio>
   <lower>0.634</lower>
   <upper>1.366</upper>
   <failed/>

   <confidence-scale>2.1447867e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
</fixed>

<approximate>
   <point> <id>1</id> <X>184423.033525</X> <Y>726419.661598</Y> </point>
   <point> <id>2</id> <X>186444.354388</X> <Y>726476.794806</Y> </point>
   <point> <id>3</id> <X>183257.312823</X> <Y>725490.580365</Y> </point>
   <point> <id>4</id> <X>184292.076630</X> <Y>723313.296831</Y> </point>
   <point> <id>5</id> <X>185487.393714</X> <Y>721828.522307</Y> </point>
   <point> <id>6</id> <X>186708.656165</X> <Y>722103.983271</Y> </point>
   <point> <id>7</id> <X>184868.009025</X> <Y>725139.662267</Y> </point>
   <point> <id>8</id> <X>186579.491808</X> <Y>725336.459278</Y> </point>
   <point> <id>9</id> <X>185963.261923</X> <Y>723322.279278</Y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>1</id> <X>184423.0335191525809933</X> <Y>726419.6616475640330464</Y> </point>
   <point> <id>2</id> <X>186444.3543309529486578</X> <Y>726476.7948364237090573</Y> </point>
   <point> <id>3</id> <X>183257.3128003873862326</X> <Y>725490.5804074039915577</Y> </point>
   <point> <id>4</id> <X>184292.0766665592091158</X> <Y>723313.2969145753886551</Y> </point>
   <point> <id>5</id> <X>185487.3938482430821750</X> <Y>721828.5221295624505728</Y> </point>
   <point> <id>6</id> <X>186708.6560809594520833</X> <Y>722103.9830570801859722</Y> </point>
   <point> <id>7</id> <X>184868.0090370051620994</X> <Y>725139.6623019193066284</Y> </point>
   <point> <id>8</id> <X>186579.4917683259991463</X> <Y>725336.4593213897896931</Y> </point>
   <point> <id>9</id> <X>185963.2619484141760040</X> <Y>723322.2793840811355039</Y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>1</id> <approx>1.799336</approx> <adj>1.799336</adj> </orientation>
   <orientation> <id>2</id> <approx>307.510329</approx> <adj>307.510330</adj> </orientation>
   <orientation> <id>3</id> <approx>42.839054</approx> <adj>42.839054</adj> </orientation>
   <orientation> <id>4</id> <approx>80.552844</approx> <adj>80.552844</adj> </orientation>
   <orientation> <id>5</id> <approx>80.367003</approx> <adj>80.367004</adj> </orientation>
   <orientation> <id>6</id> <approx>214.123856</approx> <adj>214.123856</adj> </orientation>
   <orientation> <id>7</id> <approx>44.785331</approx> <adj>44.785332</adj> </orientation>
   <orientation> <id>8</id> <approx>302.543417</approx> <adj>302.543417</adj> </orientation>
   <orientation> <id>9</id> <approx>81.098390</approx> <adj>81.098391</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>27</dim> <band>26</band>
<flt>4.7641385e+02</flt> <flt>1.8359275e+02</flt> <flt>-3.8172733e+02</flt>
<flt>4.0703872e+02</flt> <flt>2.5484124e+02</flt> <flt>5.4041003e+01</flt>
<flt>1.0068645e+02</flt> <flt>-4.2262470e+01</flt> <flt>7.0686088e+01</flt>
<flt>-2.6965623e+02</flt> <flt>-1.2410242e+02</flt> <flt>-3.2727383e+02</flt>
<flt>8.9960146e+01</flt> <flt>-5.8864884e+01</flt> <flt>-4.3822274e+02</flt>
<flt>1.0407341e+02</flt> <flt>-4.8535296e+01</flt> <flt>-5.0688461e+01</flt>
<flt>9.9670381e+01</flt> <flt>2.9825088e+01</flt> <flt>2.9718074e+01</flt>
<flt>-1.4824890e+01</flt> <flt>-3.6444614e+01</flt> <flt>-5.0379925e+01</flt>
<flt>3.1633515e+01</flt> <flt>-7.1892249e+01</flt> <flt>-1.6754373e+01</flt>
<flt>9.7161640e+02</flt> <flt>-3.5480719e+02</flt> <flt>5.4307762e+02</flt>
<flt>9.1320345e+02</flt> <flt>2.8205008e+02</flt> <flt>2.1853925e+02</flt>
<flt>-3.8366195e+02</flt> <flt>-6.5450031e+01</flt> <flt>-7.2186491e+02</flt>
<flt>-4.6681096e+02</flt> <flt>-5.9091364e+02</flt> <flt>-3.2692502e+01</flt>
<flt>7.7648382e+00</flt> <flt>-2.8568410e+02</flt> <flt>5.7504099e+00</flt>
<flt>-1.0989066e+02</flt> <flt>-1.1381885e+02</flt> <flt>-5.2089608e+01</flt>
<flt>-5.0403044e+01</flt> <flt>4.0330355e+01</flt> <flt>2.9208884e+01</flt>
<flt>2.6951296e+01</flt> <flt>2.5233153e+01</flt> <flt>-1.1303314e+01</flt>
<flt>-6.0465154e+00</flt> <flt>3.4351138e+01</flt> <flt>6.3013182e+02</flt>
<flt>-4.3158141e+02</flt> <flt>-6.0713978e+02</flt> <flt>9.8241673e+00</flt>
<flt>-1.8821471e+02</flt> <flt>1.8557916e+02</flt> <flt>-2.3169558e+01</flt>
<flt>2.9679760e+02</flt> <flt>1.6572850e+02</flt> <flt>2.6483838e+02</flt>
<flt>-1.2210491e+02</flt> <flt>7.3384660e+01</flt> <flt>4.9211980e+02</flt>
<flt>-1.1452559e+02</flt> <flt>3.4376170e+01</flt> <flt>7.0490233e+01</flt>
<flt>-4.2029598e+01</flt> <flt>3.7590531e+01</flt> <flt>-5.5656002e+01</flt>
<flt>-1.7236568e+01</flt> <flt>-6.6639590e+00</flt> <flt>2.2569891e+01</flt>
<flt>-1.7958179e+01</flt> <flt>7.6732194e+01</flt> <flt>-7.2377113e+00</flt>
<flt>1.2336829e+03</flt> <flt>5.7951811e+02</flt> <flt>1.6890399e+01</flt>
<flt>2.4660099e+02</flt> <flt>-2.6134164e+02</flt> <flt>1.8124832e+02</flt>
<flt>-7.3564734e+02</flt> <flt>-2.7532007e+02</flt> <flt>-7.9385106e+02</flt>
<flt>3.9092803e+01</flt> <flt>-5.3729083e+01</flt> <flt>-6.9021420e+02</flt>
<flt>2.1992754e+02</flt> <flt>-5.6383252e+01</flt> <flt>-1.6900929e+02</flt>
<flt>1.3696813e+02</flt> <flt>1.6490725e+02</flt> <flt>6.0460215e+01</flt>
<flt>-1.9837129e+01</flt> <flt>-6.1463492e+01</flt> <flt>-7.7204787e+01</flt>
<flt>5.4818944e+01</flt> <flt>-9.7526160e+01</flt> <flt>-2.4234242e+01</flt>
<flt>1.2649065e+03</flt> <flt>2.5221099e+02</flt> <flt>2.6170092e+02</flt>
<flt>-3.9991746e+02</flt> <flt>-5.6470645e+01</flt> <flt>-6.7633641e+02</flt>
<flt>-4.4884901e+02</flt> <flt>-5.7368913e+02</flt> <flt>-1.0610504e+01</flt>
<flt>-3.4365198e+01</flt> <flt>-5.2668161e+02</flt> <flt>7.2192676e+01</flt>
<flt>-1.3169708e+02</flt> <flt>-1.3281703e+02</flt> <flt>-6.3053851e+01</flt>
<flt>-5.4912205e+01</flt> <flt>5.4788632e+01</flt> <flt>4.1245773e+01</flt>
<flt>2.3262108e+01</flt> <flt>1.5547093e+00</flt> <flt>-3.8174595e+00</flt>
<flt>-5.0524520e+01</flt> <flt>3.0311486e+01</flt> <flt>4.4063278e+02</flt>
<flt>1.0939169e+02</flt> <flt>-1.3839049e+02</flt> <flt>-1.0805249e+02</flt>
<flt>-3.8503126e+02</flt> <flt>-3.3590294e+02</flt> <flt>-2.4923346e+02</flt>
<flt>9.6625604e+00</flt> <flt>5.8623416e+01</flt> <flt>7.1494985e+01</flt>
<flt>-3.6270021e+01</flt> <flt>-6.2669962e+01</flt> <flt>1.0728563e+01</flt>
<flt>-6.8107748e+01</flt> <flt>-4.3676508e+01</flt> <flt>-7.1732747e+01</flt>
<flt>5.7168754e+00</flt> <flt>3.7707778e+01</flt> <flt>5.4571869e+01</flt>
<flt>-3.0287779e+01</flt> <flt>4.1255452e+01</flt> <flt>3.1092085e+01</flt>
<flt>4.7188295e+02</flt> <flt>2.6305671e+01</flt> <flt>1.2237395e+01</flt>
<flt>-5.4272093e+02</flt> <flt>-4.4983883e+02</flt> <flt>-3.7648621e+02</flt>
<flt>7.9574853e+01</flt> <flt>6.1544556e+01</flt> <flt>-2.0993602e+02</flt>
<flt>1.8634966e+02</flt> <flt>-7.8092998e+01</flt> <flt>7.0475319e+01</flt>
<flt>-4.9981949e+00</flt> <flt>1.4673108e+00</flt> <flt>-8.9010402e+00</flt>
<flt>-4.6696321e+01</flt> <flt>2.3932256e+01</flt> <flt>3.6959433e+01</flt>
<flt>-1.2196593e+01</flt> <flt>-1.8095496e+01</flt> <flt>2.3529036e+01</flt>
<flt>4.7981021e+02</flt> <flt>-5.3141662e-01</flt> <flt>1.1546328e+02</flt>
<flt>1.4938156e+01</flt> <flt>7.1059778e+01</flt> <flt>5.7846639e+01</flt>
<flt>7.8479186e+00</flt> <flt>1.5369662e+02</flt> <flt>-1.8951714e+01</flt>
<flt>4.3451020e+00</flt> <flt>1.2816460e+02</flt> <flt>2.3259460e+01</flt>
<flt>1.2037309e+01</flt> <flt>-2.2430568e+00</flt> <flt>-6.6476659e+01</flt>
<flt>-2.8723155e+01</flt> <flt>-3.2052771e+00</flt> <flt>-2.4755572e+00</flt>
<flt>-7.1383032e-01</flt> <flt>-1.5590115e+01</flt> <flt>3.1670191e+02</flt>
<flt>-9.8894559e+01</flt> <flt>-1.5497725e+02</flt> <flt>-1.0563532e+02</flt>
<flt>1.6234675e+00</flt> <flt>4.3105910e+00</flt> <flt>-1.4180351e+02</flt>
<flt>1.6026414e+02</flt> <flt>-2.4827900e+01</flt> <flt>3.2740774e+01</flt>
<flt>5.5427402e+01</flt> <flt>5.9120853e+01</flt> <flt>2.4509014e+01</flt>
<flt>-1.8091666e+01</flt> <flt>-9.0615308e+01</flt> <flt>-1.2773860e+01</flt>
<flt>2.9193967e+01</flt> <flt>-6.0656687e+00</flt> <flt>-1.3469794e+01</flt>
<flt>1.3722906e+03</flt> <flt>8.8095238e+02</flt> <flt>1.0528818e+03</flt>
<flt>-8.1160233e+01</flt> <flt>-1.8512744e+02</flt> <flt>3.7223996e+02</flt>
<flt>-4.1786637e+02</flt> <flt>1.1877842e+02</flt> <flt>-9.5098433e+01</flt>
<flt>-1.4629600e+00</flt> <flt>-2.4699926e+01</flt> <flt>-6.5546990e-01</flt>
<flt>5.0629058e+01</flt> <flt>7.6760996e-01</flt> <flt>-5.3340404e+01</flt>
<flt>-2.6331720e+00</flt> <flt>-2.2356766e-01</flt> <flt>-4.0117982e+01</flt>
<flt>8.8519301e+02</flt> <flt>6.5283656e+02</flt> <flt>-8.6443495e+01</flt>
<flt>-1.5133993e+02</flt> <flt>1.1756689e+02</flt> <flt>-1.7143655e+02</flt>
<flt>9.5722616e+01</flt> <flt>-1.4791663e+02</flt> <flt>4.5838103e+01</flt>
<flt>3.9084430e+01</flt> <flt>2.1747318e+01</flt> <flt>4.6321332e+01</flt>
<flt>2.6023825e+01</flt> <flt>-8.5043532e+01</flt> <flt>2.4410798e+01</flt>
<flt>-3.0321709e+01</flt> <flt>-4.7043864e+01</flt> <flt>1.1475891e+03</flt>
<flt>-7.2536157e+01</flt> <flt>-1.3372406e+02</flt> <flt>4.3860101e+02</flt>
<flt>-4.5430533e+02</flt> <flt>9.9344709e+01</flt> <flt>-4.9503129e+01</flt>
<flt>-4.9876648e+01</flt> <flt>-7.3312148e+01</flt> <flt>-2.6379136e+01</flt>
<flt>3.7183378e+01</flt> <flt>7.0145924e+01</flt> <flt>5.6777813e+01</flt>
<flt>-2.9883128e+01</flt> <flt>2.1084993e+01</flt> <flt>-8.5017749e+00</flt>
<flt>1.5721011e+02</flt> <flt>-8.6296880e+00</flt> <flt>-1.1159412e+02</flt>
<flt>4.2331347e+01</flt> <flt>2.3844601e+00</flt> <flt>4.6085231e+01</flt>
<flt>2.3998478e+00</flt> <flt>-9.7696167e+00</flt> <flt>-5.0992199e+00</flt>
<flt>-8.0758929e+00</flt> <flt>5.2319351e-01</flt> <flt>-1.7480864e+00</flt>
<flt>-2.9464046e+00</flt> <flt>-2.2649197e+01</flt> <flt>6.0384764e+00</flt>
<flt>1.5598389e+02</flt> <flt>1.0953849e+02</flt> <flt>5.6788121e+01</flt>
<flt>4.4214009e+00</flt> <flt>8.5572408e+01</flt> <flt>-1.3703167e+01</flt>
<flt>-2.1261576e+01</flt> <flt>-4.5271867e+00</flt> <flt>-3.5670760e+00</flt>
<flt>5.3221234e+00</flt> <flt>2.2030544e+01</flt> <flt>-8.4740428e+00</flt>
<flt>3.0635396e+01</flt> <flt>1.4015709e+01</flt> <flt>7.8015345e+02</flt>
<flt>-2.9137227e+02</flt> <flt>3.8397849e+01</flt> <flt>1.2169951e+02</flt>
<flt>-9.9580905e+01</flt> <flt>-1.0638119e+02</flt> <flt>-5.9855996e+01</flt>
<flt>8.8290470e+00</flt> <flt>4.2941799e+01</flt> <flt>8.0525818e+01</flt>
<flt>-4.8455203e+01</flt> <flt>1.2704044e+02</flt> <flt>2.5715671e+01</flt>
<flt>6.4871018e+02</flt> <flt>1.2123188e+01</flt> <flt>-3.7828103e+00</flt>
<flt>4.1082306e+01</flt> <flt>6.5953347e+01</flt> <flt>1.1593489e+01</flt>
<flt>-1.9283142e+01</flt> <flt>-4.6075869e+01</flt> <flt>-4.0816511e+01</flt>
<flt>4.0569449e+01</flt> <flt>-7.9970225e+00</flt> <flt>-9.3258833e+00</flt>
<flt>1.1227218e+02</flt> <flt>-1.0068945e+01</flt> <flt>6.3268142e+00</flt>
<flt>3.9747972e+00</flt> <flt>-1.2507803e+00</flt> <flt>8.5291854e+00</flt>
<flt>1.7040698e+01</flt> <flt>8.3355518e+00</flt> <flt>1.3555865e-01</flt>
<flt>-4.2237935e+00</flt> <flt>-1.0889272e+00</flt> <flt>2.0674694e+02</flt>
<flt>-1.6069769e+01</flt> <flt>-2.9544700e+01</flt> <flt>-6.8464637e+00</flt>
<flt>-1.3574191e+01</flt> <flt>-4.6322147e+00</flt> <flt>1.5953600e+01</flt>
<flt>-1.0331400e+01</flt> <flt>1.9531255e+01</flt> <flt>1.8311066e+01</flt>
<flt>8.6688571e+01</flt> <flt>3.6733629e+01</flt> <flt>1.4952764e+01</flt>
<flt>-1.0195343e+01</flt> <flt>-2.2261532e+01</flt> <flt>-2.5761396e+01</flt>
<flt>1.7308288e+01</flt> <flt>-2.1714732e+01</flt> <flt>-1.4347502e+01</flt>
<flt>9.9292237e+01</flt> <flt>3.2969028e+00</flt> <flt>-1.1805558e+01</flt>
<flt>-2.3660993e+01</flt> <flt>-2.6527931e+01</flt> <flt>1.6034163e+01</flt>
<flt>-1.9874644e+01</flt> <flt>-1.5716782e+01</flt> <flt>5.0979059e+01</flt>
<flt>1.8142062e+00</flt> <flt>-1.0719493e+01</flt> <flt>-1.4233781e+01</flt>
<flt>7.8731658e+00</flt> <flt>-1.2176144e+01</flt> <flt>-4.4469285e+00</flt>
<flt>3.7559438e+01</flt> <flt>6.6694452e+00</flt> <flt>-2.9842714e+00</flt>
<flt>-9.1403686e-01</flt> <flt>2.5639176e+00</flt> <flt>2.4745464e+00</flt>
<flt>7.6171011e+01</flt> <flt>2.1894904e+01</flt> <flt>-1.2348511e+01</flt>
<flt>2.6589355e+00</flt> <flt>9.4691481e+00</flt> <flt>7.6314873e+01</flt>
<flt>-1.4237273e+01</flt> <flt>1.6437075e+01</flt> <flt>1.2491761e+01</flt>
<flt>2.6205761e+01</flt> <flt>-7.5700457e+00</flt> <flt>-6.1924267e+00</flt>
<flt>6.3221679e+01</flt> <flt>6.9655545e+00</flt> <flt>2.4957971e+01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>2</ind>
<ind>3</ind>
<ind>4</ind>
<ind>5</ind>
<ind>8</ind>
<ind>9</ind>
<ind>16</ind>
<ind>17</ind>
<ind>19</ind>
<ind>20</ind>
<ind>22</ind>
<ind>23</ind>
<ind>6</ind>
<ind>7</ind>
<ind>11</ind>
<ind>12</ind>
<ind>14</ind>
<ind>15</ind>
<ind>1</ind>
<ind>10</ind>
<ind>13</ind>
<ind>18</ind>
<ind>21</ind>
<ind>24</ind>
<ind>25</ind>
<ind>26</ind>
<ind>27</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>1</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>0.0003921350785112</adj> <stdev>8.9173763926075544</stdev>
   <qrr>0.000</qrr> <f>12.593</f> <std-residual>0.791</std-residual>
   <err-obs>16.616</err-obs> <err-adj>12.695</err-adj>
   </direction>
<direction> <from>1</from> <to>7</to>
   <obs>80.4999999999999858</obs> <adj>80.5000495548570711</adj> <stdev>8.2359765723334135</stdev>
   <qrr>0.000</qrr> <f>19.272</f> <std-residual>0.082</std-residual>
   <err-obs>1.423</err-obs> <err-adj>0.927</err-adj>
   </direction>
<direction> <from>1</from> <to>3</to>
   <obs>158.9609999999999843</obs> <adj>158.9605583100643855</adj> <stdev>8.7600935740736183</stdev>
   <qrr>0.000</qrr> <f>14.134</f> <std-residual>0.845</std-residual>
   <err-obs>-16.813</err-obs> <err-adj>-12.396</err-adj>
   </direction>
<direction> <from>2</from> <to>8</to>
   <obs>0.0000000000000000</obs> <adj>0.0009797105325778</adj> <stdev>9.1146804257719758</stdev>
   <qrr>0.000</qrr> <f>10.659</f> <std-residual>2.138</std-residual>
   <err-obs>48.545</err-obs> <err-adj>38.748</err-adj>
   </direction>
<direction> <from>2</from> <to>7</to>
   <obs>62.7259999999999991</obs> <adj>62.7256346114709658</adj> <stdev>8.0484524688694012</stdev>
   <qrr>0.000</qrr> <f>21.110</f> <std-residual>0.583</std-residual>
   <err-obs>-9.676</err-obs> <err-adj>-6.022</err-adj>
   </direction>
<direction> <from>2</from> <to>1</to>
   <obs>105.7120000000000033</obs> <adj>105.7113856779964607</adj> <stdev>8.5405410678769709</stdev>
   <qrr>0.000</qrr> <f>16.286</f> <std-residual>1.101</std-residual>
   <err-obs>-20.532</err-obs> <err-adj>-14.389</err-adj>
   </direction>
<direction> <from>3</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>0.0002761367323553</adj> <stdev>8.7664255391841568</stdev>
   <qrr>0.000</qrr> <f>14.072</f> <std-residual>0.529</std-residual>
   <err-obs>10.554</err-obs> <err-adj>7.793</err-adj>
   </direction>
<direction> <from>3</from> <to>7</to>
   <obs>56.4960000000000022</obs> <adj>56.4955156266706595</adj> <stdev>7.1956812744606342</stdev>
   <qrr>0.000</qrr> <f>29.469</f> <std-residual>0.670</std-residual>
   <err-obs>-9.639</err-obs> <err-adj>-4.795</err-adj>
   </direction>
<direction> <from>3</from> <to>9</to>
   <obs>85.8449999999999847</obs> <adj>85.8451720057301912</adj> <stdev>6.2923643026966678</stdev>
   <qrr>0.000</qrr> <f>38.323</f> <std-residual>0.214</std-residual>
   <err-obs>2.776</err-obs> <err-adj>1.056</err-adj>
   </direction>
<direction> <from>3</from> <to>4</to>
   <obs>114.5949999999999989</obs> <adj>114.5950362308667820</adj> <stdev>7.6476265184523635</stdev>
   <qrr>0.000</qrr> <f>25.039</f> <std-residual>0.054</std-residual>
   <err-obs>0.827</err-obs> <err-adj>0.465</err-adj>
   </direction>
<direction> <from>4</from> <to>7</to>
   <obs>0.0000000000000000</obs> <adj>399.9998751248329540</adj> <stdev>6.8904963745135674</stdev>
   <qrr>0.000</qrr> <f>32.460</f> <std-residual>0.166</std-residual>
   <err-obs>-2.296</err-obs> <err-adj>-1.047</err-adj>
   </direction>
<direction> <from>4</from> <to>8</to>
   <obs>34.4500000000000028</obs> <adj>34.4506567352253796</adj> <stdev>6.4588474454997087</stdev>
   <qrr>0.000</qrr> <f>36.691</f> <std-residual>0.832</std-residual>
   <err-obs>10.960</err-obs> <err-adj>4.393</err-adj>
   </direction>
<direction> <from>4</from> <to>9</to>
   <obs>80.2109999999999985</obs> <adj>80.2106702660659607</adj> <stdev>7.7051726197703552</stdev>
   <qrr>0.000</qrr> <f>24.475</f> <std-residual>0.493</std-residual>
   <err-obs>-7.676</err-obs> <err-adj>-4.378</err-adj>
   </direction>
<direction> <from>4</from> <to>5</to>
   <obs>137.4019999999999868</obs> <adj>137.4019716021635418</adj> <stdev>8.6561054486037357</stdev>
   <qrr>0.000</qrr> <f>15.154</f> <std-residual>0.053</std-residual>
   <err-obs>-1.014</err-obs> <err-adj>-0.730</err-adj>
   </direction>
<direction> <from>4</from> <to>3</to>
   <obs>352.3090000000000259</obs> <adj>352.3088262717121779</adj> <stdev>8.1005447394474235</stdev>
   <qrr>0.000</qrr> <f>20.599</f> <std-residual>0.280</std-residual>
   <err-obs>-4.701</err-obs> <err-adj>-2.964</err-adj>
   </direction>
<direction> <from>5</from> <to>9</to>
   <obs>0.0000000000000000</obs> <adj>0.0007625981850244</adj> <stdev>8.2390843713601711</stdev>
   <qrr>0.000</qrr> <f>19.241</f> <std-residual>1.267</std-residual>
   <err-obs>21.926</err-obs> <err-adj>14.300</err-adj>
   </direction>
<direction> <from>5</from> <to>6</to>
   <obs>66.2449999999999903</obs> <adj>66.2441063393733600</adj> <stdev>8.8029357824522911</stdev>
   <qrr>0.000</qrr> <f>13.714</f> <std-residual>1.733</std-residual>
   <err-obs>-34.980</err-obs> <err-adj>-26.043</err-adj>
   </direction>
<direction> <from>5</from> <to>4</to>
   <obs>337.2159999999999513</obs> <adj>337.2161310624415478</adj> <stdev>8.7037761402609082</stdev>
   <qrr>0.000</qrr> <f>14.686</f> <std-residual>0.246</std-residual>
   <err-obs>4.816</err-obs> <err-adj>3.505</err-adj>
   </direction>
<direction> <from>6</from> <to>5</to>
   <obs>0.0000000000000000</obs> <adj>0.0009588443883187</adj> <stdev>8.9157183896136871</stdev>
   <qrr>0.000</qrr> <f>12.609</f> <std-residual>1.934</std-residual>
   <err-obs>40.581</err-obs> <err-adj>30.992</err-adj>
   </direction>
<direction> <from>6</from> <to>9</to>
   <obs>79.1689999999999827</obs> <adj>79.1686577674239231</adj> <stdev>7.6933148052125810</stdev>
   <qrr>0.000</qrr> <f>24.591</f> <std-residual>0.511</std-residual>
   <err-obs>-7.934</err-obs> <err-adj>-4.512</err-adj>
   </direction>
<direction> <from>6</from> <to>8</to>
   <obs>111.5819999999999936</obs> <adj>111.5813833881877315</adj> <stdev>8.0524605909233440</stdev>
   <qrr>0.000</qrr> <f>21.071</f> <std-residual>0.984</std-residual>
   <err-obs>-16.355</err-obs> <err-adj>-10.189</err-adj>
   </direction>
<direction> <from>7</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>0.0006368133174955</adj> <stdev>8.6175332139936174</stdev>
   <qrr>0.000</qrr> <f>15.532</f> <std-residual>1.166</std-residual>
   <err-obs>22.226</err-obs> <err-adj>15.858</err-adj>
   </direction>
<direction> <from>7</from> <to>8</to>
   <obs>37.4979999999999976</obs> <adj>37.4970876209858375</adj> <stdev>8.6744417965491110</stdev>
   <qrr>0.000</qrr> <f>14.974</f> <std-residual>1.699</std-residual>
   <err-obs>-32.931</err-obs> <err-adj>-23.807</err-adj>
   </direction>
<direction> <from>7</from> <to>9</to>
   <obs>110.2579999999999956</obs> <adj>110.2570737192236550</adj> <stdev>7.4797781255809532</stdev>
   <qrr>0.000</qrr> <f>26.684</f> <std-residual>1.335</std-residual>
   <err-obs>-20.029</err-obs> <err-adj>-10.766</err-adj>
   </direction>
<direction> <from>7</from> <to>4</to>
   <obs>164.2319999999999993</obs> <adj>164.2323630020841563</adj> <stdev>8.2781148434691900</stdev>
   <qrr>0.000</qrr> <f>18.859</f> <std-residual>0.609</std-residual>
   <err-obs>10.626</err-obs> <err-adj>6.996</err-adj>
   </direction>
<direction> <from>7</from> <to>3</to>
   <obs>258.4409999999999741</obs> <adj>258.4417935447671653</adj> <stdev>8.4409816526145072</stdev>
   <qrr>0.000</qrr> <f>17.262</f> <std-residual>1.385</std-residual>
   <err-obs>25.156</err-obs> <err-adj>17.221</err-adj>
   </direction>
<direction> <from>7</from> <to>1</to>
   <obs>323.4859999999999332</obs> <adj>323.4860452996215940</adj> <stdev>8.5996704265891406</stdev>
   <qrr>0.000</qrr> <f>15.707</f> <std-residual>0.083</std-residual>
   <err-obs>1.565</err-obs> <err-adj>1.112</err-adj>
   </direction>
<direction> <from>8</from> <to>6</to>
   <obs>0.0000000000000000</obs> <adj>0.0009438389727845</adj> <stdev>7.4868629208464821</stdev>
   <qrr>0.000</qrr> <f>26.614</f> <std-residual>1.362</std-residual>
   <err-obs>20.453</err-obs> <err-adj>11.015</err-adj>
   </direction>
<direction> <from>8</from> <to>9</to>
   <obs>21.4450000000000003</obs> <adj>21.4448270097238662</adj> <stdev>6.6966814337601761</stdev>
   <qrr>0.000</qrr> <f>34.360</f> <std-residual>0.225</std-residual>
   <err-obs>-3.040</err-obs> <err-adj>-1.310</err-adj>
   </direction>
<direction> <from>8</from> <to>4</to>
   <obs>56.4419999999999931</obs> <adj>56.4412291513033466</adj> <stdev>7.7226557984899333</stdev>
   <qrr>0.000</qrr> <f>24.303</f> <std-residual>1.156</std-residual>
   <err-obs>-18.053</err-obs> <err-adj>-10.344</err-adj>
   </direction>
<direction> <from>9</from> <to>8</to>
   <obs>0.0000000000000000</obs> <adj>399.9998009789295565</adj> <stdev>8.1842599471199495</stdev>
   <qrr>0.000</qrr> <f>19.779</f> <std-residual>0.327</std-residual>
   <err-obs>-5.583</err-obs> <err-adj>-3.593</err-adj>
   </direction>
<direction> <from>9</from> <to>6</to>
   <obs>146.1430000000000007</obs> <adj>146.1431921874147122</adj> <stdev>8.6811351240613561</stdev>
   <qrr>0.000</qrr> <f>14.908</f> <std-residual>0.359</std-residual>
   <err-obs>6.965</err-obs> <err-adj>5.043</err-adj>
   </direction>
<direction> <from>9</from> <to>5</to>
   <obs>200.7329999999999757</obs> <adj>200.7321495231906283</adj> <stdev>8.6407056412076724</stdev>
   <qrr>0.000</qrr> <f>15.305</f> <std-residual>1.568</std-residual>
   <err-obs>-30.087</err-obs> <err-adj>-21.583</err-adj>
   </direction>
<direction> <from>9</from> <to>4</to>
   <obs>280.7559999999999150</obs> <adj>280.7562166513496322</adj> <stdev>7.8467455485743729</stdev>
   <qrr>0.000</qrr> <f>23.087</f> <std-residual>0.332</std-residual>
   <err-obs>5.304</err-obs> <err-adj>3.138</err-adj>
   </direction>
<direction> <from>9</from> <to>3</to>
   <obs>324.1050000000000182</obs> <adj>324.1045084318591876</adj> <stdev>6.4409058432233657</stdev>
   <qrr>0.000</qrr> <f>36.867</f> <std-residual>0.621</std-residual>
   <err-obs>-8.173</err-obs> <err-adj>-3.258</err-adj>
   </direction>
<direction> <from>9</from> <to>7</to>
   <obs>346.5689999999999600</obs> <adj>346.5701322272561811</adj> <stdev>6.8954125743470902</stdev>
   <qrr>0.000</qrr> <f>32.412</f> <std-residual>1.506</std-residual>
   <err-obs>20.844</err-obs> <err-adj>9.522</err-adj>
   </direction>
<distance> <from>7</from> <to>9</to>
   <obs>2121.9000000000000909</obs> <adj>2121.9000000000000909</adj> <stdev>12.2425154110866199</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<angle> <from>8</from> <left>7</left> <right>2</right>
   <obs>99.7809999999999917</obs><adj>99.7788942913932146</adj> <stdev>10.9535137980416728</stdev>
   <qrr>0.000</qrr> <f>23.310</f> <std-residual>2.297</std-residual>
   <err-obs>-51.125</err-obs> <err-adj>-30.068</err-adj>
   </angle>

</observations>

</gama-local-adjustment>
