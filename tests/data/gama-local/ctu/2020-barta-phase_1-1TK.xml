<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Ales Barta,
Geodetic measurement of the displacement of metro tunnels
on route B in Krizikova station,
https://dspace.cvut.cz/handle/10467/88808

Appendix A.3
Fixed network configuration, phase 1, tunnel 1
(Konfigurace vazane site na 1TK v prvni etape)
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
   <coordinates-summary-adjusted>    <count-xyz>12</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>12</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>8</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>36</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>36</z-angles>
   <s-dists>36</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>108</equations>
   <unknowns>38</unknowns>
   <degrees-of-freedom>70</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>1.0672146e+02</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>1.2347438e+00</aposteriori>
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
   <point> <id>201</id> <x>1051.159410</x> <y>4999.089930</y> <z>103.081180</z> </point>
   <point> <id>202</id> <x>1051.090310</x> <y>4996.911620</y> <z>102.584780</z> </point>
   <point> <id>203</id> <x>1050.558590</x> <y>4996.214240</y> <z>99.507550</z> </point>
   <point> <id>204</id> <x>1048.231300</x> <y>5000.910370</y> <z>99.772450</z> </point>
   <point> <id>211</id> <x>961.513110</x> <y>5003.657390</y> <z>98.673280</z> </point>
   <point> <id>212</id> <x>961.488210</x> <y>5002.632330</y> <z>101.692440</z> </point>
   <point> <id>213</id> <x>961.321550</x> <y>4999.754770</y> <z>101.558220</z> </point>
   <point> <id>214</id> <x>961.493940</x> <y>4999.017410</y> <z>98.487200</z> </point>
</fixed>

<approximate>
   <point> <id>31</id> <X>1012.471830</X> <Y>5002.501400</Y> <Z>100.182880</Z> </point>
   <point> <id>32</id> <X>1012.449500</X> <Y>5001.742140</Y> <Z>102.431380</Z> </point>
   <point> <id>33</id> <X>1012.354890</X> <Y>4999.542390</Y> <Z>103.215450</Z> </point>
   <point> <id>34</id> <X>1012.317310</X> <Y>4998.149410</Y> <Z>102.741970</Z> </point>
   <point> <id>35</id> <X>1012.308670</X> <Y>4997.238020</Y> <Z>99.410230</Z> </point>
   <point> <id>41</id> <X>987.680020</X> <Y>5002.787680</Y> <Z>99.218270</Z> </point>
   <point> <id>42</id> <X>987.693470</X> <Y>5002.070120</Y> <Z>102.141090</Z> </point>
   <point> <id>43</id> <X>987.609580</X> <Y>5000.311000</Y> <Z>102.663500</Z> </point>
   <point> <id>44</id> <X>987.560280</X> <Y>4998.922960</Y> <Z>102.200280</Z> </point>
   <point> <id>45</id> <X>987.558360</X> <Y>4998.280290</Y> <Z>98.953330</Z> </point>
   <point> <id>4901</id> <X>1002.580441</X> <Y>4999.861576</Y> <Z>99.993867</Z> </point>
   <point> <id>4902</id> <X>995.971998</X> <Y>5000.050951</Y> <Z>99.942681</Z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>31</id> <X>1012.4723588988231313</X> <Y>5002.5016245988117589</Y> <Z>100.1826762505252191</Z> </point>
   <point> <id>32</id> <X>1012.4484416928850123</X> <Y>5001.7418678227459168</Y> <Z>102.4310431683825442</Z> </point>
   <point> <id>33</id> <X>1012.3544678841311679</X> <Y>4999.5423034500145150</Y> <Z>103.2155506997958412</Z> </point>
   <point> <id>34</id> <X>1012.3172513540146156</X> <Y>4998.1492223933846617</Y> <Z>102.7420135689716432</Z> </point>
   <point> <id>35</id> <X>1012.3093717432573158</X> <Y>4997.2378738033494301</Y> <Z>99.4101320555047607</Z> </point>
   <point> <id>41</id> <X>987.6795077571548518</X> <Y>5002.7879419333567057</Y> <Z>99.2181923399040357</Z> </point>
   <point> <id>42</id> <X>987.6934228722398075</X> <Y>5002.0703350162202696</Y> <Z>102.1412911305763771</Z> </point>
   <point> <id>43</id> <X>987.6100688550619680</X> <Y>5000.3111838148888637</Y> <Z>102.6635038517241725</Z> </point>
   <point> <id>44</id> <X>987.5608383112268029</X> <Y>4998.9230676302649954</Y> <Z>102.2003483465313138</Z> </point>
   <point> <id>45</id> <X>987.5579113364424302</X> <Y>4998.2803284248720956</Y> <Z>98.9534070654536606</Z> </point>
   <point> <id>4901</id> <X>1002.5805606158023693</X> <Y>4999.8615987992588998</Y> <Z>99.9938395068094508</Z> </point>
   <point> <id>4902</id> <X>995.9719449193053151</X> <Y>5000.0510030401474069</Y> <Z>99.9427283580937029</Z> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>4901</id> <approx>1.462874</approx> <adj>1.462562</adj> </orientation>
   <orientation> <id>4902</id> <approx>1.047816</approx> <adj>1.047401</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>38</dim> <band>37</band>
