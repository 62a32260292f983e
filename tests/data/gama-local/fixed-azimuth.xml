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
   <distances>23</distances>
   <directions>46</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>1</azimuths>
</observations-summary>

<project-equations>
   <equations>70</equations>
   <unknowns>34</unknowns>
   <degrees-of-freedom>36</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>3.4297495e+03</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>9.7606772e+00</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.976</ratio>
   <lower>0.770</lower>
   <upper>1.230</upper>
   <passed/>

   <confidence-scale>2.0280940e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>1</id> <x>1054980.484000</x> <y>644498.590000</y> </point>
</fixed>

<approximate>
   <point> <id>2</id> <x>1054933.801073</x> <y>643654.102322</y> </point>
   <point> <id>403</id> <x>1054612.601384</x> <y>644373.599583</y> </point>
   <point> <id>407</id> <x>1054821.174160</x> <y>644025.971546</y> </point>
   <point> <id>409</id> <x>1054703.677925</x> <y>643769.618386</y> </point>
   <point> <id>411</id> <x>1054614.594787</x> <y>643487.051187</y> </point>
   <point> <id>413</id> <x>1054700.750059</x> <y>643249.953309</y> </point>
   <point> <id>416</id> <x>1054931.435519</x> <y>643315.195788</y> </point>
   <point> <id>418</id> <x>1055216.478914</x> <y>643580.481475</y> </point>
   <point> <id>420</id> <x>1055139.908054</x> <y>643814.895342</y> </point>
   <point> <id>422</id> <x>1055167.227256</x> <y>644041.462410</y> </point>
   <point> <id>424</id> <x>1055205.411797</x> <y>644318.245273</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>2</id> <x>1054933.8009591037407517</x> <y>643654.1002601946238428</y> </point>
   <point> <id>403</id> <x>1054612.5951828020624816</x> <y>644373.6082871510880068</y> </point>
   <point> <id>407</id> <x>1054821.1631249603815377</x> <y>644025.9750207969918847</y> </point>
   <point> <id>409</id> <x>1054703.6702259788289666</x> <y>643769.6174999102950096</y> </point>
   <point> <id>411</id> <x>1054614.5886628087610006</x> <y>643487.0447846873430535</y> </point>
   <point> <id>413</id> <x>1054700.7435000329278409</x> <y>643249.9465367401717231</y> </point>
   <point> <id>416</id> <x>1054931.4336577821522951</x> <y>643315.1927975470898673</y> </point>
   <point> <id>418</id> <x>1055216.4723269601818174</x> <y>643580.4862953196279705</y> </point>
   <point> <id>420</id> <x>1055139.8988244920037687</x> <y>643814.8939087358303368</y> </point>
   <point> <id>422</id> <x>1055167.2223448345903307</x> <y>644041.4610266304807737</y> </point>
   <point> <id>424</id> <x>1055205.4114523404277861</x> <y>644318.2428261918248609</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>1</id> <approx>296.484371</approx> <adj>296.483452</adj> </orientation>
   <orientation> <id>2</id> <approx>96.484371</approx> <adj>96.485081</adj> </orientation>
   <orientation> <id>403</id> <approx>20.850571</approx> <adj>20.848624</adj> </orientation>
   <orientation> <id>407</id> <approx>79.302329</approx> <adj>79.301644</adj> </orientation>
   <orientation> <id>409</id> <approx>370.382771</approx> <adj>370.383464</adj> </orientation>
   <orientation> <id>411</id> <approx>30.693415</approx> <adj>30.693918</adj> </orientation>
   <orientation> <id>413</id> <approx>122.188715</approx> <adj>122.188819</adj> </orientation>
   <orientation> <id>416</id> <approx>99.554431</approx> <adj>99.555388</adj> </orientation>
   <orientation> <id>418</id> <approx>183.780428</approx> <adj>183.781681</adj> </orientation>
   <orientation> <id>420</id> <approx>242.177213</approx> <adj>242.178687</adj> </orientation>
   <orientation> <id>422</id> <approx>265.476341</approx> <adj>265.475327</adj> </orientation>
   <orientation> <id>424</id> <approx>156.976069</approx> <adj>156.975303</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>34</dim> <band>33</band>
<flt>3.7722472e+02</flt> <flt>-2.0358854e+01</flt> <flt>5.5850506e+01</flt>
<flt>-1.6418845e+02</flt> <flt>2.1111141e+02</flt> <flt>-7.0890860e+01</flt>
<flt>3.2565079e+02</flt> <flt>-1.2320285e+02</flt> <flt>4.5184796e+02</flt>
<flt>-1.6295314e+02</flt> <flt>5.5774324e+02</flt> <flt>-1.2446663e+02</flt>
<flt>5.2859668e+02</flt> <flt>-2.1430598e+01</flt> <flt>4.1009416e+02</flt>
<flt>1.0587483e+02</flt> <flt>3.0540241e+02</flt> <flt>7.1635405e+01</flt>
<flt>2.0419875e+02</flt> <flt>8.3671915e+01</flt> <flt>8.0532557e+01</flt>
<flt>1.0057994e+02</flt> <flt>2.8435887e+02</flt> <flt>2.8434147e+02</flt>
<flt>2.8430558e+02</flt> <flt>2.8436003e+02</flt> <flt>2.8434026e+02</flt>
<flt>2.8434271e+02</flt> <flt>2.8434581e+02</flt> <flt>2.8434804e+02</flt>
<flt>2.8433058e+02</flt> <flt>2.8429905e+02</flt> <flt>2.8434851e+02</flt>
<flt>2.8445688e+02</flt> <flt>1.0061298e+01</flt> <flt>-2.6793261e+00</flt>
<flt>1.1424400e+01</flt> <flt>-1.1444932e+01</flt> <flt>8.7493356e+00</flt>
<flt>-1.7103485e+01</flt> <flt>1.4701920e+01</flt> <flt>-2.4330761e+01</flt>
<flt>1.7614932e+01</flt> <flt>-3.0302036e+01</flt> <flt>1.5569816e+01</flt>
<flt>-2.8789907e+01</flt> <flt>9.8456498e+00</flt> <flt>-2.2428695e+01</flt>
<flt>2.5978799e+00</flt> <flt>-1.6438693e+01</flt> <flt>3.7937091e+00</flt>
<flt>-1.0945457e+01</flt> <flt>1.1915151e-01</flt> <flt>-4.8133768e+00</flt>
<flt>-3.4904804e+00</flt> <flt>-1.5586623e+01</flt> <flt>-1.5901260e+01</flt>
<flt>-1.6550517e+01</flt> <flt>-1.5565648e+01</flt> <flt>-1.5923241e+01</flt>
<flt>-1.5878964e+01</flt> <flt>-1.5822723e+01</flt> <flt>-1.5782451e+01</flt>
<flt>-1.6098254e+01</flt> <flt>-1.6668624e+01</flt> <flt>-1.5773929e+01</flt>
<flt>-1.3813501e+01</flt> <flt>2.2460735e+01</flt> <flt>-2.2472227e+01</flt>
<flt>3.5008881e+01</flt> <flt>-9.6214945e+00</flt> <flt>4.9551847e+01</flt>
<flt>-1.6688282e+01</flt> <flt>6.6231218e+01</flt> <flt>-2.2023771e+01</flt>
<flt>8.0569040e+01</flt> <flt>-1.6818385e+01</flt> <flt>7.6614859e+01</flt>
<flt>-2.7951304e+00</flt> <flt>6.0484299e+01</flt> <flt>1.4686337e+01</flt>
<flt>4.6078517e+01</flt> <flt>1.0103844e+01</flt> <flt>3.1812062e+01</flt>
<flt>1.2128284e+01</flt> <flt>1.3115510e+01</flt> <flt>1.5102395e+01</flt>
<flt>4.4614579e+01</flt> <flt>3.8987039e+01</flt> <flt>3.6991136e+01</flt>
<flt>3.7242978e+01</flt> <flt>3.7354122e+01</flt> <flt>3.8377436e+01</flt>
<flt>3.8592510e+01</flt> <flt>3.8795209e+01</flt> <flt>3.9027678e+01</flt>
<flt>3.9465472e+01</flt> <flt>4.1426050e+01</flt> <flt>4.3630720e+01</flt>
<flt>9.0822082e+01</flt> <flt>-9.3384580e+01</flt> <flt>3.5618406e+01</flt>
<flt>-1.4329414e+02</flt> <flt>5.7048419e+01</flt> <flt>-1.9732699e+02</flt>
<flt>7.3626752e+01</flt> <flt>-2.4317342e+02</flt> <flt>5.6809773e+01</flt>
<flt>-2.3036047e+02</flt> <flt>1.2003367e+01</flt> <flt>-1.7893004e+02</flt>
<flt>-4.3465530e+01</flt> <flt>-1.3371174e+02</flt> <flt>-2.8892269e+01</flt>
<flt>-9.0006094e+01</flt> <flt>-3.4964599e+01</flt> <flt>-3.6096918e+01</flt>
<flt>-4.4400904e+01</flt> <flt>-1.3098393e+02</flt> <flt>-1.2366114e+02</flt>
<flt>-1.4641855e+02</flt> <flt>-1.2850732e+02</flt> <flt>-1.2267115e+02</flt>
<flt>-1.2317513e+02</flt> <flt>-1.2349461e+02</flt> <flt>-1.2380351e+02</flt>
<flt>-1.2339253e+02</flt> <flt>-1.2292904e+02</flt> <flt>-1.2503367e+02</flt>
<flt>-1.2548634e+02</flt> <flt>1.2534452e+02</flt> <flt>-3.9697150e+01</flt>
<flt>1.8581617e+02</flt> <flt>-6.7701323e+01</flt> <flt>2.5246714e+02</flt>
<flt>-8.8566621e+01</flt> <flt>3.0939799e+02</flt> <flt>-6.7754022e+01</flt>
<flt>2.9350992e+02</flt> <flt>-1.2059413e+01</flt> <flt>2.2935663e+02</flt>
<flt>5.7141047e+01</flt> <flt>1.7251866e+02</flt> <flt>3.8895796e+01</flt>
<flt>1.1703101e+02</flt> <flt>4.6467547e+01</flt> <flt>4.6971711e+01</flt>
<flt>5.6686139e+01</flt> <flt>1.6302775e+02</flt> <flt>1.5418368e+02</flt>
<flt>1.6417529e+02</flt> <flt>1.5801028e+02</flt> <flt>1.5095884e+02</flt>
<flt>1.5275134e+02</flt> <flt>1.5338432e+02</flt> <flt>1.5404888e+02</flt>
<flt>1.5435005e+02</flt> <flt>1.5492733e+02</flt> <flt>1.5884689e+02</flt>
<flt>1.6192774e+02</flt> <flt>2.1580344e+01</flt> <flt>-6.1844824e+01</flt>
<flt>2.9459301e+01</flt> <flt>-8.5677919e+01</flt> <flt>3.6484167e+01</flt>
<flt>-1.0600072e+02</flt> <flt>2.8983343e+01</flt> <flt>-1.0029339e+02</flt>
<flt>9.0764437e+00</flt> <flt>-7.7472495e+01</flt> <flt>-1.5565804e+01</flt>
<flt>-5.7489783e+01</flt> <flt>-9.1315301e+00</flt> <flt>-3.8282198e+01</flt>
<flt>-1.1858892e+01</flt> <flt>-1.5390144e+01</flt> <flt>-1.7560170e+01</flt>
<flt>-5.4753972e+01</flt> <flt>-5.4851180e+01</flt> <flt>-5.6085609e+01</flt>
<flt>-5.5607751e+01</flt> <flt>-5.4012959e+01</flt> <flt>-5.4610834e+01</flt>
<flt>-5.4830207e+01</flt> <flt>-5.4998567e+01</flt> <flt>-5.4667157e+01</flt>
<flt>-5.4236849e+01</flt> <flt>-5.4964354e+01</flt> <flt>-5.2478309e+01</flt>
<flt>2.8844725e+02</flt> <flt>-1.0564696e+02</flt> <flt>3.9239319e+02</flt>
<flt>-1.3864870e+02</flt> <flt>4.8163384e+02</flt> <flt>-1.0575333e+02</flt>
<flt>4.5606220e+02</flt> <flt>-1.8139772e+01</flt> <flt>3.5428609e+02</flt>
<flt>9.0814989e+01</flt> <flt>2.6460963e+02</flt> <flt>6.1714922e+01</flt>
<flt>1.7772021e+02</flt> <flt>7.2360341e+01</flt> <flt>7.0425179e+01</flt>
<flt>8.7249154e+01</flt> <flt>2.4776672e+02</flt> <flt>2.4278912e+02</flt>
<flt>2.4886128e+02</flt> <flt>2.4773648e+02</flt> <flt>2.4102643e+02</flt>
<flt>2.4000999e+02</flt> <flt>2.4118881e+02</flt> <flt>2.4294926e+02</flt>
<flt>2.4349320e+02</flt> <flt>2.4345737e+02</flt> <flt>2.4576353e+02</flt>
<flt>2.4720283e+02</flt> <flt>5.6256348e+01</flt> <flt>-1.5094319e+02</flt>
<flt>6.7520714e+01</flt> <flt>-1.8891693e+02</flt> <flt>5.3113350e+01</flt>
<flt>-1.7792530e+02</flt> <flt>1.5832855e+01</flt> <flt>-1.3543268e+02</flt>
<flt>-2.9866192e+01</flt> <flt>-9.9028620e+01</flt> <flt>-1.8150077e+01</flt>
<flt>-6.5287232e+01</flt> <flt>-2.3526274e+01</flt> <flt>-2.5719719e+01</flt>
<flt>-3.1305111e+01</flt> <flt>-9.2651282e+01</flt> <flt>-1.0054652e+02</flt>
<flt>-9.4142488e+01</flt> <flt>-9.5896667e+01</flt> <flt>-1.0482546e+02</flt>
<flt>-1.0274470e+02</flt> <flt>-1.0284613e+02</flt> <flt>-1.0274977e+02</flt>
<flt>-1.0048701e+02</flt> <flt>-9.7754514e+01</flt> <flt>-9.4288956e+01</flt>
<flt>-9.0595078e+01</flt> <flt>5.5120626e+02</flt> <flt>-1.9932755e+02</flt>
<flt>6.8042285e+02</flt> <flt>-1.5123842e+02</flt> <flt>6.4131769e+02</flt>
<flt>-2.5038908e+01</flt> <flt>4.9341266e+02</flt> <flt>1.3013979e+02</flt>
<flt>3.6563918e+02</flt> <flt>8.7749477e+01</flt> <flt>2.4366727e+02</flt>
<flt>1.0095210e+02</flt> <flt>9.5681705e+01</flt> <flt>1.2086737e+02</flt>
<flt>3.4047695e+02</flt> <flt>3.4679625e+02</flt> <flt>3.4101565e+02</flt>
<flt>3.4300118e+02</flt> <flt>3.5032796e+02</flt> <flt>3.5162462e+02</flt>
<flt>3.4933474e+02</flt> <flt>3.5089145e+02</flt> <flt>3.4886795e+02</flt>
<flt>3.4469993e+02</flt> <flt>3.4157288e+02</flt> <flt>3.4030937e+02</flt>
<flt>9.6132034e+01</flt> <flt>-2.5352606e+02</flt> <flt>7.4583842e+01</flt>
<flt>-2.3795559e+02</flt> <flt>2.1444605e+01</flt> <flt>-1.7945478e+02</flt>
<flt>-4.2123716e+01</flt> <flt>-1.3052644e+02</flt> <flt>-2.6048419e+01</flt>
<flt>-8.5731180e+01</flt> <flt>-3.2448927e+01</flt> <flt>-3.3503199e+01</flt>
<flt>-4.1791429e+01</flt> <flt>-1.2149069e+02</flt> <flt>-1.3458106e+02</flt>
<flt>-1.2272386e+02</flt> <flt>-1.2519828e+02</flt> <flt>-1.3734703e+02</flt>
<flt>-1.4779226e+02</flt> <flt>-1.4708131e+02</flt> <flt>-1.4442272e+02</flt>
<flt>-1.3641577e+02</flt> <flt>-1.3052331e+02</flt> <flt>-1.2428084e+02</flt>
<flt>-1.1953523e+02</flt> <flt>8.5661666e+02</flt> <flt>-1.9481146e+02</flt>
<flt>7.9977609e+02</flt> <flt>-3.1112962e+01</flt> <flt>6.1056450e+02</flt>
<flt>1.6452321e+02</flt> <flt>4.5043614e+02</flt> <flt>1.1011880e+02</flt>
<flt>2.9905003e+02</flt> <flt>1.2513369e+02</flt> <flt>1.1687579e+02</flt>
<flt>1.4926669e+02</flt> <flt>4.1882829e+02</flt> <flt>4.3505745e+02</flt>
<flt>4.1934575e+02</flt> <flt>4.2369485e+02</flt> <flt>4.3849562e+02</flt>
<flt>4.5335903e+02</flt> <flt>4.6394462e+02</flt> <flt>4.5117596e+02</flt>
<flt>4.4045073e+02</flt> <flt>4.3040694e+02</flt> <flt>4.2218971e+02</flt>
<flt>4.1865095e+02</flt> <flt>6.8198583e+01</flt> <flt>-1.8304067e+02</flt>
<flt>2.2153126e+01</flt> <flt>-1.3750516e+02</flt> <flt>-2.9650036e+01</flt>
<flt>-9.9671981e+01</flt> <flt>-1.7882788e+01</flt> <flt>-6.5485867e+01</flt>
<flt>-2.3635955e+01</flt> <flt>-2.5729515e+01</flt> <flt>-3.1436891e+01</flt>
<flt>-9.2868278e+01</flt> <flt>-1.0264346e+02</flt> <flt>-9.4035407e+01</flt>
<flt>-9.5523676e+01</flt> <flt>-1.0382663e+02</flt> <flt>-1.0961112e+02</flt>
<flt>-1.1750959e+02</flt> <flt>-1.1429308e+02</flt> <flt>-1.0584079e+02</flt>
<flt>-1.0008392e+02</flt> <flt>-9.4967203e+01</flt> <flt>-9.0931914e+01</flt>
<flt>7.5864013e+02</flt> <flt>-2.9714585e+01</flt> <flt>5.7915152e+02</flt>
<flt>1.5521547e+02</flt> <flt>4.2725197e+02</flt> <flt>1.0407610e+02</flt>
<flt>2.8375001e+02</flt> <flt>1.1847887e+02</flt> <flt>1.1098785e+02</flt>
<flt>1.4143260e+02</flt> <flt>3.9710633e+02</flt> <flt>4.1099730e+02</flt>
<flt>3.9745917e+02</flt> <flt>4.0094941e+02</flt> <flt>4.1167970e+02</flt>
<flt>4.2088025e+02</flt> <flt>4.2234710e+02</flt> <flt>4.2424388e+02</flt>
<flt>4.1694487e+02</flt> <flt>4.0764411e+02</flt> <flt>4.0008385e+02</flt>
<flt>3.9703045e+02</flt> <flt>1.7975218e+01</flt> <flt>-2.4060834e+01</flt>
<flt>4.4401182e+00</flt> <flt>-1.7254115e+01</flt> <flt>4.0258740e+00</flt>
<flt>-1.1571491e+01</flt> <flt>-5.8634496e-02</flt> <flt>-5.0878081e+00</flt>
<flt>-3.7531598e+00</flt> <flt>-1.6446195e+01</flt> <flt>-1.6733304e+01</flt>
<flt>-1.7467641e+01</flt> <flt>-1.6620487e+01</flt> <flt>-1.7825796e+01</flt>
<flt>-1.5499894e+01</flt> <flt>-1.2741288e+01</flt> <flt>-1.4793222e+01</flt>
<flt>-1.7237527e+01</flt> <flt>-1.6968330e+01</flt> <flt>-1.6524170e+01</flt>
<flt>-1.4639333e+01</flt> <flt>4.5420911e+02</flt> <flt>1.1625608e+02</flt>
<flt>3.3493575e+02</flt> <flt>8.0151169e+01</flt> <flt>2.2262491e+02</flt>
<flt>9.1741268e+01</flt> <flt>8.7528853e+01</flt> <flt>1.0991903e+02</flt>
<flt>3.0966554e+02</flt> <flt>3.1215357e+02</flt> <flt>3.0942270e+02</flt>
<flt>3.1001379e+02</flt> <flt>3.1201972e+02</flt> <flt>3.1378392e+02</flt>
<flt>3.1330484e+02</flt> <flt>3.1267609e+02</flt> <flt>3.1515053e+02</flt>
<flt>3.1537053e+02</flt> <flt>3.1122788e+02</flt> <flt>3.1043058e+02</flt>
<flt>5.0476239e+01</flt> <flt>8.4353942e+01</flt> <flt>3.1820869e+01</flt>
<flt>5.4801972e+01</flt> <flt>2.9200562e+01</flt> <flt>2.0256863e+01</flt>
<flt>3.0531482e+01</flt> <flt>7.8064507e+01</flt> <flt>8.8929354e+01</flt>
<flt>7.7441805e+01</flt> <flt>8.1031856e+01</flt> <flt>8.6501499e+01</flt>
<flt>9.1028961e+01</flt> <flt>9.3070358e+01</flt> <flt>9.4597343e+01</flt>
<flt>9.9469982e+01</flt> <flt>8.7520704e+01</flt> <flt>8.0457414e+01</flt>
<flt>7.9483729e+01</flt> <flt>2.5360942e+02</flt> <flt>5.8428501e+01</flt>
<flt>1.6942584e+02</flt> <flt>6.8053063e+01</flt> <flt>6.7326861e+01</flt>
<flt>8.2073657e+01</flt> <flt>2.3276718e+02</flt> <flt>2.2726868e+02</flt>
<flt>2.3178659e+02</flt> <flt>2.3012859e+02</flt> <flt>2.2773239e+02</flt>
<flt>2.2770519e+02</flt> <flt>2.2753844e+02</flt> <flt>2.2710358e+02</flt>
<flt>2.2452646e+02</flt> <flt>2.2602035e+02</flt> <flt>2.3252902e+02</flt>
<flt>2.3460557e+02</flt> <flt>2.8385719e+01</flt> <flt>3.7597829e+01</flt>
<flt>2.2091581e+01</flt> <flt>1.3601314e+01</flt> <flt>2.1818797e+01</flt>
<flt>5.3324127e+01</flt> <flt>5.9578725e+01</flt> <flt>5.2442691e+01</flt>
<flt>5.5145830e+01</flt> <flt>5.7753602e+01</flt> <flt>5.9728372e+01</flt>
<flt>6.0222473e+01</flt> <flt>6.0408727e+01</flt> <flt>5.9920432e+01</flt>
<flt>5.9551424e+01</flt> <flt>5.5414996e+01</flt> <flt>5.5227534e+01</flt>
<flt>1.1777123e+02</flt> <flt>4.5156260e+01</flt> <flt>4.8139830e+01</flt>
<flt>5.4880509e+01</flt> <flt>1.5822210e+02</flt> <flt>1.4886784e+02</flt>
<flt>1.5647385e+02</flt> <flt>1.5329228e+02</flt> <flt>1.4925011e+02</flt>
<flt>1.4886834e+02</flt> <flt>1.4881692e+02</flt> <flt>1.4866607e+02</flt>
<flt>1.4688082e+02</flt> <flt>1.4507466e+02</flt> <flt>1.5328933e+02</flt>
<flt>1.6061927e+02</flt> <flt>2.7379738e+01</flt> <flt>1.6127438e+01</flt>
<flt>2.6615245e+01</flt> <flt>6.3985912e+01</flt> <flt>6.4978551e+01</flt>
<flt>6.2772761e+01</flt> <flt>6.5248076e+01</flt> <flt>6.4421849e+01</flt>
<flt>6.4875396e+01</flt> <flt>6.5003805e+01</flt> <flt>6.5070682e+01</flt>
<flt>6.4797655e+01</flt> <flt>6.4865287e+01</flt> <flt>6.7219595e+01</flt>
<flt>6.6706571e+01</flt> <flt>2.7219876e+01</flt> <flt>1.9011505e+01</flt>
<flt>6.4479795e+01</flt> <flt>5.7055901e+01</flt> <flt>6.2616966e+01</flt>
<flt>5.9735690e+01</flt> <flt>5.7347369e+01</flt> <flt>5.7022522e+01</flt>
<flt>5.6985170e+01</flt> <flt>5.6919166e+01</flt> <flt>5.6029549e+01</flt>
<flt>5.4678079e+01</flt> <flt>5.5891212e+01</flt> <flt>5.9234579e+01</flt>
<flt>4.0271853e+01</flt> <flt>8.0484629e+01</flt> <flt>7.6374451e+01</flt>
<flt>7.7262825e+01</flt> <flt>7.7164829e+01</flt> <flt>7.5855774e+01</flt>
<flt>7.6227917e+01</flt> <flt>7.6342742e+01</flt> <flt>7.6411617e+01</flt>
<flt>7.6110434e+01</flt> <flt>7.6183436e+01</flt> <flt>7.9765642e+01</flt>
<flt>9.0427083e+01</flt> <flt>2.4072645e+02</flt> <flt>2.1107212e+02</flt>
<flt>2.2388357e+02</flt> <flt>2.1547439e+02</flt> <flt>2.0968309e+02</flt>
<flt>2.1042130e+02</flt> <flt>2.1074361e+02</flt> <flt>2.1101134e+02</flt>
<flt>2.1015185e+02</flt> <flt>2.0938602e+02</flt> <flt>2.1501306e+02</flt>
<flt>2.2222528e+02</flt> <flt>2.4114271e+02</flt> <flt>2.1155702e+02</flt>
<flt>2.1748772e+02</flt> <flt>2.3102621e+02</flt> <flt>2.3650036e+02</flt>
<flt>2.3689200e+02</flt> <flt>2.3710134e+02</flt> <flt>2.3491714e+02</flt>
<flt>2.2706608e+02</flt> <flt>2.1632211e+02</flt> <flt>2.1058437e+02</flt>
<flt>2.9308504e+02</flt> <flt>2.2025929e+02</flt> <flt>2.0922559e+02</flt>
<flt>2.1036618e+02</flt> <flt>2.1099249e+02</flt> <flt>2.1165327e+02</flt>
<flt>2.1140985e+02</flt> <flt>2.1124620e+02</flt> <flt>2.1527076e+02</flt>
<flt>2.1798001e+02</flt> <flt>2.3840972e+02</flt> <flt>2.1810658e+02</flt>
<flt>2.1704551e+02</flt> <flt>2.1751470e+02</flt> <flt>2.1814817e+02</flt>
<flt>2.1758690e+02</flt> <flt>2.1665894e+02</flt> <flt>2.1696690e+02</flt>
<flt>2.1516606e+02</flt> <flt>2.7246533e+02</flt> <flt>2.4110137e+02</flt>
<flt>2.3857480e+02</flt> <flt>2.3785913e+02</flt> <flt>2.3232197e+02</flt>
<flt>2.2524638e+02</flt> <flt>2.1579059e+02</flt> <flt>2.1044728e+02</flt>
<flt>2.8816768e+02</flt> <flt>2.6908102e+02</flt> <flt>2.5772544e+02</flt>
<flt>2.4158291e+02</flt> <flt>2.2880219e+02</flt> <flt>2.1638165e+02</flt>
<flt>2.1046657e+02</flt> <flt>3.4518676e+02</flt> <flt>2.6877235e+02</flt>
<flt>2.4348453e+02</flt> <flt>2.2917802e+02</flt> <flt>2.1644898e+02</flt>
<flt>2.1052170e+02</flt> <flt>2.8748868e+02</flt> <flt>2.4697923e+02</flt>
<flt>2.2941386e+02</flt> <flt>2.1635659e+02</flt> <flt>2.1043999e+02</flt>
<flt>2.8769477e+02</flt> <flt>2.3543899e+02</flt> <flt>2.1531836e+02</flt>
<flt>2.0855097e+02</flt> <flt>2.6552212e+02</flt> <flt>2.1697266e+02</flt>
<flt>2.0716814e+02</flt> <flt>2.4024708e+02</flt> <flt>2.1918452e+02</flt>
<flt>2.8455169e+02</flt> </cov-mat>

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
<ind>27</ind>
<ind>28</ind>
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
<ind>26</ind>
<ind>29</ind>
<ind>30</ind>
<ind>31</ind>
<ind>32</ind>
<ind>33</ind>
<ind>34</ind>
</original-index>