<flt>3.6609315e-01</flt> <flt>6.7388641e-02</flt> <flt>5.5967573e-03</flt>
<flt>9.0582464e-02</flt> <flt>1.4795497e-03</flt> <flt>6.0430066e-03</flt>
<flt>7.5707814e-02</flt> <flt>-3.2967276e-03</flt> <flt>3.6323000e-03</flt>
<flt>6.5388442e-02</flt> <flt>-3.0960936e-03</flt> <flt>5.6334699e-04</flt>
<flt>5.2242349e-02</flt> <flt>1.3032492e-05</flt> <flt>8.6714086e-04</flt>
<flt>4.4865882e-02</flt> <flt>1.5638079e-03</flt> <flt>-3.6305962e-04</flt>
<flt>4.1618946e-02</flt> <flt>1.7541961e-03</flt> <flt>2.5832094e-03</flt>
<flt>3.9141670e-02</flt> <flt>-8.2486428e-05</flt> <flt>3.8674854e-03</flt>
<flt>3.6755137e-02</flt> <flt>-2.2441664e-03</flt> <flt>3.8034783e-03</flt>
<flt>3.7014084e-02</flt> <flt>-3.2414961e-03</flt> <flt>-1.3977436e-03</flt>
<flt>6.7707872e-02</flt> <flt>-3.4954189e-03</flt> <flt>2.4751927e-04</flt>
<flt>4.8923915e-02</flt> <flt>5.0480513e-04</flt> <flt>1.7629825e-04</flt>
<flt>-6.4690915e-02</flt> <flt>4.3303669e-02</flt> <flt>2.1074084e-02</flt>
<flt>1.2177624e-03</flt> <flt>3.5787779e-03</flt> <flt>4.1433177e-03</flt>
<flt>9.3923775e-04</flt> <flt>1.0383249e-03</flt> <flt>3.3750910e-03</flt>
<flt>4.9051071e-04</flt> <flt>-7.4380374e-04</flt> <flt>3.4571793e-03</flt>
<flt>-3.5699983e-05</flt> <flt>-3.0038181e-03</flt> <flt>4.0292643e-03</flt>
<flt>1.3109217e-04</flt> <flt>-3.4909976e-03</flt> <flt>3.3861632e-03</flt>
<flt>-7.7400407e-05</flt> <flt>-3.7685335e-03</flt> <flt>3.3713140e-03</flt>
<flt>3.3178420e-04</flt> <flt>-3.9585630e-03</flt> <flt>3.1174511e-03</flt>
<flt>4.8065350e-04</flt> <flt>-4.1957570e-03</flt> <flt>2.8408323e-03</flt>
<flt>4.6708732e-04</flt> <flt>-4.2364830e-03</flt> <flt>2.6964090e-03</flt>
<flt>-2.0348551e-04</flt> <flt>-1.4749284e-04</flt> <flt>3.0460435e-03</flt>
<flt>-3.6641154e-06</flt> <flt>-2.7167842e-03</flt> <flt>3.4894594e-03</flt>
<flt>1.2924228e-05</flt> <flt>7.1067027e-03</flt> <flt>2.8282116e-02</flt>
<flt>4.8223424e-03</flt> <flt>3.1150878e-04</flt> <flt>-2.2868612e-05</flt>
<flt>3.0428585e-03</flt> <flt>-9.2547184e-05</flt> <flt>-1.6357280e-05</flt>
<flt>2.9268425e-03</flt> <flt>-1.9370861e-04</flt> <flt>4.7760005e-05</flt>
<flt>2.9173848e-03</flt> <flt>2.5177259e-04</flt> <flt>-2.1455655e-05</flt>
<flt>3.0381770e-03</flt> <flt>6.8215193e-05</flt> <flt>1.2513917e-06</flt>
<flt>2.9588249e-03</flt> <flt>-6.5186729e-04</flt> <flt>1.6218638e-04</flt>
<flt>3.1218804e-03</flt> <flt>-8.3961944e-04</flt> <flt>3.5601968e-05</flt>
<flt>3.2139804e-03</flt> <flt>-7.9050793e-04</flt> <flt>-8.9951484e-05</flt>
<flt>3.1575318e-03</flt> <flt>6.8490281e-05</flt> <flt>1.1804750e-05</flt>
<flt>2.9586425e-03</flt> <flt>3.4309807e-04</flt> <flt>-3.9596975e-05</flt>
<flt>3.0812250e-03</flt> <flt>-7.1732419e-06</flt> <flt>2.6220422e-05</flt>
<flt>2.9161325e-03</flt> <flt>-9.7282382e-04</flt> <flt>8.5718869e-04</flt>
<flt>3.4094655e-01</flt> <flt>4.3216829e-02</flt> <flt>6.0333017e-02</flt>
<flt>8.5396448e-02</flt> <flt>-3.2303333e-03</flt> <flt>6.0117985e-03</flt>
<flt>7.6951923e-02</flt> <flt>-4.5343865e-03</flt> <flt>3.0101440e-03</flt>
<flt>5.6715442e-02</flt> <flt>-6.3885072e-04</flt> <flt>2.4784104e-04</flt>
<flt>3.9412208e-02</flt> <flt>2.8277611e-03</flt> <flt>-2.0092814e-05</flt>
<flt>4.6079727e-02</flt> <flt>4.5560761e-04</flt> <flt>2.0850341e-03</flt>
<flt>4.6687135e-02</flt> <flt>-4.9722760e-04</flt> <flt>2.1948303e-03</flt>
<flt>4.3876955e-02</flt> <flt>-1.4800329e-03</flt> <flt>2.6456523e-03</flt>
<flt>3.2869136e-02</flt> <flt>-4.0265875e-03</flt> <flt>-1.0316152e-03</flt>
<flt>6.8288458e-02</flt> <flt>-2.9692384e-03</flt> <flt>-7.8622248e-04</flt>
<flt>4.7961522e-02</flt> <flt>5.9811424e-05</flt> <flt>1.4787151e-03</flt>
<flt>-4.6740561e-02</flt> <flt>2.8218465e-02</flt> <flt>1.2566943e-02</flt>
<flt>9.6466183e-03</flt> <flt>1.8728108e-03</flt> <flt>3.4885232e-03</flt>
<flt>7.3346254e-04</flt> <flt>1.0966377e-03</flt> <flt>3.2730912e-03</flt>
<flt>4.1402749e-04</flt> <flt>-1.5143688e-03</flt> <flt>3.7578759e-03</flt>
<flt>-2.7849711e-05</flt> <flt>-3.9963185e-03</flt> <flt>3.5117813e-03</flt>
<flt>-1.3078799e-05</flt> <flt>-2.4492334e-03</flt> <flt>3.0413509e-03</flt>
<flt>1.7267723e-04</flt> <flt>-1.9217714e-03</flt> <flt>2.9859234e-03</flt>
<flt>4.8461360e-05</flt> <flt>-2.0326927e-03</flt> <flt>3.0060628e-03</flt>
<flt>9.8802407e-05</flt> <flt>-3.8512519e-03</flt> <flt>2.6719392e-03</flt>
<flt>-5.8842412e-05</flt> <flt>-4.6867798e-04</flt> <flt>3.2697013e-03</flt>
<flt>-1.7697384e-04</flt> <flt>-2.4905120e-03</flt> <flt>3.2933094e-03</flt>
<flt>2.2512463e-04</flt> <flt>1.3636801e-02</flt> <flt>2.2185948e-02</flt>
<flt>1.7708686e-02</flt> <flt>4.3936381e-03</flt> <flt>-3.2132169e-04</flt>
<flt>3.9151080e-03</flt> <flt>2.6542680e-03</flt> <flt>-4.5563808e-04</flt>
<flt>3.3407863e-03</flt> <flt>-9.5838009e-04</flt> <flt>3.0014981e-04</flt>
<flt>3.0645782e-03</flt> <flt>-2.3764070e-03</flt> <flt>5.5454943e-04</flt>
<flt>3.0120188e-03</flt> <flt>-1.3621102e-03</flt> <flt>2.1746635e-04</flt>
<flt>3.2396956e-03</flt> <flt>-1.4345462e-03</flt> <flt>1.3379141e-04</flt>
<flt>3.2903842e-03</flt> <flt>-2.0427134e-03</flt> <flt>-2.0033883e-05</flt>
<flt>3.4095660e-03</flt> <flt>-3.9978171e-03</flt> <flt>-4.6457165e-04</flt>
<flt>2.7980658e-03</flt> <flt>1.7126729e-03</flt> <flt>-3.2862798e-04</flt>
<flt>2.8517390e-03</flt> <flt>-1.3578095e-03</flt> <flt>2.8509999e-04</flt>
<flt>3.2234520e-03</flt> <flt>-8.2499152e-03</flt> <flt>7.5665053e-03</flt>
<flt>3.3665771e-01</flt> <flt>-1.0381945e-02</flt> <flt>7.9129810e-02</flt>
<flt>8.6127963e-02</flt> <flt>-5.1499548e-03</flt> <flt>5.2363009e-03</flt>
<flt>6.9090526e-02</flt> <flt>-2.8285783e-03</flt> <flt>-5.6200578e-04</flt>
<flt>3.5266489e-02</flt> <flt>3.6401975e-03</flt> <flt>-9.0685408e-05</flt>
<flt>4.6622878e-02</flt> <flt>-9.5573100e-05</flt> <flt>2.2047203e-03</flt>
<flt>5.0129931e-02</flt> <flt>-1.0343219e-03</flt> <flt>1.4283077e-03</flt>
<flt>4.8758315e-02</flt> <flt>-1.3156976e-03</flt> <flt>1.7035866e-03</flt>
<flt>3.4953004e-02</flt> <flt>-4.0313605e-03</flt> <flt>-5.3646098e-04</flt>
<flt>6.7956269e-02</flt> <flt>-1.6789567e-03</flt> <flt>-1.1602096e-03</flt>
<flt>4.7909354e-02</flt> <flt>-1.0460554e-03</flt> <flt>1.9428888e-03</flt>
<flt>-5.0179518e-03</flt> <flt>-5.9349596e-03</flt> <flt>5.5862687e-03</flt>
<flt>-2.5458135e-03</flt> <flt>-1.7494920e-03</flt> <flt>3.7572138e-03</flt>
<flt>-2.1579784e-05</flt> <flt>-5.9663212e-04</flt> <flt>3.4917676e-03</flt>
<flt>-4.0947411e-05</flt> <flt>-1.5930317e-03</flt> <flt>2.9724114e-03</flt>
<flt>-5.8731204e-05</flt> <flt>-1.7171043e-03</flt> <flt>2.9857810e-03</flt>
<flt>4.9357329e-05</flt> <flt>-1.3324017e-03</flt> <flt>2.8993718e-03</flt>
<flt>-2.8135470e-05</flt> <flt>-8.4537594e-04</flt> <flt>2.9448422e-03</flt>
<flt>-1.3757547e-04</flt> <flt>-7.5370977e-06</flt> <flt>3.1254027e-03</flt>
<flt>8.9642038e-05</flt> <flt>-1.7814184e-03</flt> <flt>3.5239761e-03</flt>
<flt>4.1716049e-05</flt> <flt>-1.1903735e-03</flt> <flt>3.0641322e-03</flt>
<flt>-6.7876533e-05</flt> <flt>1.9803834e-02</flt> <flt>1.6307740e-02</flt>
<flt>2.7408134e-02</flt> <flt>6.2914411e-03</flt> <flt>-8.2513916e-04</flt>
<flt>4.1280077e-03</flt> <flt>2.1888879e-03</flt> <flt>-2.3544885e-04</flt>
<flt>2.8415737e-03</flt> <flt>-4.4672467e-03</flt> <flt>1.0031545e-03</flt>
<flt>3.0053543e-03</flt> <flt>-1.5019176e-03</flt> <flt>9.6777449e-05</flt>
<flt>3.3260363e-03</flt> <flt>-6.7895539e-04</flt> <flt>2.1852662e-05</flt>
<flt>3.1035118e-03</flt> <flt>-1.0793579e-03</flt> <flt>5.8775705e-05</flt>
<flt>3.2262082e-03</flt> <flt>-4.7821739e-03</flt> <flt>-6.1790110e-04</flt>
<flt>2.8871760e-03</flt> <flt>2.1109473e-03</flt> <flt>-6.3823616e-05</flt>
<flt>2.6658852e-03</flt> <flt>-1.8465481e-03</flt> <flt>5.5511051e-05</flt>
<flt>3.4621382e-03</flt> <flt>3.5019633e-04</flt> <flt>-4.4225797e-04</flt>
<flt>3.4303548e-01</flt> <flt>-4.5359880e-02</flt> <flt>6.9478920e-02</flt>
<flt>7.8510188e-02</flt> <flt>-4.5560314e-03</flt> <flt>-9.8303763e-04</flt>
<flt>3.3567391e-02</flt> <flt>3.8862291e-03</flt> <flt>-3.7837585e-04</flt>
<flt>4.3931960e-02</flt> <flt>2.2462081e-04</flt> <flt>2.7152332e-03</flt>
<flt>4.8524071e-02</flt> <flt>-1.2802599e-03</flt> <flt>1.7619567e-03</flt>
<flt>4.8740879e-02</flt> <flt>-1.6134308e-03</flt> <flt>1.5666659e-03</flt>
<flt>3.8467500e-02</flt> <flt>-3.6718038e-03</flt> <flt>-3.1155440e-04</flt>
<flt>6.7733913e-02</flt> <flt>-7.9133976e-04</flt> <flt>-9.5143490e-04</flt>
<flt>4.8002241e-02</flt> <flt>-1.8097550e-03</flt> <flt>1.6792337e-03</flt>
<flt>2.2875590e-02</flt> <flt>-2.8988620e-02</flt> <flt>1.2166992e-02</flt>
<flt>-1.0807733e-02</flt> <flt>-2.8566031e-03</flt> <flt>3.8476414e-03</flt>
<flt>1.0565244e-04</flt> <flt>6.9026455e-04</flt> <flt>2.4849711e-03</flt>
<flt>-3.1688707e-05</flt> <flt>-8.6408894e-04</flt> <flt>2.9489958e-03</flt>
<flt>-1.2893141e-04</flt> <flt>-1.0787980e-03</flt> <flt>2.9363125e-03</flt>
<flt>-4.7068881e-05</flt> <flt>-6.3714457e-04</flt> <flt>2.9278015e-03</flt>
<flt>-1.5998544e-04</flt> <flt>1.6238351e-03</flt> <flt>3.3466493e-03</flt>
<flt>9.1306352e-05</flt> <flt>-2.5530956e-03</flt> <flt>3.4080439e-03</flt>
<flt>1.8871300e-04</flt> <flt>-3.7403297e-04</flt> <flt>3.1617892e-03</flt>
<flt>-2.6340754e-04</flt> <flt>1.5411625e-02</flt> <flt>2.0351250e-02</flt>
<flt>2.1797240e-02</flt> <flt>4.2964152e-03</flt> <flt>-6.5230324e-04</flt>
<flt>2.7625622e-03</flt> <flt>-4.2396655e-03</flt> <flt>9.2732480e-04</flt>
<flt>2.9249715e-03</flt> <flt>-2.0420614e-03</flt> <flt>1.8934249e-04</flt>
<flt>3.4250794e-03</flt> <flt>-1.0721468e-03</flt> <flt>-3.6290950e-05</flt>
<flt>3.1974556e-03</flt> <flt>-9.8997995e-04</flt> <flt>-3.0614865e-05</flt>
<flt>3.1724167e-03</flt> <flt>-3.1337982e-03</flt> <flt>-4.2458195e-04</flt>
<flt>2.9594080e-03</flt> <flt>1.7870763e-03</flt> <flt>1.6472053e-04</flt>
<flt>2.7783116e-03</flt> <flt>-1.5390803e-03</flt> <flt>-1.4610710e-04</flt>
<flt>3.3168393e-03</flt> <flt>6.8224336e-03</flt> <flt>-6.4591657e-03</flt>
<flt>3.9299385e-01</flt> <flt>-8.0203110e-02</flt> <flt>-1.6778177e-02</flt>
<flt>3.8065025e-02</flt> <flt>2.6104580e-03</flt> <flt>-1.3491344e-03</flt>
<flt>3.3621281e-02</flt> <flt>2.4595338e-03</flt> <flt>4.2393889e-03</flt>
<flt>3.6262764e-02</flt> <flt>-1.2026987e-03</flt> <flt>4.4591718e-03</flt>
<flt>4.0088583e-02</flt> <flt>-3.1108833e-03</flt> <flt>2.7093690e-03</flt>
<flt>5.1244911e-02</flt> <flt>-1.8665713e-03</flt> <flt>-3.2080660e-04</flt>
<flt>6.6228996e-02</flt> <flt>1.6182694e-04</flt> <flt>7.9769152e-04</flt>
<flt>4.9784522e-02</flt> <flt>-2.6457298e-03</flt> <flt>-5.3064294e-04</flt>
<flt>4.8634203e-02</flt> <flt>-5.1192705e-02</flt> <flt>2.4090930e-02</flt>
<flt>4.0330598e-03</flt> <flt>1.0737398e-03</flt> <flt>2.4736941e-03</flt>
<flt>2.1881226e-04</flt> <flt>2.1759667e-03</flt> <flt>2.3792561e-03</flt>
<flt>-6.1148954e-04</flt> <flt>2.0595809e-03</flt> <flt>2.9336197e-03</flt>
<flt>-7.1390846e-04</flt> <flt>1.6158709e-03</flt> <flt>3.2737812e-03</flt>
<flt>-4.5693035e-04</flt> <flt>-3.5980514e-04</flt> <flt>3.0542552e-03</flt>
<flt>9.8641552e-05</flt> <flt>-2.7038612e-03</flt> <flt>3.1197470e-03</flt>
<flt>-1.3803461e-04</flt> <flt>-2.6890403e-04</flt> <flt>3.4144964e-03</flt>
<flt>1.4287926e-04</flt> <flt>7.1122716e-03</flt> <flt>2.8114886e-02</flt>
<flt>5.5588096e-03</flt> <flt>8.6256269e-04</flt> <flt>-1.5492688e-04</flt>
<flt>3.0187801e-03</flt> <flt>3.4993676e-04</flt> <flt>4.3019744e-06</flt>
<flt>2.9556216e-03</flt> <flt>7.9735283e-05</flt> <flt>2.6456015e-05</flt>
<flt>3.0311198e-03</flt> <flt>-8.0099904e-06</flt> <flt>-1.4849246e-05</flt>
<flt>3.0426801e-03</flt> <flt>3.9698743e-04</flt> <flt>3.9665941e-05</flt>
<flt>2.9838062e-03</flt> <flt>-8.7714984e-06</flt> <flt>-8.9137490e-05</flt>
<flt>3.0536463e-03</flt> <flt>3.3721369e-04</flt> <flt>6.8361095e-05</flt>
<flt>2.9453364e-03</flt> <flt>-2.7145022e-03</flt> <flt>2.5060321e-03</flt>
<flt>3.0647866e-01</flt> <flt>-7.1912041e-02</flt> <flt>1.8738607e-02</flt>
<flt>9.0431595e-02</flt> <flt>-6.3194717e-03</flt> <flt>-6.1072019e-03</flt>
<flt>7.6353255e-02</flt> <flt>-1.0290039e-03</flt> <flt>-3.4317166e-03</flt>
<flt>6.5276823e-02</flt> <flt>-6.4894425e-04</flt> <flt>-2.2339796e-04</flt>
<flt>5.7492543e-02</flt> <flt>-2.0650211e-03</flt> <flt>-8.7633525e-04</flt>
<flt>4.7071520e-02</flt> <flt>-3.0679925e-03</flt> <flt>3.6618930e-04</flt>
<flt>6.8178368e-02</flt> <flt>-1.7197148e-04</flt> <flt>-2.7615500e-04</flt>
<flt>4.2369995e-02</flt> <flt>-4.7082007e-02</flt> <flt>2.4941568e-02</flt>
<flt>-5.3626146e-03</flt> <flt>-8.3673430e-03</flt> <flt>4.3955354e-03</flt>
<flt>1.4200527e-03</flt> <flt>-4.6879422e-03</flt> <flt>3.1898197e-03</flt>
<flt>6.6302281e-04</flt> <flt>-1.8243535e-03</flt> <flt>3.2311899e-03</flt>
<flt>-1.2422635e-04</flt> <flt>-1.2344961e-04</flt> <flt>3.6061815e-03</flt>
<flt>3.3945847e-04</flt> <flt>9.7212747e-04</flt> <flt>3.5026711e-03</flt>
<flt>-8.1988559e-05</flt> <flt>-3.3241116e-03</flt> <flt>2.8676574e-03</flt>
<flt>1.2542104e-04</flt> <flt>-2.3300017e-02</flt> <flt>3.1978914e-03</flt>
<flt>5.7879162e-03</flt> <flt>3.0398750e-03</flt> <flt>-5.1655628e-04</flt>
<flt>2.4776699e-03</flt> <flt>2.1950862e-03</flt> <flt>-5.5186051e-06</flt>
<flt>2.5840038e-03</flt> <flt>1.1572732e-03</flt> <flt>1.2340297e-04</flt>
<flt>2.9169404e-03</flt> <flt>-9.2151766e-04</flt> <flt>-2.1689116e-04</flt>
<flt>2.9289653e-03</flt> <flt>-4.4996787e-04</flt> <flt>-1.4578625e-04</flt>
<flt>2.8955224e-03</flt> <flt>6.6723565e-04</flt> <flt>9.9688867e-05</flt>
<flt>3.1368274e-03</flt> <flt>4.0580749e-03</flt> <flt>-3.0931593e-03</flt>
<flt>2.8204856e-01</flt> <flt>-4.8371094e-02</flt> <flt>-4.9397530e-02</flt>
<flt>9.4231012e-02</flt> <flt>-1.8453022e-03</flt> <flt>-7.2148314e-03</flt>
<flt>8.4926383e-02</flt> <flt>1.2848472e-03</flt> <flt>-3.5519460e-03</flt>
<flt>5.9630480e-02</flt> <flt>-2.0830230e-03</flt> <flt>4.7295997e-04</flt>
<flt>4.5617688e-02</flt> <flt>-2.3833089e-03</flt> <flt>-1.3805177e-03</flt>
<flt>6.9282659e-02</flt> <flt>-6.7968400e-04</flt> <flt>1.8864940e-03</flt>
<flt>2.3623549e-02</flt> <flt>-3.0971241e-02</flt> <flt>1.4575117e-02</flt>
<flt>1.0563191e-02</flt> <flt>-7.7949367e-03</flt> <flt>3.4014668e-03</flt>
<flt>1.3338920e-03</flt> <flt>-6.1757515e-03</flt> <flt>2.8082284e-03</flt>
<flt>6.7430638e-04</flt> <flt>-1.1340778e-03</flt> <flt>3.4922649e-03</flt>
<flt>-7.0315988e-05</flt> <flt>7.3415411e-04</flt> <flt>3.2178146e-03</flt>
<flt>3.2362515e-04</flt> <flt>-3.0609664e-03</flt> <flt>3.0794317e-03</flt>
<flt>-3.8518410e-04</flt> <flt>-1.4982189e-02</flt> <flt>-3.2057577e-03</flt>
<flt>1.5504096e-02</flt> <flt>-5.4425004e-03</flt> <flt>4.9210255e-05</flt>
<flt>4.1442489e-03</flt> <flt>-3.4323515e-03</flt> <flt>-3.5976374e-04</flt>
<flt>3.4441374e-03</flt> <flt>7.5864346e-04</flt> <flt>2.5575600e-04</flt>
<flt>3.0646261e-03</flt> <flt>2.1542530e-03</flt> <flt>2.4196708e-04</flt>
<flt>3.2269412e-03</flt> <flt>-1.6573320e-03</flt> <flt>-1.8096189e-04</flt>
<flt>2.7605367e-03</flt> <flt>-7.7502395e-03</flt> <flt>5.7655173e-03</flt>
<flt>2.9100924e-01</flt> <flt>-8.3795230e-03</flt> <flt>-6.3246055e-02</flt>
<flt>9.4362884e-02</flt> <flt>1.9041531e-03</flt> <flt>-5.5591389e-03</flt>
<flt>7.0452399e-02</flt> <flt>-5.5528757e-04</flt> <flt>1.8752269e-03</flt>
<flt>4.5979181e-02</flt> <flt>-1.1603891e-03</flt> <flt>-1.7417470e-03</flt>
<flt>6.9125161e-02</flt> <flt>-1.5853820e-03</flt> <flt>2.3424065e-03</flt>
<flt>-8.4915152e-03</flt> <flt>-2.8309690e-03</flt> <flt>4.7184206e-03</flt>
<flt>1.9426501e-03</flt> <flt>-2.7955381e-03</flt> <flt>3.1717005e-03</flt>
<flt>2.6659071e-04</flt> <flt>-2.4289942e-03</flt> <flt>3.1532145e-03</flt>
<flt>-1.3577972e-04</flt> <flt>-9.1056310e-04</flt> <flt>2.9743848e-03</flt>
<flt>5.1609281e-05</flt> <flt>-1.6076155e-03</flt> <flt>3.2552187e-03</flt>
<flt>-6.9100367e-05</flt> <flt>-7.7200247e-03</flt> <flt>-8.8046461e-03</flt>
<flt>2.1878399e-02</flt> <flt>-7.1947995e-03</flt> <flt>-6.5246920e-04</flt>
<flt>4.1557144e-03</flt> <flt>-2.0945417e-03</flt> <flt>-1.0845878e-04</flt>
<flt>2.6665714e-03</flt> <flt>2.5092631e-03</flt> <flt>-4.8699479e-05</flt>
<flt>3.4109639e-03</flt> <flt>-2.0268274e-03</flt> <flt>4.0836038e-05</flt>
<flt>2.5359707e-03</flt> <flt>1.4957310e-04</flt> <flt>-3.6850356e-04</flt>
<flt>3.0068558e-01</flt> <flt>2.5370324e-02</flt> <flt>-5.4425679e-02</flt>
<flt>8.2246610e-02</flt> <flt>1.1961129e-03</flt> <flt>2.9468740e-03</flt>
<flt>4.6402428e-02</flt> <flt>-7.6478069e-05</flt> <flt>-1.4886621e-03</flt>
<flt>6.9040321e-02</flt> <flt>-2.3945439e-03</flt> <flt>2.0308985e-03</flt>
<flt>-3.6444384e-02</flt> <flt>2.1306983e-02</flt> <flt>7.5157512e-03</flt>
<flt>-6.0945042e-03</flt> <flt>-1.7407258e-04</flt> <flt>3.3654306e-03</flt>
<flt>1.8186798e-04</flt> <flt>-2.0726848e-03</flt> <flt>3.1208758e-03</flt>
<flt>-1.9234724e-04</flt> <flt>-5.1186515e-04</flt> <flt>3.1377140e-03</flt>
<flt>2.1859598e-04</flt> <flt>-1.1290722e-02</flt> <flt>-6.0330668e-03</flt>
<flt>1.6820814e-02</flt> <flt>-4.5924873e-03</flt> <flt>-5.2638515e-04</flt>
<flt>2.4784011e-03</flt> <flt>1.9857322e-03</flt> <flt>-2.9634867e-04</flt>
<flt>3.2567109e-03</flt> <flt>-1.6266992e-03</flt> <flt>2.2713990e-04</flt>
<flt>2.7214415e-03</flt> <flt>7.0231361e-03</flt> <flt>-5.6045898e-03</flt>
<flt>3.4542102e-01</flt> <flt>4.9367967e-02</flt> <flt>2.9141519e-02</flt>
<flt>4.8912487e-02</flt> <flt>7.9954244e-04</flt> <flt>7.8664701e-04</flt>
<flt>6.7431000e-02</flt> <flt>-3.0589623e-03</flt> <flt>-7.7904666e-04</flt>
<flt>-5.7851387e-02</flt> <flt>3.8525367e-02</flt> <flt>1.3620174e-02</flt>
<flt>5.1767712e-03</flt> <flt>-2.1408280e-03</flt> <flt>3.3655827e-03</flt>
<flt>1.2047626e-04</flt> <flt>-3.0077543e-04</flt> <flt>2.9480579e-03</flt>
<flt>-1.7404177e-04</flt> <flt>-1.7403231e-02</flt> <flt>-1.3698894e-03</flt>
<flt>7.3123700e-03</flt> <flt>-4.4474980e-04</flt> <flt>2.1091018e-04</flt>
<flt>2.9458736e-03</flt> <flt>7.6751850e-04</flt> <flt>-1.7222808e-04</flt>
<flt>3.0734871e-03</flt> <flt>-5.4938072e-03</flt> <flt>4.2509327e-03</flt>
<flt>6.3677649e-02</flt> <flt>-1.5312736e-03</flt> <flt>2.8544538e-04</flt>
<flt>5.2475520e-02</flt> <flt>-1.2000816e-03</flt> <flt>7.0471056e-05</flt>
<flt>-6.4126402e-03</flt> <flt>-5.1882186e-03</flt> <flt>3.5386993e-03</flt>
<flt>-9.6028672e-07</flt> <flt>-1.2522035e-03</flt> <flt>2.9537909e-03</flt>
<flt>-1.1597442e-05</flt> <flt>7.2886657e-03</flt> <flt>7.2732975e-03</flt>
<flt>3.1990373e-03</flt> <flt>7.5420329e-05</flt> <flt>-8.3206463e-06</flt>
<flt>2.7679153e-03</flt> <flt>1.7691862e-05</flt> <flt>-7.2494550e-05</flt>
<flt>6.3309007e-02</flt> <flt>-1.4857680e-03</flt> <flt>1.6605031e-04</flt>
<flt>-7.7893802e-03</flt> <flt>-3.5706002e-03</flt> <flt>3.3622507e-03</flt>
<flt>2.1692921e-06</flt> <flt>3.6379943e-05</flt> <flt>1.4766492e-03</flt>
<flt>3.3040448e-03</flt> <flt>-5.6119531e-05</flt> <flt>4.9464756e-05</flt>
<flt>1.0660006e+00</flt> <flt>3.5378334e-01</flt> <flt>9.6246046e-01</flt>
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
<ind>1</ind>
<ind>35</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>4901</from> <to>204</to>
   <obs>0.0000000000000000</obs> <adj>399.9997382699236823</adj> <stdev>1.4074606566490608</stdev>
   <qrr>7.019</qrr> <f>53.085</f> <std-residual>0.988</std-residual>
   <err-obs>-3.356</err-obs> <err-adj>-0.739</err-adj>
   </direction>