</coordinates>

<observations>

<azimuth> <from>1</from> <to>2</to>
   <obs>96.4843705724329652</obs> <adj>96.4843705724329652</adj> <stdev>14.6410157620770480</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </azimuth>
<direction> <from>1</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>0.0009181339700501</adj> <stdev>5.1348910028151042</stdev>
   <qrr>0.723</qrr> <f>47.392</f> <std-residual>1.106</std-residual>
   <err-obs>12.695</err-obs> <err-adj>3.513</err-adj>
   </direction>
<direction> <from>1</from> <to>422</to>
   <obs>28.2057000000000002</obs> <adj>28.2055912830878803</adj> <stdev>5.2417672301370155</stdev>
   <qrr>0.712</qrr> <f>46.297</f> <std-residual>0.132</std-residual>
   <err-obs>-1.528</err-obs> <err-adj>-0.441</err-adj>
   </direction>
<direction> <from>1</from> <to>424</to>
   <obs>60.4905999999999935</obs> <adj>60.4913344700506030</adj> <stdev>6.8719857452900417</stdev>
   <qrr>0.504</qrr> <f>29.595</f> <std-residual>1.060</std-residual>
   <err-obs>14.564</err-obs> <err-adj>7.219</err-adj>
   </direction>
<direction> <from>1</from> <to>403</to>
   <obs>324.3661999999999352</obs> <adj>324.3654408344448825</adj> <stdev>6.9903556275688992</stdev>
   <qrr>0.487</qrr> <f>28.382</f> <std-residual>1.114</std-residual>
   <err-obs>-15.586</err-obs> <err-adj>-7.994</err-adj>
   </direction>