<direction> <from>4901</from> <to>201</to>
   <obs>397.5251599999999712</obs> <adj>397.5262603169301769</adj> <stdev>1.3624035220654895</stdev>
   <qrr>98.144</qrr> <f>86.376</f> <std-residual>1.111</std-residual>
   <err-obs>11.211</err-obs> <err-adj>0.208</err-adj>
   </direction>
<direction> <from>4901</from> <to>202</to>
   <obs>394.6712699999999927</obs> <adj>394.6707820687586263</adj> <stdev>1.3637440342033023</stdev>
   <qrr>7.140</qrr> <f>54.542</f> <std-residual>1.826</std-residual>
   <err-obs>-6.150</err-obs> <err-adj>-1.271</err-adj>
   </direction>
<direction> <from>4901</from> <to>203</to>
   <obs>393.7066800000000057</obs> <adj>393.7070536023587124</adj> <stdev>1.3729104853848093</stdev>
   <qrr>7.115</qrr> <f>54.236</f> <std-residual>1.401</std-residual>
   <err-obs>4.726</err-obs> <err-adj>0.990</err-adj>
   </direction>
<direction> <from>4901</from> <to>31</to>
   <obs>15.1409799999999990</obs> <adj>15.1411969259005001</adj> <stdev>2.8009200910649485</stdev>
   <qrr>1.155</qrr> <f>6.636</f> <std-residual>2.019</std-residual>
   <err-obs>16.906</err-obs> <err-adj>14.736</err-adj>
   </direction>
<direction> <from>4901</from> <to>32</to>
   <obs>10.5240200000000002</obs> <adj>10.5241782994109396</adj> <stdev>2.7321603581778509</stdev>
   <qrr>1.535</qrr> <f>8.928</f> <std-residual>1.278</std-residual>
   <err-obs>9.280</err-obs> <err-adj>7.697</err-adj>
   </direction>
<direction> <from>4901</from> <to>33</to>
   <obs>396.4585499999999456</obs> <adj>396.4584587846023283</adj> <stdev>2.6608859128937148</stdev>
   <qrr>1.920</qrr> <f>11.304</f> <std-residual>0.658</std-residual>
   <err-obs>-4.276</err-obs> <err-adj>-3.364</err-adj>
   </direction>
<direction> <from>4901</from> <to>34</to>
   <obs>387.4547800000000279</obs> <adj>387.4546414282685305</adj> <stdev>2.6970133472439191</stdev>
   <qrr>1.726</qrr> <f>10.100</f> <std-residual>1.055</std-residual>
   <err-obs>-7.225</err-obs> <err-adj>-5.839</err-adj>
   </direction>
<direction> <from>4901</from> <to>35</to>
   <obs>381.7678199999999720</obs> <adj>381.7676487934983811</adj> <stdev>2.7699509878726376</stdev>
   <qrr>1.327</qrr> <f>7.668</f> <std-residual>1.486</std-residual>
   <err-obs>-11.608</err-obs> <err-adj>-9.896</err-adj>
   </direction>