<direction> <from>1</from> <to>407</to>
   <obs>382.8181999999999334</obs> <adj>382.8174152784464468</adj> <stdev>5.2744116302193049</stdev>
   <qrr>0.708</qrr> <f>45.963</f> <std-residual>0.955</std-residual>
   <err-obs>-11.084</err-obs> <err-adj>-3.236</err-adj>
   </direction>
<distance> <from>1</from> <to>2</to>
   <obs>845.7770000000000437</obs> <adj>845.7790650895576618</adj> <stdev>2.9892924315093881</stdev>
   <qrr>0.156</qrr> <f>38.748</f> <std-residual>0.535</std-residual>
   <err-obs>3.305</err-obs> <err-adj>1.240</err-adj>
   </distance>
<distance> <from>1</from> <to>422</to>
   <obs>493.7930000000000064</obs> <adj>493.7996635273316315</adj> <stdev>2.9478349991967483</stdev>
   <qrr>0.159</qrr> <f>39.598</f> <std-residual>1.713</std-residual>
   <err-obs>10.491</err-obs> <err-adj>3.828</err-adj>
   </distance>
<distance> <from>1</from> <to>424</to>
   <obs>288.3009999999999877</obs> <adj>288.3009918687175173</adj> <stdev>3.7108422589495360</stdev>
   <qrr>0.105</qrr> <f>23.963</f> <std-residual>0.003</std-residual>
   <err-obs>-0.019</err-obs> <err-adj>-0.011</err-adj>
   </distance>