<direction> <from>4901</from> <to>41</to>
   <obs>186.1922700000000077</obs> <adj>186.1922861433550622</adj> <stdev>2.5042444087958593</stdev>
   <qrr>2.729</qrr> <f>16.525</f> <std-residual>0.098</std-residual>
   <err-obs>0.532</err-obs> <err-adj>0.371</err-adj>
   </direction>
<direction> <from>4901</from> <to>42</to>
   <obs>189.1604499999999973</obs> <adj>189.1606051865634299</adj> <stdev>2.1820366411048631</stdev>
   <qrr>4.239</qrr> <f>27.265</f> <std-residual>0.754</std-residual>
   <err-obs>3.295</err-obs> <err-adj>1.743</err-adj>
   </direction>
<direction> <from>4901</from> <to>43</to>
   <obs>196.6266500000000121</obs> <adj>196.6261529836491775</adj> <stdev>1.8787692975019668</stdev>
   <qrr>5.470</qrr> <f>37.374</f> <std-residual>2.125</std-residual>
   <err-obs>-8.177</err-obs> <err-adj>-3.207</err-adj>
   </direction>
<direction> <from>4901</from> <to>44</to>
   <obs>202.5104300000000137</obs> <adj>202.5102918521890842</adj> <stdev>2.0820373517443365</stdev>
   <qrr>4.665</qrr> <f>30.599</f> <std-residual>0.640</std-residual>
   <err-obs>-2.665</err-obs> <err-adj>-1.284</err-adj>
   </direction>
<direction> <from>4901</from> <to>45</to>
   <obs>205.2137800000000141</obs> <adj>205.2138546916853272</adj> <stdev>2.3748825025043012</stdev>
   <qrr>3.360</qrr> <f>20.837</f> <std-residual>0.407</std-residual>
   <err-obs>2.001</err-obs> <err-adj>1.254</err-adj>
   </direction>
<direction> <from>4901</from> <to>211</to>
   <obs>192.6732700000000023</obs> <adj>192.6699453541907587</adj> <stdev>1.3258346723381795</stdev>
   <qrr>2498.242</qrr> <f>97.348</f> <std-residual>0.665</std-residual>
   <err-obs>-33.270</err-obs> <err-adj>-0.023</err-adj>
   </direction>
<direction> <from>4901</from> <to>212</to>
   <obs>194.2509499999999889</obs> <adj>194.2513931962786273</adj> <stdev>1.3099387413932471</stdev>
   <qrr>7.284</qrr> <f>56.335</f> <std-residual>1.642</std-residual>
   <err-obs>5.476</err-obs> <err-adj>1.044</err-adj>
   </direction>
<direction> <from>4901</from> <to>213</to>
   <obs>198.7021200000000363</obs> <adj>198.7022723440196330</adj> <stdev>1.2980904999412748</stdev>
   <qrr>7.315</qrr> <f>56.730</f> <std-residual>0.563</std-residual>
   <err-obs>1.874</err-obs> <err-adj>0.351</err-adj>
   </direction>
<direction> <from>4901</from> <to>214</to>
   <obs>199.8451799999999992</obs> <adj>199.8452883697392224</adj> <stdev>1.3063508083651341</stdev>
   <qrr>7.293</qrr> <f>56.455</f> <std-residual>0.401</std-residual>
   <err-obs>1.337</err-obs> <err-adj>0.254</err-adj>
   </direction>
<slope-distance> <from>4901</from> <to>204</to>
   <obs>45.6634999999999991</obs> <adj>45.6633216122961656</adj> <stdev>0.2521337220867855</stdev>
   <qrr>0.936</qrr> <f>74.787</f> <std-residual>0.184</std-residual>
   <err-obs>-0.190</err-obs> <err-adj>-0.012</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>201</to>
   <obs>48.6834100000000021</obs> <adj>48.6829718849139539</adj> <stdev>0.2519997672929800</stdev>
   <qrr>0.936</qrr> <f>74.800</f> <std-residual>0.453</std-residual>
   <err-obs>-0.468</err-obs> <err-adj>-0.030</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>202</to>
   <obs>48.6686600000000027</obs> <adj>48.6683791888626160</adj> <stdev>0.2519933034306790</stdev>
   <qrr>0.936</qrr> <f>74.801</f> <std-residual>0.290</std-residual>
   <err-obs>-0.300</err-obs> <err-adj>-0.019</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>203</to>
   <obs>48.1193400000000011</obs> <adj>48.1189256663545990</adj> <stdev>0.2520945312789345</stdev>
   <qrr>0.936</qrr> <f>74.791</f> <std-residual>0.428</std-residual>
   <err-obs>-0.442</err-obs> <err-adj>-0.028</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>31</to>
   <obs>10.2391100000000002</obs> <adj>10.2397787460559577</adj> <stdev>0.5574410043776361</stdev>
   <qrr>0.689</qrr> <f>44.256</f> <std-residual>0.806</std-residual>
   <err-obs>0.970</err-obs> <err-adj>0.301</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>32</to>
   <obs>10.3373899999999992</obs> <adj>10.3368491444477204</adj> <stdev>0.5374493274457428</stdev>
   <qrr>0.711</qrr> <f>46.255</f> <std-residual>0.641</std-residual>
   <err-obs>-0.761</err-obs> <err-adj>-0.220</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>33</to>
   <obs>10.2962600000000002</obs> <adj>10.2961466442760514</adj> <stdev>0.5365781198364331</stdev>
   <qrr>0.712</qrr> <f>46.342</f> <std-residual>0.134</std-residual>
   <err-obs>-0.159</err-obs> <err-adj>-0.046</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>34</to>
   <obs>10.2616899999999998</obs> <adj>10.2609863119895941</adj> <stdev>0.5437845503983255</stdev>
   <qrr>0.704</qrr> <f>45.622</f> <std-residual>0.838</std-residual>
   <err-obs>-0.999</err-obs> <err-adj>-0.295</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>35</to>
   <obs>10.0924899999999997</obs> <adj>10.0932855500671863</adj> <stdev>0.5868689666311111</stdev>
   <qrr>0.656</qrr> <f>41.313</f> <std-residual>0.983</std-residual>
   <err-obs>1.213</err-obs> <err-adj>0.418</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>41</to>
   <obs>15.2053399999999996</obs> <adj>15.2054756239091393</adj> <stdev>0.5429539143474763</stdev>
   <qrr>0.705</qrr> <f>45.705</f> <std-residual>0.162</std-residual>
   <err-obs>0.192</err-obs> <err-adj>0.057</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>42</to>
   <obs>15.2026900000000005</obs> <adj>15.2025305222932712</adj> <stdev>0.5219893642516599</stdev>
   <qrr>0.728</qrr> <f>47.801</f> <std-residual>0.187</std-residual>
   <err-obs>-0.219</err-obs> <err-adj>-0.060</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>43</to>
   <obs>15.2140900000000006</obs> <adj>15.2133118656215611</adj> <stdev>0.5267427915381899</stdev>
   <qrr>0.723</qrr> <f>47.326</f> <std-residual>0.915</std-residual>
   <err-obs>-1.077</err-obs> <err-adj>-0.299</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>44</to>
   <obs>15.2102699999999995</obs> <adj>15.2099171625902070</adj> <stdev>0.5329478807704372</stdev>
   <qrr>0.716</qrr> <f>46.705</f> <std-residual>0.417</std-residual>
   <err-obs>-0.493</err-obs> <err-adj>-0.140</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>45</to>
   <obs>15.1408400000000007</obs> <adj>15.1414301506316065</adj> <stdev>0.5663667779168209</stdev>
   <qrr>0.679</qrr> <f>43.363</f> <std-residual>0.716</std-residual>
   <err-obs>0.869</err-obs> <err-adj>0.279</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>211</to>
   <obs>41.2638699999999972</obs> <adj>41.2636329996508024</adj> <stdev>0.2518042407537078</stdev>
   <qrr>0.937</qrr> <f>74.820</f> <std-residual>0.245</std-residual>
   <err-obs>-0.253</err-obs> <err-adj>-0.016</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>212</to>
   <obs>41.2206699999999984</obs> <adj>41.2206680459302603</adj> <stdev>0.2519622863555934</stdev>
   <qrr>0.937</qrr> <f>74.804</f> <std-residual>0.002</std-residual>
   <err-obs>-0.002</err-obs> <err-adj>-0.000</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>213</to>
   <obs>41.2888900000000021</obs> <adj>41.2887957648762622</adj> <stdev>0.2521128670464174</stdev>
   <qrr>0.936</qrr> <f>74.789</f> <std-residual>0.097</std-residual>
   <err-obs>-0.101</err-obs> <err-adj>-0.006</err-adj>
   </slope-distance>
<slope-distance> <from>4901</from> <to>214</to>
   <obs>41.1228199999999973</obs> <adj>41.1229012954788473</adj> <stdev>0.2520500079243041</stdev>
   <qrr>0.936</qrr> <f>74.795</f> <std-residual>0.084</std-residual>
   <err-obs>0.087</err-obs> <err-adj>0.006</err-adj>
   </slope-distance>
<zenith-angle> <from>4901</from> <to>204</to>
   <obs>100.3089999999999975</obs><adj>100.3086536078951809</adj> <stdev>0.7890511148815751</stdev>
   <qrr>8.377</qrr> <f>73.698</f> <std-residual>1.197</std-residual>
   <err-obs>-3.721</err-obs> <err-adj>-0.257</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>201</to>
   <obs>95.9594500000000039</obs><adj>95.9600210339435478</adj> <stdev>0.7632053034529024</stdev>
   <qrr>8.418</qrr> <f>74.560</f> <std-residual>1.968</std-residual>
   <err-obs>6.105</err-obs> <err-adj>0.395</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>202</to>
   <obs>96.6093099999999794</obs><adj>96.6092479443586143</adj> <stdev>0.7559756416903349</stdev>
   <qrr>8.429</qrr> <f>74.801</f> <std-residual>0.214</std-residual>
   <err-obs>-0.663</err-obs> <err-adj>-0.042</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>203</to>
   <obs>100.6440900000000056</obs><adj>100.6433784228880484</adj> <stdev>0.7496877354522731</stdev>
   <qrr>8.438</qrr> <f>75.010</f> <std-residual>2.450</std-residual>
   <err-obs>-7.590</err-obs> <err-adj>-0.474</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>31</to>
   <obs>98.8254999999999910</obs><adj>98.8259119869629927</adj> <stdev>2.6108869295364592</stdev>
   <qrr>2.183</qrr> <f>12.970</f> <std-residual>2.788</std-residual>
   <err-obs>16.983</err-obs> <err-adj>12.863</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>32</to>
   <obs>84.8469000000000051</obs><adj>84.8472229937976010</adj> <stdev>2.7104523913211782</stdev>
   <qrr>1.653</qrr> <f>9.652</f> <std-residual>2.512</std-residual>
   <err-obs>17.581</err-obs> <err-adj>14.351</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>33</to>
   <obs>79.7395999999999958</obs><adj>79.7396000938040004</adj> <stdev>2.8022207474865324</stdev>
   <qrr>1.148</qrr> <f>6.593</f> <std-residual>0.001</std-residual>
   <err-obs>0.007</err-obs> <err-adj>0.006</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>34</to>
   <obs>82.7385699999999957</obs><adj>82.7388557815517771</adj> <stdev>2.7535911998833940</stdev>
   <qrr>1.418</qrr> <f>8.214</f> <std-residual>2.400</std-residual>
   <err-obs>18.142</err-obs> <err-adj>15.284</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>35</to>
   <obs>103.6835099999999983</obs><adj>103.6837078443400344</adj> <stdev>2.6279720400100581</stdev>
   <qrr>2.094</qrr> <f>12.401</f> <std-residual>1.367</std-residual>
   <err-obs>8.504</err-obs> <err-adj>6.526</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>41</to>
   <obs>103.2490800000000206</obs><adj>103.2488738815208364</adj> <stdev>1.8442657373823643</stdev>
   <qrr>5.599</qrr> <f>38.524</f> <std-residual>0.871</std-residual>
   <err-obs>-3.313</err-obs> <err-adj>-1.252</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>42</to>
   <obs>90.9773200000000060</obs><adj>90.9771740085112413</adj> <stdev>2.3115803002516939</stdev>
   <qrr>3.657</qrr> <f>22.947</f> <std-residual>0.763</std-residual>
   <err-obs>-3.593</err-obs> <err-adj>-2.133</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>43</to>
   <obs>88.7706100000000049</obs><adj>88.7703153324302434</adj> <stdev>2.5665415071442794</stdev>
   <qrr>2.413</qrr> <f>14.449</f> <std-residual>1.897</std-residual>
   <err-obs>-10.991</err-obs> <err-adj>-8.044</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>44</to>
   <obs>90.7320299999999804</obs><adj>90.7318264691982392</adj> <stdev>2.3784024796101702</stdev>
   <qrr>3.343</qrr> <f>20.720</f> <std-residual>1.113</std-residual>
   <err-obs>-5.479</err-obs> <err-adj>-3.444</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>45</to>
   <obs>104.3785299999999836</obs><adj>104.3779365847713478</adj> <stdev>1.9106480431197645</stdev>
   <qrr>5.349</qrr> <f>36.312</f> <std-residual>2.566</std-residual>
   <err-obs>-9.984</err-obs> <err-adj>-4.050</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>211</to>
   <obs>102.0380499999999842</obs><adj>102.0377213611604788</adj> <stdev>0.8785323773669756</stdev>
   <qrr>8.228</qrr> <f>70.716</f> <std-residual>1.146</std-residual>
   <err-obs>-3.595</err-obs> <err-adj>-0.308</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>212</to>
   <obs>97.3761699999999877</obs><adj>97.3759063577743262</adj> <stdev>0.8905678830848888</stdev>
   <qrr>8.207</qrr> <f>70.314</f> <std-residual>0.920</std-residual>
   <err-obs>-2.891</err-obs> <err-adj>-0.255</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>213</to>
   <obs>97.5867299999999886</obs><adj>97.5873503420706641</adj> <stdev>0.8867400205584082</stdev>
   <qrr>8.214</qrr> <f>70.442</f> <std-residual>2.165</std-residual>
   <err-obs>6.797</err-obs> <err-adj>0.594</err-adj>
   </zenith-angle>
<zenith-angle> <from>4901</from> <to>214</to>
   <obs>102.3334399999999818</obs><adj>102.3329365861720106</adj> <stdev>0.8837991289830831</stdev>
   <qrr>8.219</qrr> <f>70.540</f> <std-residual>1.756</std-residual>
   <err-obs>-5.513</err-obs> <err-adj>-0.478</err-adj>
   </zenith-angle>