<distance> <from>1</from> <to>403</to>
   <obs>388.5360000000000014</obs> <adj>388.5390717304676400</adj> <stdev>3.9806345778629519</stdev>
   <qrr>0.084</qrr> <f>18.435</f> <std-residual>1.088</std-residual>
   <err-obs>9.177</err-obs> <err-adj>6.105</err-adj>
   </distance>
<distance> <from>1</from> <to>407</to>
   <obs>498.7500000000000000</obs> <adj>498.7464883651374521</adj> <stdev>2.8523185490560312</stdev>
   <qrr>0.165</qrr> <f>41.555</f> <std-residual>0.887</std-residual>
   <err-obs>-5.333</err-obs> <err-adj>-1.822</err-adj>
   </distance>
<direction> <from>2</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9992900591138323</adj> <stdev>5.1752649871440157</stdev>
   <qrr>0.719</qrr> <f>46.978</f> <std-residual>0.858</std-residual>
   <err-obs>-9.876</err-obs> <err-adj>-2.776</err-adj>
   </direction>
<direction> <from>2</from> <to>407</to>
   <obs>22.2376000000000005</obs> <adj>22.2384005022925564</adj> <stdev>5.4669060662412754</stdev>
   <qrr>0.686</qrr> <f>43.991</f> <std-residual>0.990</std-residual>
   <err-obs>11.664</err-obs> <err-adj>3.659</err-adj>
   </direction>
<direction> <from>2</from> <to>409</to>
   <obs>73.8983999999999810</obs> <adj>73.8982717679415089</adj> <stdev>6.5500676921833261</stdev>
   <qrr>0.550</qrr> <f>32.893</f> <std-residual>0.177</std-residual>
   <err-obs>-2.333</err-obs> <err-adj>-1.051</err-adj>
   </direction>