<direction> <from>4902</from> <to>204</to>
   <obs>0.0000000000000000</obs> <adj>399.9993791726186032</adj> <stdev>1.2281419581800856</stdev>
   <qrr>7.492</qrr> <f>59.062</f> <std-residual>2.268</std-residual>
   <err-obs>-7.458</err-obs> <err-adj>-1.250</err-adj>
   </direction>
<direction> <from>4902</from> <to>201</to>
   <obs>397.8439799999999877</obs> <adj>397.8440567036610105</adj> <stdev>1.1991243125397988</stdev>
   <qrr>7.562</qrr> <f>60.029</f> <std-residual>0.279</std-residual>
   <err-obs>0.913</err-obs> <err-adj>0.146</err-adj>
   </direction>
<direction> <from>4902</from> <to>202</to>
   <obs>395.3304099999999721</obs> <adj>395.3305096619129131</adj> <stdev>1.2009196461200877</stdev>
   <qrr>7.558</qrr> <f>59.969</f> <std-residual>0.363</std-residual>
   <err-obs>1.187</err-obs> <err-adj>0.190</err-adj>
   </direction>
<direction> <from>4902</from> <to>203</to>
   <obs>394.4845199999999181</obs> <adj>394.4852996059578913</adj> <stdev>1.2073671897142559</stdev>
   <qrr>7.542</qrr> <f>59.754</f> <std-residual>2.839</std-residual>
   <err-obs>9.303</err-obs> <err-adj>1.507</err-adj>
   </direction>
<direction> <from>4902</from> <to>31</to>
   <obs>8.3393400000000000</obs> <adj>8.3389856315034194</adj> <stdev>2.4355384482903775</stdev>
   <qrr>3.068</qrr> <f>18.815</f> <std-residual>2.023</std-residual>
   <err-obs>-10.395</err-obs> <err-adj>-6.851</err-adj>
   </direction>
<direction> <from>4902</from> <to>32</to>
   <obs>5.4632499999999995</obs> <adj>5.4629805486251604</adj> <stdev>2.1867089329953577</stdev>
   <qrr>4.218</qrr> <f>27.110</f> <std-residual>1.312</std-residual>
   <err-obs>-5.749</err-obs> <err-adj>-3.054</err-adj>
   </direction>
<direction> <from>4902</from> <to>33</to>
   <obs>396.9762900000000059</obs> <adj>396.9764428735551860</adj> <stdev>1.8993610100641178</stdev>
   <qrr>5.392</qrr> <f>36.688</f> <std-residual>0.658</std-residual>
   <err-obs>2.551</err-obs> <err-adj>1.023</err-adj>
   </direction>
<direction> <from>4902</from> <to>34</to>
   <obs>391.5784300000000258</obs> <adj>391.5786664869692117</adj> <stdev>2.0470267872455543</stdev>
   <qrr>4.810</qrr> <f>31.766</f> <std-residual>1.078</std-residual>
   <err-obs>4.425</err-obs> <err-adj>2.060</err-adj>
   </direction>
<direction> <from>4902</from> <to>35</to>
   <obs>388.0968599999999924</obs> <adj>388.0971404442351513</adj> <stdev>2.3239802734685195</stdev>
   <qrr>3.599</qrr> <f>22.534</f> <std-residual>1.478</std-residual>
   <err-obs>7.013</err-obs> <err-adj>4.208</err-adj>
   </direction>
<direction> <from>4902</from> <to>41</to>
   <obs>178.6574999999999989</obs> <adj>178.6574898289458417</adj> <stdev>2.8464319848549717</stdev>
   <qrr>0.898</qrr> <f>5.119</f> <std-residual>0.107</std-residual>
   <err-obs>-1.020</err-obs> <err-adj>-0.918</err-adj>
   </direction>
<direction> <from>4902</from> <to>42</to>
   <obs>183.7214199999999664</obs> <adj>183.7213337409596647</adj> <stdev>2.7677201213123932</stdev>
   <qrr>1.340</qrr> <f>7.743</f> <std-residual>0.745</std-residual>
   <err-obs>-5.795</err-obs> <err-adj>-4.932</err-adj>
   </direction>
<direction> <from>4902</from> <to>43</to>
   <obs>196.9721099999999581</obs> <adj>196.9723876725597620</adj> <stdev>2.7005779431578159</stdev>
   <qrr>1.707</qrr> <f>9.981</f> <std-residual>2.125</std-residual>
   <err-obs>14.641</err-obs> <err-adj>11.864</err-adj>
   </direction>
<direction> <from>4902</from> <to>44</to>
   <obs>207.4390099999999961</obs> <adj>207.4390862479668556</adj> <stdev>2.7438979014456590</stdev>
   <qrr>1.471</qrr> <f>8.537</f> <std-residual>0.629</std-residual>
   <err-obs>4.665</err-obs> <err-adj>3.903</err-adj>
   </direction>
<direction> <from>4902</from> <to>45</to>
   <obs>212.1571800000000110</obs> <adj>212.1571408114283201</adj> <stdev>2.8138825868187034</stdev>
   <qrr>1.082</qrr> <f>6.204</f> <std-residual>0.377</std-residual>
   <err-obs>-3.259</err-obs> <err-adj>-2.868</err-adj>
   </direction>
<direction> <from>4902</from> <to>211</to>
   <obs>192.3150200000000041</obs> <adj>192.3140417924502970</adj> <stdev>1.4740197963923660</stdev>
   <qrr>6.827</qrr> <f>50.866</f> <std-residual>3.744</std-residual>
   <err-obs>-12.895</err-obs> <err-adj>-3.113</err-adj>
   </direction>
<direction> <from>4902</from> <to>212</to>
   <obs>194.1954399999999623</obs> <adj>194.1959660378849151</adj> <stdev>1.4477063024413817</stdev>
   <qrr>97.904</qrr> <f>85.523</f> <std-residual>0.532</std-residual>
   <err-obs>5.373</err-obs> <err-adj>0.113</err-adj>
   </direction>
<direction> <from>4902</from> <to>213</to>
   <obs>199.4965399999999818</obs> <adj>199.4968442632339816</adj> <stdev>1.4324769647938425</stdev>
   <qrr>6.948</qrr> <f>52.251</f> <std-residual>1.154</std-residual>
   <err-obs>3.941</err-obs> <err-adj>0.899</err-adj>
   </direction>
<direction> <from>4902</from> <to>214</to>
   <obs>200.8604799999999955</obs> <adj>200.8605071700069402</adj> <stdev>1.4484353589827452</stdev>
   <qrr>6.902</qrr> <f>51.719</f> <std-residual>0.103</std-residual>
   <err-obs>0.354</err-obs> <err-adj>0.083</err-adj>
   </direction>