<direction> <from>2</from> <to>411</to>
   <obs>134.2090000000000032</obs> <adj>134.2090398444874211</adj> <stdev>6.3923456507557095</stdev>
   <qrr>0.571</qrr> <f>34.509</f> <std-residual>0.054</std-residual>
   <err-obs>0.698</err-obs> <err-adj>0.299</err-adj>
   </direction>
<direction> <from>2</from> <to>416</to>
   <obs>203.0706000000000131</obs> <adj>203.0702416652598856</adj> <stdev>6.5479983051380541</stdev>
   <qrr>0.550</qrr> <f>32.915</f> <std-residual>0.495</std-residual>
   <err-obs>-6.516</err-obs> <err-adj>-2.932</err-adj>
   </direction>
<direction> <from>2</from> <to>418</to>
   <obs>287.2950999999999908</obs> <adj>287.2961585262049198</adj> <stdev>6.8417628528795040</stdev>
   <qrr>0.509</qrr> <f>29.905</f> <std-residual>1.521</std-residual>
   <err-obs>20.810</err-obs> <err-adj>10.225</err-adj>
   </direction>
<direction> <from>2</from> <to>420</to>
   <obs>345.6927999999999201</obs> <adj>345.6934524941346467</adj> <stdev>6.1269087602924168</stdev>
   <qrr>0.606</qrr> <f>37.229</f> <std-residual>0.859</std-residual>
   <err-obs>10.768</err-obs> <err-adj>4.243</err-adj>
   </direction>
<direction> <from>2</from> <to>422</to>
   <obs>368.9907999999999788</obs> <adj>368.9894451405651239</adj> <stdev>5.1414276394339673</stdev>
   <qrr>0.723</qrr> <f>47.325</f> <std-residual>1.633</std-residual>
   <err-obs>-18.751</err-obs> <err-adj>-5.203</err-adj>
   </direction>
<distance> <from>2</from> <to>407</to>
   <obs>388.5620000000000118</obs> <adj>388.5590292032017032</adj> <stdev>2.7099383318854118</stdev>
   <qrr>0.173</qrr> <f>44.472</f> <std-residual>0.732</std-residual>
   <err-obs>-4.295</err-obs> <err-adj>-1.324</err-adj>
   </distance>
<distance> <from>2</from> <to>409</to>
   <obs>257.4979999999999905</obs> <adj>257.4963824884741257</adj> <stdev>2.7276598762125932</stdev>
   <qrr>0.172</qrr> <f>44.109</f> <std-residual>0.400</std-residual>
   <err-obs>-2.352</err-obs> <err-adj>-0.735</err-adj>
   </distance>
<distance> <from>2</from> <to>411</to>
   <obs>360.2819999999999823</obs> <adj>360.2832524581407938</adj> <stdev>2.8373974547975438</stdev>
   <qrr>0.165</qrr> <f>41.861</f> <std-residual>0.315</std-residual>
   <err-obs>1.892</err-obs> <err-adj>0.640</err-adj>
   </distance>
<distance> <from>2</from> <to>416</to>
   <obs>338.9189999999999827</obs> <adj>338.9157304562434092</adj> <stdev>2.8897569524015432</stdev>
   <qrr>0.162</qrr> <f>40.788</f> <std-residual>0.831</std-residual>
   <err-obs>-5.035</err-obs> <err-adj>-1.765</err-adj>
   </distance>
<distance> <from>2</from> <to>418</to>
   <obs>292.0939999999999941</obs> <adj>292.0995001794689188</adj> <stdev>2.8236445260094785</stdev>
   <qrr>0.166</qrr> <f>42.142</f> <std-residual>1.382</std-residual>
   <err-obs>8.268</err-obs> <err-adj>2.768</err-adj>
   </distance>
<distance> <from>2</from> <to>420</to>
   <obs>261.4080000000000155</obs> <adj>261.4018505892356643</adj> <stdev>2.7412673452244247</stdev>
   <qrr>0.171</qrr> <f>43.830</f> <std-residual>1.523</std-residual>
   <err-obs>-8.984</err-obs> <err-adj>-2.834</err-adj>
   </distance>
<distance> <from>2</from> <to>422</to>
   <obs>452.2490000000000236</obs> <adj>452.2542500301096311</adj> <stdev>2.8258105803733864</stdev>
   <qrr>0.166</qrr> <f>42.098</f> <std-residual>1.319</std-residual>
   <err-obs>7.898</err-obs> <err-adj>2.648</err-adj>
   </distance>
<direction> <from>403</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>0.0002688029330805</adj> <stdev>7.8338655843850855</stdev>
   <qrr>0.356</qrr> <f>19.741</f> <std-residual>0.462</std-residual>
   <err-obs>7.554</err-obs> <err-adj>4.866</err-adj>
   </direction>
<direction> <from>403</from> <to>407</to>
   <obs>313.5541999999999234</obs> <adj>313.5539311970668450</adj> <stdev>7.8338655843850855</stdev>
   <qrr>0.356</qrr> <f>19.741</f> <std-residual>0.462</std-residual>
   <err-obs>-7.554</err-obs> <err-adj>-4.866</err-adj>
   </direction>
<distance> <from>403</from> <to>407</to>
   <obs>405.4030000000000200</obs> <adj>405.4003876730200773</adj> <stdev>3.8506250722760704</stdev>
   <qrr>0.094</qrr> <f>21.099</f> <std-residual>0.871</std-residual>
   <err-obs>-6.921</err-obs> <err-adj>-4.308</err-adj>
   </distance>
<direction> <from>407</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9992241911843394</adj> <stdev>6.0781966440325021</stdev>
   <qrr>0.612</qrr> <f>37.728</f> <std-residual>1.016</std-residual>
   <err-obs>-12.672</err-obs> <err-adj>-4.914</err-adj>
   </direction>
<direction> <from>407</from> <to>403</to>
   <obs>55.1013000000000019</obs> <adj>55.1009121413165346</adj> <stdev>7.2211914420098546</stdev>
   <qrr>0.453</qrr> <f>26.018</f> <std-residual>0.591</std-residual>
   <err-obs>-8.568</err-obs> <err-adj>-4.690</err-adj>
   </direction>
<direction> <from>407</from> <to>409</to>
   <obs>193.3409999999999798</obs> <adj>193.3397221234323240</adj> <stdev>7.0448558589127783</stdev>
   <qrr>0.479</qrr> <f>27.824</f> <std-residual>1.892</std-residual>
   <err-obs>-26.674</err-obs> <err-adj>-13.896</err-adj>
   </direction>
<direction> <from>407</from> <to>2</to>
   <obs>239.4204000000000008</obs> <adj>239.4218374898865989</adj> <stdev>6.1692366989215284</stdev>
   <qrr>0.601</qrr> <f>36.795</f> <std-residual>1.900</std-residual>
   <err-obs>23.938</err-obs> <err-adj>9.563</err-adj>
   </direction>
<direction> <from>407</from> <to>422</to>
   <obs>323.5442999999999643</obs> <adj>323.5453040541801784</adj> <stdev>6.3027404371399189</stdev>
   <qrr>0.583</qrr> <f>35.427</f> <std-residual>1.347</std-residual>
   <err-obs>17.221</err-obs> <err-adj>7.181</err-adj>
   </direction>
<distance> <from>407</from> <to>409</to>
   <obs>281.9970000000000141</obs> <adj>281.9995741180135838</adj> <stdev>3.3144135735420721</stdev>
   <qrr>0.135</qrr> <f>32.086</f> <std-residual>0.719</std-residual>
   <err-obs>4.778</err-obs> <err-adj>2.204</err-adj>
   </distance>
<distance> <from>407</from> <to>422</to>
   <obs>346.4150000000000205</obs> <adj>346.4055426956633710</adj> <stdev>2.9895459252864476</stdev>
   <qrr>0.156</qrr> <f>38.743</f> <std-residual>2.452</std-residual>
   <err-obs>-15.138</err-obs> <err-adj>-5.680</err-adj>
   </distance>
<direction> <from>409</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9998878809548728</adj> <stdev>7.1767416800469155</stdev>
   <qrr>0.459</qrr> <f>26.473</f> <std-residual>0.169</std-residual>
   <err-obs>-2.441</err-obs> <err-adj>-1.319</err-adj>
   </direction>
<direction> <from>409</from> <to>407</to>
   <obs>102.2574999999999932</obs> <adj>102.2579012488516668</adj> <stdev>7.9048676869688403</stdev>
   <qrr>0.344</qrr> <f>19.013</f> <std-residual>0.701</std-residual>
   <err-obs>11.660</err-obs> <err-adj>7.648</err-adj>
   </direction>
<direction> <from>409</from> <to>411</to>
   <obs>310.1750999999999863</obs> <adj>310.1748108701934257</adj> <stdev>7.8009689661115615</stdev>
   <qrr>0.361</qrr> <f>20.078</f> <std-residual>0.493</std-residual>
   <err-obs>-8.004</err-obs> <err-adj>-5.113</err-adj>
   </direction>
<distance> <from>409</from> <to>411</to>
   <obs>296.2810000000000059</obs> <adj>296.2817312548039581</adj> <stdev>3.4520553172865007</stdev>
   <qrr>0.125</qrr> <f>29.266</f> <std-residual>0.212</std-residual>
   <err-obs>1.463</err-obs> <err-adj>0.732</err-adj>
   </distance>
<direction> <from>411</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>0.0002021561259303</adj> <stdev>6.2080807360702215</stdev>
   <qrr>0.595</qrr> <f>36.397</f> <std-residual>0.268</std-residual>
   <err-obs>3.395</err-obs> <err-adj>1.373</err-adj>
   </direction>
<direction> <from>411</from> <to>409</to>
   <obs>49.8646999999999991</obs> <adj>49.8643570688185136</adj> <stdev>7.1338368451216425</stdev>
   <qrr>0.466</qrr> <f>26.912</f> <std-residual>0.515</std-residual>
   <err-obs>-7.362</err-obs> <err-adj>-3.933</err-adj>
   </direction>
<direction> <from>411</from> <to>413</to>
   <obs>291.4952999999999861</obs> <adj>291.4946613705816958</adj> <stdev>7.6641968605435773</stdev>
   <qrr>0.383</qrr> <f>21.479</f> <std-residual>1.057</std-residual>
   <err-obs>-16.655</err-obs> <err-adj>-10.269</err-adj>
   </direction>
<direction> <from>411</from> <to>416</to>
   <obs>337.6666999999999916</obs> <adj>337.6674794044737951</adj> <stdev>6.3628308015562984</stdev>
   <qrr>0.575</qrr> <f>34.812</f> <std-residual>1.053</std-residual>
   <err-obs>13.554</err-obs> <err-adj>5.760</err-adj>
   </direction>
<distance> <from>411</from> <to>413</to>
   <obs>252.2659999999999911</obs> <adj>252.2661989970214336</adj> <stdev>3.4716558620608473</stdev>
   <qrr>0.123</qrr> <f>28.864</f> <std-residual>0.058</std-residual>
   <err-obs>0.403</err-obs> <err-adj>0.204</err-adj>
   </distance>
<distance> <from>411</from> <to>416</to>
   <obs>360.4490000000000123</obs> <adj>360.4495197644067161</adj> <stdev>2.9590130014962401</stdev>
   <qrr>0.158</qrr> <f>39.369</f> <std-residual>0.134</std-residual>
   <err-obs>0.822</err-obs> <err-adj>0.302</err-adj>
   </distance>
<direction> <from>413</from> <to>411</to>
   <obs>0.0000000000000000</obs> <adj>399.9997607642243338</adj> <stdev>8.3379667640930677</stdev>
   <qrr>0.270</qrr> <f>14.576</f> <std-residual>0.471</std-residual>
   <err-obs>-8.852</err-obs> <err-adj>-6.459</err-adj>
   </direction>
<direction> <from>413</from> <to>416</to>
   <obs>295.3582000000000107</obs> <adj>295.3584392357756769</adj> <stdev>8.3379667640930659</stdev>
   <qrr>0.270</qrr> <f>14.576</f> <std-residual>0.471</std-residual>
   <err-obs>8.852</err-obs> <err-adj>6.459</err-adj>
   </direction>
<distance> <from>413</from> <to>416</to>
   <obs>239.7450000000000045</obs> <adj>239.7394907522182734</adj> <stdev>3.4942534411335844</stdev>
   <qrr>0.122</qrr> <f>28.401</f> <std-residual>1.617</std-residual>
   <err-obs>-11.304</err-obs> <err-adj>-5.795</err-adj>
   </distance>
<direction> <from>416</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9999342258466868</adj> <stdev>6.2873662805010353</stdev>
   <qrr>0.585</qrr> <f>35.585</f> <std-residual>0.088</std-residual>
   <err-obs>-1.124</err-obs> <err-adj>-0.466</err-adj>
   </direction>
<direction> <from>416</from> <to>411</to>
   <obs>68.8064999999999998</obs> <adj>68.8060096534221231</adj> <stdev>6.4167869799854813</stdev>
   <qrr>0.568</qrr> <f>34.259</f> <std-residual>0.667</std-residual>
   <err-obs>-8.636</err-obs> <err-adj>-3.732</err-adj>
   </direction>