<slope-distance> <from>4902</from> <to>204</to>
   <obs>52.2670400000000015</obs> <adj>52.2666978078391224</adj> <stdev>0.2514800728027624</stdev>
   <qrr>0.937</qrr> <f>74.852</f> <std-residual>0.354</std-residual>
   <err-obs>-0.365</err-obs> <err-adj>-0.023</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>201</to>
   <obs>55.2854299999999981</obs> <adj>55.2849874932136203</adj> <stdev>0.2513322288925894</stdev>
   <qrr>0.937</qrr> <f>74.867</f> <std-residual>0.457</std-residual>
   <err-obs>-0.472</err-obs> <err-adj>-0.030</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>202</to>
   <obs>55.2709100000000007</obs> <adj>55.2708814106947628</adj> <stdev>0.2513217614680680</stdev>
   <qrr>0.937</qrr> <f>74.868</f> <std-residual>0.030</std-residual>
   <err-obs>-0.031</err-obs> <err-adj>-0.002</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>203</to>
   <obs>54.7236100000000008</obs> <adj>54.7230477220592704</adj> <stdev>0.2514273762684171</stdev>
   <qrr>0.937</qrr> <f>74.857</f> <std-residual>0.581</std-residual>
   <err-obs>-0.600</err-obs> <err-adj>-0.038</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>31</to>
   <obs>16.6822100000000013</obs> <adj>16.6831286764699875</adj> <stdev>0.5870815334439107</stdev>
   <qrr>0.655</qrr> <f>41.292</f> <std-residual>1.135</std-residual>
   <err-obs>1.402</err-obs> <err-adj>0.483</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>32</to>
   <obs>16.7493599999999994</obs> <adj>16.7489008635816177</adj> <stdev>0.5705227977867113</stdev>
   <qrr>0.675</qrr> <f>42.948</f> <std-residual>0.559</std-residual>
   <err-obs>-0.681</err-obs> <err-adj>-0.222</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>33</to>
   <obs>16.7138600000000004</obs> <adj>16.7139821708814011</adj> <stdev>0.5693198980988624</stdev>
   <qrr>0.676</qrr> <f>43.068</f> <std-residual>0.149</std-residual>
   <err-obs>0.181</err-obs> <err-adj>0.059</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>34</to>
   <obs>16.6927100000000017</obs> <adj>16.6919684192019666</adj> <stdev>0.5756849160909516</stdev>
   <qrr>0.669</qrr> <f>42.432</f> <std-residual>0.907</std-residual>
   <err-obs>-1.109</err-obs> <err-adj>-0.368</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>35</to>
   <obs>16.5857300000000016</obs> <adj>16.5864061849881921</adj> <stdev>0.6116375424882978</stdev>
   <qrr>0.626</qrr> <f>38.836</f> <std-residual>0.855</std-residual>
   <err-obs>1.080</err-obs> <err-adj>0.404</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>41</to>
   <obs>8.7621699999999993</obs> <adj>8.7624369341558239</adj> <stdev>0.5057601904440917</stdev>
   <qrr>0.744</qrr> <f>49.424</f> <std-residual>0.309</std-residual>
   <err-obs>0.359</err-obs> <err-adj>0.092</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>42</to>
   <obs>8.8002500000000001</obs> <adj>8.8003015364597807</adj> <stdev>0.4784144443100702</stdev>
   <qrr>0.771</qrr> <f>52.159</f> <std-residual>0.059</std-residual>
   <err-obs>0.067</err-obs> <err-adj>0.015</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>43</to>
   <obs>8.7983700000000002</obs> <adj>8.7972316440148628</adj> <stdev>0.4845832754917008</stdev>
   <qrr>0.765</qrr> <f>51.542</f> <std-residual>1.301</std-residual>
   <err-obs>-1.488</err-obs> <err-adj>-0.349</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>44</to>
   <obs>8.7818500000000004</obs> <adj>8.7815602623413938</adj> <stdev>0.4921856187072754</stdev>
   <qrr>0.758</qrr> <f>50.781</f> <std-residual>0.333</std-residual>
   <err-obs>-0.382</err-obs> <err-adj>-0.093</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>45</to>
   <obs>8.6547199999999993</obs> <adj>8.6550566917109855</adj> <stdev>0.5352630179759162</stdev>
   <qrr>0.713</qrr> <f>46.474</f> <std-residual>0.399</std-residual>
   <err-obs>0.472</err-obs> <err-adj>0.135</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>211</to>
   <obs>34.6701600000000028</obs> <adj>34.6702874235185163</adj> <stdev>0.2507971465194122</stdev>
   <qrr>0.937</qrr> <f>74.920</f> <std-residual>0.132</std-residual>
   <err-obs>0.136</err-obs> <err-adj>0.009</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>212</to>
   <obs>34.6243399999999966</obs> <adj>34.6244525398468141</adj> <stdev>0.2510508072871283</stdev>
   <qrr>0.937</qrr> <f>74.895</f> <std-residual>0.116</std-residual>
   <err-obs>0.120</err-obs> <err-adj>0.008</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>213</to>
   <obs>34.6893900000000031</obs> <adj>34.6892985705701662</adj> <stdev>0.2512641993527854</stdev>
   <qrr>0.937</qrr> <f>74.874</f> <std-residual>0.094</std-residual>
   <err-obs>-0.098</err-obs> <err-adj>-0.006</err-adj>
   </slope-distance>
<slope-distance> <from>4902</from> <to>214</to>
   <obs>34.5244900000000001</obs> <adj>34.5241900786120794</adj> <stdev>0.2511449451807836</stdev>
   <qrr>0.937</qrr> <f>74.886</f> <std-residual>0.310</std-residual>
   <err-obs>-0.320</err-obs> <err-adj>-0.020</err-adj>
   </slope-distance>
<zenith-angle> <from>4902</from> <to>204</to>
   <obs>100.2087899999999792</obs><adj>100.2074031188236205</adj> <stdev>0.7003115911628415</stdev>
   <qrr>99.510</qrr> <f>92.997</f> <std-residual>1.390</std-residual>
   <err-obs>-13.937</err-obs> <err-adj>-0.068</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>201</to>
   <obs>96.3838499999999812</obs><adj>96.3840543869542614</adj> <stdev>0.6791771215900877</stdev>
   <qrr>8.539</qrr> <f>77.361</f> <std-residual>0.699</std-residual>
   <err-obs>2.154</err-obs> <err-adj>0.110</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>202</to>
   <obs>96.9559799999999825</obs><adj>96.9556781225407889</adj> <stdev>0.6741127353389191</stdev>
   <qrr>8.546</qrr> <f>77.530</f> <std-residual>1.033</std-residual>
   <err-obs>-3.179</err-obs> <err-adj>-0.161</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>203</to>
   <obs>100.5078100000000063</obs><adj>100.5062694403274719</adj> <stdev>0.6693523580919547</stdev>
   <qrr>99.552</qrr> <f>93.306</f> <std-residual>1.544</std-residual>
   <err-obs>-15.475</err-obs> <err-adj>-0.069</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>31</to>
   <obs>99.0850099999999969</obs><adj>99.0843394143868608</adj> <stdev>1.7902165513566302</stdev>
   <qrr>5.795</qrr> <f>40.326</f> <std-residual>2.786</std-residual>
   <err-obs>-10.414</err-obs> <err-adj>-3.709</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>32</to>
   <obs>90.5073799999999835</obs><adj>90.5068610384446259</adj> <stdev>2.1687384590404974</stdev>
   <qrr>4.297</qrr> <f>27.709</f> <std-residual>2.504</std-residual>
   <err-obs>-10.871</err-obs> <err-adj>-5.681</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>33</to>
   <obs>87.4530599999999794</obs><adj>87.4530595743420491</adj> <stdev>2.4442037194537085</stdev>
   <qrr>3.026</qrr> <f>18.527</f> <std-residual>0.002</std-residual>
   <err-obs>-0.013</err-obs> <err-adj>-0.008</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>34</to>
   <obs>89.2734999999999985</obs><adj>89.2730381731424245</adj> <stdev>2.2966509473723158</stdev>
   <qrr>3.725</qrr> <f>23.445</f> <std-residual>2.393</std-residual>
   <err-obs>-11.157</err-obs> <err-adj>-6.539</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>35</to>
   <obs>102.0448899999999952</obs><adj>102.0445636641367457</adj> <stdev>1.8303694537936237</stdev>
   <qrr>5.650</qrr> <f>38.988</f> <std-residual>1.373</std-residual>
   <err-obs>-5.199</err-obs> <err-adj>-1.935</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>41</to>
   <obs>105.2698900000000037</obs><adj>105.2700086704803653</adj> <stdev>2.6714968003735660</stdev>
   <qrr>1.863</qrr> <f>10.950</f> <std-residual>0.869</std-residual>
   <err-obs>5.733</err-obs> <err-adj>4.546</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>42</to>
   <obs>83.9250899999999973</obs><adj>83.9251762790435976</adj> <stdev>2.7847750195537024</stdev>
   <qrr>1.245</qrr> <f>7.174</f> <std-residual>0.773</std-residual>
   <err-obs>6.237</err-obs> <err-adj>5.374</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>43</to>
   <obs>79.9824700000000064</obs><adj>79.9826400141057547</adj> <stdev>2.8624767345887552</stdev>
   <qrr>0.806</qrr> <f>4.584</f> <std-residual>1.893</std-residual>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>44</to>
   <obs>83.4473799999999812</obs><adj>83.4474987005699376</adj> <stdev>2.8058175895523134</stdev>
   <qrr>1.127</qrr> <f>6.473</f> <std-residual>1.118</std-residual>
   <err-obs>9.476</err-obs> <err-adj>8.289</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>45</to>
   <obs>107.2925199999999819</obs><adj>107.2928596594521622</adj> <stdev>2.6918431035860668</stdev>
   <qrr>1.754</qrr> <f>10.272</f> <std-residual>2.565</std-residual>
   <err-obs>17.429</err-obs> <err-adj>14.032</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>211</to>
   <obs>102.3309600000000046</obs><adj>102.3314967063214596</adj> <stdev>1.0662596945140224</stdev>
   <qrr>7.863</qrr> <f>64.458</f> <std-residual>1.914</std-residual>
   <err-obs>6.143</err-obs> <err-adj>0.776</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>212</to>
   <obs>96.7814400000000035</obs><adj>96.7815356403773279</adj> <stdev>1.0836583587685193</stdev>
   <qrr>7.826</qrr> <f>63.878</f> <std-residual>0.342</std-residual>
   <err-obs>1.100</err-obs> <err-adj>0.144</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>213</to>
   <obs>97.0336599999999976</obs><adj>97.0341688131106395</adj> <stdev>1.0778710738874828</stdev>
   <qrr>7.838</qrr> <f>64.071</f> <std-residual>1.817</std-residual>
   <err-obs>5.842</err-obs> <err-adj>0.754</err-adj>
   </zenith-angle>
<zenith-angle> <from>4902</from> <to>214</to>
   <obs>102.6858200000000068</obs><adj>102.6847634965843810</adj> <stdev>1.0746540765245929</stdev>
   <qrr>98.845</qrr> <f>89.253</f> <std-residual>1.063</std-residual>
   <err-obs>-10.688</err-obs> <err-adj>-0.123</err-adj>
   </zenith-angle>

</observations>

</gama-local-adjustment>