<direction> <from>416</from> <to>413</to>
   <obs>117.9921999999999969</obs> <adj>117.9918700910814096</adj> <stdev>7.7424542957260565</stdev>
   <qrr>0.371</qrr> <f>20.677</f> <std-residual>0.555</std-residual>
   <err-obs>-8.898</err-obs> <err-adj>-5.598</err-adj>
   </direction>
<direction> <from>416</from> <to>418</to>
   <obs>348.1605999999999881</obs> <adj>348.1614860296497795</adj> <stdev>7.0038644088065318</stdev>
   <qrr>0.485</qrr> <f>28.244</f> <std-residual>1.303</std-residual>
   <err-obs>18.265</err-obs> <err-adj>9.404</err-adj>
   </direction>
<distance> <from>416</from> <to>418</to>
   <obs>389.3969999999999914</obs> <adj>389.3939943133132715</adj> <stdev>3.5185592160364019</stdev>
   <qrr>0.120</qrr> <f>27.903</f> <std-residual>0.889</std-residual>
   <err-obs>-6.259</err-obs> <err-adj>-3.253</err-adj>
   </distance>
<direction> <from>418</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9995582646262733</adj> <stdev>6.6906763695148816</stdev>
   <qrr>0.530</qrr> <f>31.453</f> <std-residual>0.622</std-residual>
   <err-obs>-8.333</err-obs> <err-adj>-3.915</err-adj>
   </direction>
<direction> <from>418</from> <to>416</to>
   <obs>63.9346999999999994</obs> <adj>63.9351932074843106</adj> <stdev>7.3156342881818599</stdev>
   <qrr>0.438</qrr> <f>25.050</f> <std-residual>0.763</std-residual>
   <err-obs>11.254</err-obs> <err-adj>6.322</err-adj>
   </direction>
<direction> <from>418</from> <to>420</to>
   <obs>336.3190000000000168</obs> <adj>336.3189485278894040</adj> <stdev>7.6062567143659443</stdev>
   <qrr>0.393</qrr> <f>22.072</f> <std-residual>0.084</std-residual>
   <err-obs>-1.311</err-obs> <err-adj>-0.796</err-adj>
   </direction>
<distance> <from>418</from> <to>420</to>
   <obs>246.5939999999999941</obs> <adj>246.5977098187665320</adj> <stdev>3.3767300846307347</stdev>
   <qrr>0.130</qrr> <f>30.810</f> <std-residual>1.053</std-residual>
   <err-obs>7.117</err-obs> <err-adj>3.407</err-adj>
   </distance>
<direction> <from>420</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9998464214228875</adj> <stdev>7.4473826080657428</stdev>
   <qrr>0.418</qrr> <f>23.700</f> <std-residual>0.243</std-residual>
   <err-obs>-3.676</err-obs> <err-adj>-2.140</err-adj>
   </direction>
<direction> <from>420</from> <to>418</to>
   <obs>77.9221000000000004</obs> <adj>77.9219427167563339</adj> <stdev>7.7781528391070074</stdev>
   <qrr>0.365</qrr> <f>20.311</f> <std-residual>0.267</std-residual>
   <err-obs>-4.309</err-obs> <err-adj>-2.737</err-adj>
   </direction>
<direction> <from>420</from> <to>422</to>
   <obs>250.1803999999999633</obs> <adj>250.1807108618207280</adj> <stdev>8.2602308504566473</stdev>
   <qrr>0.284</qrr> <f>15.372</f> <std-residual>0.598</std-residual>
   <err-obs>10.953</err-obs> <err-adj>7.844</err-adj>
   </direction>
<distance> <from>420</from> <to>422</to>
   <obs>228.2069999999999936</obs> <adj>228.2087501755276548</adj> <stdev>3.3751083303743874</stdev>
   <qrr>0.130</qrr> <f>30.843</f> <std-residual>0.496</std-residual>
   <err-obs>3.355</err-obs> <err-adj>1.604</err-adj>
   </distance>
<direction> <from>422</from> <to>2</to>
   <obs>0.0000000000000000</obs> <adj>399.9991991004274610</adj> <stdev>5.7542958905476462</stdev>
   <qrr>0.652</qrr> <f>41.046</f> <std-residual>1.016</std-residual>
   <err-obs>-12.275</err-obs> <err-adj>-4.266</err-adj>
   </direction>
<direction> <from>422</from> <to>420</to>
   <obs>26.8834000000000017</obs> <adj>26.8840708943948918</adj> <stdev>6.9333238013133993</stdev>
   <qrr>0.495</qrr> <f>28.967</f> <std-residual>0.977</std-residual>
   <err-obs>13.542</err-obs> <err-adj>6.833</err-adj>
   </direction>
<direction> <from>422</from> <to>424</to>
   <obs>225.7963999999999771</obs> <adj>225.7959918106352575</adj> <stdev>7.2064728814885655</stdev>
   <qrr>0.455</qrr> <f>26.168</f> <std-residual>0.620</std-residual>
   <err-obs>-8.973</err-obs> <err-adj>-4.892</err-adj>
   </direction>
<direction> <from>422</from> <to>1</to>
   <obs>259.2124000000000024</obs> <adj>259.2137171680939787</adj> <stdev>5.9680734128535260</stdev>
   <qrr>0.626</qrr> <f>38.856</f> <std-residual>1.705</std-residual>
   <err-obs>21.036</err-obs> <err-adj>7.865</err-adj>
   </direction>
<direction> <from>422</from> <to>407</to>
   <obs>337.3724000000000274</obs> <adj>337.3716210264483948</adj> <stdev>6.0454180777832498</stdev>
   <qrr>0.616</qrr> <f>38.064</f> <std-residual>1.017</std-residual>
   <err-obs>-12.638</err-obs> <err-adj>-4.848</err-adj>
   </direction>
<distance> <from>422</from> <to>424</to>
   <obs>279.4049999999999727</obs> <adj>279.4039593111342015</adj> <stdev>3.6344838036923681</stdev>
   <qrr>0.111</qrr> <f>25.528</f> <std-residual>0.320</std-residual>
   <err-obs>-2.337</err-obs> <err-adj>-1.296</err-adj>
   </distance>
<direction> <from>424</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9994842722107364</adj> <stdev>8.4428897388713970</stdev>
   <qrr>0.252</qrr> <f>13.501</f> <std-residual>1.053</std-residual>
   <err-obs>-20.482</err-obs> <err-adj>-15.325</err-adj>
   </direction>
<direction> <from>424</from> <to>422</to>
   <obs>134.2955000000000041</obs> <adj>134.2960157277892677</adj> <stdev>8.4428897388713988</stdev>
   <qrr>0.252</qrr> <f>13.501</f> <std-residual>1.053</std-residual>
   <err-obs>20.482</err-obs> <err-adj>15.325</err-adj>
   </direction>

</observations>

</gama-local-adjustment>
