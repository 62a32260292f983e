<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Monika Talapkova,
Measurement of geometric position of the rail,
https://dspace.cvut.cz/handle/10467/95897
</description>

<network-general-parameters
   gama-local-version="2.15.1"
   gama-local-algorithm="envelope"
   gama-local-compiler="GNU C/C++ 11.2"
   axes-xy="sw"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>39</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>39</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>17</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>157</distances>
   <directions>158</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>315</equations>
   <unknowns>103</unknowns>
   <degrees-of-freedom>212</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>2.4736429e+02</sum-of-squares>
   <disconnected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>1.0801910e+00</aposteriori>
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
   <point> <id>50</id> <x>978048.608000</x> <y>785208.148000</y> </point>
   <point> <id>60</id> <x>978062.730000</x> <y>785270.962000</y> </point>
   <point> <id>70</id> <x>978076.014000</x> <y>785303.603000</y> </point>
   <point> <id>80</id> <x>978092.946000</x> <y>785338.076000</y> </point>
   <point> <id>88</id> <x>978096.907000</x> <y>785345.111000</y> </point>
   <point> <id>90</id> <x>978111.806000</x> <y>785369.404000</y> </point>
   <point> <id>200</id> <x>977669.251000</x> <y>783980.225000</y> </point>
   <point> <id>300</id> <x>977688.101000</x> <y>784039.705000</y> </point>
   <point> <id>3001</id> <x>977650.089000</x> <y>783921.462000</y> </point>
   <point> <id>3004</id> <x>977707.601000</x> <y>784100.251000</y> </point>
   <point> <id>3011</id> <x>977775.324000</x> <y>784327.302000</y> </point>
   <point> <id>3019</id> <x>977841.183000</x> <y>784549.739000</y> </point>
   <point> <id>3028</id> <x>977900.634000</x> <y>784736.165000</y> </point>
   <point> <id>3031</id> <x>977955.337000</x> <y>784912.721000</y> </point>
   <point> <id>4004</id> <x>978029.925000</x> <y>785148.279000</y> </point>
   <point> <id>4010</id> <x>978134.086000</x> <y>785400.194000</y> </point>
   <point> <id>40065</id> <x>978060.167000</x> <y>785263.483000</y> </point>
</fixed>

<approximate>
   <point> <id>1</id> <X>977974.225503</X> <Y>784971.993075</Y> </point>
   <point> <id>2</id> <X>977992.900449</X> <Y>785031.083453</Y> </point>
   <point> <id>3</id> <X>978011.267307</X> <Y>785089.373630</Y> </point>
   <point> <id>5</id> <X>977724.850912</X> <Y>784152.647773</Y> </point>
   <point> <id>7</id> <X>977743.484731</X> <Y>784211.539256</Y> </point>
   <point> <id>9</id> <X>977759.358464</X> <Y>784266.229531</Y> </point>
   <point> <id>13</id> <X>977789.633557</X> <Y>784382.251664</Y> </point>
   <point> <id>15</id> <X>977806.002698</X> <Y>784438.124517</Y> </point>
   <point> <id>17</id> <X>977824.344848</X> <Y>784496.462112</Y> </point>
   <point> <id>21</id> <X>977856.889636</X> <Y>784599.539835</Y> </point>
   <point> <id>23</id> <X>977873.871766</X> <Y>784653.278121</Y> </point>
   <point> <id>26</id> <X>977886.859275</X> <Y>784694.521294</Y> </point>
   <point> <id>29</id> <X>977919.701491</X> <Y>784796.523607</Y> </point>
   <point> <id>30</id> <X>977937.548368</X> <Y>784855.064425</Y> </point>
   <point> <id>1001</id> <X>978082.286532</X> <Y>785325.369589</Y> </point>
   <point> <id>1002</id> <X>978068.346836</X> <Y>785285.770055</Y> </point>
   <point> <id>1003</id> <X>978054.050515</X> <Y>785235.851332</Y> </point>
   <point> <id>1004</id> <X>978036.177217</X> <Y>785178.978167</Y> </point>
   <point> <id>1005</id> <X>978012.914764</X> <Y>785126.156911</Y> </point>
   <point> <id>1006</id> <X>977995.639041</X> <Y>785064.009234</Y> </point>
   <point> <id>1007</id> <X>977974.937892</X> <Y>785004.035560</Y> </point>
   <point> <id>1008</id> <X>977949.209027</X> <Y>784941.225366</Y> </point>
   <point> <id>1009</id> <X>977930.532869</X> <Y>784881.665309</Y> </point>
   <point> <id>1010</id> <X>977915.643344</X> <Y>784830.779973</Y> </point>
   <point> <id>1012</id> <X>977898.019099</X> <Y>784775.075818</Y> </point>
   <point> <id>1013</id> <X>977881.864979</X> <Y>784723.793620</Y> </point>
   <point> <id>1014</id> <X>977874.452090</X> <Y>784678.270560</Y> </point>
   <point> <id>1015</id> <X>977860.036382</X> <Y>784638.682387</Y> </point>
   <point> <id>1016</id> <X>977846.392374</X> <Y>784577.345602</Y> </point>
   <point> <id>1017</id> <X>977830.606070</X> <Y>784526.738730</Y> </point>
   <point> <id>1018</id> <X>977818.028463</X> <Y>784478.156328</Y> </point>
   <point> <id>1019</id> <X>977796.967000</X> <Y>784411.276963</Y> </point>
   <point> <id>1020</id> <X>977783.095009</X> <Y>784350.858394</Y> </point>
   <point> <id>1021</id> <X>977763.038044</X> <Y>784295.347893</Y> </point>
   <point> <id>1022</id> <X>977748.203236</X> <Y>784236.242048</Y> </point>
   <point> <id>1023</id> <X>977731.285738</X> <Y>784186.086064</Y> </point>
   <point> <id>1024</id> <X>977712.263540</X> <Y>784128.039994</Y> </point>
   <point> <id>1025</id> <X>977694.035681</X> <Y>784072.261869</Y> </point>
   <point> <id>1026</id> <X>977677.472958</X> <Y>784011.223726</Y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>1</id> <X>977974.2255018457071856</X> <Y>784971.9930747491307557</Y> </point>
   <point> <id>2</id> <X>977992.9004489319631830</X> <Y>785031.0834538794588298</Y> </point>
   <point> <id>3</id> <X>978011.2673062911489978</X> <Y>785089.3736300203017890</Y> </point>
   <point> <id>5</id> <X>977724.8509137678192928</X> <Y>784152.6477709058672190</Y> </point>
   <point> <id>7</id> <X>977743.4847328611649573</X> <Y>784211.5392557929735631</Y> </point>
   <point> <id>9</id> <X>977759.3584651267156005</X> <Y>784266.2295303205028176</Y> </point>
   <point> <id>13</id> <X>977789.6335572004318237</X> <Y>784382.2516644096467644</Y> </point>
   <point> <id>15</id> <X>977806.0026980983093381</X> <Y>784438.1245169339235872</Y> </point>
   <point> <id>17</id> <X>977824.3448478674981743</X> <Y>784496.4621117376955226</Y> </point>
   <point> <id>21</id> <X>977856.8896360782673582</X> <Y>784599.5398348154267296</Y> </point>
   <point> <id>23</id> <X>977873.8717661976115778</X> <Y>784653.2781220754841343</Y> </point>
   <point> <id>26</id> <X>977886.8592756665311754</X> <Y>784694.5212949462002143</Y> </point>
   <point> <id>29</id> <X>977919.7014911182923242</X> <Y>784796.5236079127062112</Y> </point>
   <point> <id>30</id> <X>977937.5483675770228729</X> <Y>784855.0644251699559391</Y> </point>
   <point> <id>1001</id> <X>978082.2865316082024947</X> <Y>785325.3695885079214349</Y> </point>
   <point> <id>1002</id> <X>978068.3468357248930261</X> <Y>785285.7700547409476712</Y> </point>
   <point> <id>1003</id> <X>978054.0505153585691005</X> <Y>785235.8513315826421604</Y> </point>
   <point> <id>1004</id> <X>978036.1772173256613314</X> <Y>785178.9781672086101025</Y> </point>
   <point> <id>1005</id> <X>978012.9147638462018222</X> <Y>785126.1569110633572564</Y> </point>
   <point> <id>1006</id> <X>977995.6390383652178571</X> <Y>785064.0092321925330907</Y> </point>
   <point> <id>1007</id> <X>977974.9378899121657014</X> <Y>785004.0355606941739097</Y> </point>
   <point> <id>1008</id> <X>977949.2090252949856222</X> <Y>784941.2253667722688988</Y> </point>
   <point> <id>1009</id> <X>977930.5328687772853300</X> <Y>784881.6653101011179388</Y> </point>
   <point> <id>1010</id> <X>977915.6433440824039280</X> <Y>784830.7799730966798961</Y> </point>
   <point> <id>1012</id> <X>977898.0190989582333714</X> <Y>784775.0758181228302419</Y> </point>
   <point> <id>1013</id> <X>977881.8649787569884211</X> <Y>784723.7936199590330943</Y> </point>
   <point> <id>1014</id> <X>977874.4520897414768115</X> <Y>784678.2705607477109879</Y> </point>
   <point> <id>1015</id> <X>977860.0363818791229278</X> <Y>784638.6823876807466149</Y> </point>
   <point> <id>1016</id> <X>977846.3923743107588962</X> <Y>784577.3456017893040553</Y> </point>
   <point> <id>1017</id> <X>977830.6060692691244185</X> <Y>784526.7387303209397942</Y> </point>
   <point> <id>1018</id> <X>977818.0284633353585377</X> <Y>784478.1563286157324910</Y> </point>
   <point> <id>1019</id> <X>977796.9670003037899733</X> <Y>784411.2769626064691693</Y> </point>
   <point> <id>1020</id> <X>977783.0950096449814737</X> <Y>784350.8583934145281091</Y> </point>
   <point> <id>1021</id> <X>977763.0380438942229375</X> <Y>784295.3478929485427216</Y> </point>
   <point> <id>1022</id> <X>977748.2032365101622418</X> <Y>784236.2420474351383746</Y> </point>
   <point> <id>1023</id> <X>977731.2857407144038007</X> <Y>784186.0860632800031453</Y> </point>
   <point> <id>1024</id> <X>977712.2635404579341412</X> <Y>784128.0399949825368822</Y> </point>
   <point> <id>1025</id> <X>977694.0356806686613709</X> <Y>784072.2618688158690929</Y> </point>
   <point> <id>1026</id> <X>977677.4729575798846781</X> <Y>784011.2237259109970182</Y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>1001</id> <approx>378.366767</approx> <adj>378.366767</adj> </orientation>
   <orientation> <id>1002</id> <approx>119.929427</approx> <adj>119.929427</adj> </orientation>
   <orientation> <id>1003</id> <approx>31.124952</approx> <adj>31.124952</adj> </orientation>
   <orientation> <id>1004</id> <approx>236.279820</approx> <adj>236.279820</adj> </orientation>
   <orientation> <id>1005</id> <approx>176.964767</approx> <adj>176.964767</adj> </orientation>
   <orientation> <id>1006</id> <approx>373.430792</approx> <adj>373.430791</adj> </orientation>
   <orientation> <id>1007</id> <approx>204.979910</approx> <adj>204.979910</adj> </orientation>
   <orientation> <id>1008</id> <approx>269.508875</approx> <adj>269.508875</adj> </orientation>
   <orientation> <id>1009</id> <approx>271.807565</approx> <adj>271.807565</adj> </orientation>
   <orientation> <id>1010</id> <approx>274.569150</approx> <adj>274.569151</adj> </orientation>
   <orientation> <id>1012</id> <approx>268.446124</approx> <adj>268.446125</adj> </orientation>
   <orientation> <id>1013</id> <approx>211.386050</approx> <adj>211.386051</adj> </orientation>
   <orientation> <id>1014</id> <approx>255.339961</approx> <adj>255.339961</adj> </orientation>
   <orientation> <id>1015</id> <approx>275.567903</approx> <adj>275.567903</adj> </orientation>
   <orientation> <id>1016</id> <approx>341.012446</approx> <adj>341.012446</adj> </orientation>
   <orientation> <id>1017</id> <approx>274.836989</approx> <adj>274.836990</adj> </orientation>
   <orientation> <id>1018</id> <approx>96.143979</approx> <adj>96.143979</adj> </orientation>
   <orientation> <id>1019</id> <approx>91.309661</approx> <adj>91.309662</adj> </orientation>
   <orientation> <id>1020</id> <approx>349.674187</approx> <adj>349.674188</adj> </orientation>
   <orientation> <id>1021</id> <approx>37.739325</approx> <adj>37.739327</adj> </orientation>
   <orientation> <id>1022</id> <approx>218.409013</approx> <adj>218.409013</adj> </orientation>
   <orientation> <id>1023</id> <approx>47.112220</approx> <adj>47.112221</adj> </orientation>
   <orientation> <id>1024</id> <approx>316.740897</approx> <adj>316.740898</adj> </orientation>
   <orientation> <id>1025</id> <approx>208.293834</approx> <adj>208.293834</adj> </orientation>
   <orientation> <id>1026</id> <approx>354.117691</approx> <adj>354.117691</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>103</dim> <band>102</band>
<flt>2.7448109e+00</flt> <flt>-3.1560896e-01</flt> <flt>1.6887681e+00</flt>
<flt>-4.5746586e-01</flt> <flt>1.0278746e+00</flt> <flt>-2.3170992e-01</flt>
<flt>-1.9637076e-04</flt> <flt>1.0364553e-03</flt> <flt>-2.8275610e-04</flt>
<flt>1.5489400e-03</flt> <flt>1.9631585e-04</flt> <flt>1.9936411e-03</flt>
<flt>4.5667234e-03</flt> <flt>2.4741635e-03</flt> <flt>7.4088772e-03</flt>
<flt>3.8895238e-03</flt> <flt>5.5499090e-03</flt> <flt>6.8765013e-03</flt>
<flt>-1.6155102e-02</flt> <flt>1.9229601e-02</flt> <flt>-2.7675758e-02</flt>
<flt>2.4589445e-02</flt> <flt>-2.6900586e-02</flt> <flt>4.7574907e-02</flt>
<flt>-9.4083415e-03</flt> <flt>3.7937026e-02</flt> <flt>2.5254578e-01</flt>
<flt>-4.2898510e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.2231123e-02</flt>
<flt>-3.9034645e-03</flt> <flt>7.5719133e-02</flt> <flt>-2.9684505e-02</flt>
<flt>5.3792718e-01</flt> <flt>-6.5932135e-02</flt> <flt>1.2966047e+00</flt>
<flt>-3.3113254e-01</flt> <flt>1.9961023e+00</flt> <flt>-3.5077447e-01</flt>
<flt>9.5433888e-01</flt> <flt>-3.6115695e-01</flt> <flt>3.7778837e-01</flt>
<flt>1.9481079e-01</flt> <flt>2.1015015e-01</flt> <flt>1.1220360e-01</flt>
<flt>1.3498063e-02</flt> <flt>4.1660235e-02</flt> <flt>3.9536694e-03</flt>
<flt>2.4783027e-02</flt> <flt>-2.8693448e-02</flt> <flt>3.1795264e-02</flt>
<flt>-2.2688626e-02</flt> <flt>2.1653908e-02</flt> <flt>-8.0316783e-03</flt>
<flt>1.6593283e-02</flt> <flt>2.3161869e-03</flt> <flt>5.9747361e-03</flt>
<flt>4.8144014e-03</flt> <flt>3.8969007e-03</flt> <flt>5.1253652e-03</flt>
<flt>1.8966870e-03</flt> <flt>2.6320314e-03</flt> <flt>3.0283374e-03</flt>
<flt>8.1511753e-04</flt> <flt>2.2416009e-03</flt> <flt>-6.7847945e-05</flt>
<flt>1.4109682e-03</flt> <flt>-3.4774597e-04</flt> <flt>8.7584573e-04</flt>
<flt>-7.5779661e-05</flt> <flt>7.8865631e-04</flt> <flt>6.6920044e-05</flt>
<flt>3.6079782e-04</flt> <flt>4.8594124e-05</flt> <flt>1.7479347e-04</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.6986205e-01</flt>
<flt>1.8060339e+00</flt> <flt>6.9971643e+00</flt> <flt>6.0118461e+00</flt>
<flt>2.0386521e+00</flt> <flt>-9.1538456e+00</flt> <flt>-4.3697827e+00</flt>
<flt>-3.0888309e+00</flt> <flt>-3.8428229e-01</flt> <flt>-4.1167833e-01</flt>
<flt>1.6797790e-02</flt> <flt>9.7753276e-02</flt> <flt>1.6411432e-01</flt>
<flt>7.4388589e-02</flt> <flt>3.6703497e-02</flt> <flt>-1.2565023e-02</flt>
<flt>-2.3934993e-02</flt> <flt>-1.2108479e-02</flt> <flt>-4.3948538e-03</flt>
<flt>1.7180789e-03</flt> <flt>2.7889130e-03</flt> <flt>9.3032213e-04</flt>
<flt>3.5070650e-04</flt> <flt>2.0574762e+00</flt> <flt>-3.8441766e-01</flt>
<flt>5.9293260e-01</flt> <flt>-2.0141754e-01</flt> <flt>4.6166785e-01</flt>
<flt>1.6325350e-03</flt> <flt>5.0257333e-03</flt> <flt>2.7350896e-03</flt>
<flt>7.3415899e-03</flt> <flt>3.6232154e-03</flt> <flt>1.0407659e-02</flt>
<flt>4.0092671e-03</flt> <flt>2.1442334e-02</flt> <flt>5.5591105e-03</flt>
<flt>3.1732619e-02</flt> <flt>1.0345406e-02</flt> <flt>3.9989858e-02</flt>
<flt>3.3096582e-02</flt> <flt>7.3175267e-02</flt> <flt>5.6671245e-02</flt>
<flt>8.7029017e-02</flt> <flt>9.5195441e-02</flt> <flt>1.5359634e-01</flt>
<flt>1.7069629e-01</flt> <flt>3.0611568e-01</flt> <flt>1.0850426e-01</flt>
<flt>4.3236915e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.2419788e-03</flt>
<flt>4.6959114e-02</flt> <flt>6.9945782e-03</flt> <flt>1.1240163e-01</flt>
<flt>3.3729170e-02</flt> <flt>4.5886222e-01</flt> <flt>-2.6142470e-01</flt>
<flt>5.6524844e-01</flt> <flt>-3.2232213e-01</flt> <flt>6.4107696e-01</flt>
<flt>-3.9113739e-01</flt> <flt>7.8559045e-01</flt> <flt>1.0172619e-01</flt>
<flt>4.0847306e-01</flt> <flt>1.2683580e-01</flt> <flt>4.2361542e-01</flt>
<flt>3.9363163e-02</flt> <flt>1.6816267e-01</flt> <flt>1.2225848e-01</flt>
<flt>1.2797567e-01</flt> <flt>5.8321296e-02</flt> <flt>1.0653187e-01</flt>
<flt>3.3930732e-02</flt> <flt>6.1968206e-02</flt> <flt>2.3972837e-02</flt>
<flt>6.5918238e-02</flt> <flt>1.5220772e-02</flt> <flt>4.0699758e-02</flt>
<flt>6.3095263e-03</flt> <flt>2.8561134e-02</flt> <flt>2.3349538e-03</flt>
<flt>1.7754118e-02</flt> <flt>4.9137723e-03</flt> <flt>1.8813931e-02</flt>
<flt>3.9248474e-03</flt> <flt>1.2265888e-02</flt> <flt>2.5111871e-03</flt>
<flt>7.2230290e-03</flt> <flt>1.2715333e-03</flt> <flt>3.8444817e-03</flt>
<flt>9.7960910e-04</flt> <flt>3.8873087e-03</flt> <flt>7.1493106e-04</flt>
<flt>2.0456572e-03</flt> <flt>3.2361420e-04</flt> <flt>1.0037072e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-1.9434575e-01</flt>
<flt>-6.2008787e-01</flt> <flt>-2.8684786e+00</flt> <flt>-1.9632947e+00</flt>
<flt>2.6301967e-01</flt> <flt>3.6131096e+00</flt> <flt>1.1656725e+00</flt>
<flt>7.4427663e-01</flt> <flt>3.0454176e-02</flt> <flt>-2.7270606e-01</flt>
<flt>-6.8325526e-02</flt> <flt>-5.6307870e-02</flt> <flt>-1.4012138e-01</flt>
<flt>-6.8240470e-02</flt> <flt>-2.0832650e-02</flt> <flt>9.3558555e-03</flt>
<flt>1.5464414e-02</flt> <flt>3.0952389e-03</flt> <flt>2.7006424e-03</flt>
<flt>7.8335599e-04</flt> <flt>-2.0703262e-03</flt> <flt>-1.6514042e-03</flt>
<flt>-4.3213713e-04</flt> <flt>3.2078472e+00</flt> <flt>-3.8578370e-01</flt>
<flt>1.6108426e+00</flt> <flt>-4.3821757e-01</flt> <flt>-6.6652583e-05</flt>
<flt>7.0469599e-04</flt> <flt>-8.9103121e-05</flt> <flt>1.0481046e-03</flt>
<flt>1.8859602e-04</flt> <flt>1.3774617e-03</flt> <flt>2.5349461e-03</flt>
<flt>1.9694523e-03</flt> <flt>4.1447262e-03</flt> <flt>3.0066267e-03</flt>
<flt>3.7787677e-03</flt> <flt>4.6712018e-03</flt> <flt>-4.2175456e-03</flt>
<flt>9.6868261e-03</flt> <flt>-1.0799918e-02</flt> <flt>1.8601114e-02</flt>
<flt>-2.3649724e-02</flt> <flt>3.6460833e-02</flt> <flt>-1.2766623e-01</flt>
<flt>8.9253760e-02</flt> <flt>3.5878952e-02</flt> <flt>2.6202636e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>3.3469010e-02</flt> <flt>-1.4450507e-02</flt>
<flt>1.4214376e-01</flt> <flt>-5.0496035e-03</flt> <flt>8.1756414e-01</flt>
<flt>-8.8663161e-02</flt> <flt>2.1464188e+00</flt> <flt>-4.7057984e-01</flt>
<flt>2.0484361e+00</flt> <flt>-5.7268134e-01</flt> <flt>7.9912690e-01</flt>
<flt>-9.8729667e-02</flt> <flt>2.3996263e-01</flt> <flt>2.4282983e-01</flt>
<flt>2.1253626e-02</flt> <flt>8.6592705e-02</flt> <flt>-5.8071507e-02</flt>
<flt>6.6385384e-02</flt> <flt>-1.6178676e-02</flt> <flt>4.2347217e-03</flt>
<flt>-2.0358427e-02</flt> <flt>2.3966630e-02</flt> <flt>-1.1179923e-02</flt>
<flt>1.3284995e-02</flt> <flt>-1.6464062e-03</flt> <flt>1.0225928e-02</flt>
<flt>2.1935997e-03</flt> <flt>4.5643606e-03</flt> <flt>3.0511446e-03</flt>
<flt>2.5625589e-03</flt> <flt>2.8297480e-03</flt> <flt>1.5297691e-03</flt>
<flt>1.5495515e-03</flt> <flt>2.1635974e-03</flt> <flt>5.3818796e-04</flt>
<flt>1.5629309e-03</flt> <flt>1.9423674e-05</flt> <flt>9.7324338e-04</flt>
<flt>-1.6202920e-04</flt> <flt>5.8506073e-04</flt> <flt>-1.7260171e-05</flt>
<flt>5.3719231e-04</flt> <flt>5.5455781e-05</flt> <flt>2.5271416e-04</flt>
<flt>3.5315563e-05</flt> <flt>1.2288281e-04</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>9.0797888e-01</flt> <flt>3.0835960e+00</flt>
<flt>9.7491770e+00</flt> <flt>7.9370029e+00</flt> <flt>-5.9069428e+00</flt>
<flt>-9.7346245e+00</flt> <flt>-5.0595032e+00</flt> <flt>-1.8700867e+00</flt>
<flt>2.9212757e-01</flt> <flt>9.8332990e-02</flt> <flt>1.9544118e-01</flt>
<flt>8.6303370e-02</flt> <flt>7.2537026e-02</flt> <flt>3.3004034e-02</flt>
<flt>1.3686076e-02</flt> <flt>-7.2706877e-03</flt> <flt>-1.2699638e-02</flt>
<flt>-6.4723610e-03</flt> <flt>-2.2466542e-03</flt> <flt>9.9912399e-04</flt>
<flt>1.5072574e-03</flt> <flt>4.7495651e-04</flt> <flt>1.8328005e-04</flt>
<flt>2.1059540e+00</flt> <flt>-3.3225402e-01</flt> <flt>5.1923097e-01</flt>
<flt>1.0796693e-03</flt> <flt>3.2356047e-03</flt> <flt>1.8053934e-03</flt>
<flt>4.7203006e-03</flt> <flt>2.3594001e-03</flt> <flt>6.6973300e-03</flt>
<flt>2.4110625e-03</flt> <flt>1.3992279e-02</flt> <flt>3.2293839e-03</flt>
<flt>2.0466491e-02</flt> <flt>6.3705085e-03</flt> <flt>2.5662902e-02</flt>
<flt>2.2117844e-02</flt> <flt>4.8131376e-02</flt> <flt>3.9810531e-02</flt>
<flt>5.7994646e-02</flt> <flt>6.2972843e-02</flt> <flt>8.7529119e-02</flt>
<flt>1.1258489e-01</flt> <flt>2.0899420e-01</flt> <flt>1.3596595e-01</flt>
<flt>3.2923966e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>9.2457746e-04</flt>
<flt>5.0570913e-02</flt> <flt>4.4199585e-02</flt> <flt>2.9325233e-01</flt>
<flt>-3.1013818e-02</flt> <flt>4.7097043e-01</flt> <flt>-3.8125386e-01</flt>
<flt>6.0235821e-01</flt> <flt>-6.4293118e-01</flt> <flt>8.0416257e-01</flt>
<flt>-2.1004185e-01</flt> <flt>5.7861334e-01</flt> <flt>1.1132031e-01</flt>
<flt>3.8023097e-01</flt> <flt>5.3507285e-02</flt> <flt>1.6938173e-01</flt>
<flt>3.2359002e-02</flt> <flt>1.2194175e-01</flt> <flt>8.5353474e-02</flt>
<flt>9.1808831e-02</flt> <flt>4.2457923e-02</flt> <flt>6.6122937e-02</flt>
<flt>2.2793739e-02</flt> <flt>3.9082667e-02</flt> <flt>1.5368682e-02</flt>
<flt>4.1296154e-02</flt> <flt>9.9387959e-03</flt> <flt>2.6779621e-02</flt>
<flt>3.8843018e-03</flt> <flt>1.8639582e-02</flt> <flt>1.2538180e-03</flt>
<flt>1.1488098e-02</flt> <flt>3.0705283e-03</flt> <flt>1.2122410e-02</flt>
<flt>2.5254068e-03</flt> <flt>7.9070766e-03</flt> <flt>1.6518211e-03</flt>
<flt>4.6657800e-03</flt> <flt>8.5097540e-04</flt> <flt>2.4679356e-03</flt>
<flt>6.4480120e-04</flt> <flt>2.5009020e-03</flt> <flt>4.6436825e-04</flt>
<flt>1.3195930e-03</flt> <flt>2.0931984e-04</flt> <flt>6.4792380e-04</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-2.7245765e-01</flt>
<flt>-1.0975265e+00</flt> <flt>-3.4915053e+00</flt> <flt>-1.7076000e+00</flt>
<flt>2.7259266e+00</flt> <flt>2.5183598e+00</flt> <flt>1.0211535e+00</flt>
<flt>7.4457682e-01</flt> <flt>-4.1797328e-02</flt> <flt>-2.5510577e-01</flt>
<flt>-6.1201801e-02</flt> <flt>-4.6080648e-02</flt> <flt>-9.7389733e-02</flt>
<flt>-4.8603082e-02</flt> <flt>-1.4683501e-02</flt> <flt>6.8354545e-03</flt>
<flt>1.1375469e-02</flt> <flt>2.6585717e-03</flt> <flt>1.9873212e-03</flt>
<flt>4.1844776e-04</flt> <flt>-1.5037178e-03</flt> <flt>-1.1311080e-03</flt>
<flt>-3.0183707e-04</flt> <flt>2.5082211e+00</flt> <flt>-1.7120967e-01</flt>
<flt>6.6655399e-05</flt> <flt>6.8070318e-04</flt> <flt>1.2248364e-04</flt>
<flt>1.0042320e-03</flt> <flt>3.1922238e-04</flt> <flt>1.3686580e-03</flt>
<flt>1.5373809e-03</flt> <flt>2.3712005e-03</flt> <flt>2.4756343e-03</flt>
<flt>3.5609167e-03</flt> <flt>2.7744136e-03</flt> <flt>4.8786812e-03</flt>
<flt>1.2287250e-03</flt> <flt>8.5562567e-03</flt> <flt>-1.2002150e-03</flt>
<flt>1.5866964e-02</flt> <flt>-1.0134711e-02</flt> <flt>3.1399815e-02</flt>
<flt>-1.0021795e-01</flt> <flt>8.0754850e-02</flt> <flt>-1.9961406e-02</flt>
<flt>6.6502609e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>6.1444141e-02</flt>
<flt>3.4221574e-02</flt> <flt>1.4351048e-01</flt> <flt>1.2520865e-02</flt>
<flt>1.0758813e+00</flt> <flt>1.1766844e-02</flt> <flt>1.7254445e+00</flt>
<flt>-5.1694943e-01</flt> <flt>1.2637966e+00</flt> <flt>-2.0220787e-01</flt>
<flt>5.1608115e-01</flt> <flt>4.2864978e-02</flt> <flt>1.1372269e-01</flt>
<flt>1.2864638e-01</flt> <flt>-1.7113684e-02</flt> <flt>8.3364085e-02</flt>
<flt>-5.0248367e-02</flt> <flt>5.7517622e-02</flt> <flt>-8.2610379e-03</flt>
<flt>5.8404668e-03</flt> <flt>-9.4644141e-03</flt> <flt>1.9870337e-02</flt>
<flt>-3.5062574e-03</flt> <flt>1.0715663e-02</flt> <flt>1.4344706e-03</flt>
<flt>9.2735953e-03</flt> <flt>2.2616450e-03</flt> <flt>4.9496526e-03</flt>
<flt>2.0620030e-03</flt> <flt>2.9921459e-03</flt> <flt>1.5991647e-03</flt>
<flt>1.9123026e-03</flt> <flt>1.1030848e-03</flt> <flt>2.3021378e-03</flt>
<flt>5.2007869e-04</flt> <flt>1.5805599e-03</flt> <flt>1.6330376e-04</flt>
<flt>9.5826354e-04</flt> <flt>-6.3202586e-06</flt> <flt>5.4493818e-04</flt>
<flt>5.1737255e-05</flt> <flt>5.2235117e-04</flt> <flt>7.3393543e-05</flt>
<flt>2.5920160e-04</flt> <flt>3.8573673e-05</flt> <flt>1.2661489e-04</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.3122803e+00</flt>
<flt>2.6985127e+00</flt> <flt>9.9205781e+00</flt> <flt>-5.2760243e-01</flt>
<flt>-4.7528477e+00</flt> <flt>-6.9233404e+00</flt> <flt>-2.8966519e+00</flt>
<flt>-1.0439120e+00</flt> <flt>3.3389220e-01</flt> <flt>1.5639297e-01</flt>
<flt>1.6399341e-01</flt> <flt>5.3301623e-02</flt> <flt>2.3855948e-02</flt>
<flt>1.0800578e-02</flt> <flt>3.6828471e-03</flt> <flt>-3.4069938e-03</flt>
<flt>-5.6142420e-03</flt> <flt>-3.1333616e-03</flt> <flt>-9.6383937e-04</flt>
<flt>5.7998092e-04</flt> <flt>6.6378598e-04</flt> <flt>1.4615303e-04</flt>
<flt>6.8917902e-05</flt> <flt>1.9722931e+00</flt> <flt>7.3159442e-04</flt>
<flt>2.1548272e-03</flt> <flt>1.2221218e-03</flt> <flt>3.1435261e-03</flt>
<flt>1.5831836e-03</flt> <flt>4.4663274e-03</flt> <flt>1.4997154e-03</flt>
<flt>9.3531979e-03</flt> <flt>1.9933361e-03</flt> <flt>1.3717279e-02</flt>
<flt>4.2330637e-03</flt> <flt>1.7131393e-02</flt> <flt>1.5814411e-02</flt>
<flt>3.1401417e-02</flt> <flt>2.7558330e-02</flt> <flt>3.8270335e-02</flt>
<flt>4.1871724e-02</flt> <flt>6.0727374e-02</flt> <flt>6.3159368e-02</flt>
<flt>1.4320155e-01</flt> <flt>5.1130423e-02</flt> <flt>2.2445960e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>3.1593923e-02</flt> <flt>2.1523960e-01</flt>
<flt>3.9210803e-02</flt> <flt>2.8152379e-01</flt> <flt>-8.2144879e-03</flt>
<flt>4.2945138e-01</flt> <flt>-5.5585506e-01</flt> <flt>7.0033381e-01</flt>
<flt>-2.7846001e-01</flt> <flt>5.6062168e-01</flt> <flt>-1.1639542e-01</flt>
<flt>4.8600203e-01</flt> <flt>3.6960312e-02</flt> <flt>1.4237398e-01</flt>
<flt>2.2912647e-02</flt> <flt>1.3461672e-01</flt> <flt>1.2792314e-02</flt>
<flt>8.2186998e-02</flt> <flt>5.3834089e-02</flt> <flt>5.8006812e-02</flt>
<flt>2.8008801e-02</flt> <flt>4.4588567e-02</flt> <flt>1.6081699e-02</flt>
<flt>2.5828684e-02</flt> <flt>1.0944910e-02</flt> <flt>2.7547361e-02</flt>
<flt>6.6789371e-03</flt> <flt>1.7824161e-02</flt> <flt>2.5286573e-03</flt>
<flt>1.2396309e-02</flt> <flt>7.1701028e-04</flt> <flt>7.7015622e-03</flt>
<flt>2.0035259e-03</flt> <flt>8.0997985e-03</flt> <flt>1.6801633e-03</flt>
<flt>5.2741016e-03</flt> <flt>1.1122320e-03</flt> <flt>3.1073801e-03</flt>
<flt>5.8093354e-04</flt> <flt>1.6421336e-03</flt> <flt>4.3605079e-04</flt>
<flt>1.6662324e-03</flt> <flt>3.1118210e-04</flt> <flt>8.8035495e-04</flt>
<flt>1.3982912e-04</flt> <flt>4.3225904e-04</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-4.7899138e-01</flt> <flt>-1.0171579e+00</flt>
<flt>-2.6379847e+00</flt> <flt>1.0030458e+00</flt> <flt>1.4459898e+00</flt>
<flt>1.3972265e+00</flt> <flt>7.8535162e-01</flt> <flt>4.8319410e-01</flt>
<flt>5.9068025e-02</flt> <flt>-1.0138705e-01</flt> <flt>-1.8307626e-02</flt>
<flt>-2.8602286e-02</flt> <flt>-7.1754142e-02</flt> <flt>-3.5231851e-02</flt>
<flt>-1.1642640e-02</flt> <flt>4.8233653e-03</flt> <flt>8.2424459e-03</flt>
<flt>2.0934357e-03</flt> <flt>1.4576683e-03</flt> <flt>2.4549658e-04</flt>
<flt>-1.0758991e-03</flt> <flt>-7.8308926e-04</flt> <flt>-2.1138159e-04</flt>
<flt>2.0922132e+00</flt> <flt>1.9772802e-02</flt> <flt>1.2953925e+00</flt>
<flt>-2.8671083e-01</flt> <flt>8.4032429e-01</flt> <flt>-1.4584142e-01</flt>
<flt>-1.0635709e-01</flt> <flt>1.0860052e-01</flt> <flt>-1.8263249e-01</flt>
<flt>1.0923025e-01</flt> <flt>-1.0376505e-01</flt> <flt>6.4951690e-02</flt>
<flt>2.0172387e-02</flt> <flt>1.0765215e-02</flt> <flt>2.5624610e-02</flt>
<flt>6.6518381e-03</flt> <flt>1.9570442e-02</flt> <flt>3.9821633e-03</flt>
<flt>2.6309968e-03</flt> <flt>4.4998774e-03</flt> <flt>3.0517912e-04</flt>
<flt>3.4506907e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.5070124e-05</flt>
<flt>8.2602011e-05</flt> <flt>4.7466239e-05</flt> <flt>2.1160061e-04</flt>
<flt>1.6546354e-04</flt> <flt>5.2208684e-04</flt> <flt>-7.2657484e-05</flt>
<flt>6.0396054e-04</flt> <flt>-8.8829783e-05</flt> <flt>1.1795630e-03</flt>
<flt>-1.2735134e-04</flt> <flt>1.9201468e-03</flt> <flt>7.2611972e-04</flt>
<flt>1.5383575e-03</flt> <flt>1.6434778e-03</flt> <flt>2.5361645e-03</flt>
<flt>2.8352165e-03</flt> <flt>2.1773051e-03</flt> <flt>1.3162298e-02</flt>
<flt>4.3678295e-03</flt> <flt>1.9796299e-02</flt> <flt>2.2275413e-03</flt>
<flt>1.8532433e-02</flt> <flt>8.1747351e-03</flt> <flt>7.2689163e-03</flt>
<flt>2.4002638e-02</flt> <flt>-4.2091927e-02</flt> <flt>4.3524471e-02</flt>
<flt>-1.1804150e-01</flt> <flt>6.6562248e-02</flt> <flt>-1.2356491e-01</flt>
<flt>7.4366280e-02</flt> <flt>1.0087340e-02</flt> <flt>6.4486437e-02</flt>
<flt>5.1685303e-01</flt> <flt>-2.3223606e-03</flt> <flt>1.0500360e+00</flt>
<flt>-1.5243005e-01</flt> <flt>1.4293594e+00</flt> <flt>-2.4597560e-01</flt>
<flt>8.7779088e-01</flt> <flt>-2.6161508e-01</flt> <flt>2.3460589e-01</flt>
<flt>1.1507551e-01</flt> <flt>7.2272615e-02</flt> <flt>1.2994880e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-1.1133953e-04</flt>
<flt>-4.5646188e-04</flt> <flt>-1.8879984e-03</flt> <flt>-1.1772718e-03</flt>
<flt>-1.0784771e-03</flt> <flt>-3.8353868e-04</flt> <flt>2.1350192e-03</flt>
<flt>2.2090358e-02</flt> <flt>4.2448964e-02</flt> <flt>8.2854653e-02</flt>
<flt>5.6622691e-02</flt> <flt>-1.3452082e-01</flt> <flt>-4.4923161e-01</flt>
<flt>-8.4722642e-01</flt> <flt>-5.7978523e-01</flt> <flt>1.0214626e+00</flt>
<flt>2.7714434e+00</flt> <flt>6.0595138e+00</flt> <flt>3.8604242e+00</flt>
<flt>1.3056126e+00</flt> <flt>-9.1965764e+00</flt> <flt>-3.7548105e+00</flt>
<flt>-1.7227178e+00</flt> <flt>1.9197813e+00</flt> <flt>-2.1524954e-01</flt>
<flt>5.2345239e-01</flt> <flt>-1.0917962e-01</flt> <flt>4.4658831e-01</flt>
<flt>1.1782934e-01</flt> <flt>2.5407245e-01</flt> <flt>1.2125524e-01</flt>
<flt>1.8205103e-01</flt> <flt>7.4142464e-02</flt> <flt>1.1237086e-01</flt>
<flt>1.6911739e-02</flt> <flt>6.9317048e-02</flt> <flt>1.1495834e-02</flt>
<flt>4.9151357e-02</flt> <flt>1.1138642e-02</flt> <flt>3.2619041e-02</flt>
<flt>6.3594234e-03</flt> <flt>1.4134188e-02</flt> <flt>4.5009275e-03</flt>
<flt>9.4447631e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.6856681e-05</flt>
<flt>2.5357260e-04</flt> <flt>1.8846198e-04</flt> <flt>6.5591052e-04</flt>
<flt>7.8970231e-04</flt> <flt>1.6255356e-03</flt> <flt>4.5540160e-04</flt>
<flt>1.7516906e-03</flt> <flt>8.8805485e-04</flt> <flt>3.3848430e-03</flt>
<flt>2.9117939e-04</flt> <flt>5.4757074e-03</flt> <flt>4.1619454e-03</flt>
<flt>5.0465653e-03</flt> <flt>5.1492661e-03</flt> <flt>1.0090334e-02</flt>
<flt>4.1076076e-03</flt> <flt>1.5461024e-02</flt> <flt>1.5875614e-02</flt>
<flt>1.9538691e-02</flt> <flt>9.0563956e-03</flt> <flt>2.8457912e-02</flt>
<flt>1.2239734e-02</flt> <flt>4.6617644e-02</flt> <flt>2.2063688e-02</flt>
<flt>7.8679946e-02</flt> <flt>6.0519341e-02</flt> <flt>1.1300843e-01</flt>
<flt>7.2915347e-02</flt> <flt>9.7344707e-02</flt> <flt>9.1271613e-02</flt>
<flt>1.5097488e-01</flt> <flt>7.4466929e-02</flt> <flt>2.1873898e-01</flt>
<flt>2.2818010e-02</flt> <flt>5.4343428e-01</flt> <flt>-1.3250640e-01</flt>
<flt>5.5172257e-01</flt> <flt>-1.9715377e-01</flt> <flt>5.2265909e-01</flt>
<flt>-2.1304949e-01</flt> <flt>5.9229336e-01</flt> <flt>6.5713439e-02</flt>
<flt>3.5511259e-01</flt> <flt>1.0306304e-01</flt> <flt>3.4692924e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-8.1082636e-05</flt>
<flt>-5.3069902e-04</flt> <flt>-2.3665479e-03</flt> <flt>-1.2639982e-04</flt>
<flt>1.2307670e-03</flt> <flt>-2.5808781e-03</flt> <flt>9.5536778e-03</flt>
<flt>3.9177124e-03</flt> <flt>-2.1273306e-02</flt> <flt>-5.0884233e-02</flt>
<flt>1.9223484e-03</flt> <flt>3.3548596e-02</flt> <flt>7.8100112e-02</flt>
<flt>1.9306118e-01</flt> <flt>1.6667002e-01</flt> <flt>-2.8425628e-01</flt>
<flt>-7.6320205e-01</flt> <flt>-1.8519829e+00</flt> <flt>-1.0405012e+00</flt>
<flt>1.4835267e-01</flt> <flt>3.2275397e+00</flt> <flt>8.6269737e-01</flt>
<flt>3.3316522e-01</flt> <flt>2.7299621e+00</flt> <flt>-1.6910752e-01</flt>
<flt>1.4469515e+00</flt> <flt>-3.1112060e-01</flt> <flt>-1.5814506e-01</flt>
<flt>1.6435479e-01</flt> <flt>-2.9242984e-01</flt> <flt>1.7554392e-01</flt>
<flt>-1.6766239e-01</flt> <flt>1.1374124e-01</flt> <flt>3.1783969e-02</flt>
<flt>1.8543477e-02</flt> <flt>4.0850000e-02</flt> <flt>1.1938584e-02</flt>
<flt>3.1513044e-02</flt> <flt>7.3075079e-03</flt> <flt>4.3893347e-03</flt>
<flt>7.5156269e-03</flt> <flt>6.2996129e-04</flt> <flt>5.7396621e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>2.5461190e-05</flt> <flt>1.3822221e-04</flt>
<flt>8.0469028e-05</flt> <flt>3.5432259e-04</flt> <flt>2.8386050e-04</flt>
<flt>8.7482562e-04</flt> <flt>-1.0477697e-04</flt> <flt>1.0088504e-03</flt>
<flt>-1.1710699e-04</flt> <flt>1.9681845e-03</flt> <flt>-1.9346582e-04</flt>
<flt>3.1969081e-03</flt> <flt>1.2816601e-03</flt> <flt>2.5789701e-03</flt>
<flt>2.7805375e-03</flt> <flt>4.3135859e-03</flt> <flt>4.6428382e-03</flt>
<flt>3.8869407e-03</flt> <flt>2.1373423e-02</flt> <flt>7.4718976e-03</flt>
<flt>3.1593570e-02</flt> <flt>4.2408793e-03</flt> <flt>2.9791406e-02</flt>
<flt>1.5149944e-02</flt> <flt>1.1666904e-02</flt> <flt>4.0807112e-02</flt>
<flt>-6.8275529e-02</flt> <flt>7.0582541e-02</flt> <flt>-1.9106431e-01</flt>
<flt>1.0811882e-01</flt> <flt>-1.9263407e-01</flt> <flt>1.0950346e-01</flt>
<flt>4.6729305e-02</flt> <flt>1.5177320e-01</flt> <flt>8.6605146e-01</flt>
<flt>-6.2794904e-02</flt> <flt>1.9104826e+00</flt> <flt>-3.3922164e-01</flt>
<flt>1.7702959e+00</flt> <flt>-4.4599198e-01</flt> <flt>7.1555519e-01</flt>
<flt>-8.7320937e-02</flt> <flt>2.1136552e-01</flt> <flt>1.3865904e-01</flt>
<flt>3.2614452e-02</flt> <flt>3.9488547e-02</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.8031618e-04</flt> <flt>-7.4308390e-04</flt>
<flt>-3.0757109e-03</flt> <flt>-1.8773341e-03</flt> <flt>-1.6531178e-03</flt>
<flt>-6.0761816e-04</flt> <flt>3.7648503e-03</flt> <flt>3.5274478e-02</flt>
<flt>6.6648196e-02</flt> <flt>1.2982092e-01</flt> <flt>8.8486884e-02</flt>
<flt>-2.2235310e-01</flt> <flt>-7.2234609e-01</flt> <flt>-1.3585443e+00</flt>
<flt>-9.0161030e-01</flt> <flt>1.7793815e+00</flt> <flt>4.9492980e+00</flt>
<flt>9.4243990e+00</flt> <flt>6.0188047e+00</flt> <flt>-6.0908509e+00</flt>
<flt>-9.0691369e+00</flt> <flt>-3.5840275e+00</flt> <flt>-1.1080326e+00</flt>
<flt>2.1117310e+00</flt> <flt>-2.5105388e-01</flt> <flt>5.7270232e-01</flt>
<flt>1.6516542e-01</flt> <flt>3.2854343e-01</flt> <flt>1.8058484e-01</flt>
<flt>2.5170912e-01</flt> <flt>1.1803457e-01</flt> <flt>1.8075631e-01</flt>
<flt>2.3181313e-02</flt> <flt>1.0021233e-01</flt> <flt>1.5016641e-02</flt>
<flt>7.2388976e-02</flt> <flt>1.5476857e-02</flt> <flt>4.8346053e-02</flt>
<flt>9.2294339e-03</flt> <flt>2.0605148e-02</flt> <flt>6.6291129e-03</flt>
<flt>1.3772369e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>8.3232593e-05</flt>
<flt>3.7015696e-04</flt> <flt>2.7600477e-04</flt> <flt>9.5746377e-04</flt>
<flt>1.1591811e-03</flt> <flt>2.3739615e-03</flt> <flt>6.7965063e-04</flt>
<flt>2.5553685e-03</flt> <flt>1.3218210e-03</flt> <flt>4.9377191e-03</flt>
<flt>4.3750603e-04</flt> <flt>7.9823255e-03</flt> <flt>6.1073451e-03</flt>
<flt>7.3701057e-03</flt> <flt>7.5190164e-03</flt> <flt>1.4822928e-02</flt>
<flt>5.9188862e-03</flt> <flt>2.2793454e-02</flt> <flt>2.2697897e-02</flt>
<flt>2.8543106e-02</flt> <flt>1.1901292e-02</flt> <flt>4.1751987e-02</flt>
<flt>1.7827714e-02</flt> <flt>7.0845404e-02</flt> <flt>3.2224747e-02</flt>
<flt>1.1566525e-01</flt> <flt>8.8842666e-02</flt> <flt>1.5827999e-01</flt>
<flt>1.0887712e-01</flt> <flt>1.3482815e-01</flt> <flt>1.3112604e-01</flt>
<flt>1.9756708e-01</flt> <flt>1.4432590e-01</flt> <flt>4.5989298e-01</flt>
<flt>-5.3349937e-02</flt> <flt>6.2505052e-01</flt> <flt>-3.1042019e-01</flt>
<flt>6.4698122e-01</flt> <flt>-4.7623798e-01</flt> <flt>6.8035112e-01</flt>
<flt>-9.6151658e-02</flt> <flt>5.3340037e-01</flt> <flt>7.5149175e-02</flt>
<flt>3.6869440e-01</flt> <flt>1.8158394e-02</flt> <flt>7.6949084e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-1.1257689e-04</flt>
<flt>-7.5551695e-04</flt> <flt>-3.3814868e-03</flt> <flt>-1.1232592e-04</flt>
<flt>1.8766263e-03</flt> <flt>-3.8121198e-03</flt> <flt>1.3970602e-02</flt>
<flt>4.3705815e-03</flt> <flt>-3.4433215e-02</flt> <flt>-7.9843243e-02</flt>
<flt>-1.7518930e-03</flt> <flt>4.8300822e-02</flt> <flt>1.3287140e-01</flt>
<flt>3.2684069e-01</flt> <flt>2.6797771e-01</flt> <flt>-4.7529953e-01</flt>
<flt>-1.3132326e+00</flt> <flt>-2.8146199e+00</flt> <flt>-1.3133909e+00</flt>
<flt>2.3893737e+00</flt> <flt>2.6151722e+00</flt> <flt>8.2500873e-01</flt>
<flt>3.3185962e-01</flt> <flt>2.2013982e+00</flt> <flt>-9.3091859e-02</flt>
<flt>1.7717125e-02</flt> <flt>1.4212312e-01</flt> <flt>-1.7041936e-01</flt>
<flt>1.8839959e-01</flt> <flt>-1.0187917e-01</flt> <flt>1.2951469e-01</flt>
<flt>2.4151553e-02</flt> <flt>3.6398297e-02</flt> <flt>3.0260338e-02</flt>
<flt>2.5591739e-02</flt> <flt>2.4906600e-02</flt> <flt>1.6868462e-02</flt>
<flt>5.3213288e-03</flt> <flt>9.9709285e-03</flt> <flt>2.1415731e-03</flt>
<flt>7.1648287e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.7116517e-05</flt>
<flt>1.8246508e-04</flt> <flt>1.2058475e-04</flt> <flt>4.7020022e-04</flt>
<flt>4.6956516e-04</flt> <flt>1.1643927e-03</flt> <flt>9.0244074e-05</flt>
<flt>1.2995514e-03</flt> <flt>2.4560957e-04</flt> <flt>2.5184424e-03</flt>
<flt>-1.5543657e-05</flt> <flt>4.0607592e-03</flt> <flt>2.4086551e-03</flt>
<flt>3.5042508e-03</flt> <flt>3.7984096e-03</flt> <flt>6.4963326e-03</flt>
<flt>4.6079703e-03</flt> <flt>8.1439561e-03</flt> <flt>1.9783017e-02</flt>
<flt>1.2018514e-02</flt> <flt>2.3549735e-02</flt> <flt>1.2938634e-02</flt>
<flt>2.3101639e-02</flt> <flt>2.8363871e-02</flt> <flt>1.3915370e-02</flt>
<flt>5.8037551e-02</flt> <flt>-3.2052372e-02</flt> <flt>8.3241253e-02</flt>
<flt>-1.1630591e-01</flt> <flt>1.0708201e-01</flt> <flt>-3.6724222e-02</flt>
<flt>1.5201229e-01</flt> <flt>1.3316708e-01</flt> <flt>1.6893974e-01</flt>
<flt>1.1583716e+00</flt> <flt>-5.7228772e-02</flt> <flt>1.5492774e+00</flt>
<flt>-3.1679509e-01</flt> <flt>1.1204254e+00</flt> <flt>-1.9112958e-01</flt>
<flt>4.8421219e-01</flt> <flt>-5.2687354e-04</flt> <flt>1.1947513e-01</flt>
<flt>5.6859408e-02</flt> <flt>2.2781275e-02</flt> <flt>3.1100670e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-1.5176559e-04</flt>
<flt>-6.9042106e-04</flt> <flt>-2.9086824e-03</flt> <flt>-1.2809479e-03</flt>
<flt>-5.1553756e-04</flt> <flt>-1.0412239e-03</flt> <flt>6.3863560e-03</flt>
<flt>2.4654922e-02</flt> <flt>3.4965355e-02</flt> <flt>6.3883284e-02</flt>
<flt>5.2738481e-02</flt> <flt>-1.6226819e-01</flt> <flt>-4.8593443e-01</flt>
<flt>-8.5429239e-01</flt> <flt>-4.6409999e-01</flt> <flt>2.3874039e+00</flt>
<flt>4.0427015e+00</flt> <flt>9.6589068e+00</flt> <flt>-1.1432429e+00</flt>
<flt>-4.6680233e+00</flt> <flt>-6.4480298e+00</flt> <flt>-2.1241042e+00</flt>
<flt>-7.1323969e-01</flt> <flt>2.0908815e+00</flt> <flt>1.3542069e-01</flt>
<flt>4.3955021e-01</flt> <flt>1.6486863e-01</flt> <flt>3.6112806e-01</flt>
<flt>1.2847669e-01</flt> <flt>2.8514055e-01</flt> <flt>3.8718394e-02</flt>
<flt>1.3559750e-01</flt> <flt>2.9338655e-02</flt> <flt>9.9107536e-02</flt>
<flt>2.8204922e-02</flt> <flt>6.6331594e-02</flt> <flt>1.3215324e-02</flt>
<flt>2.9150771e-02</flt> <flt>8.8980100e-03</flt> <flt>1.9683069e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.1675988e-04</flt> <flt>5.2468565e-04</flt>
<flt>3.8613390e-04</flt> <flt>1.3560668e-03</flt> <flt>1.6101110e-03</flt>
<flt>3.3621953e-03</flt> <flt>8.8313739e-04</flt> <flt>3.6339424e-03</flt>
<flt>1.7320989e-03</flt> <flt>7.0294509e-03</flt> <flt>5.3144604e-04</flt>
<flt>1.1370478e-02</flt> <flt>8.3836159e-03</flt> <flt>1.0407829e-02</flt>
<flt>1.0602585e-02</flt> <flt>2.0783953e-02</flt> <flt>8.9508187e-03</flt>
<flt>3.1281876e-02</flt> <flt>3.5235055e-02</flt> <flt>3.9543196e-02</flt>
<flt>2.3088189e-02</flt> <flt>5.6253413e-02</flt> <flt>3.2235533e-02</flt>
<flt>1.0015729e-01</flt> <flt>4.6454104e-02</flt> <flt>1.6343084e-01</flt>
<flt>1.0164730e-01</flt> <flt>2.1994832e-01</flt> <flt>9.8576081e-02</flt>
<flt>1.9714122e-01</flt> <flt>1.6523661e-01</flt> <flt>5.0211189e-01</flt>
<flt>1.4989374e-01</flt> <flt>5.8087010e-01</flt> <flt>-6.6761150e-02</flt>
<flt>6.4496404e-01</flt> <flt>-3.5772866e-01</flt> <flt>6.9021943e-01</flt>
<flt>-2.1065372e-01</flt> <flt>5.5334257e-01</flt> <flt>-2.3864083e-02</flt>
<flt>4.9165437e-01</flt> <flt>1.1708455e-02</flt> <flt>1.2912936e-01</flt>
<flt>1.8854045e-02</flt> <flt>7.1616316e-02</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.8958804e-04</flt> <flt>-1.1724661e-03</flt>
<flt>-5.1997435e-03</flt> <flt>-5.8785006e-04</flt> <flt>2.0329842e-03</flt>
<flt>-5.3649982e-03</flt> <flt>1.9203592e-02</flt> <flt>1.3999523e-02</flt>
<flt>-3.0015181e-02</flt> <flt>-7.3405916e-02</flt> <flt>1.9710668e-02</flt>
<flt>1.1816379e-02</flt> <flt>7.5953526e-03</flt> <flt>1.1924251e-01</flt>
<flt>9.1594070e-02</flt> <flt>-7.5096596e-01</flt> <flt>-1.1015676e+00</flt>
<flt>-2.4633800e+00</flt> <flt>7.1933624e-01</flt> <flt>1.5339295e+00</flt>
<flt>1.7970553e+00</flt> <flt>5.9733726e-01</flt> <flt>2.0163364e-01</flt>
<flt>2.1083953e+00</flt> <flt>-3.1237979e-02</flt> <flt>1.4277522e+00</flt>
<flt>-2.2513841e-01</flt> <flt>7.9536030e-01</flt> <flt>-6.3534082e-02</flt>
<flt>-1.0609606e-01</flt> <flt>1.4403749e-01</flt> <flt>-1.4703203e-01</flt>
<flt>1.0588145e-01</flt> <flt>-1.0253818e-01</flt> <flt>7.0811291e-02</flt>
<flt>2.5177027e-03</flt> <flt>1.1468901e-02</flt> <flt>1.2691880e-02</flt>
<flt>4.5600987e-03</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>6.6952073e-05</flt>
<flt>1.9905012e-04</flt> <flt>2.4091926e-04</flt> <flt>5.3393833e-04</flt>
<flt>1.2294768e-03</flt> <flt>1.3399555e-03</flt> <flt>1.8329225e-03</flt>
<flt>1.1712155e-03</flt> <flt>3.3220272e-03</flt> <flt>2.1269234e-03</flt>
<flt>1.8470079e-03</flt> <flt>3.2019878e-03</flt> <flt>8.3036858e-03</flt>
<flt>4.6043517e-03</flt> <flt>5.2603628e-03</flt> <flt>1.2755841e-02</flt>
<flt>-6.6424193e-03</flt> <flt>3.1878563e-02</flt> <flt>-4.3348499e-02</flt>
<flt>3.0683843e-02</flt> <flt>-1.1213149e-01</flt> <flt>7.2085632e-02</flt>
<flt>-1.0119206e-01</flt> <flt>9.0984641e-02</flt> <flt>-4.3779060e-03</flt>
<flt>7.2937925e-02</flt> <flt>4.3175476e-01</flt> <flt>6.5909178e-02</flt>
<flt>9.4175569e-01</flt> <flt>-1.0686557e-01</flt> <flt>1.5282937e+00</flt>
<flt>-2.4786698e-01</flt> <flt>8.3977929e-01</flt> <flt>1.8207140e-02</flt>
<flt>1.7935190e-01</flt> <flt>1.7587184e-01</flt> <flt>-3.2772130e-02</flt>
<flt>1.6679233e-01</flt> <flt>-1.2684257e-01</flt> <flt>1.0211439e-01</flt>
<flt>-5.2512732e-02</flt> <flt>8.0717988e-02</flt> <flt>-5.5515017e-03</flt>
<flt>2.9361873e-02</flt> <flt>2.6639818e-03</flt> <flt>1.4795075e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.8562781e-04</flt>
<flt>1.4453933e-03</flt> <flt>5.5810371e-03</flt> <flt>7.7735153e-03</flt>
<flt>1.2533618e-02</flt> <flt>-2.3964629e-03</flt> <flt>1.8875013e-02</flt>
<flt>-1.4043911e-01</flt> <flt>-3.6964013e-01</flt> <flt>-7.6490047e-01</flt>
<flt>-4.3476631e-01</flt> <flt>8.5700455e-01</flt> <flt>3.0885732e+00</flt>
<flt>6.3706046e+00</flt> <flt>5.2188202e+00</flt> <flt>1.2115305e+00</flt>
<flt>-9.9831209e+00</flt> <flt>-3.9850712e+00</flt> <flt>-2.3481443e+00</flt>
<flt>2.7933777e-01</flt> <flt>7.4533253e-01</flt> <flt>3.0063819e-01</flt>
<flt>1.0920671e-01</flt> <flt>2.1347623e+00</flt> <flt>-2.3145495e-01</flt>
<flt>6.3770455e-01</flt> <flt>-5.6982301e-02</flt> <flt>5.1650893e-01</flt>
<flt>1.4573001e-01</flt> <flt>2.7698831e-01</flt> <flt>1.3280643e-01</flt>
<flt>1.8307442e-01</flt> <flt>1.0166443e-01</flt> <flt>1.1021203e-01</flt>
<flt>2.9130890e-02</flt> <flt>6.0956928e-02</flt> <flt>1.5159097e-02</flt>
<flt>4.1832689e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.3177124e-04</flt>
<flt>1.0882720e-03</flt> <flt>7.5971945e-04</flt> <flt>2.8093231e-03</flt>
<flt>3.0558865e-03</flt> <flt>6.9342153e-03</flt> <flt>1.1604637e-03</flt>
<flt>7.6209271e-03</flt> <flt>2.4257233e-03</flt> <flt>1.4781373e-02</flt>
<flt>4.6086280e-04</flt> <flt>2.4069902e-02</flt> <flt>1.5588649e-02</flt>
<flt>2.1374272e-02</flt> <flt>2.1649876e-02</flt> <flt>3.9788494e-02</flt>
<flt>2.2676668e-02</flt> <flt>5.6108872e-02</flt> <flt>9.6338706e-02</flt>
<flt>7.8015802e-02</flt> <flt>1.0345667e-01</flt> <flt>9.9844896e-02</flt>
<flt>1.1034742e-01</flt> <flt>1.7130385e-01</flt> <flt>8.8057052e-02</flt>
<flt>2.7375021e-01</flt> <flt>1.0880205e-01</flt> <flt>6.0352470e-01</flt>
<flt>-8.0863718e-02</flt> <flt>6.1158843e-01</flt> <flt>-2.5218244e-01</flt>
<flt>6.8187032e-01</flt> <flt>-8.8702640e-03</flt> <flt>6.7697657e-01</flt>
<flt>1.4248661e-01</flt> <flt>5.8223750e-01</flt> <flt>1.6791843e-01</flt>
<flt>4.9428537e-01</flt> <flt>8.5080523e-02</flt> <flt>1.6559486e-01</flt>
<flt>5.4332457e-02</flt> <flt>1.7313216e-01</flt> <flt>3.7661594e-02</flt>
<flt>9.9587383e-02</flt> <flt>1.7247464e-02</flt> <flt>5.2316507e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-6.4928923e-04</flt>
<flt>-3.2896648e-03</flt> <flt>-1.4122842e-02</flt> <flt>-4.6225540e-03</flt>
<flt>-1.3776381e-04</flt> <flt>-9.9505651e-03</flt> <flt>3.6912713e-02</flt>
<flt>9.2271445e-02</flt> <flt>8.8053185e-02</flt> <flt>1.3716979e-01</flt>
<flt>2.3510470e-01</flt> <flt>-2.2934755e-01</flt> <flt>-1.1025054e+00</flt>
<flt>-2.2438866e+00</flt> <flt>-1.6480544e+00</flt> <flt>-4.1532313e-01</flt>
<flt>2.6872223e+00</flt> <flt>9.5324947e-01</flt> <flt>6.2204702e-01</flt>
<flt>1.5269016e-02</flt> <flt>-2.0408145e-01</flt> <flt>-1.3858747e-01</flt>
<flt>-4.3356203e-02</flt> <flt>2.9467121e+00</flt> <flt>-1.8735125e-01</flt>
<flt>1.3237525e+00</flt> <flt>-2.0918116e-01</flt> <flt>-1.8105891e-01</flt>
<flt>2.1193387e-01</flt> <flt>-2.4633896e-01</flt> <flt>1.5907931e-01</flt>
<flt>-1.7314222e-01</flt> <flt>1.1457916e-01</flt> <flt>1.6990511e-03</flt>
<flt>1.5917481e-02</flt> <flt>1.9322052e-02</flt> <flt>5.6057072e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.0011594e-04</flt> <flt>2.7373756e-04</flt>
<flt>3.6213073e-04</flt> <flt>7.3533686e-04</flt> <flt>1.9001506e-03</flt>
<flt>1.8593465e-03</flt> <flt>3.0169002e-03</flt> <flt>1.5340431e-03</flt>
<flt>5.3773789e-03</flt> <flt>2.7661258e-03</flt> <flt>2.9663611e-03</flt>
<flt>4.1598875e-03</flt> <flt>1.2404460e-02</flt> <flt>6.5571148e-03</flt>
<flt>6.9743670e-03</flt> <flt>1.9699575e-02</flt> <flt>-1.2445225e-02</flt>
<flt>4.9625384e-02</flt> <flt>-7.6110486e-02</flt> <flt>4.5089287e-02</flt>
<flt>-1.8964284e-01</flt> <flt>1.1276343e-01</flt> <flt>-1.7419742e-01</flt>
<flt>1.2709198e-01</flt> <flt>1.3506154e-02</flt> <flt>1.4284799e-01</flt>
<flt>6.8791062e-01</flt> <flt>3.3680322e-02</flt> <flt>1.6107505e+00</flt>
<flt>-2.8309457e-01</flt> <flt>1.9269036e+00</flt> <flt>-3.8384375e-01</flt>
<flt>6.9024531e-01</flt> <flt>2.6162748e-02</flt> <flt>8.1871475e-02</flt>
<flt>2.0455461e-01</flt> <flt>-1.9785522e-01</flt> <flt>1.3749322e-01</flt>
<flt>-2.2709405e-01</flt> <flt>1.2076437e-01</flt> <flt>-9.4774068e-02</flt>
<flt>8.1615169e-02</flt> <flt>-1.7001324e-02</flt> <flt>2.1988809e-02</flt>
<flt>2.5031750e-04</flt> <flt>1.0804350e-02</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>8.6575058e-04</flt> <flt>2.6373855e-03</flt>
<flt>1.0170783e-02</flt> <flt>1.3093402e-02</flt> <flt>1.9747899e-02</flt>
<flt>-5.4460030e-03</flt> <flt>2.5938084e-02</flt> <flt>-2.3800217e-01</flt>
<flt>-6.0560365e-01</flt> <flt>-1.2447569e+00</flt> <flt>-7.0044963e-01</flt>
<flt>1.4740836e+00</flt> <flt>5.4913504e+00</flt> <flt>9.9363755e+00</flt>
<flt>8.5311898e+00</flt> <flt>-6.9988276e+00</flt> <flt>-1.0203319e+01</flt>
<flt>-5.1723422e+00</flt> <flt>-1.7607901e+00</flt> <flt>6.9883523e-01</flt>
<flt>1.3148317e+00</flt> <flt>4.9235632e-01</flt> <flt>1.7276637e-01</flt>
<flt>2.1774046e+00</flt> <flt>-1.8524281e-01</flt> <flt>6.3398774e-01</flt>
<flt>1.7003058e-01</flt> <flt>3.5894132e-01</flt> <flt>1.8241712e-01</flt>
<flt>2.5020688e-01</flt> <flt>1.5276616e-01</flt> <flt>1.7884740e-01</flt>
<flt>4.2126221e-02</flt> <flt>8.8211978e-02</flt> <flt>2.1752585e-02</flt>
<flt>6.1565161e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.4205826e-04</flt>
<flt>1.5978141e-03</flt> <flt>1.1197512e-03</flt> <flt>4.1175215e-03</flt>
<flt>4.5413399e-03</flt> <flt>1.0212289e-02</flt> <flt>1.8089069e-03</flt>
<flt>1.1200987e-02</flt> <flt>3.7345884e-03</flt> <flt>2.1724346e-02</flt>
<flt>6.6430721e-04</flt> <flt>3.5218836e-02</flt> <flt>2.2609235e-02</flt>
<flt>3.1242968e-02</flt> <flt>3.1929853e-02</flt> <flt>6.0915933e-02</flt>
<flt>3.3161508e-02</flt> <flt>8.2575074e-02</flt> <flt>1.4064132e-01</flt>
<flt>1.1107977e-01</flt> <flt>1.3986335e-01</flt> <flt>1.4171064e-01</flt>
<flt>1.3583392e-01</flt> <flt>2.2309229e-01</flt> <flt>1.7020751e-01</flt>
<flt>5.7852900e-01</flt> <flt>5.2751257e-02</flt> <flt>6.5272171e-01</flt>
<flt>-2.5802973e-01</flt> <flt>6.9235197e-01</flt> <flt>-3.7292591e-01</flt>
<flt>7.2897747e-01</flt> <flt>1.8753213e-02</flt> <flt>6.7137719e-01</flt>
<flt>1.6814461e-01</flt> <flt>5.4193902e-01</flt> <flt>1.3700971e-01</flt>
<flt>2.1034749e-01</flt> <flt>1.0286407e-01</flt> <flt>1.2517805e-01</flt>
<flt>5.9912254e-02</flt> <flt>1.3627195e-01</flt> <flt>3.2853443e-02</flt>
<flt>7.8067581e-02</flt> <flt>1.3427695e-02</flt> <flt>3.9384158e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-9.0976397e-04</flt>
<flt>-4.6893797e-03</flt> <flt>-2.0306660e-02</flt> <flt>-6.4547434e-03</flt>
<flt>-4.3721110e-04</flt> <flt>-1.5451226e-02</flt> <flt>5.2637109e-02</flt>
<flt>1.2685034e-01</flt> <flt>1.2179966e-01</flt> <flt>1.9937105e-01</flt>
<flt>3.0606000e-01</flt> <flt>-4.3521229e-01</flt> <flt>-1.9926070e+00</flt>
<flt>-3.1410517e+00</flt> <flt>-2.4524383e+00</flt> <flt>2.1058227e+00</flt>
<flt>2.8982948e+00</flt> <flt>1.2037450e+00</flt> <flt>4.8772980e-01</flt>
<flt>-1.3695790e-01</flt> <flt>-3.8127004e-01</flt> <flt>-1.7796960e-01</flt>
<flt>-5.6986693e-02</flt> <flt>1.9101086e+00</flt> <flt>7.7833733e-02</flt>
<flt>2.6515287e-02</flt> <flt>1.8705164e-01</flt> <flt>-1.1154904e-01</flt>
<flt>1.6489219e-01</flt> <flt>-8.1013654e-02</flt> <flt>1.1533856e-01</flt>
<flt>3.3463937e-03</flt> <flt>3.1609998e-02</flt> <flt>1.2625823e-02</flt>
<flt>1.8336158e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.4869046e-04</flt>
<flt>5.2862792e-04</flt> <flt>5.0245676e-04</flt> <flt>1.3620417e-03</flt>
<flt>2.3795496e-03</flt> <flt>3.3834845e-03</flt> <flt>2.6845501e-03</flt>
<flt>3.3071782e-03</flt> <flt>4.3951653e-03</flt> <flt>6.5317383e-03</flt>
<flt>1.7836133e-03</flt> <flt>1.1127163e-02</flt> <flt>1.0141322e-02</flt>
<flt>1.1629755e-02</flt> <flt>6.6975011e-03</flt> <flt>2.7488828e-02</flt>
<flt>-3.6776835e-03</flt> <flt>5.2876651e-02</flt> <flt>-1.9248794e-02</flt>
<flt>4.8036263e-02</flt> <flt>-8.6579707e-02</flt> <flt>1.0185146e-01</flt>
<flt>-7.6391627e-03</flt> <flt>1.5821567e-01</flt> <flt>1.1451688e-01</flt>
<flt>1.2237923e-01</flt> <flt>8.2462879e-01</flt> <flt>6.9609791e-02</flt>
<flt>1.4904388e+00</flt> <flt>-2.6194973e-01</flt> <flt>1.0164657e+00</flt>
<flt>-1.0502727e-01</flt> <flt>4.0544936e-01</flt> <flt>8.7724842e-02</flt>
<flt>2.9803325e-02</flt> <flt>1.0794463e-01</flt> <flt>-1.1615289e-01</flt>
<flt>1.0001662e-01</flt> <flt>-1.3104353e-01</flt> <flt>7.8143638e-02</flt>
<flt>-5.2752413e-02</flt> <flt>5.4486089e-02</flt> <flt>-8.8855622e-03</flt>
<flt>1.5474211e-02</flt> <flt>4.2220990e-04</flt> <flt>7.0840565e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.7316363e-04</flt>
<flt>1.2526312e-03</flt> <flt>3.9284398e-03</flt> <flt>7.4446460e-03</flt>
<flt>7.0322860e-03</flt> <flt>-2.0381616e-02</flt> <flt>7.0658104e-03</flt>
<flt>-1.3545204e-01</flt> <flt>-3.4206966e-01</flt> <flt>-6.2479995e-01</flt>
<flt>-1.7770623e-01</flt> <flt>1.9282606e+00</flt> <flt>3.8468668e+00</flt>
<flt>9.1095286e+00</flt> <flt>7.0570115e-01</flt> <flt>-4.2449693e+00</flt>
<flt>-6.0459120e+00</flt> <flt>-2.6946166e+00</flt> <flt>-9.4432245e-01</flt>
<flt>4.3279281e-01</flt> <flt>7.6530290e-01</flt> <flt>2.8351702e-01</flt>
<flt>9.9115148e-02</flt> <flt>2.0924090e+00</flt> <flt>1.2191580e-01</flt>
<flt>4.4063754e-01</flt> <flt>1.2685677e-01</flt> <flt>3.7209280e-01</flt>
<flt>1.4234311e-01</flt> <flt>2.5235169e-01</flt> <flt>5.2960789e-02</flt>
<flt>1.0932749e-01</flt> <flt>3.3288245e-02</flt> <flt>7.5765360e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>4.3830134e-04</flt> <flt>2.0046519e-03</flt>
<flt>1.4465029e-03</flt> <flt>5.1799908e-03</flt> <flt>5.9754220e-03</flt>
<flt>1.2875087e-02</flt> <flt>2.9419606e-03</flt> <flt>1.4000047e-02</flt>
<flt>6.0421942e-03</flt> <flt>2.7051972e-02</flt> <flt>1.7197790e-03</flt>
<flt>4.3342014e-02</flt> <flt>3.1758547e-02</flt> <flt>3.9317425e-02</flt>
<flt>4.2027671e-02</flt> <flt>7.9247375e-02</flt> <flt>3.8318410e-02</flt>
<flt>1.1656807e-01</flt> <flt>1.4850134e-01</flt> <flt>1.4596236e-01</flt>
<flt>1.0281259e-01</flt> <flt>1.9509638e-01</flt> <flt>1.7458098e-01</flt>
<flt>4.9363767e-01</flt> <flt>1.3979835e-01</flt> <flt>6.2381985e-01</flt>
<flt>4.8855560e-02</flt> <flt>6.4968624e-01</flt> <flt>-2.8336820e-01</flt>
<flt>7.0282169e-01</flt> <flt>-1.1220448e-01</flt> <flt>6.1594833e-01</flt>
<flt>8.4692657e-02</flt> <flt>6.1294149e-01</flt> <flt>9.0588676e-02</flt>
<flt>2.5800814e-01</flt> <flt>9.1982890e-02</flt> <flt>1.6755302e-01</flt>
<flt>6.4515697e-02</flt> <flt>9.2285599e-02</flt> <flt>4.0394425e-02</flt>
<flt>9.8088966e-02</flt> <flt>2.1392378e-02</flt> <flt>5.2101046e-02</flt>
<flt>8.2041366e-03</flt> <flt>2.4160596e-02</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-9.1629827e-04</flt> <flt>-5.0809618e-03</flt>
<flt>-2.2157751e-02</flt> <flt>-4.1622635e-03</flt> <flt>6.8691711e-03</flt>
<flt>-1.5807578e-02</flt> <flt>7.7735523e-02</flt> <flt>8.8973738e-02</flt>
<flt>-5.9990082e-02</flt> <flt>-1.4156720e-01</flt> <flt>5.1091110e-02</flt>
<flt>-9.7606259e-01</flt> <flt>-1.4040104e+00</flt> <flt>-2.5109883e+00</flt>
<flt>-5.6381395e-03</flt> <flt>1.2712537e+00</flt> <flt>1.7863684e+00</flt>
<flt>7.0283911e-01</flt> <flt>2.7982723e-01</flt> <flt>-7.5864364e-02</flt>
<flt>-2.3561720e-01</flt> <flt>-1.0822319e-01</flt> <flt>-3.3136464e-02</flt>
<flt>1.8778613e+00</flt> <flt>1.1951645e-01</flt> <flt>1.0383453e+00</flt>
<flt>-1.4849702e-01</flt> <flt>7.1198198e-01</flt> <flt>-4.9041208e-02</flt>
<flt>1.5059370e-02</flt> <flt>1.1082241e-01</flt> <flt>-5.3598347e-02</flt>
<flt>9.1055849e-02</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.2030060e-04</flt>
<flt>1.7810541e-03</flt> <flt>9.0357816e-04</flt> <flt>4.3704124e-03</flt>
<flt>2.8185459e-03</flt> <flt>1.0560577e-02</flt> <flt>-3.5774602e-03</flt>
<flt>1.2527725e-02</flt> <flt>-9.0771919e-03</flt> <flt>2.6695393e-02</flt>
<flt>-9.4924517e-03</flt> <flt>4.9677986e-02</flt> <flt>-1.9505728e-02</flt>
<flt>3.5049524e-02</flt> <flt>-3.1097620e-03</flt> <flt>4.7976028e-02</flt>
<flt>6.1793201e-02</flt> <flt>-1.0094255e-02</flt> <flt>4.4758114e-01</flt>
<flt>2.9991350e-02</flt> <flt>8.2226977e-01</flt> <flt>-9.1756168e-02</flt>
<flt>1.1411743e+00</flt> <flt>-1.1431448e-01</flt> <flt>8.6036884e-01</flt>
<flt>-1.6982212e-01</flt> <flt>1.6887787e-01</flt> <flt>2.1841917e-01</flt>
<flt>4.9833982e-03</flt> <flt>1.8136804e-01</flt> <flt>-1.3540870e-01</flt>
<flt>1.0881122e-01</flt> <flt>-3.6073889e-02</flt> <flt>8.2728060e-02</flt>
<flt>9.5945993e-03</flt> <flt>4.8741906e-02</flt> <flt>2.3422192e-02</flt>
<flt>2.8934165e-02</flt> <flt>2.0594171e-02</flt> <flt>1.0384527e-02</flt>
<flt>1.0746897e-02</flt> <flt>1.3062845e-02</flt> <flt>4.5702476e-03</flt>
<flt>8.4443612e-03</flt> <flt>1.5886334e-03</flt> <flt>4.2642351e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-2.5148605e-03</flt>
<flt>-1.1264515e-02</flt> <flt>-4.9798736e-02</flt> <flt>-4.5897172e-02</flt>
<flt>-9.7696624e-02</flt> <flt>-1.0299560e-01</flt> <flt>-1.3848173e-01</flt>
<flt>8.3030439e-01</flt> <flt>2.1559719e+00</flt> <flt>4.9009974e+00</flt>
<flt>4.1586532e+00</flt> <flt>1.8624572e+00</flt> <flt>-9.2433808e+00</flt>
<flt>-3.6942312e+00</flt> <flt>-2.6178878e+00</flt> <flt>3.2298189e-01</flt>
<flt>8.2707124e-01</flt> <flt>3.9442535e-01</flt> <flt>1.6813393e-01</flt>
<flt>-3.4936329e-02</flt> <flt>-9.2309670e-02</flt> <flt>-4.0136013e-02</flt>
<flt>-1.3565906e-02</flt> <flt>1.9845475e+00</flt> <flt>-7.9083149e-02</flt>
<flt>5.3648600e-01</flt> <flt>4.0653262e-03</flt> <flt>4.5561572e-01</flt>
<flt>1.3319235e-01</flt> <flt>1.9864863e-01</flt> <flt>1.0400784e-01</flt>
<flt>1.2591793e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>7.9345230e-04</flt>
<flt>3.6662814e-03</flt> <flt>2.6966781e-03</flt> <flt>9.6397263e-03</flt>
<flt>1.1100586e-02</flt> <flt>2.3841813e-02</flt> <flt>6.0888477e-03</flt>
<flt>2.5885178e-02</flt> <flt>1.4875059e-02</flt> <flt>4.8413898e-02</flt>
<flt>7.8380802e-03</flt> <flt>7.4370655e-02</flt> <flt>8.3361244e-02</flt>
<flt>7.1192353e-02</flt> <flt>1.0307881e-01</flt> <flt>1.3550385e-01</flt>
<flt>5.2104557e-02</flt> <flt>2.0091563e-01</flt> <flt>1.8085381e-01</flt>
<flt>3.7498397e-01</flt> <flt>-4.4284634e-03</flt> <flt>5.3398557e-01</flt>
<flt>-1.2024418e-02</flt> <flt>5.9296499e-01</flt> <flt>-1.2934330e-01</flt>
<flt>7.4596665e-01</flt> <flt>1.9952715e-01</flt> <flt>5.4974323e-01</flt>
<flt>2.0489718e-01</flt> <flt>4.7893563e-01</flt> <flt>1.3176829e-01</flt>
<flt>1.9173215e-01</flt> <flt>9.9636594e-02</flt> <flt>2.2606222e-01</flt>
<flt>5.3859416e-02</flt> <flt>1.6257818e-01</flt> <flt>2.2515108e-02</flt>
<flt>1.0079162e-01</flt> <flt>3.8584660e-03</flt> <flt>5.3756058e-02</flt>
<flt>7.0458360e-03</flt> <flt>5.2303081e-02</flt> <flt>7.9844130e-03</flt>
<flt>2.6574361e-02</flt> <flt>4.0634118e-03</flt> <flt>1.3133669e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-1.8763950e-03</flt>
<flt>-9.2087670e-03</flt> <flt>-3.7039422e-02</flt> <flt>4.3205291e-03</flt>
<flt>6.4639641e-02</flt> <flt>4.2474211e-02</flt> <flt>2.7992879e-01</flt>
<flt>-4.5257002e-02</flt> <flt>-7.7108406e-01</flt> <flt>-2.3817923e+00</flt>
<flt>-1.3270833e+00</flt> <flt>6.1606463e-02</flt> <flt>2.9908935e+00</flt>
<flt>8.9539808e-01</flt> <flt>7.1554683e-01</flt> <flt>-1.9268050e-01</flt>
<flt>-3.9322934e-01</flt> <flt>-2.4197283e-01</flt> <flt>-7.4758269e-02</flt>
<flt>4.4871265e-02</flt> <flt>4.3467478e-02</flt> <flt>5.4509804e-03</flt>
<flt>3.7360423e-03</flt> <flt>2.1845738e+00</flt> <flt>1.5004312e-01</flt>
<flt>1.1864204e+00</flt> <flt>-2.0250883e-01</flt> <flt>8.6512774e-02</flt>
<flt>1.9016438e-01</flt> <flt>-5.0817703e-02</flt> <flt>1.4054426e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>4.7214066e-04</flt> <flt>3.0327801e-03</flt>
<flt>1.3635943e-03</flt> <flt>7.6408655e-03</flt> <flt>3.4217258e-03</flt>
<flt>1.8317560e-02</flt> <flt>-9.0057866e-03</flt> <flt>2.2379241e-02</flt>
<flt>-1.6916226e-02</flt> <flt>4.4869184e-02</flt> <flt>-1.3490346e-02</flt>
<flt>8.0470411e-02</flt> <flt>-9.0323774e-03</flt> <flt>5.7122121e-02</flt>
<flt>3.3617304e-02</flt> <flt>5.5780398e-02</flt> <flt>1.5006920e-01</flt>
<flt>-1.9337983e-03</flt> <flt>7.3072628e-01</flt> <flt>5.8488306e-02</flt>
<flt>1.5302490e+00</flt> <flt>-8.5574926e-02</flt> <flt>1.3070390e+00</flt>
<flt>-3.4169498e-01</flt> <flt>6.1020893e-01</flt> <flt>6.3310416e-03</flt>
<flt>9.0642083e-02</flt> <flt>2.2341219e-01</flt> <flt>-1.2735533e-01</flt>
<flt>1.3198844e-01</flt> <flt>-1.8794853e-01</flt> <flt>1.1106701e-01</flt>
<flt>-5.7120320e-02</flt> <flt>7.5367328e-02</flt> <flt>8.3128113e-03</flt>
<flt>4.0233217e-02</flt> <flt>2.9623351e-02</flt> <flt>2.0073254e-02</flt>
<flt>2.7855626e-02</flt> <flt>5.1886363e-03</flt> <flt>1.3571505e-02</flt>
<flt>9.2244614e-03</flt> <flt>4.9196976e-03</flt> <flt>7.1273972e-03</flt>
<flt>1.4853718e-03</flt> <flt>3.6182425e-03</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-6.0853098e-03</flt> <flt>-2.4099679e-02</flt>
<flt>-9.9980423e-02</flt> <flt>-8.1613273e-02</flt> <flt>-1.1773961e-01</flt>
<flt>-6.7038223e-02</flt> <flt>-6.2601807e-02</flt> <flt>1.5171518e+00</flt>
<flt>3.6672654e+00</flt> <flt>6.9129285e+00</flt> <flt>5.5684595e+00</flt>
<flt>-3.3750435e+00</flt> <flt>-8.3189099e+00</flt> <flt>-4.1180867e+00</flt>
<flt>-1.8116601e+00</flt> <flt>5.9906088e-01</flt> <flt>1.1544752e+00</flt>
<flt>5.3416490e-01</flt> <flt>2.1289260e-01</flt> <flt>-6.1422355e-02</flt>
<flt>-1.3618698e-01</flt> <flt>-5.5876843e-02</flt> <flt>-1.9050539e-02</flt>
<flt>1.9931454e+00</flt> <flt>-6.8760522e-02</flt> <flt>5.1930336e-01</flt>
<flt>7.6123750e-02</flt> <flt>2.8037729e-01</flt> <flt>8.7642702e-02</flt>
<flt>1.6777564e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.1070347e-03</flt>
<flt>4.5836741e-03</flt> <flt>3.7022902e-03</flt> <flt>1.1895275e-02</flt>
<flt>1.5940881e-02</flt> <flt>2.8868480e-02</flt> <flt>1.2415397e-02</flt>
<flt>3.0284152e-02</flt> <flt>2.1095972e-02</flt> <flt>5.9452788e-02</flt>
<flt>7.9761043e-03</flt> <flt>1.0104171e-01</flt> <flt>7.6983560e-02</flt>
<flt>9.7265409e-02</flt> <flt>7.0051165e-02</flt> <flt>1.7244163e-01</flt>
<flt>6.7352724e-02</flt> <flt>4.1565359e-01</flt> <flt>1.2541178e-01</flt>
<flt>3.2822622e-01</flt> <flt>4.0056099e-02</flt> <flt>6.0474573e-01</flt>
<flt>-4.2036697e-01</flt> <flt>9.4298867e-01</flt> <flt>-1.5721762e-02</flt>
<flt>5.6784293e-01</flt> <flt>1.6477539e-01</flt> <flt>4.3963266e-01</flt>
<flt>1.1056212e-01</flt> <flt>2.0263340e-01</flt> <flt>1.0372988e-01</flt>
<flt>1.4266916e-01</flt> <flt>7.6178331e-02</flt> <flt>1.6892350e-01</flt>
<flt>3.8030166e-02</flt> <flt>1.1380760e-01</flt> <flt>1.4554642e-02</flt>
<flt>7.0477499e-02</flt> <flt>1.7585984e-03</flt> <flt>3.9033507e-02</flt>
<flt>4.7167036e-03</flt> <flt>3.7772636e-02</flt> <flt>5.5835606e-03</flt>
<flt>1.8935376e-02</flt> <flt>2.8478735e-03</flt> <flt>9.2535320e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.8508417e-04</flt>
<flt>-3.6311951e-03</flt> <flt>-2.0024036e-02</flt> <flt>1.5494217e-02</flt>
<flt>2.5808314e-02</flt> <flt>-1.0712309e-01</flt> <flt>1.0869024e-01</flt>
<flt>-2.0742370e-01</flt> <flt>-1.2236958e+00</flt> <flt>-2.0325154e+00</flt>
<flt>-1.0327918e-01</flt> <flt>2.0558848e+00</flt> <flt>1.9419026e+00</flt>
<flt>8.2533235e-01</flt> <flt>5.0208165e-01</flt> <flt>-1.6619805e-01</flt>
<flt>-3.2275690e-01</flt> <flt>-1.9060884e-01</flt> <flt>-5.9618554e-02</flt>
<flt>3.5133876e-02</flt> <flt>3.6123393e-02</flt> <flt>6.0634702e-03</flt>
<flt>3.4590580e-03</flt> <flt>1.8867627e+00</flt> <flt>1.2161236e-01</flt>
<flt>2.9268155e-01</flt> <flt>1.6237625e-01</flt> <flt>6.6942541e-02</flt>
<flt>1.8611863e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.0340975e-04</flt>
<flt>4.4316100e-03</flt> <flt>1.5670293e-03</flt> <flt>1.1621971e-02</flt>
<flt>2.5549085e-03</flt> <flt>2.9504170e-02</flt> <flt>-1.8833146e-02</flt>
<flt>3.7106361e-02</flt> <flt>-1.9645066e-02</flt> <flt>6.8948418e-02</flt>
<flt>-1.0170773e-02</flt> <flt>9.0770366e-02</flt> <flt>7.3900518e-02</flt>
<flt>6.5099831e-02</flt> <flt>1.8726327e-01</flt> <flt>1.0740677e-01</flt>
<flt>2.6741093e-01</flt> <flt>-9.5905653e-03</flt> <flt>1.0731592e+00</flt>
<flt>2.5750736e-01</flt> <flt>1.2246752e+00</flt> <flt>-3.2149047e-01</flt>
<flt>9.5990038e-01</flt> <flt>-7.6014225e-02</flt> <flt>4.3912638e-01</flt>
<flt>1.0135142e-01</flt> <flt>4.7022393e-02</flt> <flt>1.4439827e-01</flt>
<flt>-9.6620633e-02</flt> <flt>1.1827526e-01</flt> <flt>-1.3245521e-01</flt>
<flt>9.3801904e-02</flt> <flt>-3.6527884e-02</flt> <flt>6.9154479e-02</flt>
<flt>8.8104225e-03</flt> <flt>3.5855395e-02</flt> <flt>2.3085975e-02</flt>
<flt>1.7863451e-02</flt> <flt>2.1132273e-02</flt> <flt>6.1830256e-03</flt>
<flt>1.0538198e-02</flt> <flt>9.1503855e-03</flt> <flt>4.0095299e-03</flt>
<flt>6.4040651e-03</flt> <flt>1.2602400e-03</flt> <flt>3.1881912e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-1.3481560e-02</flt>
<flt>-4.6816735e-02</flt> <flt>-1.8052590e-01</flt> <flt>-1.1383156e-01</flt>
<flt>-9.1442314e-04</flt> <flt>2.7699283e-01</flt> <flt>5.1781825e-01</flt>
<flt>2.1570678e+00</flt> <flt>2.9839171e+00</flt> <flt>6.0331975e+00</flt>
<flt>-3.2712644e-01</flt> <flt>-3.7740467e+00</flt> <flt>-6.0088678e+00</flt>
<flt>-2.6762280e+00</flt> <flt>-1.2162545e+00</flt> <flt>4.6255615e-01</flt>
<flt>8.4462312e-01</flt> <flt>3.8657889e-01</flt> <flt>1.5286850e-01</flt>
<flt>-4.5180424e-02</flt> <flt>-1.0118107e-01</flt> <flt>-4.1745772e-02</flt>
<flt>-1.4120175e-02</flt> <flt>1.7722761e+00</flt> <flt>5.1992977e-02</flt>
<flt>3.9730098e-01</flt> <flt>5.7123846e-02</flt> <flt>2.9032877e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.9168192e-03</flt> <flt>7.4054003e-03</flt>
<flt>6.2236950e-03</flt> <flt>1.8591379e-02</flt> <flt>2.8995003e-02</flt>
<flt>4.7862987e-02</flt> <flt>2.6075725e-02</flt> <flt>4.8860133e-02</flt>
<flt>4.0167347e-02</flt> <flt>9.7465112e-02</flt> <flt>7.3281646e-03</flt>
<flt>1.6377802e-01</flt> <flt>7.5997170e-02</flt> <flt>1.5115099e-01</flt>
<flt>8.5696972e-02</flt> <flt>4.2817176e-01</flt> <flt>3.6160621e-02</flt>
<flt>4.9560307e-01</flt> <flt>2.9221661e-01</flt> <flt>4.0003089e-01</flt>
<flt>-3.2123360e-01</flt> <flt>7.9210987e-01</flt> <flt>-1.1482692e-01</flt>
<flt>5.3822009e-01</flt> <flt>3.6292200e-02</flt> <flt>5.2042894e-01</flt>
<flt>8.2573444e-02</flt> <flt>2.0855219e-01</flt> <flt>8.3587427e-02</flt>
<flt>1.5247305e-01</flt> <flt>7.2885777e-02</flt> <flt>9.5508928e-02</flt>
<flt>5.2398779e-02</flt> <flt>1.1368551e-01</flt> <flt>2.5623884e-02</flt>
<flt>7.6310202e-02</flt> <flt>8.8352818e-03</flt> <flt>4.5261113e-02</flt>
<flt>7.1222046e-04</flt> <flt>2.6143792e-02</flt> <flt>2.9598101e-03</flt>
<flt>2.5217265e-02</flt> <flt>3.6553874e-03</flt> <flt>1.2561331e-02</flt>
<flt>1.8752612e-03</flt> <flt>6.1149438e-03</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>3.9407320e-03</flt> <flt>3.3818382e-03</flt>
<flt>-6.8368719e-03</flt> <flt>3.3555985e-02</flt> <flt>-3.5235081e-02</flt>
<flt>-3.1885644e-01</flt> <flt>-9.0043862e-02</flt> <flt>-7.2537849e-01</flt>
<flt>-1.0348984e+00</flt> <flt>-1.2346555e+00</flt> <flt>1.1995452e+00</flt>
<flt>1.1711310e+00</flt> <flt>1.3100429e+00</flt> <flt>6.6311469e-01</flt>
<flt>3.2512641e-01</flt> <flt>-1.2027905e-01</flt> <flt>-2.3426488e-01</flt>
<flt>-1.3714719e-01</flt> <flt>-4.3072708e-02</flt> <flt>2.4496240e-02</flt>
<flt>2.6329680e-02</flt> <flt>5.0267187e-03</flt> <flt>2.6522784e-03</flt>
<flt>2.2411296e+00</flt> <flt>-2.3145412e-02</flt> <flt>9.9239088e-01</flt>
<flt>-1.8118264e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-1.4270345e-03</flt>
<flt>4.8825223e-03</flt> <flt>-3.5250903e-03</flt> <flt>1.6372469e-02</flt>
<flt>-3.1591467e-02</flt> <flt>4.8376837e-02</flt> <flt>-9.7837460e-02</flt>
<flt>7.5921905e-02</flt> <flt>-5.1802635e-02</flt> <flt>6.4115964e-02</flt>
<flt>5.0806986e-02</flt> <flt>-3.2689125e-02</flt> <flt>6.5281243e-01</flt>
<flt>-5.4116890e-02</flt> <flt>1.3922518e+00</flt> <flt>-9.6726327e-02</flt>
<flt>9.0561711e-01</flt> <flt>-3.0923313e-01</flt> <flt>4.5195661e-01</flt>
<flt>3.2532154e-01</flt> <flt>2.2989901e-01</flt> <flt>1.3424548e-01</flt>
<flt>6.6396446e-02</flt> <flt>6.7225241e-02</flt> <flt>1.2284055e-02</flt>
<flt>8.4062544e-02</flt> <flt>1.4203746e-02</flt> <flt>5.3896727e-02</flt>
<flt>1.6912054e-03</flt> <flt>4.3534299e-02</flt> <flt>-1.0862815e-03</flt>
<flt>2.3843857e-02</flt> <flt>4.9057695e-03</flt> <flt>2.4481463e-02</flt>
<flt>5.1460955e-03</flt> <flt>1.5778058e-02</flt> <flt>3.9158209e-03</flt>
<flt>9.2316867e-03</flt> <flt>2.2785943e-03</flt> <flt>4.7576607e-03</flt>
<flt>1.5355880e-03</flt> <flt>4.9230608e-03</flt> <flt>9.9010516e-04</flt>
<flt>2.6514239e-03</flt> <flt>4.2873270e-04</flt> <flt>1.3042082e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-6.3619191e-02</flt>
<flt>-1.8302673e-01</flt> <flt>-6.2004169e-01</flt> <flt>-2.2775762e-01</flt>
<flt>1.2418975e+00</flt> <flt>3.3704836e+00</flt> <flt>5.3197145e+00</flt>
<flt>3.4953730e+00</flt> <flt>-5.9147756e+00</flt> <flt>-4.4408659e+00</flt>
<flt>-2.9109827e+00</flt> <flt>-6.2359125e-01</flt> <flt>-1.7411286e-01</flt>
<flt>-1.0233795e-01</flt> <flt>1.2665033e-02</flt> <flt>3.4108224e-02</flt>
<flt>4.6009282e-02</flt> <flt>1.5305141e-02</flt> <flt>7.0836650e-03</flt>
<flt>-9.9792747e-04</flt> <flt>-6.1937108e-03</flt> <flt>-3.4571202e-03</flt>
<flt>-1.0131962e-03</flt> <flt>1.8163944e+00</flt> <flt>-1.1514069e-01</flt>
<flt>4.9281835e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.6928176e-03</flt>
<flt>1.7605109e-02</flt> <flt>1.5136827e-02</flt> <flt>4.4311176e-02</flt>
<flt>6.6200149e-02</flt> <flt>1.0380849e-01</flt> <flt>5.9457137e-02</flt>
<flt>1.0567985e-01</flt> <flt>4.7473778e-02</flt> <flt>1.8760759e-01</flt>
<flt>2.1614380e-03</flt> <flt>5.0057610e-01</flt> <flt>8.4484111e-04</flt>
<flt>4.4433509e-01</flt> <flt>3.3129061e-03</flt> <flt>5.3731076e-01</flt>
<flt>-3.3624130e-01</flt> <flt>7.6532671e-01</flt> <flt>2.0156873e-01</flt>
<flt>2.7229107e-01</flt> <flt>1.7036459e-01</flt> <flt>3.9682062e-01</flt>
<flt>9.0079205e-02</flt> <flt>1.6704218e-01</flt> <flt>7.3282808e-02</flt>
<flt>1.7395764e-01</flt> <flt>4.6982830e-02</flt> <flt>1.1912598e-01</flt>
<flt>1.9941091e-02</flt> <flt>7.8984186e-02</flt> <flt>6.8511502e-03</flt>
<flt>4.9397082e-02</flt> <flt>1.3773423e-02</flt> <flt>5.2397034e-02</flt>
<flt>1.0927125e-02</flt> <flt>3.4436105e-02</flt> <flt>6.9367554e-03</flt>
<flt>2.0417954e-02</flt> <flt>3.4526466e-03</flt> <flt>1.0799427e-02</flt>
<flt>2.6954321e-03</flt> <flt>1.0901287e-02</flt> <flt>1.9935067e-03</flt>
<flt>5.7339611e-03</flt> <flt>9.0700935e-04</flt> <flt>2.8172678e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.2712700e-02</flt>
<flt>1.3630091e-02</flt> <flt>-1.0520629e-02</flt> <flt>1.6582199e-02</flt>
<flt>-3.5401088e-01</flt> <flt>-1.4980576e+00</flt> <flt>-1.5153729e+00</flt>
<flt>4.4774508e-01</flt> <flt>3.0293622e+00</flt> <flt>7.6828467e-01</flt>
<flt>6.2067871e-01</flt> <flt>6.2040963e-02</flt> <flt>-4.2877486e-01</flt>
<flt>-2.2386481e-01</flt> <flt>-8.3991555e-02</flt> <flt>2.0312510e-02</flt>
<flt>3.9726988e-02</flt> <flt>7.4454289e-03</flt> <flt>7.4305997e-03</flt>
<flt>2.6297885e-03</flt> <flt>-5.1522135e-03</flt> <flt>-4.4100934e-03</flt>
<flt>-1.1399077e-03</flt> <flt>2.1352325e+00</flt> <flt>-1.9460659e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>4.1944468e-04</flt> <flt>5.2505709e-03</flt>
<flt>5.0610061e-03</flt> <flt>2.2313576e-02</flt> <flt>1.4370537e-02</flt>
<flt>4.8332342e-02</flt> <flt>1.7388389e-02</flt> <flt>5.5061080e-02</flt>
<flt>1.5406546e-01</flt> <flt>5.8570497e-02</flt> <flt>1.8379869e-01</flt>
<flt>-1.2458737e-01</flt> <flt>1.2575587e+00</flt> <flt>8.8675527e-02</flt>
<flt>1.2017927e+00</flt> <flt>-3.3955915e-01</flt> <flt>5.9188692e-01</flt>
<flt>-3.0708464e-02</flt> <flt>2.6237750e-01</flt> <flt>2.6204083e-01</flt>
<flt>2.8615849e-02</flt> <flt>7.9978528e-02</flt> <flt>-4.2659143e-02</flt>
<flt>7.5714648e-02</flt> <flt>-2.8602736e-02</flt> <flt>6.4628000e-02</flt>
<flt>8.4393724e-03</flt> <flt>3.2558661e-02</flt> <flt>1.1587945e-02</flt>
<flt>2.4676886e-02</flt> <flt>1.2740397e-02</flt> <flt>1.1697254e-02</flt>
<flt>8.1675792e-03</flt> <flt>1.4800127e-02</flt> <flt>3.6399160e-03</flt>
<flt>1.0303928e-02</flt> <flt>1.0627372e-03</flt> <flt>6.3378549e-03</flt>
<flt>-1.7104193e-04</flt> <flt>3.6068462e-03</flt> <flt>2.7410159e-04</flt>
<flt>3.4432114e-03</flt> <flt>4.6522531e-04</flt> <flt>1.6972672e-03</flt>
<flt>2.5044148e-04</flt> <flt>8.2901073e-04</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-2.0328542e-02</flt> <flt>-4.0473974e-02</flt>
<flt>-2.9010742e-02</flt> <flt>3.9898780e-01</flt> <flt>2.2612191e+00</flt>
<flt>3.0625549e+00</flt> <flt>6.0259564e+00</flt> <flt>-2.6135324e+00</flt>
<flt>-5.3768564e+00</flt> <flt>-4.3108797e+00</flt> <flt>-1.5106499e+00</flt>
<flt>-9.9577739e-02</flt> <flt>4.2951123e-01</flt> <flt>1.8223839e-01</flt>
<flt>1.2421746e-01</flt> <flt>-1.8588103e-02</flt> <flt>-4.6598656e-02</flt>
<flt>-2.6273879e-02</flt> <flt>-9.3800927e-03</flt> <flt>3.8599908e-03</flt>
<flt>5.0237076e-03</flt> <flt>1.2669190e-03</flt> <flt>5.6754806e-04</flt>
<flt>1.8791262e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.8091705e-03</flt>
<flt>2.6320192e-02</flt> <flt>1.7871179e-02</flt> <flt>6.6356949e-02</flt>
<flt>6.8311217e-02</flt> <flt>1.5161975e-01</flt> <flt>1.3972281e-02</flt>
<flt>1.6721058e-01</flt> <flt>2.3978128e-02</flt> <flt>4.6878195e-01</flt>
<flt>-6.0336640e-02</flt> <flt>5.8514484e-01</flt> <flt>1.1149300e-01</flt>
<flt>4.9741731e-01</flt> <flt>-4.3752775e-01</flt> <flt>7.6871966e-01</flt>
<flt>-8.5794094e-02</flt> <flt>4.6450541e-01</flt> <flt>2.0353126e-01</flt>
<flt>2.4984342e-01</flt> <flt>1.0458410e-01</flt> <flt>1.5619199e-01</flt>
<flt>8.6022070e-02</flt> <flt>1.1069922e-01</flt> <flt>6.1036128e-02</flt>
<flt>1.1915797e-01</flt> <flt>3.0722989e-02</flt> <flt>7.8811653e-02</flt>
<flt>1.0008223e-02</flt> <flt>5.4143928e-02</flt> <flt>8.4481455e-04</flt>
<flt>3.4706373e-02</flt> <flt>7.9705585e-03</flt> <flt>3.5980635e-02</flt>
<flt>7.3251259e-03</flt> <flt>2.3258639e-02</flt> <flt>5.1173203e-03</flt>
<flt>1.3646136e-02</flt> <flt>2.8216038e-03</flt> <flt>7.1666564e-03</flt>
<flt>2.0391418e-03</flt> <flt>7.3141277e-03</flt> <flt>1.4010803e-03</flt>
<flt>3.8878566e-03</flt> <flt>6.2118882e-04</flt> <flt>1.9093659e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-1.0690210e-02</flt>
<flt>-8.2770345e-02</flt> <flt>-3.4902307e-01</flt> <flt>-2.7532343e-01</flt>
<flt>-1.0290945e+00</flt> <flt>-1.3437690e+00</flt> <flt>-6.1726926e-01</flt>
<flt>2.4712820e+00</flt> <flt>1.7510657e+00</flt> <flt>6.8845057e-01</flt>
<flt>5.5534734e-01</flt> <flt>-8.8403950e-02</flt> <flt>-4.4921176e-01</flt>
<flt>-2.0925740e-01</flt> <flt>-8.7607068e-02</flt> <flt>2.6398620e-02</flt>
<flt>4.9028158e-02</flt> <flt>1.5456095e-02</flt> <flt>8.9830025e-03</flt>
<flt>4.3263473e-04</flt> <flt>-6.1582813e-03</flt> <flt>-4.0108008e-03</flt>
<flt>-1.1278781e-03</flt> <flt>4.3278112e-01</flt> <flt>3.8863151e-01</flt>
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
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>-8.9666996e-01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>8.3851251e-01</flt> <flt>0.0000000e+00</flt>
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
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-2.9195292e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.3414011e-01</flt> <flt>3.1954306e-01</flt> <flt>0.0000000e+00</flt>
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
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-2.3830093e-01</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.0034541e+00</flt> <flt>0.0000000e+00</flt>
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
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-8.0321630e-01</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>4.6766281e-01</flt> <flt>1.0079881e-01</flt>
<flt>4.4101385e-03</flt> <flt>5.4611394e-03</flt> <flt>2.7546551e-02</flt>
<flt>8.1419351e-03</flt> <flt>3.4271912e-02</flt> <flt>-5.2427734e-04</flt>
<flt>2.7451124e-02</flt> <flt>5.0278937e-03</flt> <flt>1.1160885e-02</flt>
<flt>9.9747479e-03</flt> <flt>3.6022296e-03</flt> <flt>5.9105869e-03</flt>
<flt>-2.2321294e-05</flt> <flt>4.6032836e-03</flt> <flt>-1.0600422e-03</flt>
<flt>2.9808866e-03</flt> <flt>7.6999973e-04</flt> <flt>1.2091829e-03</flt>
<flt>2.6761744e-04</flt> <flt>1.3254241e-03</flt> <flt>2.0328655e-04</flt>
<flt>7.4731980e-04</flt> <flt>2.3671135e-04</flt> <flt>7.4156853e-04</flt>
<flt>1.8013614e-04</flt> <flt>4.5277384e-04</flt> <flt>9.9239323e-05</flt>
<flt>3.0330392e-04</flt> <flt>5.4255415e-05</flt> <flt>1.8980955e-04</flt>
<flt>6.4968295e-05</flt> <flt>2.0711434e-04</flt> <flt>4.4057402e-05</flt>
<flt>1.3695965e-04</flt> <flt>2.4506144e-05</flt> <flt>8.1389429e-05</flt>
<flt>1.0441408e-05</flt> <flt>4.4003185e-05</flt> <flt>9.2913593e-06</flt>
<flt>4.3861614e-05</flt> <flt>7.5695596e-06</flt> <flt>2.2742267e-05</flt>
<flt>3.5453855e-06</flt> <flt>1.1149727e-05</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.2084427e+00</flt> <flt>5.0901258e-02</flt>
<flt>2.0723357e-01</flt> <flt>4.7270558e-03</flt> <flt>-9.5958449e-02</flt>
<flt>-1.5272372e-01</flt> <flt>-6.0233262e-02</flt> <flt>-1.8053491e-02</flt>
<flt>9.6736148e-03</flt> <flt>2.1753607e-03</flt> <flt>3.8875155e-03</flt>
<flt>8.5005399e-04</flt> <flt>-6.9564368e-04</flt> <flt>-3.6506691e-04</flt>
<flt>-1.1771191e-04</flt> <flt>3.3712736e-07</flt> <flt>5.9261890e-06</flt>
<flt>-4.2449695e-05</flt> <flt>1.7954587e-06</flt> <flt>1.9411682e-05</flt>
<flt>-2.5511044e-06</flt> <flt>-1.0531745e-05</flt> <flt>-2.0843096e-06</flt>
<flt>1.0511162e+00</flt> <flt>7.3964776e-03</flt> <flt>3.1507385e-02</flt>
<flt>2.1917269e-02</flt> <flt>4.7907443e-02</flt> <flt>-2.5073454e-02</flt>
<flt>6.6749542e-02</flt> <flt>-4.0855193e-03</flt> <flt>5.7923607e-02</flt>
<flt>-1.9662192e-03</flt> <flt>5.4842936e-02</flt> <flt>6.5146728e-03</flt>
<flt>1.8529469e-02</flt> <flt>2.1795679e-03</flt> <flt>1.6707784e-02</flt>
<flt>3.5340135e-04</flt> <flt>1.0341039e-02</flt> <flt>5.7988738e-03</flt>
<flt>6.5611522e-03</flt> <flt>2.9074144e-03</flt> <flt>5.3697777e-03</flt>
<flt>1.7102456e-03</flt> <flt>3.0936751e-03</flt> <flt>1.2450337e-03</flt>
<flt>3.2538040e-03</flt> <flt>7.8917499e-04</flt> <flt>2.0830368e-03</flt>
<flt>3.2436734e-04</flt> <flt>1.4391526e-03</flt> <flt>1.1350149e-04</flt>
<flt>8.9524677e-04</flt> <flt>2.4574457e-04</flt> <flt>9.4771230e-04</flt>
<flt>1.9748919e-04</flt> <flt>6.1882355e-04</flt> <flt>1.2689349e-04</flt>
<flt>3.6517032e-04</flt> <flt>6.4334178e-05</flt> <flt>1.9379639e-04</flt>
<flt>4.9487926e-05</flt> <flt>1.9599145e-04</flt> <flt>3.6090318e-05</flt>
<flt>1.0319609e-04</flt> <flt>1.6335826e-05</flt> <flt>5.0655952e-05</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-8.1885536e-01</flt>
<flt>-5.5618597e-02</flt> <flt>-8.2244349e-02</flt> <flt>1.0011654e-01</flt>
<flt>5.9617188e-02</flt> <flt>8.1505967e-03</flt> <flt>2.5689951e-02</flt>
<flt>3.1471276e-02</flt> <flt>1.3639768e-02</flt> <flt>-7.9328224e-03</flt>
<flt>1.4480727e-03</flt> <flt>-2.0431046e-03</flt> <flt>-7.4566220e-03</flt>
<flt>-3.6806305e-03</flt> <flt>-1.2138802e-03</flt> <flt>4.6297405e-04</flt>
<flt>7.9556667e-04</flt> <flt>1.6583006e-04</flt> <flt>1.4131123e-04</flt>
<flt>3.9550113e-05</flt> <flt>-1.0531168e-04</flt> <flt>-8.3801049e-05</flt>
<flt>-2.1995424e-05</flt> <flt>7.5033007e-01</flt> <flt>2.3918476e-01</flt>
<flt>6.9742402e-02</flt> <flt>2.0753790e-02</flt> <flt>1.1424651e-01</flt>
<flt>-3.6638097e-03</flt> <flt>9.0227920e-02</flt> <flt>9.6481029e-03</flt>
<flt>3.7161119e-02</flt> <flt>2.6091243e-02</flt> <flt>1.5788190e-02</flt>
<flt>2.6342061e-02</flt> <flt>1.8518567e-03</flt> <flt>1.3888173e-02</flt>
<flt>-2.6917920e-03</flt> <flt>9.6682957e-03</flt> <flt>2.7529979e-03</flt>
<flt>4.2314428e-03</flt> <flt>8.0924799e-04</flt> <flt>4.4002920e-03</flt>
<flt>5.2046694e-04</flt> <flt>2.5183203e-03</flt> <flt>6.8919072e-04</flt>
<flt>2.4674395e-03</flt> <flt>5.8861426e-04</flt> <flt>1.4931441e-03</flt>
<flt>3.4286654e-04</flt> <flt>1.0015177e-03</flt> <flt>2.0233702e-04</flt>
<flt>6.2024477e-04</flt> <flt>2.2324869e-04</flt> <flt>6.8211993e-04</flt>
<flt>1.4622449e-04</flt> <flt>4.5253612e-04</flt> <flt>7.8635074e-05</flt>
<flt>2.6951048e-04</flt> <flt>3.1783720e-05</flt> <flt>1.4620997e-04</flt>
<flt>2.9498701e-05</flt> <flt>1.4530305e-04</flt> <flt>2.4713808e-05</flt>
<flt>7.5092724e-05</flt> <flt>1.1667197e-05</flt> <flt>3.6807627e-05</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>6.5349756e-02</flt>
<flt>4.7411781e-01</flt> <flt>5.5959145e-01</flt> <flt>1.7980347e-01</flt>
<flt>-2.7030721e-01</flt> <flt>-4.8229936e-01</flt> <flt>-2.2634975e-01</flt>
<flt>-6.7968080e-02</flt> <flt>2.3262343e-02</flt> <flt>3.5993145e-04</flt>
<flt>1.0712822e-02</flt> <flt>2.8957131e-03</flt> <flt>-1.1932721e-03</flt>
<flt>-7.2249067e-04</flt> <flt>-1.1620618e-04</flt> <flt>-5.9798810e-05</flt>
<flt>-1.0932401e-04</flt> <flt>-2.0226221e-04</flt> <flt>-1.8749210e-05</flt>
<flt>7.1273861e-05</flt> <flt>6.4028568e-06</flt> <flt>-2.8997998e-05</flt>
<flt>-4.8572014e-06</flt> <flt>1.5025153e+00</flt> <flt>2.8709898e-02</flt>
<flt>1.0381771e-01</flt> <flt>-3.9033979e-02</flt> <flt>1.3514993e-01</flt>
<flt>-4.5688326e-02</flt> <flt>1.4468953e-01</flt> <flt>-1.3651607e-02</flt>
<flt>1.2327260e-01</flt> <flt>2.4065781e-02</flt> <flt>6.8084161e-02</flt>
<flt>9.1224254e-03</flt> <flt>3.8671613e-02</flt> <flt>3.3023026e-03</flt>
<flt>2.6149392e-02</flt> <flt>1.5823689e-02</flt> <flt>1.7707846e-02</flt>
<flt>7.6773958e-03</flt> <flt>1.3759816e-02</flt> <flt>4.2633226e-03</flt>
<flt>8.0368754e-03</flt> <flt>3.0673308e-03</flt> <flt>8.4114294e-03</flt>
<flt>2.0250011e-03</flt> <flt>5.3905363e-03</flt> <flt>8.4555290e-04</flt>
<flt>3.7311321e-03</flt> <flt>3.1399758e-04</flt> <flt>2.3068233e-03</flt>
<flt>6.4293013e-04</flt> <flt>2.4468146e-03</flt> <flt>5.1132542e-04</flt>
<flt>1.5992738e-03</flt> <flt>3.2637247e-04</flt> <flt>9.4458970e-04</flt>
<flt>1.6410406e-04</flt> <flt>5.0150603e-04</flt> <flt>1.2692203e-04</flt>
<flt>5.0684234e-04</flt> <flt>9.3037938e-05</flt> <flt>2.6668013e-04</flt>
<flt>4.2185250e-05</flt> <flt>1.3090592e-04</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-4.9535237e-02</flt> <flt>-1.2549873e+00</flt>
<flt>-3.6427145e-01</flt> <flt>7.8881871e-02</flt> <flt>2.9255330e-01</flt>
<flt>1.4965395e-01</flt> <flt>6.1778758e-02</flt> <flt>8.8730338e-02</flt>
<flt>1.3250627e-02</flt> <flt>-3.7245960e-02</flt> <flt>-2.7183251e-03</flt>
<flt>-6.1259863e-03</flt> <flt>-1.7921109e-02</flt> <flt>-8.9592319e-03</flt>
<flt>-2.7401587e-03</flt> <flt>1.1609266e-03</flt> <flt>1.9456507e-03</flt>
<flt>3.7348419e-04</flt> <flt>3.4166385e-04</flt> <flt>1.0736902e-04</flt>
<flt>-2.6036112e-04</flt> <flt>-2.1189304e-04</flt> <flt>-5.5191912e-05</flt>
<flt>1.3516921e+00</flt> <flt>3.7110144e-01</flt> <flt>7.9407703e-01</flt>
<flt>-1.6763301e-01</flt> <flt>6.1962705e-01</flt> <flt>-4.1133063e-02</flt>
<flt>2.4359489e-01</flt> <flt>7.7802002e-02</flt> <flt>8.0349153e-02</flt>
<flt>1.1117163e-01</flt> <flt>1.0138002e-02</flt> <flt>7.3465751e-02</flt>
<flt>-1.8859490e-02</flt> <flt>4.3512463e-02</flt> <flt>7.2787673e-03</flt>
<flt>1.5255259e-02</flt> <flt>-1.8113906e-04</flt> <flt>1.9543742e-02</flt>
<flt>4.5297725e-04</flt> <flt>1.1117529e-02</flt> <flt>2.4029083e-03</flt>
<flt>1.0571221e-02</flt> <flt>2.4589260e-03</flt> <flt>6.0721391e-03</flt>
<flt>1.6794803e-03</flt> <flt>4.0180707e-03</flt> <flt>1.1312693e-03</flt>
<flt>2.4948311e-03</flt> <flt>1.0337419e-03</flt> <flt>2.8089699e-03</flt>
<flt>6.1155516e-04</flt> <flt>1.8790912e-03</flt> <flt>2.9147201e-04</flt>
<flt>1.1234615e-03</flt> <flt>9.4748191e-05</flt> <flt>6.1818946e-04</flt>
<flt>1.0621813e-04</flt> <flt>6.0826998e-04</flt> <flt>9.8520018e-05</flt>
<flt>3.1088369e-04</flt> <flt>4.7750441e-05</flt> <flt>1.5221349e-04</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.4993717e-01</flt>
<flt>1.1834871e+00</flt> <flt>3.6569840e+00</flt> <flt>2.6946108e-01</flt>
<flt>-1.9759252e+00</flt> <flt>-3.2070820e+00</flt> <flt>-1.4292764e+00</flt>
<flt>-5.2407478e-01</flt> <flt>1.3740119e-01</flt> <flt>2.7201474e-02</flt>
<flt>6.9276522e-02</flt> <flt>2.3084060e-02</flt> <flt>5.1087931e-03</flt>
<flt>1.8153423e-03</flt> <flt>1.3078483e-03</flt> <flt>-1.2225769e-03</flt>
<flt>-2.1362311e-03</flt> <flt>-1.6272494e-03</flt> <flt>-3.7404730e-04</flt>
<flt>3.9938634e-04</flt> <flt>2.2984829e-04</flt> <flt>-4.1644773e-05</flt>
<flt>7.2321644e-06</flt> <flt>1.5297581e+00</flt> <flt>-8.8640269e-02</flt>
<flt>2.5547674e-01</flt> <flt>-1.0496806e-01</flt> <flt>2.9007163e-01</flt>
<flt>-7.2345391e-02</flt> <flt>2.7613371e-01</flt> <flt>4.8931924e-02</flt>
<flt>1.5025957e-01</flt> <flt>3.3646909e-02</flt> <flt>1.1559641e-01</flt>
<flt>1.1028906e-02</flt> <flt>5.9523686e-02</flt> <flt>3.9415655e-02</flt>
<flt>4.2812765e-02</flt> <flt>1.8689089e-02</flt> <flt>3.4299493e-02</flt>
<flt>1.0530739e-02</flt> <flt>2.0048452e-02</flt> <flt>7.5557706e-03</flt>
<flt>2.1102007e-02</flt> <flt>4.9618547e-03</flt> <flt>1.3245643e-02</flt>
<flt>2.0940628e-03</flt> <flt>9.2305258e-03</flt> <flt>8.0318161e-04</flt>
<flt>5.7155625e-03</flt> <flt>1.6040833e-03</flt> <flt>6.0676536e-03</flt>
<flt>1.2684720e-03</flt> <flt>3.9630855e-03</flt> <flt>8.0607999e-04</flt>
<flt>2.3380681e-03</flt> <flt>4.0426396e-04</flt> <flt>1.2437915e-03</flt>
<flt>3.1354121e-04</flt> <flt>1.2565920e-03</flt> <flt>2.3028155e-04</flt>
<flt>6.6080320e-04</flt> <flt>1.0446823e-04</flt> <flt>3.2428245e-04</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-7.9300910e-02</flt>
<flt>-2.7365012e-01</flt> <flt>-4.1096069e+00</flt> <flt>-3.3605887e-01</flt>
<flt>5.1233035e-01</flt> <flt>7.1129345e-01</flt> <flt>2.6037263e-01</flt>
<flt>2.0614131e-01</flt> <flt>1.4241498e-02</flt> <flt>-9.6106134e-02</flt>
<flt>-1.5551629e-02</flt> <flt>-1.6109288e-02</flt> <flt>-4.3244476e-02</flt>
<flt>-2.1407874e-02</flt> <flt>-6.3978362e-03</flt> <flt>2.8431547e-03</flt>
<flt>4.7001013e-03</flt> <flt>8.6330785e-04</flt> <flt>8.2077668e-04</flt>
<flt>2.7160338e-04</flt> <flt>-6.3258802e-04</flt> <flt>-5.1978972e-04</flt>
<flt>-1.3486677e-04</flt> <flt>2.5052757e+00</flt> <flt>-2.6350440e-01</flt>
<flt>1.5080290e+00</flt> <flt>-4.0932614e-01</flt> <flt>5.9868524e-01</flt>
<flt>-9.5016579e-02</flt> <flt>1.6526506e-01</flt> <flt>1.5600051e-01</flt>
<flt>1.4938756e-02</flt> <flt>6.8790549e-02</flt> <flt>-4.4129744e-02</flt>
<flt>4.5749463e-02</flt> <flt>-1.4151224e-02</flt> <flt>7.1568838e-04</flt>
<flt>-1.6350881e-02</flt> <flt>1.6334152e-02</flt> <flt>-8.7580506e-03</flt>
<flt>9.0861566e-03</flt> <flt>-1.4947779e-03</flt> <flt>6.8057716e-03</flt>
<flt>1.4120468e-03</flt> <flt>2.7891495e-03</flt> <flt>2.1870525e-03</flt>
<flt>1.4988040e-03</flt> <flt>2.0794276e-03</flt> <flt>8.9627010e-04</flt>
<flt>1.0882816e-03</flt> <flt>1.3544091e-03</flt> <flt>3.4674266e-04</flt>
<flt>9.9480812e-04</flt> <flt>-2.1083973e-05</flt> <flt>6.2384799e-04</flt>
<flt>-1.3872376e-04</flt> <flt>3.8297190e-04</flt> <flt>-2.6546186e-05</flt>
<flt>3.4662304e-04</flt> <flt>3.1379116e-05</flt> <flt>1.5997079e-04</flt>
<flt>2.1815245e-05</flt> <flt>7.7624456e-05</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>9.8974907e-01</flt> <flt>2.5943995e+00</flt>
<flt>8.6803303e+00</flt> <flt>2.8628732e+00</flt> <flt>-4.4661076e+00</flt>
<flt>-7.4356751e+00</flt> <flt>-3.6100028e+00</flt> <flt>-1.4244283e+00</flt>
<flt>2.2411610e-01</flt> <flt>8.6051049e-02</flt> <flt>1.4829608e-01</flt>
<flt>6.5466077e-02</flt> <flt>5.5815877e-02</flt> <flt>2.5611131e-02</flt>
<flt>1.0429103e-02</flt> <flt>-5.5590873e-03</flt> <flt>-9.6920648e-03</flt>
<flt>-4.8725792e-03</flt> <flt>-1.7133280e-03</flt> <flt>7.3482678e-04</flt>
<flt>1.1537255e-03</flt> <flt>3.7761091e-04</flt> <flt>1.4285284e-04</flt>
<flt>1.8031605e+00</flt> <flt>-4.0916731e-01</flt> <flt>4.0052220e-01</flt>
<flt>-2.0056980e-01</flt> <flt>3.3280264e-01</flt> <flt>2.6562632e-02</flt>
<flt>1.4114100e-01</flt> <flt>3.7258784e-02</flt> <flt>1.1543616e-01</flt>
<flt>2.2182593e-02</flt> <flt>5.8111810e-02</flt> <flt>4.7729430e-02</flt>
<flt>4.8622020e-02</flt> <flt>2.4419562e-02</flt> <flt>3.5665864e-02</flt>
<flt>1.3537112e-02</flt> <flt>2.0946292e-02</flt> <flt>8.7654241e-03</flt>
<flt>2.2565429e-02</flt> <flt>5.3345206e-03</flt> <flt>1.4452866e-02</flt>
<flt>1.9500747e-03</flt> <flt>1.0161695e-02</flt> <flt>5.1663699e-04</flt>
<flt>6.2911659e-03</flt> <flt>1.6084827e-03</flt> <flt>6.6031089e-03</flt>
<flt>1.3688278e-03</flt> <flt>4.2923179e-03</flt> <flt>9.1550943e-04</flt>
<flt>2.5255520e-03</flt> <flt>4.8327127e-04</flt> <flt>1.3337433e-03</flt>
<flt>3.5947743e-04</flt> <flt>1.3550984e-03</flt> <flt>2.5441064e-04</flt>
<flt>7.1682963e-04</flt> <flt>1.1398356e-04</flt> <flt>3.5194769e-04</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-4.0255537e-01</flt>
<flt>-9.4440864e-01</flt> <flt>-3.1982220e+00</flt> <flt>-2.8799788e+00</flt>
<flt>1.5654275e+00</flt> <flt>2.3555598e+00</flt> <flt>9.7280398e-01</flt>
<flt>5.1003695e-01</flt> <flt>-3.7807696e-02</flt> <flt>-1.3347096e-01</flt>
<flt>-4.9848907e-02</flt> <flt>-3.1316159e-02</flt> <flt>-5.9069363e-02</flt>
<flt>-2.8913223e-02</flt> <flt>-9.0614431e-03</flt> <flt>4.2758490e-03</flt>
<flt>7.1403542e-03</flt> <flt>1.8928560e-03</flt> <flt>1.2488427e-03</flt>
<flt>1.6767831e-04</flt> <flt>-9.3334912e-04</flt> <flt>-6.5899953e-04</flt>
<flt>-1.7945655e-04</flt> <flt>2.6031504e+00</flt> <flt>-2.5424783e-01</flt>
<flt>7.8188444e-01</flt> <flt>-2.4123681e-01</flt> <flt>2.8652371e-01</flt>
<flt>1.5785608e-01</flt> <flt>1.1000822e-01</flt> <flt>9.3727296e-02</flt>
<flt>-1.0622841e-02</flt> <flt>4.9868820e-02</flt> <flt>7.2586517e-05</flt>
<flt>1.8817829e-02</flt> <flt>-2.1138830e-02</flt> <flt>2.5208018e-02</flt>
<flt>-1.4877890e-02</flt> <flt>1.7190857e-02</flt> <flt>-4.2052877e-03</flt>
<flt>1.3509566e-02</flt> <flt>2.2834052e-03</flt> <flt>5.5527190e-03</flt>
<flt>3.6758082e-03</flt> <flt>3.5215941e-03</flt> <flt>3.6752587e-03</flt>
<flt>1.8950302e-03</flt> <flt>2.0017716e-03</flt> <flt>2.7214992e-03</flt>
<flt>6.9230659e-04</flt> <flt>1.9641234e-03</flt> <flt>2.6527283e-05</flt>
<flt>1.2222674e-03</flt> <flt>-2.0776943e-04</flt> <flt>7.3811328e-04</flt>
<flt>-2.3718740e-05</flt> <flt>6.7749896e-04</flt> <flt>6.9291968e-05</flt>
<flt>3.1816545e-04</flt> <flt>4.4339957e-05</flt> <flt>1.5456434e-04</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>6.9938140e-01</flt>
<flt>2.2230586e+00</flt> <flt>7.7390247e+00</flt> <flt>5.7290453e+00</flt>
<flt>-2.7036034e+00</flt> <flt>-8.3852098e+00</flt> <flt>-3.9825795e+00</flt>
<flt>-2.2129324e+00</flt> <flt>-1.0568789e-01</flt> <flt>-1.9038456e-01</flt>
<flt>8.0275902e-02</flt> <flt>7.8698047e-02</flt> <flt>1.0671923e-01</flt>
<flt>4.8429051e-02</flt> <flt>2.3236937e-02</flt> <flt>-8.7898590e-03</flt>
<flt>-1.6409124e-02</flt> <flt>-8.4205108e-03</flt> <flt>-2.9872680e-03</flt>
<flt>1.2490448e-03</flt> <flt>1.9152625e-03</flt> <flt>6.0836213e-04</flt>
<flt>2.3495774e-04</flt> <flt>1.8941126e+00</flt> <flt>-2.1078825e-01</flt>
<flt>4.3873256e-01</flt> <flt>6.2656646e-02</flt> <flt>2.3471393e-01</flt>
<flt>-1.3763854e-02</flt> <flt>2.3455194e-01</flt> <flt>1.7725508e-02</flt>
<flt>1.3420096e-01</flt> <flt>8.5670780e-02</flt> <flt>9.4057995e-02</flt>
<flt>4.2446912e-02</flt> <flt>6.3095513e-02</flt> <flt>2.7077759e-02</flt>
<flt>4.0426638e-02</flt> <flt>1.8369470e-02</flt> <flt>4.3274058e-02</flt>
<flt>1.0548134e-02</flt> <flt>2.8013730e-02</flt> <flt>3.7864112e-03</flt>
<flt>1.9513287e-02</flt> <flt>8.5741747e-04</flt> <flt>1.2214806e-02</flt>
<flt>3.0555219e-03</flt> <flt>1.2786560e-02</flt> <flt>2.6379072e-03</flt>
<flt>8.3017238e-03</flt> <flt>1.7788853e-03</flt> <flt>4.8828661e-03</flt>
<flt>9.4731870e-04</flt> <flt>2.5758931e-03</flt> <flt>7.0107402e-04</flt>
<flt>2.6190799e-03</flt> <flt>4.9348634e-04</flt> <flt>1.3866327e-03</flt>
<flt>2.2067968e-04</flt> <flt>6.8083468e-04</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-2.1440275e-01</flt> <flt>-8.0508032e-01</flt>
<flt>-2.5155618e+00</flt> <flt>-1.7920563e+00</flt> <flt>-1.4268831e+00</flt>
<flt>2.1381352e+00</flt> <flt>1.0623089e+00</flt> <flt>8.8517757e-01</flt>
<flt>1.6160927e-01</flt> <flt>-9.2574261e-02</flt> <flt>1.4837834e-02</flt>
<flt>-4.7863956e-02</flt> <flt>-1.2637155e-01</flt> <flt>-6.0620964e-02</flt>
<flt>-2.1513490e-02</flt> <flt>8.3551566e-03</flt> <flt>1.4514649e-02</flt>
<flt>4.0340901e-03</flt> <flt>2.5857010e-03</flt> <flt>2.9971330e-04</flt>
<flt>-1.8730046e-03</flt> <flt>-1.3025116e-03</flt> <flt>-3.5709326e-04</flt>
<flt>1.2152716e+00</flt> <flt>-2.0439068e-01</flt> <flt>1.8898653e-01</flt>
<flt>3.4383093e-02</flt> <flt>1.2525274e-01</flt> <flt>-2.6033596e-02</flt>
<flt>3.3604064e-02</flt> <flt>2.9550034e-03</flt> <flt>8.9597604e-03</flt>
<flt>1.5015746e-02</flt> <flt>-8.8180587e-03</flt> <flt>1.0035259e-02</flt>
<flt>-1.0938249e-02</flt> <flt>7.1408785e-03</flt> <flt>-5.3363775e-03</flt>
<flt>4.8088785e-03</flt> <flt>3.8622740e-04</flt> <flt>1.5251809e-03</flt>
<flt>1.7458781e-03</flt> <flt>1.0421341e-03</flt> <flt>2.0975892e-03</flt>
<flt>2.6425778e-04</flt> <flt>9.6961517e-04</flt> <flt>7.1485196e-04</flt>
<flt>2.3533774e-04</flt> <flt>5.8702853e-04</flt> <flt>-9.3173379e-05</flt>
<flt>3.9039637e-04</flt> <flt>-1.7970225e-04</flt> <flt>2.5568262e-04</flt>
<flt>-5.9155235e-05</flt> <flt>2.1857785e-04</flt> <flt>7.8130421e-06</flt>
<flt>9.2775017e-05</flt> <flt>1.1194831e-05</flt> <flt>4.4745574e-05</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.8613094e-01</flt>
<flt>8.7455996e-01</flt> <flt>3.3134031e+00</flt> <flt>2.4905049e+00</flt>
<flt>6.9508767e-02</flt> <flt>-5.2181017e+00</flt> <flt>-1.4224657e+00</flt>
<flt>-1.1644950e+00</flt> <flt>-4.0567913e-01</flt> <flt>-3.5141723e-01</flt>
<flt>-8.3318661e-02</flt> <flt>2.6695307e-02</flt> <flt>8.0189372e-02</flt>
<flt>3.5442487e-02</flt> <flt>1.8898204e-02</flt> <flt>-5.2557813e-03</flt>
<flt>-1.0486911e-02</flt> <flt>-5.2039326e-03</flt> <flt>-1.9632788e-03</flt>
<flt>6.8160203e-04</flt> <flt>1.2143630e-03</flt> <flt>4.3293834e-04</flt>
<flt>1.5808630e-04</flt> <flt>1.9678192e+00</flt> <flt>-1.9219111e-02</flt>
<flt>3.1786393e-01</flt> <flt>-1.1222250e-01</flt> <flt>3.6909074e-01</flt>
<flt>-8.8965729e-02</flt> <flt>2.7052989e-01</flt> <flt>9.8701892e-02</flt>
<flt>1.2030952e-01</flt> <flt>6.7276799e-02</flt> <flt>1.2408470e-01</flt>
<flt>4.5318143e-02</flt> <flt>6.3747035e-02</flt> <flt>3.3153164e-02</flt>
<flt>6.8482630e-02</flt> <flt>1.7987617e-02</flt> <flt>4.5929417e-02</flt>
<flt>6.4173565e-03</flt> <flt>3.1145269e-02</flt> <flt>1.1591820e-03</flt>
<flt>1.9801717e-02</flt> <flt>4.8381021e-03</flt> <flt>2.0671320e-02</flt>
<flt>4.2416518e-03</flt> <flt>1.3441011e-02</flt> <flt>2.8792796e-03</flt>
<flt>7.9124844e-03</flt> <flt>1.5422672e-03</flt> <flt>4.1629571e-03</flt>
<flt>1.1387314e-03</flt> <flt>4.2340894e-03</flt> <flt>7.9968819e-04</flt>
<flt>2.2435371e-03</flt> <flt>3.5740339e-04</flt> <flt>1.1021177e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-7.4684343e-02</flt>
<flt>-3.0043944e-01</flt> <flt>-1.2148332e+00</flt> <flt>-9.7134518e-01</flt>
<flt>-6.7158016e-01</flt> <flt>-3.0686339e+00</flt> <flt>-3.0831977e-02</flt>
<flt>1.1253755e+00</flt> <flt>1.1163232e+00</flt> <flt>3.8995999e-01</flt>
<flt>2.5876605e-01</flt> <flt>-2.5084210e-02</flt> <flt>-2.3040103e-01</flt>
<flt>-1.1147508e-01</flt> <flt>-4.5097127e-02</flt> <flt>1.2938603e-02</flt>
<flt>2.4360073e-02</flt> <flt>7.0665135e-03</flt> <flt>4.4864272e-03</flt>
<flt>4.9229028e-04</flt> <flt>-3.0762692e-03</flt> <flt>-2.1321738e-03</flt>
<flt>-5.8753601e-04</flt> <flt>1.5694422e+00</flt> <flt>8.5568385e-02</flt>
<flt>7.1570409e-01</flt> <flt>-9.0287461e-02</flt> <flt>3.7139176e-01</flt>
<flt>2.9435607e-02</flt> <flt>1.9762565e-01</flt> <flt>1.9866950e-01</flt>
<flt>3.8657535e-02</flt> <flt>7.4970968e-02</flt> <flt>-1.1924145e-02</flt>
<flt>6.2254980e-02</flt> <flt>-8.5668684e-03</flt> <flt>5.7454583e-02</flt>
<flt>9.6032434e-03</flt> <flt>3.1703848e-02</flt> <flt>8.3491768e-03</flt>
<flt>2.3398610e-02</flt> <flt>7.7272294e-03</flt> <flt>1.2403593e-02</flt>
<flt>6.1209658e-03</flt> <flt>1.4456299e-02</flt> <flt>3.3242094e-03</flt>
<flt>9.7854872e-03</flt> <flt>1.4431665e-03</flt> <flt>5.9142557e-03</flt>
<flt>3.4520510e-04</flt> <flt>3.2711040e-03</flt> <flt>4.8482215e-04</flt>
<flt>3.1976960e-03</flt> <flt>4.9731576e-04</flt> <flt>1.6209520e-03</flt>
<flt>2.4669079e-04</flt> <flt>7.9339168e-04</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>5.0615881e-02</flt> <flt>1.7278110e-01</flt>
<flt>6.7505245e-01</flt> <flt>8.4430265e-01</flt> <flt>1.1920479e+00</flt>
<flt>8.2110471e-01</flt> <flt>1.7491335e+00</flt> <flt>-1.2650293e+00</flt>
<flt>-3.1579532e+00</flt> <flt>-2.6169740e+00</flt> <flt>-9.3229900e-01</flt>
<flt>-9.0490501e-02</flt> <flt>1.9224333e-01</flt> <flt>7.8158194e-02</flt>
<flt>6.3192671e-02</flt> <flt>-6.5775285e-03</flt> <flt>-1.9989285e-02</flt>
<flt>-1.3230851e-02</flt> <flt>-4.2086926e-03</flt> <flt>2.3444114e-03</flt>
<flt>2.0005055e-03</flt> <flt>1.1716659e-04</flt> <flt>1.5851468e-04</flt>
<flt>1.6921762e+00</flt> <flt>-2.8382925e-02</flt> <flt>2.8898616e-01</flt>
<flt>-6.8684708e-02</flt> <flt>2.6064884e-01</flt> <flt>8.8083114e-02</flt>
<flt>1.1793249e-01</flt> <flt>4.5683359e-02</flt> <flt>1.1482029e-01</flt>
<flt>2.8349427e-02</flt> <flt>6.2691055e-02</flt> <flt>2.4247267e-02</flt>
<flt>6.3968215e-02</flt> <flt>1.6203231e-02</flt> <flt>4.1499370e-02</flt>
<flt>7.4058480e-03</flt> <flt>2.7935715e-02</flt> <flt>3.0945216e-03</flt>
<flt>1.7465445e-02</flt> <flt>5.1644923e-03</flt> <flt>1.8666743e-02</flt>
<flt>3.9131542e-03</flt> <flt>1.2258795e-02</flt> <flt>2.4024964e-03</flt>
<flt>7.2636673e-03</flt> <flt>1.1568528e-03</flt> <flt>3.8715606e-03</flt>
<flt>9.2868585e-04</flt> <flt>3.8956488e-03</flt> <flt>7.0199771e-04</flt>
<flt>2.0409469e-03</flt> <flt>3.2151950e-04</flt> <flt>1.0017697e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.7284222e-02</flt>
<flt>8.9503399e-02</flt> <flt>2.3018404e-01</flt> <flt>4.1520941e-01</flt>
<flt>-3.5348967e-02</flt> <flt>-8.6209254e-01</flt> <flt>-4.7187493e+00</flt>
<flt>3.3232431e-02</flt> <flt>7.2324405e-01</flt> <flt>9.2809079e-02</flt>
<flt>2.3837776e-01</flt> <flt>1.7655582e-02</flt> <flt>-1.2514513e-01</flt>
<flt>-6.3268007e-02</flt> <flt>-2.2485653e-02</flt> <flt>5.7315761e-03</flt>
<flt>1.0637089e-02</flt> <flt>9.5025528e-04</flt> <flt>1.9601410e-03</flt>
<flt>1.1243135e-03</flt> <flt>-1.4410150e-03</flt> <flt>-1.4137358e-03</flt>
<flt>-3.5063757e-04</flt> <flt>2.0255006e+00</flt> <flt>-5.1447706e-02</flt>
<flt>6.1171865e-01</flt> <flt>-1.6473566e-01</flt> <flt>3.0966746e-01</flt>
<flt>2.3087652e-01</flt> <flt>1.2725896e-01</flt> <flt>1.0709794e-01</flt>
<flt>2.7531595e-02</flt> <flt>6.5128722e-02</flt> <flt>2.8430885e-03</flt>
<flt>7.2016451e-02</flt> <flt>1.1205919e-02</flt> <flt>4.0763659e-02</flt>
<flt>4.7292916e-03</flt> <flt>3.2386475e-02</flt> <flt>3.2828211e-03</flt>
<flt>1.7838749e-02</flt> <flt>5.4314569e-03</flt> <flt>1.9162242e-02</flt>
<flt>4.1551194e-03</flt> <flt>1.2521338e-02</flt> <flt>2.6175751e-03</flt>
<flt>7.3817989e-03</flt> <flt>1.2868750e-03</flt> <flt>3.9371437e-03</flt>
<flt>9.9165312e-04</flt> <flt>3.9818828e-03</flt> <flt>7.2878276e-04</flt>
<flt>2.0931481e-03</flt> <flt>3.3057521e-04</flt> <flt>1.0266154e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-1.3272627e-02</flt>
<flt>-1.8822696e-02</flt> <flt>-8.6218771e-03</flt> <flt>2.9006103e-01</flt>
<flt>1.5858982e+00</flt> <flt>2.3954485e+00</flt> <flt>4.2637963e+00</flt>
<flt>-1.0239306e+00</flt> <flt>-4.5673728e+00</flt> <flt>-3.4267086e+00</flt>
<flt>-1.8530134e+00</flt> <flt>-3.5338168e-01</flt> <flt>6.7912711e-03</flt>
<flt>-8.9157813e-03</flt> <flt>3.7479691e-02</flt> <flt>1.3657422e-02</flt>
<flt>1.2777748e-02</flt> <flt>1.0039832e-03</flt> <flt>1.4010501e-03</flt>
<flt>6.5157951e-04</flt> <flt>-2.0674556e-03</flt> <flt>-1.6376469e-03</flt>
<flt>-4.1867809e-04</flt> <flt>1.7959074e+00</flt> <flt>-1.2248096e-01</flt>
<flt>3.4582520e-01</flt> <flt>1.2634642e-01</flt> <flt>1.6558039e-01</flt>
<flt>1.7351790e-02</flt> <flt>2.3395050e-01</flt> <flt>3.3111255e-02</flt>
<flt>1.3920332e-01</flt> <flt>4.1752800e-02</flt> <flt>1.4246819e-01</flt>
<flt>2.9944704e-02</flt> <flt>7.5262543e-02</flt> <flt>1.8029123e-02</flt>
<flt>5.2585499e-02</flt> <flt>1.0967887e-02</flt> <flt>3.3540375e-02</flt>
<flt>1.2075727e-02</flt> <flt>3.6877305e-02</flt> <flt>7.8581073e-03</flt>
<flt>2.4272378e-02</flt> <flt>4.1783101e-03</flt> <flt>1.4313374e-02</flt>
<flt>1.7024767e-03</flt> <flt>7.8563455e-03</flt> <flt>1.5854445e-03</flt>
<flt>7.8052431e-03</flt> <flt>1.3249474e-03</flt> <flt>4.0272510e-03</flt>
<flt>6.2448973e-04</flt> <flt>1.9703819e-03</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.5747575e-02</flt> <flt>2.5972409e-02</flt>
<flt>4.9788240e-03</flt> <flt>2.8107591e-02</flt> <flt>-5.1058897e-01</flt>
<flt>-1.2299007e+00</flt> <flt>-1.3374008e+00</flt> <flt>-2.8662376e+00</flt>
<flt>1.4197562e+00</flt> <flt>5.7396437e-01</flt> <flt>5.5579493e-01</flt>
<flt>1.5371862e-01</flt> <flt>-7.6907304e-02</flt> <flt>-3.0253485e-02</flt>
<flt>-7.9743091e-03</flt> <flt>-3.0096936e-03</flt> <flt>-5.9584387e-03</flt>
<flt>-1.0957904e-02</flt> <flt>-1.0264905e-03</flt> <flt>3.8223419e-03</flt>
<flt>3.3745514e-04</flt> <flt>-1.5458710e-03</flt> <flt>-2.5576774e-04</flt>
<flt>1.4497882e+00</flt> <flt>6.6904924e-02</flt> <flt>2.7019056e-01</flt>
<flt>1.3913364e-01</flt> <flt>1.8460693e-01</flt> <flt>-9.1659476e-04</flt>
<flt>1.0129305e-01</flt> <flt>3.4119553e-02</flt> <flt>4.2705533e-02</flt>
<flt>4.9589092e-02</flt> <flt>1.2128788e-02</flt> <flt>4.0556312e-02</flt>
<flt>-6.8956173e-03</flt> <flt>2.8778908e-02</flt> <flt>-1.0687720e-02</flt>
<flt>1.9457734e-02</flt> <flt>-2.8382227e-04</flt> <flt>1.7890511e-02</flt>
<flt>3.2850663e-03</flt> <flt>1.0804001e-02</flt> <flt>3.7496183e-03</flt>
<flt>6.0965292e-03</flt> <flt>2.7715132e-03</flt> <flt>2.9161252e-03</flt>
<flt>1.5888403e-03</flt> <flt>3.2249795e-03</flt> <flt>8.1265616e-04</flt>
<flt>1.8475829e-03</flt> <flt>3.1558548e-04</flt> <flt>9.1101376e-04</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-2.8149084e-02</flt>
<flt>-7.7411965e-02</flt> <flt>-2.4474314e-01</flt> <flt>-5.9244646e-02</flt>
<flt>6.9933263e-01</flt> <flt>1.7517919e+00</flt> <flt>2.7974043e+00</flt>
<flt>1.1061110e+00</flt> <flt>-4.4572826e+00</flt> <flt>-1.5404063e+00</flt>
<flt>-1.0771326e+00</flt> <flt>-5.3240017e-01</flt> <flt>-5.6428300e-01</flt>
<flt>-2.6608593e-01</flt> <flt>-9.2600712e-02</flt> <flt>5.1850017e-02</flt>
<flt>8.8010147e-02</flt> <flt>3.7443664e-02</flt> <flt>1.5418108e-02</flt>
<flt>-3.9032044e-03</flt> <flt>-1.0844020e-02</flt> <flt>-4.9412775e-03</flt>
<flt>-1.5916252e-03</flt> <flt>1.7914756e+00</flt> <flt>6.7115411e-02</flt>
<flt>1.8318885e-01</flt> <flt>-5.3822387e-02</flt> <flt>3.3676661e-01</flt>
<flt>-7.4837196e-02</flt> <flt>2.6021071e-01</flt> <flt>1.4990302e-02</flt>
<flt>2.0671145e-01</flt> <flt>4.7308097e-02</flt> <flt>1.1989745e-01</flt>
<flt>3.7602632e-02</flt> <flt>7.0479055e-02</flt> <flt>3.1657955e-02</flt>
<flt>4.5482605e-02</flt> <flt>2.3632019e-02</flt> <flt>5.3520152e-02</flt>
<flt>1.1998678e-02</flt> <flt>3.6106570e-02</flt> <flt>4.5740174e-03</flt>
<flt>2.1891748e-02</flt> <flt>6.4835848e-04</flt> <flt>1.2284652e-02</flt>
<flt>1.5324476e-03</flt> <flt>1.1899814e-02</flt> <flt>1.7703479e-03</flt>
<flt>5.9700319e-03</flt> <flt>8.9871573e-04</flt> <flt>2.9159151e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.2988939e-02</flt>
<flt>2.3259103e-02</flt> <flt>5.7200521e-02</flt> <flt>5.4575105e-02</flt>
<flt>-2.6190905e-01</flt> <flt>-1.0447386e+00</flt> <flt>-9.8540178e-01</flt>
<flt>-5.5029551e-01</flt> <flt>-2.8633127e+00</flt> <flt>9.0517244e-02</flt>
<flt>7.4891113e-01</flt> <flt>6.3949776e-01</flt> <flt>5.1265117e-01</flt>
<flt>2.3173534e-01</flt> <flt>1.2326009e-01</flt> <flt>-5.1395819e-02</flt>
<flt>-9.6322416e-02</flt> <flt>-5.7550581e-02</flt> <flt>-1.7495329e-02</flt>
<flt>1.0864845e-02</flt> <flt>1.0859703e-02</flt> <flt>1.7084990e-03</flt>
<flt>1.0180218e-03</flt> <flt>1.4667131e+00</flt> <flt>5.5742976e-01</flt>
<flt>7.1321398e-01</flt> <flt>-1.0733284e-02</flt> <flt>5.5983998e-01</flt>
<flt>6.5371591e-02</flt> <flt>2.6935717e-01</flt> <flt>1.7083385e-01</flt>
<flt>5.7569410e-02</flt> <flt>1.5955805e-01</flt> <flt>-3.2862673e-02</flt>
<flt>1.2226552e-01</flt> <flt>-6.2133974e-02</flt> <flt>8.2766945e-02</flt>
<flt>-8.6220463e-03</flt> <flt>7.2459515e-02</flt> <flt>1.2368321e-02</flt>
<flt>4.3090734e-02</flt> <flt>1.6733013e-02</flt> <flt>2.3916513e-02</flt>
<flt>1.3186724e-02</flt> <flt>1.0915456e-02</flt> <flt>7.2736340e-03</flt>
<flt>1.2493301e-02</flt> <flt>3.4696133e-03</flt> <flt>7.3845816e-03</flt>
<flt>1.2947520e-03</flt> <flt>3.6541682e-03</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.4902640e-02</flt> <flt>-5.0124038e-02</flt>
<flt>-1.8211360e-01</flt> <flt>-7.0306732e-02</flt> <flt>2.0367469e-01</flt>
<flt>5.4602910e-01</flt> <flt>1.1177972e+00</flt> <flt>1.4251448e+00</flt>
<flt>7.5523739e-01</flt> <flt>-5.2659817e-02</flt> <flt>-5.8958630e-02</flt>
<flt>-1.9383946e+00</flt> <flt>-3.3272652e+00</flt> <flt>-1.5169282e+00</flt>
<flt>-6.7237646e-01</flt> <flt>2.4886540e-01</flt> <flt>4.5580523e-01</flt>
<flt>2.0082307e-01</flt> <flt>8.2602141e-02</flt> <flt>-2.0972190e-02</flt>
<flt>-5.4895566e-02</flt> <flt>-2.4310990e-02</flt> <flt>-7.9703919e-03</flt>
<flt>1.1830450e+00</flt> <flt>9.3505581e-02</flt> <flt>2.3205412e-01</flt>
<flt>2.0510209e-02</flt> <flt>2.5244290e-01</flt> <flt>1.7051279e-02</flt>
<flt>2.4782935e-01</flt> <flt>5.4592235e-02</flt> <flt>1.5456872e-01</flt>
<flt>3.8761030e-02</flt> <flt>1.1398361e-01</flt> <flt>2.6581312e-02</flt>
<flt>6.1306652e-02</flt> <flt>2.5075625e-02</flt> <flt>6.8921089e-02</flt>
<flt>1.5327575e-02</flt> <flt>4.6517637e-02</flt> <flt>7.7118069e-03</flt>
<flt>2.8041217e-02</flt> <flt>2.6749244e-03</flt> <flt>1.5174037e-02</flt>
<flt>2.7556712e-03</flt> <flt>1.4993452e-02</flt> <flt>2.4740510e-03</flt>
<flt>7.7063795e-03</flt> <flt>1.1907593e-03</flt> <flt>3.7825919e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-8.5448210e-03</flt>
<flt>-3.2014709e-02</flt> <flt>-1.1609258e-01</flt> <flt>-1.9249802e-02</flt>
<flt>1.7773524e-01</flt> <flt>3.0812568e-01</flt> <flt>8.7432942e-01</flt>
<flt>4.7436175e-01</flt> <flt>-6.7842186e-01</flt> <flt>-5.9844024e+00</flt>
<flt>-6.4066344e-01</flt> <flt>-1.3054682e-01</flt> <flt>3.0893779e-01</flt>
<flt>9.8503502e-02</flt> <flt>1.1620745e-01</flt> <flt>-1.4167112e-02</flt>
<flt>-4.2389524e-02</flt> <flt>-3.6522402e-02</flt> <flt>-8.8737715e-03</flt>
<flt>8.6465299e-03</flt> <flt>3.8858676e-03</flt> <flt>-1.6983567e-03</flt>
<flt>-4.7108446e-05</flt> <flt>1.7587619e+00</flt> <flt>9.3408371e-02</flt>
<flt>1.0061067e+00</flt> <flt>-2.2982352e-01</flt> <flt>4.6362763e-01</flt>
<flt>-5.7805158e-03</flt> <flt>6.5908964e-02</flt> <flt>1.6771305e-01</flt>
<flt>-9.5848653e-02</flt> <flt>1.1255415e-01</flt> <flt>-1.4412274e-01</flt>
<flt>8.6407189e-02</flt> <flt>-4.3421302e-02</flt> <flt>5.9076977e-02</flt>
<flt>6.6099034e-03</flt> <flt>3.1284893e-02</flt> <flt>2.2991541e-02</flt>
<flt>1.5851647e-02</flt> <flt>2.1516340e-02</flt> <flt>4.1731606e-03</flt>
<flt>1.0499334e-02</flt> <flt>7.2847989e-03</flt> <flt>3.8199860e-03</flt>
<flt>5.5786001e-03</flt> <flt>1.1568731e-03</flt> <flt>2.8268416e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-1.0386499e-02</flt>
<flt>-3.5730530e-02</flt> <flt>-1.3721354e-01</flt> <flt>-9.3100148e-02</flt>
<flt>-1.4513836e-02</flt> <flt>1.8834485e-01</flt> <flt>3.2441456e-01</flt>
<flt>1.7667540e+00</flt> <flt>2.8424667e+00</flt> <flt>5.4378231e+00</flt>
<flt>1.2479587e+00</flt> <flt>-2.9842854e+00</flt> <flt>-6.4339922e+00</flt>
<flt>-3.0816631e+00</flt> <flt>-1.3931844e+00</flt> <flt>4.6549260e-01</flt>
<flt>8.8786439e-01</flt> <flt>4.1071463e-01</flt> <flt>1.6318613e-01</flt>
<flt>-4.7404552e-02</flt> <flt>-1.0504444e-01</flt> <flt>-4.3105490e-02</flt>
<flt>-1.4685589e-02</flt> <flt>1.7376187e+00</flt> <flt>-1.9162792e-01</flt>
<flt>4.0336661e-01</flt> <flt>-4.9220325e-02</flt> <flt>3.7274904e-01</flt>
<flt>8.3341667e-02</flt> <flt>2.1547484e-01</flt> <flt>8.6523300e-02</flt>
<flt>1.4393728e-01</flt> <flt>7.3400988e-02</flt> <flt>7.5286893e-02</flt>
<flt>4.8258160e-02</flt> <flt>9.3102802e-02</flt> <flt>2.2117414e-02</flt>
<flt>6.5634057e-02</flt> <flt>6.5703685e-03</flt> <flt>4.0347258e-02</flt>
<flt>-8.8008869e-04</flt> <flt>2.2695669e-02</flt> <flt>1.8342949e-03</flt>
<flt>2.1680583e-02</flt> <flt>2.9720579e-03</flt> <flt>1.0733264e-02</flt>
<flt>1.5936042e-03</flt> <flt>5.2595686e-03</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>1.2704107e-03</flt> <flt>-1.6656755e-03</flt>
<flt>-1.6844503e-02</flt> <flt>2.3280430e-02</flt> <flt>3.3611119e-02</flt>
<flt>-1.4430426e-01</flt> <flt>7.3040598e-02</flt> <flt>-4.3786176e-01</flt>
<flt>-1.1265220e+00</flt> <flt>-2.1428504e+00</flt> <flt>-3.0184044e+00</flt>
<flt>1.2798197e+00</flt> <flt>1.7863536e+00</flt> <flt>6.8728693e-01</flt>
<flt>4.0849185e-01</flt> <flt>-1.4257590e-01</flt> <flt>-2.6919170e-01</flt>
<flt>-1.4962489e-01</flt> <flt>-4.9354182e-02</flt> <flt>2.5089475e-02</flt>
<flt>3.0889731e-02</flt> <flt>7.4230981e-03</flt> <flt>3.3425453e-03</flt>
<flt>1.9146491e+00</flt> <flt>1.1095596e-01</flt> <flt>5.8280480e-01</flt>
<flt>-9.2198159e-02</flt> <flt>9.4821851e-02</flt> <flt>1.3662591e-01</flt>
<flt>-4.7106818e-02</flt> <flt>1.3136093e-01</flt> <flt>-1.2595441e-01</flt>
<flt>1.0051247e-01</flt> <flt>-3.3400869e-02</flt> <flt>7.6533750e-02</flt>
<flt>7.4888382e-03</flt> <flt>3.5856913e-02</flt> <flt>2.1502822e-02</flt>
<flt>2.0887398e-02</flt> <flt>1.9675037e-02</flt> <flt>7.6659756e-03</flt>
<flt>1.0093216e-02</flt> <flt>1.0297642e-02</flt> <flt>3.9809649e-03</flt>
<flt>6.7827367e-03</flt> <flt>1.2836324e-03</flt> <flt>3.3237828e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-4.9810571e-03</flt>
<flt>-1.8556809e-02</flt> <flt>-7.5815825e-02</flt> <flt>-6.3755221e-02</flt>
<flt>-8.2793202e-02</flt> <flt>-9.7975504e-03</flt> <flt>-2.0198975e-02</flt>
<flt>1.1617965e+00</flt> <flt>2.7420590e+00</flt> <flt>5.4078020e+00</flt>
<flt>3.5195922e+00</flt> <flt>-2.1381231e+00</flt> <flt>-7.2775825e+00</flt>
<flt>-3.1472450e+00</flt> <flt>-1.7645896e+00</flt> <flt>3.6763320e-01</flt>
<flt>7.9626952e-01</flt> <flt>3.7438238e-01</flt> <flt>1.5391751e-01</flt>
<flt>-3.7811264e-02</flt> <flt>-9.1967825e-02</flt> <flt>-3.8680687e-02</flt>
<flt>-1.3063254e-02</flt> <flt>1.7392486e+00</flt> <flt>-5.8911480e-02</flt>
<flt>4.5596746e-01</flt> <flt>1.0876574e-01</flt> <flt>3.2460278e-01</flt>
<flt>8.3906530e-02</flt> <flt>2.3355896e-01</flt> <flt>9.0993811e-02</flt>
<flt>1.5765568e-01</flt> <flt>7.3610289e-02</flt> <flt>1.8160335e-01</flt>
<flt>3.6220795e-02</flt> <flt>1.0527272e-01</flt> <flt>1.6219290e-02</flt>
<flt>6.7177627e-02</flt> <flt>4.2052513e-03</flt> <flt>3.8085951e-02</flt>
<flt>5.8961897e-03</flt> <flt>3.7177523e-02</flt> <flt>5.7140946e-03</flt>
<flt>1.8557908e-02</flt> <flt>2.7645787e-03</flt> <flt>8.8892301e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.3096871e-04</flt>
<flt>-2.0213365e-03</flt> <flt>-1.1298408e-02</flt> <flt>1.6869995e-02</flt>
<flt>4.0745652e-02</flt> <flt>-3.3763250e-02</flt> <flt>1.4006891e-01</flt>
<flt>-2.8118371e-01</flt> <flt>-1.2439895e+00</flt> <flt>-2.1773880e+00</flt>
<flt>-1.3155187e+00</flt> <flt>-2.1395994e+00</flt> <flt>2.1400743e+00</flt>
<flt>8.7309791e-01</flt> <flt>5.1664497e-01</flt> <flt>-7.9941842e-02</flt>
<flt>-2.0981495e-01</flt> <flt>-1.3873511e-01</flt> <flt>-4.2651861e-02</flt>
<flt>2.7071056e-02</flt> <flt>2.1044058e-02</flt> <flt>9.0609495e-04</flt>
<flt>1.7412512e-03</flt> <flt>1.0359172e+00</flt> <flt>2.6670427e-01</flt>
<flt>1.2459602e-01</flt> <flt>1.1984461e-01</flt> <flt>6.6649128e-02</flt>
<flt>7.7756378e-02</flt> <flt>-2.9656015e-03</flt> <flt>8.2463511e-02</flt>
<flt>1.4913815e-02</flt> <flt>8.3417302e-02</flt> <flt>1.5286420e-02</flt>
<flt>5.6410163e-02</flt> <flt>9.2473770e-03</flt> <flt>3.0166019e-02</flt>
<flt>5.3628675e-03</flt> <flt>1.6933416e-02</flt> <flt>4.2805962e-03</flt>
<flt>1.7026602e-02</flt> <flt>3.1354588e-03</flt> <flt>8.9663645e-03</flt>
<flt>1.4241797e-03</flt> <flt>4.4125711e-03</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.4428246e-03</flt> <flt>-6.7089061e-03</flt>
<flt>-3.0102870e-02</flt> <flt>-2.6192488e-02</flt> <flt>-5.6399971e-02</flt>
<flt>-6.3904556e-02</flt> <flt>-7.6464127e-02</flt> <flt>4.7212906e-01</flt>
<flt>1.2134707e+00</flt> <flt>2.8087541e+00</flt> <flt>2.2819729e+00</flt>
<flt>6.2713989e-01</flt> <flt>-5.0526911e+00</flt> <flt>-1.4677816e+00</flt>
<flt>-1.1692150e+00</flt> <flt>-4.8887800e-02</flt> <flt>1.0678283e-01</flt>
<flt>4.1629939e-02</flt> <flt>3.4190195e-02</flt> <flt>7.4116771e-03</flt>
<flt>-7.4557686e-03</flt> <flt>-7.1870249e-03</flt> <flt>-1.9811853e-03</flt>
<flt>1.9888855e+00</flt> <flt>1.1072989e-01</flt> <flt>4.1474590e-01</flt>
<flt>4.9196432e-02</flt> <flt>3.6292135e-01</flt> <flt>5.8123472e-02</flt>
<flt>2.7564167e-01</flt> <flt>8.6918125e-02</flt> <flt>2.9694492e-01</flt>
<flt>6.5711957e-02</flt> <flt>1.9805636e-01</flt> <flt>3.6648310e-02</flt>
<flt>1.0418509e-01</flt> <flt>1.8474716e-02</flt> <flt>6.0799122e-02</flt>
<flt>1.4718335e-02</flt> <flt>6.1234961e-02</flt> <flt>1.1003018e-02</flt>
<flt>3.1963675e-02</flt> <flt>5.0133707e-03</flt> <flt>1.5619496e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-7.4532179e-04</flt>
<flt>-5.7049110e-03</flt> <flt>-2.6112207e-02</flt> <flt>3.7547444e-03</flt>
<flt>2.6197806e-02</flt> <flt>-2.4553145e-02</flt> <flt>1.4140778e-01</flt>
<flt>-5.8051103e-02</flt> <flt>-5.0935494e-01</flt> <flt>-1.1830165e+00</flt>
<flt>-5.7814043e-01</flt> <flt>-4.1910472e-01</flt> <flt>-2.2678103e-01</flt>
<flt>2.0946921e-01</flt> <flt>4.3646794e-01</flt> <flt>1.8184367e-01</flt>
<flt>1.4727726e-01</flt> <flt>-1.2375130e-02</flt> <flt>1.4651567e-02</flt>
<flt>1.2918769e-02</flt> <flt>-2.5651636e-02</flt> <flt>-2.2389487e-02</flt>
<flt>-5.4819216e-03</flt> <flt>1.0378416e+00</flt> <flt>4.4913103e-01</flt>
<flt>6.8663552e-01</flt> <flt>-4.0130338e-02</flt> <flt>5.0714281e-01</flt>
<flt>-5.0598105e-04</flt> <flt>2.1710854e-01</flt> <flt>9.9967126e-02</flt>
<flt>3.6399383e-02</flt> <flt>1.1460987e-01</flt> <flt>-4.1235021e-02</flt>
<flt>8.6796424e-02</flt> <flt>-5.7229812e-02</flt> <flt>5.4018869e-02</flt>
<flt>-2.1375695e-02</flt> <flt>4.3082728e-02</flt> <flt>-9.9718143e-04</flt>
<flt>1.6865543e-02</flt> <flt>1.7949586e-03</flt> <flt>8.3562523e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-1.7396039e-04</flt>
<flt>-1.5165390e-03</flt> <flt>-7.1958159e-03</flt> <flt>-1.5668743e-03</flt>
<flt>-3.2087223e-03</flt> <flt>-2.0083091e-02</flt> <flt>8.8113138e-03</flt>
<flt>3.3349720e-02</flt> <flt>2.7855893e-02</flt> <flt>8.4054536e-02</flt>
<flt>3.0953643e-01</flt> <flt>9.4023973e-01</flt> <flt>1.0469691e+00</flt>
<flt>3.7564551e+00</flt> <flt>5.1068048e-01</flt> <flt>-1.9085348e+00</flt>
<flt>-2.8955262e+00</flt> <flt>-1.3246866e+00</flt> <flt>-4.7053564e-01</flt>
<flt>2.0741978e-01</flt> <flt>3.5944230e-01</flt> <flt>1.2903309e-01</flt>
<flt>4.5747732e-02</flt> <flt>1.9026083e+00</flt> <flt>-6.7382740e-04</flt>
<flt>4.3049164e-01</flt> <flt>-1.5315144e-02</flt> <flt>3.7126838e-01</flt>
<flt>7.6045892e-02</flt> <flt>3.8276052e-01</flt> <flt>8.6197248e-02</flt>
<flt>2.7677977e-01</flt> <flt>6.7136346e-02</flt> <flt>1.7548452e-01</flt>
<flt>3.5580279e-02</flt> <flt>8.1521153e-02</flt> <flt>2.4379503e-02</flt>
<flt>8.3975796e-02</flt> <flt>1.6753027e-02</flt> <flt>4.5753214e-02</flt>
<flt>7.5087675e-03</flt> <flt>2.2981026e-02</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.0177264e-03</flt> <flt>-5.5558656e-03</flt>
<flt>-2.4019281e-02</flt> <flt>-5.8389657e-03</flt> <flt>3.7629795e-03</flt>
<flt>-2.1168859e-02</flt> <flt>7.2589306e-02</flt> <flt>1.2582222e-01</flt>
<flt>3.2675495e-02</flt> <flt>-2.0526858e-02</flt> <flt>3.3852495e-01</flt>
<flt>-2.1703313e-02</flt> <flt>-7.4731293e-01</flt> <flt>-2.6506139e+00</flt>
<flt>-3.8298838e-01</flt> <flt>3.7781217e-01</flt> <flt>6.7250596e-01</flt>
<flt>2.1906382e-01</flt> <flt>1.1530006e-01</flt> <flt>-2.9666505e-03</flt>
<flt>-8.3575270e-02</flt> <flt>-5.2674172e-02</flt> <flt>-1.5340473e-02</flt>
<flt>2.0499258e+00</flt> <flt>-1.3550395e-02</flt> <flt>1.1678243e+00</flt>
<flt>-2.3568234e-01</flt> <flt>4.4143979e-01</flt> <flt>-5.1218161e-03</flt>
<flt>3.8234633e-02</flt> <flt>1.0562341e-01</flt> <flt>-1.2709381e-01</flt>
<flt>9.7094910e-02</flt> <flt>-1.4716348e-01</flt> <flt>7.4135382e-02</flt>
<flt>-6.1527107e-02</flt> <flt>4.8673933e-02</flt> <flt>-1.1556369e-02</flt>
<flt>1.2131393e-02</flt> <flt>-1.2920147e-04</flt> <flt>6.0006426e-03</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.4862447e-04</flt>
<flt>1.4431896e-03</flt> <flt>5.1597914e-03</flt> <flt>7.5606386e-03</flt>
<flt>9.1038693e-03</flt> <flt>-1.1946121e-02</flt> <flt>9.9927717e-03</flt>
<flt>-1.3782831e-01</flt> <flt>-3.3917704e-01</flt> <flt>-6.7427955e-01</flt>
<flt>-2.5673917e-01</flt> <flt>1.7361127e+00</flt> <flt>3.8759739e+00</flt>
<flt>8.4234896e+00</flt> <flt>4.1598944e+00</flt> <flt>-4.4225894e+00</flt>
<flt>-6.7888067e+00</flt> <flt>-3.1550522e+00</flt> <flt>-1.1328054e+00</flt>
<flt>4.5744757e-01</flt> <flt>8.4695571e-01</flt> <flt>3.1696552e-01</flt>
<flt>1.1067147e-01</flt> <flt>1.8888145e+00</flt> <flt>-2.4090799e-01</flt>
<flt>4.1091204e-01</flt> <flt>-7.8999011e-03</flt> <flt>3.7779903e-01</flt>
<flt>7.9428536e-02</flt> <flt>2.5245675e-01</flt> <flt>9.2855472e-02</flt>
<flt>1.5438283e-01</flt> <flt>6.4698223e-02</flt> <flt>6.5803755e-02</flt>
<flt>3.6393757e-02</flt> <flt>7.3374835e-02</flt> <flt>1.8881982e-02</flt>
<flt>4.2858960e-02</flt> <flt>7.4575516e-03</flt> <flt>2.1551817e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-9.3725751e-04</flt>
<flt>-4.5101958e-03</flt> <flt>-1.8954006e-02</flt> <flt>-5.2825344e-03</flt>
<flt>5.5518764e-03</flt> <flt>-3.1878962e-03</flt> <flt>6.6290250e-02</flt>
<flt>1.0667925e-01</flt> <flt>5.4878281e-02</flt> <flt>-1.5758965e-02</flt>
<flt>1.2089301e-01</flt> <flt>-4.9354740e-01</flt> <flt>-1.3443478e+00</flt>
<flt>-2.7233187e+00</flt> <flt>-1.4887139e+00</flt> <flt>1.3307056e+00</flt>
<flt>1.9800800e+00</flt> <flt>8.2841065e-01</flt> <flt>3.2251143e-01</flt>
<flt>-9.7052585e-02</flt> <flt>-2.5278741e-01</flt> <flt>-1.1535346e-01</flt>
<flt>-3.7200745e-02</flt> <flt>2.1871552e+00</flt> <flt>-7.4121155e-02</flt>
<flt>6.6615595e-01</flt> <flt>-2.7030981e-02</flt> <flt>1.1688321e-01</flt>
<flt>1.1527511e-01</flt> <flt>-9.5520439e-02</flt> <flt>1.0949511e-01</flt>
<flt>-1.4551253e-01</flt> <flt>9.6430776e-02</flt> <flt>-5.9585544e-02</flt>
<flt>7.1215442e-02</flt> <flt>-1.0673068e-02</flt> <flt>1.7852578e-02</flt>
<flt>6.6180038e-04</flt> <flt>8.9727733e-03</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>6.7257589e-04</flt> <flt>2.1481362e-03</flt>
<flt>8.3982061e-03</flt> <flt>9.7634189e-03</flt> <flt>1.4179924e-02</flt>
<flt>-3.2519285e-03</flt> <flt>1.5713718e-02</flt> <flt>-1.7784332e-01</flt>
<flt>-4.4380787e-01</flt> <flt>-9.0405179e-01</flt> <flt>-5.1969265e-01</flt>
<flt>1.0973451e+00</flt> <flt>3.9783845e+00</flt> <flt>7.6147344e+00</flt>
<flt>6.0709982e+00</flt> <flt>-2.8781390e+00</flt> <flt>-8.9932643e+00</flt>
<flt>-3.9368295e+00</flt> <flt>-1.8202034e+00</flt> <flt>3.7990944e-01</flt>
<flt>8.4048934e-01</flt> <flt>3.3395370e-01</flt> <flt>1.1857053e-01</flt>
<flt>1.9133201e+00</flt> <flt>-4.7978612e-02</flt> <flt>4.4579430e-01</flt>
<flt>8.5127379e-02</flt> <flt>3.2705629e-01</flt> <flt>8.2019827e-02</flt>
<flt>2.3631422e-01</flt> <flt>7.2042045e-02</flt> <flt>1.3583201e-01</flt>
<flt>4.9537604e-02</flt> <flt>1.4070523e-01</flt> <flt>2.3859639e-02</flt>
<flt>6.0545765e-02</flt> <flt>1.0583519e-02</flt> <flt>3.1681545e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-5.5511106e-04</flt>
<flt>-2.7787852e-03</flt> <flt>-1.1961194e-02</flt> <flt>-4.1996427e-03</flt>
<flt>-9.4271708e-04</flt> <flt>-8.3554898e-03</flt> <flt>2.9180469e-02</flt>
<flt>8.2272788e-02</flt> <flt>8.8529255e-02</flt> <flt>1.6250495e-01</flt>
<flt>1.9569772e-01</flt> <flt>-3.8481019e-01</flt> <flt>-1.3376802e+00</flt>
<flt>-2.3048853e+00</flt> <flt>-1.8146702e+00</flt> <flt>3.2220675e-01</flt>
<flt>2.5114423e+00</flt> <flt>1.0287640e+00</flt> <flt>5.7287740e-01</flt>
<flt>-1.2194129e-02</flt> <flt>-2.1014465e-01</flt> <flt>-1.0332979e-01</flt>
<flt>-3.3877050e-02</flt> <flt>9.7138092e-01</flt> <flt>3.5539514e-01</flt>
<flt>1.4696610e-01</flt> <flt>1.2483636e-01</flt> <flt>7.6168041e-02</flt>
<flt>8.8577521e-02</flt> <flt>1.6813308e-02</flt> <flt>6.8043540e-02</flt>
<flt>1.3407909e-02</flt> <flt>6.9087269e-02</flt> <flt>1.1089889e-02</flt>
<flt>3.5278642e-02</flt> <flt>4.3150020e-03</flt> <flt>1.4020166e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.6422883e-04</flt>
<flt>3.0551927e-04</flt> <flt>9.6240214e-04</flt> <flt>3.2858510e-03</flt>
<flt>6.0292441e-03</flt> <flt>-2.9732420e-03</flt> <flt>1.3624203e-02</flt>
<flt>-5.8525354e-02</flt> <flt>-1.7289733e-01</flt> <flt>-3.5732791e-01</flt>
<flt>-1.8571858e-01</flt> <flt>3.7898698e-01</flt> <flt>1.3706646e+00</flt>
<flt>2.8470921e+00</flt> <flt>2.2572462e+00</flt> <flt>1.6880483e-01</flt>
<flt>-4.2563374e+00</flt> <flt>-1.1970616e+00</flt> <flt>-8.7616180e-01</flt>
<flt>-1.0382759e-01</flt> <flt>-4.4650338e-02</flt> <flt>-6.3265147e-03</flt>
<flt>5.2328603e-03</flt> <flt>1.9807049e+00</flt> <flt>1.3081524e-01</flt>
<flt>4.1372958e-01</flt> <flt>9.6660265e-02</flt> <flt>3.1575215e-01</flt>
<flt>5.3110421e-02</flt> <flt>2.1513048e-01</flt> <flt>5.2882299e-02</flt>
<flt>2.1103032e-01</flt> <flt>3.8057025e-02</flt> <flt>1.1112007e-01</flt>
<flt>1.3861357e-02</flt> <flt>4.3288401e-02</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-4.3553556e-04</flt> <flt>-2.4277943e-03</flt>
<flt>-1.0617602e-02</flt> <flt>-2.3018446e-03</flt> <flt>2.0670144e-03</flt>
<flt>-9.1171752e-03</flt> <flt>3.3696045e-02</flt> <flt>4.7932228e-02</flt>
<flt>-1.5875070e-03</flt> <flt>-2.3006573e-02</flt> <flt>9.0838623e-02</flt>
<flt>-1.8418482e-01</flt> <flt>-5.4924676e-01</flt> <flt>-8.6125038e-01</flt>
<flt>-5.3693673e-01</flt> <flt>1.2719719e-01</flt> <flt>1.7267916e+00</flt>
<flt>3.2144931e-01</flt> <flt>3.1163019e-01</flt> <flt>1.1488635e-01</flt>
<flt>-7.9666198e-02</flt> <flt>-7.4694077e-02</flt> <flt>-1.3389156e-02</flt>
<flt>1.3419778e+00</flt> <flt>2.0433482e-01</flt> <flt>8.7547057e-01</flt>
<flt>-1.2878804e-01</flt> <flt>6.4892391e-01</flt> <flt>-8.7219389e-02</flt>
<flt>2.8124734e-01</flt> <flt>2.2560288e-02</flt> <flt>7.9427882e-02</flt>
<flt>6.2118155e-02</flt> <flt>1.8810437e-02</flt> <flt>3.5331736e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-6.8664518e-05</flt>
<flt>-4.2784998e-04</flt> <flt>-1.8884678e-03</flt> <flt>-1.0292271e-04</flt>
<flt>1.1255601e-03</flt> <flt>-1.6236809e-03</flt> <flt>8.0529356e-03</flt>
<flt>3.1720010e-03</flt> <flt>-1.7685257e-02</flt> <flt>-4.3784561e-02</flt>
<flt>-5.6865660e-03</flt> <flt>-5.3794819e-03</flt> <flt>1.8001453e-02</flt>
<flt>1.0224560e-01</flt> <flt>2.3357504e-01</flt> <flt>1.1793670e+00</flt>
<flt>1.4213665e+00</flt> <flt>4.2091992e+00</flt> <flt>-4.0163451e-01</flt>
<flt>-2.5021484e+00</flt> <flt>-3.6322589e+00</flt> <flt>-1.2520446e+00</flt>
<flt>-4.2230953e-01</flt> <flt>1.9328239e+00</flt> <flt>-9.3378830e-02</flt>
<flt>4.3150732e-01</flt> <flt>-1.0789182e-01</flt> <flt>3.3529282e-01</flt>
<flt>-2.5789859e-02</flt> <flt>3.0957701e-01</flt> <flt>3.9362672e-02</flt>
<flt>1.7026967e-01</flt> <flt>2.8904574e-02</flt> <flt>9.7727177e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-2.4203583e-04</flt>
<flt>-1.4435400e-03</flt> <flt>-6.3657483e-03</flt> <flt>-9.2078707e-04</flt>
<flt>2.1516986e-03</flt> <flt>-6.1553920e-03</flt> <flt>2.2603959e-02</flt>
<flt>2.0676170e-02</flt> <flt>-2.4299489e-02</flt> <flt>-6.9212112e-02</flt>
<flt>3.6811923e-02</flt> <flt>1.5864340e-02</flt> <flt>-6.2190351e-02</flt>
<flt>-1.0917616e-02</flt> <flt>5.5809524e-02</flt> <flt>-2.9421555e-01</flt>
<flt>-5.3661650e-01</flt> <flt>-2.4679445e+00</flt> <flt>-7.3112917e-02</flt>
<flt>8.0915001e-01</flt> <flt>1.0904352e+00</flt> <flt>2.8307979e-01</flt>
<flt>1.0084386e-01</flt> <flt>2.2752644e+00</flt> <flt>-1.2825109e-01</flt>
<flt>1.3508439e+00</flt> <flt>-3.4880698e-01</flt> <flt>5.5862554e-01</flt>
<flt>-9.6017465e-02</flt> <flt>1.5333347e-01</flt> <flt>7.7453826e-02</flt>
<flt>2.8675659e-02</flt> <flt>3.9568150e-02</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-1.3768654e-04</flt> <flt>-5.8758485e-04</flt>
<flt>-2.4437390e-03</flt> <flt>-1.3189544e-03</flt> <flt>-9.1024225e-04</flt>
<flt>-5.5816895e-04</flt> <flt>4.0796591e-03</flt> <flt>2.5036460e-02</flt>
<flt>4.3042301e-02</flt> <flt>8.1404551e-02</flt> <flt>5.9111441e-02</flt>
<flt>-1.5815119e-01</flt> <flt>-5.0150297e-01</flt> <flt>-9.2380784e-01</flt>
<flt>-5.5765671e-01</flt> <flt>1.8560564e+00</flt> <flt>3.9080767e+00</flt>
<flt>8.4866772e+00</flt> <flt>2.7480322e+00</flt> <flt>-4.7523216e+00</flt>
<flt>-7.2587028e+00</flt> <flt>-2.7148502e+00</flt> <flt>-8.9052252e-01</flt>
<flt>1.9013551e+00</flt> <flt>-3.0197685e-01</flt> <flt>3.7580235e-01</flt>
<flt>-1.0687078e-01</flt> <flt>3.1428201e-01</flt> <flt>1.6037213e-02</flt>
<flt>1.5412097e-01</flt> <flt>2.4237022e-02</flt> <flt>9.0152011e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-1.2882465e-04</flt>
<flt>-8.0488977e-04</flt> <flt>-3.5638502e-03</flt> <flt>-3.4186343e-04</flt>
<flt>1.5700750e-03</flt> <flt>-3.6775921e-03</flt> <flt>1.3615104e-02</flt>
<flt>8.6852581e-03</flt> <flt>-2.3779756e-02</flt> <flt>-5.9928080e-02</flt>
<flt>1.2990937e-02</flt> <flt>4.1594997e-02</flt> <flt>7.4204239e-02</flt>
<flt>1.7465962e-01</flt> <flt>1.4269547e-01</flt> <flt>-5.7850875e-01</flt>
<flt>-1.1537907e+00</flt> <flt>-2.5311495e+00</flt> <flt>-1.2861757e+00</flt>
<flt>1.5224212e+00</flt> <flt>2.1405012e+00</flt> <flt>6.6789368e-01</flt>
<flt>2.2620883e-01</flt> <flt>2.1663449e+00</flt> <flt>-1.0763687e-01</flt>
<flt>6.8615200e-01</flt> <flt>-2.0577410e-01</flt> <flt>1.7511010e-01</flt>
<flt>5.1790778e-02</flt> <flt>3.8139750e-02</flt> <flt>5.0840193e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-1.1860612e-04</flt>
<flt>-4.6148642e-04</flt> <flt>-1.8864441e-03</flt> <flt>-1.3345023e-03</flt>
<flt>-1.3613443e-03</flt> <flt>-7.9865129e-05</flt> <flt>1.3844489e-03</flt>
<flt>2.4861487e-02</flt> <flt>5.0983892e-02</flt> <flt>1.0053071e-01</flt>
<flt>6.3570873e-02</flt> <flt>-1.6371644e-01</flt> <flt>-5.3057141e-01</flt>
<flt>-1.0025315e+00</flt> <flt>-6.7217480e-01</flt> <flt>1.3553723e+00</flt>
<flt>3.5943268e+00</flt> <flt>7.3146868e+00</flt> <flt>4.1666781e+00</flt>
<flt>-2.7496109e+00</flt> <flt>-8.1459057e+00</flt> <flt>-3.1996929e+00</flt>
<flt>-1.2152766e+00</flt> <flt>1.7614120e+00</flt> <flt>-1.4540646e-01</flt>
<flt>3.0785633e-01</flt> <flt>3.9615861e-03</flt> <flt>1.4522268e-01</flt>
<flt>1.9502694e-02</flt> <flt>7.9266981e-02</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-4.8441827e-05</flt> <flt>-3.6060823e-04</flt>
<flt>-1.6332758e-03</flt> <flt>7.9368728e-05</flt> <flt>1.1567089e-03</flt>
<flt>-2.0626603e-03</flt> <flt>7.4139213e-03</flt> <flt>-2.4754346e-04</flt>
<flt>-2.4013475e-02</flt> <flt>-5.3711529e-02</flt> <flt>-7.6240552e-03</flt>
<flt>4.3067906e-02</flt> <flt>1.2698844e-01</flt> <flt>2.8283998e-01</flt>
<flt>2.1321857e-01</flt> <flt>-4.0775925e-01</flt> <flt>-1.1159196e+00</flt>
<flt>-2.2232784e+00</flt> <flt>-1.3222658e+00</flt> <flt>-5.3459421e-02</flt>
<flt>2.4425163e+00</flt> <flt>8.5592304e-01</flt> <flt>2.9810394e-01</flt>
<flt>1.0484696e+00</flt> <flt>1.4001702e-01</flt> <flt>1.0034953e-01</flt>
<flt>2.7529447e-02</flt> <flt>1.8516806e-02</flt> <flt>1.4657978e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-6.0241408e-05</flt>
<flt>-2.5179498e-04</flt> <flt>-1.0457940e-03</flt> <flt>-6.1764619e-04</flt>
<flt>-5.2913910e-04</flt> <flt>-2.5605444e-04</flt> <flt>1.3667727e-03</flt>
<flt>1.1625489e-02</flt> <flt>2.1532267e-02</flt> <flt>4.1962668e-02</flt>
<flt>2.9191774e-02</flt> <flt>-7.2148357e-02</flt> <flt>-2.3581070e-01</flt>
<flt>-4.4093471e-01</flt> <flt>-2.9816233e-01</flt> <flt>5.6549011e-01</flt>
<flt>1.4951612e+00</flt> <flt>3.2330002e+00</flt> <flt>1.9026602e+00</flt>
<flt>7.5407622e-02</flt> <flt>-5.0136442e+00</flt> <flt>-1.7629266e+00</flt>
<flt>-7.6306259e-01</flt> <flt>1.6973685e+00</flt> <flt>1.0856425e-02</flt>
<flt>1.5208281e-01</flt> <flt>2.2684219e-02</flt> <flt>9.0862705e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-6.4739422e-05</flt>
<flt>-4.1710027e-04</flt> <flt>-1.8575150e-03</flt> <flt>-1.2697466e-04</flt>
<flt>9.0858454e-04</flt> <flt>-1.9845052e-03</flt> <flt>7.3496335e-03</flt>
<flt>3.5509299e-03</flt> <flt>-1.5332322e-02</flt> <flt>-3.6430118e-02</flt>
<flt>2.2273709e-03</flt> <flt>1.6058539e-02</flt> <flt>4.0918934e-02</flt>
<flt>1.1813129e-01</flt> <flt>1.0554587e-01</flt> <flt>-1.6896993e-01</flt>
<flt>-4.5658936e-01</flt> <flt>-1.0760135e+00</flt> <flt>-6.6667615e-01</flt>
<flt>-2.1449567e-01</flt> <flt>1.5724200e-01</flt> <flt>6.7810261e-01</flt>
<flt>3.2368464e-01</flt> <flt>1.0292669e+00</flt> <flt>2.1447958e-01</flt>
<flt>1.1490658e-02</flt> <flt>2.6006619e-02</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-2.4403193e-05</flt> <flt>-1.1846398e-04</flt>
<flt>-5.0597690e-04</flt> <flt>-1.8983560e-04</flt> <flt>-4.8091230e-05</flt>
<flt>-2.9623302e-04</flt> <flt>1.2144170e-03</flt> <flt>3.7050295e-03</flt>
<flt>4.4170915e-03</flt> <flt>7.8051969e-03</flt> <flt>8.6355075e-03</flt>
<flt>-1.8012155e-02</flt> <flt>-6.1540272e-02</flt> <flt>-1.1132393e-01</flt>
<flt>-7.2270579e-02</flt> <flt>1.3449126e-01</flt> <flt>3.6853479e-01</flt>
<flt>7.5198591e-01</flt> <flt>5.0482939e-01</flt> <flt>1.0434242e-02</flt>
<flt>-1.0118937e+00</flt> <flt>-7.7622836e-01</flt> <flt>-1.8161433e-01</flt>
<flt>1.5489587e+00</flt> <flt>2.2856763e-02</flt> <flt>7.0904044e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-4.2758291e-05</flt>
<flt>-2.4855142e-04</flt> <flt>-1.0916830e-03</flt> <flt>-1.8212254e-04</flt>
<flt>3.3025923e-04</flt> <flt>-9.9632117e-04</flt> <flt>3.7759720e-03</flt>
<flt>3.9851433e-03</flt> <flt>-3.0317895e-03</flt> <flt>-9.1974093e-03</flt>
<flt>6.9880069e-03</flt> <flt>-5.0107439e-03</flt> <flt>-2.4964358e-02</flt>
<flt>-2.8787663e-02</flt> <flt>-6.5262382e-03</flt> <flt>2.2378661e-02</flt>
<flt>6.4770043e-02</flt> <flt>4.9696182e-02</flt> <flt>1.2396362e-01</flt>
<flt>1.1104682e-01</flt> <flt>1.5896350e-02</flt> <flt>-1.4123175e+00</flt>
<flt>-3.0305303e-02</flt> <flt>7.7872390e-01</flt> <flt>3.4735371e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>-8.1144269e-06</flt>
<flt>-4.3842170e-05</flt> <flt>-1.9048457e-04</flt> <flt>-4.6815262e-05</flt>
<flt>2.8931059e-05</flt> <flt>-1.5070453e-04</flt> <flt>5.8221280e-04</flt>
<flt>9.6089439e-04</flt> <flt>3.1035015e-04</flt> <flt>1.0646788e-04</flt>
<flt>2.0299392e-03</flt> <flt>-2.7897445e-03</flt> <flt>-1.1126247e-02</flt>
<flt>-1.8542466e-02</flt> <flt>-1.0846432e-02</flt> <flt>1.9609573e-02</flt>
<flt>5.3633994e-02</flt> <flt>1.0748927e-01</flt> <flt>7.5912910e-02</flt>
<flt>5.2354766e-02</flt> <flt>-1.4090934e-01</flt> <flt>-8.1800887e-02</flt>
<flt>3.9335083e-01</flt> <flt>1.7645958e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>-2.1328107e-05</flt> <flt>-1.2314824e-04</flt>
<flt>-5.4024485e-04</flt> <flt>-9.3880901e-05</flt> <flt>1.5650031e-04</flt>
<flt>-4.8796127e-04</flt> <flt>1.8495024e-03</flt> <flt>2.0399936e-03</flt>
<flt>-1.2668378e-03</flt> <flt>-4.1586353e-03</flt> <flt>3.7667008e-03</flt>
<flt>-2.0844386e-03</flt> <flt>-1.3072397e-02</flt> <flt>-1.6411329e-02</flt>
<flt>-5.0083531e-03</flt> <flt>1.0513318e-02</flt> <flt>2.9973717e-02</flt>
<flt>3.2522482e-02</flt> <flt>4.5818634e-02</flt> <flt>1.0558731e-01</flt>
<flt>2.5696620e-02</flt> <flt>-7.1459467e-02</flt> <flt>-1.0389299e+00</flt>
<flt>8.9114875e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>8.8879544e+01</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>7.6726720e+01</flt> <flt>1.5772817e+00</flt>
<flt>5.5798202e+00</flt> <flt>-4.6810921e-01</flt> <flt>-2.7094152e+00</flt>
<flt>-3.8058866e+00</flt> <flt>-1.6322187e+00</flt> <flt>-6.2798508e-01</flt>
<flt>1.5843069e-01</flt> <flt>9.9840676e-02</flt> <flt>8.7212870e-02</flt>
<flt>3.2845306e-02</flt> <flt>2.6409619e-02</flt> <flt>1.2502096e-02</flt>
<flt>4.1893666e-03</flt> <flt>-2.6943372e-03</flt> <flt>-4.4983240e-03</flt>
<flt>-2.0126659e-03</flt> <flt>-7.8072754e-04</flt> <flt>2.4681739e-04</flt>
<flt>5.5198309e-04</flt> <flt>2.3002184e-04</flt> <flt>7.7107544e-05</flt>
<flt>9.3513038e+01</flt> <flt>1.3633789e+01</flt> <flt>4.2578178e+00</flt>
<flt>-7.5350827e+00</flt> <flt>-1.1060957e+01</flt> <flt>-5.2273778e+00</flt>
<flt>-2.0569408e+00</flt> <flt>3.8027397e-01</flt> <flt>2.4939300e-01</flt>
<flt>2.3869282e-01</flt> <flt>1.0292150e-01</flt> <flt>9.9901096e-02</flt>
<flt>4.7173540e-02</flt> <flt>1.6883709e-02</flt> <flt>-9.3290002e-03</flt>
<flt>-1.5882720e-02</flt> <flt>-6.9335796e-03</flt> <flt>-2.7839274e-03</flt>
<flt>7.7671328e-04</flt> <flt>1.9475483e-03</flt> <flt>8.5354533e-04</flt>
<flt>2.8002440e-04</flt> <flt>1.6031628e+02</flt> <flt>1.2327137e+01</flt>
<flt>-2.1195839e+01</flt> <flt>-4.0016556e+01</flt> <flt>-1.8032594e+01</flt>
<flt>-7.9760563e+00</flt> <flt>1.0128349e+00</flt> <flt>6.5038982e-01</flt>
<flt>7.7185868e-01</flt> <flt>3.7721503e-01</flt> <flt>4.1604854e-01</flt>
<flt>1.9524041e-01</flt> <flt>7.3515833e-02</flt> <flt>-3.6778941e-02</flt>
<flt>-6.3597929e-02</flt> <flt>-2.7639151e-02</flt> <flt>-1.1231303e-02</flt>
<flt>2.9933389e-03</flt> <flt>7.7757259e-03</flt> <flt>3.4521975e-03</flt>
<flt>1.1270063e-03</flt> <flt>1.5392891e+02</flt> <flt>-3.5703247e+00</flt>
<flt>-2.5002098e+01</flt> <flt>-1.3893496e+01</flt> <flt>-7.0295438e+00</flt>
<flt>-3.2604055e-01</flt> <flt>-4.2854621e-01</flt> <flt>2.5581049e-01</flt>
<flt>2.6877775e-01</flt> <flt>4.0040259e-01</flt> <flt>1.8343704e-01</flt>
<flt>8.1786369e-02</flt> <flt>-3.1695091e-02</flt> <flt>-5.8035212e-02</flt>
<flt>-2.7084419e-02</flt> <flt>-1.0501421e-02</flt> <flt>3.3249682e-03</flt>
<flt>6.9225822e-03</flt> <flt>2.7525219e-03</flt> <flt>9.4837496e-04</flt>
<flt>1.4394529e+02</flt> <flt>1.2008465e+01</flt> <flt>9.1485894e+00</flt>
<flt>-4.9906801e+00</flt> <flt>-6.6223812e+00</flt> <flt>-4.9703154e+00</flt>
<flt>-1.9524907e+00</flt> <flt>-6.7626942e-02</flt> <flt>6.6949202e-01</flt>
<flt>2.9352920e-01</flt> <flt>1.7589798e-01</flt> <flt>-3.2234295e-02</flt>
<flt>-7.3361178e-02</flt> <flt>-3.6325435e-02</flt> <flt>-1.4376458e-02</flt>
<flt>4.2316466e-03</flt> <flt>8.2768217e-03</flt> <flt>3.1035571e-03</flt>
<flt>1.1139188e-03</flt> <flt>1.6916768e+02</flt> <flt>3.2354368e+01</flt>
<flt>8.2989107e+00</flt> <flt>-1.3480973e+01</flt> <flt>-8.9755496e+00</flt>
<flt>-5.1148545e+00</flt> <flt>-9.7243988e-01</flt> <flt>3.2067081e-01</flt>
<flt>1.2995073e-01</flt> <flt>1.4367476e-01</flt> <flt>2.2149546e-02</flt>
<flt>1.0442065e-02</flt> <flt>4.9050377e-03</flt> <flt>-4.4343979e-04</flt>
<flt>-2.4364993e-03</flt> <flt>-2.0479759e-03</flt> <flt>-2.8228480e-04</flt>
<flt>-1.5336353e-04</flt> <flt>1.5173766e+02</flt> <flt>3.9469514e+00</flt>
<flt>-2.1722134e+01</flt> <flt>-1.5839844e+01</flt> <flt>-7.7888520e+00</flt>
<flt>-1.2874655e+00</flt> <flt>7.2047558e-01</flt> <flt>2.8522629e-01</flt>
<flt>2.9087527e-01</flt> <flt>1.3379291e-02</flt> <flt>-2.7221750e-02</flt>
<flt>-2.3916906e-02</flt> <flt>-8.8630970e-03</flt> <flt>3.2510570e-03</flt>
<flt>1.3737854e-03</flt> <flt>-8.9645267e-04</flt> <flt>-2.2470280e-05</flt>
<flt>1.3992086e+02</flt> <flt>1.8324911e+00</flt> <flt>4.4925731e+00</flt>
<flt>-4.4646551e+00</flt> <flt>-5.0866790e+00</flt> <flt>-7.3021485e+00</flt>
<flt>-3.3553453e+00</flt> <flt>-1.4742681e+00</flt> <flt>5.8606784e-01</flt>
<flt>1.0672434e+00</flt> <flt>4.9650573e-01</flt> <flt>1.9265644e-01</flt>
<flt>-6.0784819e-02</flt> <flt>-1.2753632e-01</flt> <flt>-5.0963443e-02</flt>
<flt>-1.7513906e-02</flt> <flt>1.5202286e+02</flt> <flt>3.2633114e+01</flt>
<flt>1.3005150e+01</flt> <flt>-8.1488311e+00</flt> <flt>-1.7838567e+01</flt>
<flt>-8.3153439e+00</flt> <flt>-3.9702404e+00</flt> <flt>1.2744584e+00</flt>
<flt>2.4562260e+00</flt> <flt>1.1744356e+00</flt> <flt>4.5342018e-01</flt>
<flt>-1.4620296e-01</flt> <flt>-2.8828063e-01</flt> <flt>-1.1058476e-01</flt>
<flt>-3.8897918e-02</flt> <flt>1.7898514e+02</flt> <flt>1.9747289e+01</flt>
<flt>-1.2260456e+01</flt> <flt>-3.8547261e+01</flt> <flt>-1.7047793e+01</flt>
<flt>-8.9587959e+00</flt> <flt>2.4894700e+00</flt> <flt>4.9432581e+00</flt>
<flt>2.3832710e+00</flt> <flt>9.2429441e-01</flt> <flt>-2.9220822e-01</flt>
<flt>-5.7616114e-01</flt> <flt>-2.1994948e-01</flt> <flt>-7.7627692e-02</flt>
<flt>1.5199494e+02</flt> <flt>2.6834032e+00</flt> <flt>-2.6464315e+01</flt>
<flt>-1.2250328e+01</flt> <flt>-6.9263618e+00</flt> <flt>1.2868824e+00</flt>
<flt>2.9290853e+00</flt> <flt>1.4088944e+00</flt> <flt>5.7318609e-01</flt>
<flt>-1.5190769e-01</flt> <flt>-3.3199409e-01</flt> <flt>-1.3326770e-01</flt>
<flt>-4.6370304e-02</flt> <flt>1.4282521e+02</flt> <flt>4.8959888e+00</flt>
<flt>1.0929230e+01</flt> <flt>-1.0735192e+00</flt> <flt>-5.0140232e+00</flt>
<flt>-7.0455612e+00</flt> <flt>-3.1037286e+00</flt> <flt>-1.0952406e+00</flt>
<flt>4.8563859e-01</flt> <flt>8.9994616e-01</flt> <flt>3.4095236e-01</flt>
<flt>1.1710243e-01</flt> <flt>1.7906780e+02</flt> <flt>4.4672497e+01</flt>
<flt>2.2646030e+01</flt> <flt>-1.4648374e+01</flt> <flt>-2.3144759e+01</flt>
<flt>-1.0920487e+01</flt> <flt>-3.9811061e+00</flt> <flt>1.4734106e+00</flt>
<flt>2.8805490e+00</flt> <flt>1.1118206e+00</flt> <flt>3.8488536e-01</flt>
<flt>1.6778664e+02</flt> <flt>2.2523106e+01</flt> <flt>-2.5485659e+01</flt>
<flt>-4.6173554e+01</flt> <flt>-2.0830874e+01</flt> <flt>-8.0933364e+00</flt>
<flt>2.7824866e+00</flt> <flt>5.4686179e+00</flt> <flt>2.1162053e+00</flt>
<flt>7.3420467e-01</flt> <flt>1.6599360e+02</flt> <flt>-1.3795512e+01</flt>
<flt>-3.2547128e+01</flt> <flt>-1.6228355e+01</flt> <flt>-6.5368771e+00</flt>
<flt>1.7052592e+00</flt> <flt>3.6767998e+00</flt> <flt>1.4467133e+00</flt>
<flt>5.0873056e-01</flt> <flt>1.4274192e+02</flt> <flt>1.1801435e+01</flt>
<flt>1.4926213e+01</flt> <flt>-1.8880453e+00</flt> <flt>-5.6551901e+00</flt>
<flt>-7.9262849e+00</flt> <flt>-2.6615990e+00</flt> <flt>-8.9457090e-01</flt>
<flt>1.6896588e+02</flt> <flt>4.2257482e+01</flt> <flt>1.4793624e+01</flt>
<flt>-1.2561232e+01</flt> <flt>-1.9734219e+01</flt> <flt>-7.2936430e+00</flt>
<flt>-2.4256950e+00</flt> <flt>1.6362281e+02</flt> <flt>1.0545244e+01</flt>
<flt>-2.3973330e+01</flt> <flt>-4.2354465e+01</flt> <flt>-1.5163550e+01</flt>
<flt>-5.3369357e+00</flt> <flt>1.4892865e+02</flt> <flt>-5.3703586e+00</flt>
<flt>-2.0981250e+01</flt> <flt>-9.5896511e+00</flt> <flt>-3.3747097e+00</flt>
<flt>1.3776222e+02</flt> <flt>7.4080929e+00</flt> <flt>2.0497566e+00</flt>
<flt>-1.0502746e+00</flt> <flt>1.5846243e+02</flt> <flt>1.9895132e+01</flt>
<flt>8.1757827e+00</flt> <flt>1.3207073e+02</flt> <flt>3.2551985e+00</flt>
<flt>1.2761701e+02</flt> </cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>20</ind>
<ind>21</ind>
<ind>15</ind>
<ind>16</ind>
<ind>10</ind>
<ind>11</ind>
<ind>87</ind>
<ind>88</ind>
<ind>82</ind>
<ind>83</ind>
<ind>77</ind>
<ind>78</ind>
<ind>69</ind>
<ind>70</ind>
<ind>64</ind>
<ind>65</ind>
<ind>59</ind>
<ind>60</ind>
<ind>51</ind>
<ind>52</ind>
<ind>46</ind>
<ind>47</ind>
<ind>41</ind>
<ind>42</ind>
<ind>33</ind>
<ind>34</ind>
<ind>28</ind>
<ind>29</ind>
<ind>2</ind>
<ind>3</ind>
<ind>5</ind>
<ind>6</ind>
<ind>8</ind>
<ind>9</ind>
<ind>13</ind>
<ind>14</ind>
<ind>18</ind>
<ind>19</ind>
<ind>23</ind>
<ind>24</ind>
<ind>26</ind>
<ind>27</ind>
<ind>31</ind>
<ind>32</ind>
<ind>36</ind>
<ind>37</ind>
<ind>39</ind>
<ind>40</ind>
<ind>44</ind>
<ind>45</ind>
<ind>49</ind>
<ind>50</ind>
<ind>54</ind>
<ind>55</ind>
<ind>57</ind>
<ind>58</ind>
<ind>62</ind>
<ind>63</ind>
<ind>67</ind>
<ind>68</ind>
<ind>72</ind>
<ind>73</ind>
<ind>75</ind>
<ind>76</ind>
<ind>80</ind>
<ind>81</ind>
<ind>85</ind>
<ind>86</ind>
<ind>90</ind>
<ind>91</ind>
<ind>93</ind>
<ind>94</ind>
<ind>96</ind>
<ind>97</ind>
<ind>99</ind>
<ind>100</ind>
<ind>102</ind>
<ind>103</ind>
<ind>1</ind>
<ind>4</ind>
<ind>7</ind>
<ind>12</ind>
<ind>17</ind>
<ind>22</ind>
<ind>25</ind>
<ind>30</ind>
<ind>35</ind>
<ind>38</ind>
<ind>43</ind>
<ind>48</ind>
<ind>53</ind>
<ind>56</ind>
<ind>61</ind>
<ind>66</ind>
<ind>71</ind>
<ind>74</ind>
<ind>79</ind>
<ind>84</ind>
<ind>89</ind>
<ind>92</ind>
<ind>95</ind>
<ind>98</ind>
<ind>101</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>1001</from> <to>4010</to>
   <obs>83.0861799999999846</obs> <adj>83.0842401855151280</adj> <stdev>9.2731003598082076</stdev>
   <qrr>539.010</qrr> <f>62.908</f> <std-residual>0.836</std-residual>
   <err-obs>-22.493</err-obs> <err-adj>-3.095</err-adj>
   </direction>
<direction> <from>1001</from> <to>40065</to>
   <obs>299.7771900000000187</obs> <adj>299.7799800067704155</adj> <stdev>10.6583493555216968</stdev>
   <qrr>511.400</qrr> <f>57.367</f> <std-residual>1.234</std-residual>
   <err-obs>34.098</err-obs> <err-adj>6.198</err-adj>
   </direction>
<direction> <from>1001</from> <to>90</to>
   <obs>84.0369599999999934</obs> <adj>84.0367646000482864</adj> <stdev>9.8319831148574472</stdev>
   <qrr>528.332</qrr> <f>60.672</f> <std-residual>0.085</std-residual>
   <err-obs>-2.312</err-obs> <err-adj>-0.358</err-adj>
   </direction>
<direction> <from>1001</from> <to>88</to>
   <obs>81.0532299999999992</obs> <adj>81.0514456402715950</adj> <stdev>13.1875141852430016</stdev>
   <qrr>451.089</qrr> <f>47.250</f> <std-residual>0.840</std-residual>
   <err-obs>-24.723</err-obs> <err-adj>-6.879</err-adj>
   </direction>
<direction> <from>1001</from> <to>80</to>
   <obs>77.1949800000000010</obs> <adj>77.1960716339717408</adj> <stdev>17.8464719924080626</stdev>
   <qrr>306.503</qrr> <f>28.614</f> <std-residual>0.624</std-residual>
   <err-obs>22.260</err-obs> <err-adj>11.343</err-adj>
   </direction>
<direction> <from>1001</from> <to>70</to>
   <obs>303.7726200000000176</obs> <adj>303.7715386700721183</adj> <stdev>17.0051450116793532</stdev>
   <qrr>335.825</qrr> <f>31.979</f> <std-residual>0.590</std-residual>
   <err-obs>-20.125</err-obs> <err-adj>-9.311</err-adj>
   </direction>
<direction> <from>1001</from> <to>50</to>
   <obs>303.8207600000000070</obs> <adj>303.8224490930672914</adj> <stdev>9.7748762158132614</stdev>
   <qrr>529.452</qrr> <f>60.900</f> <std-residual>0.734</std-residual>
   <err-obs>19.939</err-obs> <err-adj>3.048</err-adj>
   </direction>
<direction> <from>1001</from> <to>60</to>
   <obs>299.6663399999999911</obs> <adj>299.6657701702835084</adj> <stdev>10.9719528215889888</stdev>
   <qrr>504.616</qrr> <f>56.112</f> <std-residual>0.254</std-residual>
   <err-obs>-7.058</err-obs> <err-adj>-1.359</err-adj>
   </direction>
<distance> <from>1001</from> <to>4010</to>
   <obs>91.0074999999999932</obs> <adj>91.0048211954726867</adj> <stdev>1.0348026825181622</stdev>
   <qrr>7.929</qrr> <f>65.507</f> <std-residual>0.951</std-residual>
   <err-obs>-3.041</err-obs> <err-adj>-0.362</err-adj>
   </distance>
<distance> <from>1001</from> <to>40065</to>
   <obs>65.7236999999999938</obs> <adj>65.7207997190192543</adj> <stdev>1.0192604778024359</stdev>
   <qrr>7.961</qrr> <f>66.025</f> <std-residual>1.028</std-residual>
   <err-obs>-3.279</err-obs> <err-adj>-0.378</err-adj>
   </distance>
<distance> <from>1001</from> <to>90</to>
   <obs>53.0153000000000034</obs> <adj>53.0134738494816915</adj> <stdev>1.0354755212817468</stdev>
   <qrr>7.928</qrr> <f>65.484</f> <std-residual>0.649</std-residual>
   <err-obs>-2.073</err-obs> <err-adj>-0.247</err-adj>
   </distance>
<distance> <from>1001</from> <to>88</to>
   <obs>24.5683000000000007</obs> <adj>24.5658589041504811</adj> <stdev>1.0327355788500856</stdev>
   <qrr>7.933</qrr> <f>65.575</f> <std-residual>0.867</std-residual>
   <err-obs>-2.769</err-obs> <err-adj>-0.328</err-adj>
   </distance>
<distance> <from>1001</from> <to>80</to>
   <obs>16.5873999999999988</obs> <adj>16.5854502321461545</adj> <stdev>1.0264656115093882</stdev>
   <qrr>7.946</qrr> <f>65.784</f> <std-residual>0.692</std-residual>
   <err-obs>-2.208</err-obs> <err-adj>-0.259</err-adj>
   </distance>
<distance> <from>1001</from> <to>70</to>
   <obs>22.6541999999999994</obs> <adj>22.6523514904586065</adj> <stdev>1.0070819981957362</stdev>
   <qrr>7.986</qrr> <f>66.431</f> <std-residual>0.654</std-residual>
   <err-obs>-2.083</err-obs> <err-adj>-0.235</err-adj>
   </distance>
<distance> <from>1001</from> <to>50</to>
   <obs>121.9664999999999964</obs> <adj>121.9637007620828797</adj> <stdev>1.0069061893879421</stdev>
   <qrr>7.986</qrr> <f>66.436</f> <std-residual>0.991</std-residual>
   <err-obs>-3.155</err-obs> <err-adj>-0.355</err-adj>
   </distance>
<distance> <from>1001</from> <to>60</to>
   <obs>57.8171999999999997</obs> <adj>57.8156001074026662</adj> <stdev>1.0195618884999580</stdev>
   <qrr>7.960</qrr> <f>66.015</f> <std-residual>0.567</std-residual>
   <err-obs>-1.809</err-obs> <err-adj>-0.209</err-adj>
   </distance>
<direction> <from>1002</from> <to>4004</to>
   <obs>162.7287999999999784</obs> <adj>162.7227888936972704</adj> <stdev>9.6475547040082841</stdev>
   <qrr>806.925</qrr> <f>67.841</f> <std-residual>2.116</std-residual>
   <err-obs>-67.045</err-obs> <err-adj>-6.934</err-adj>
   </direction>
<direction> <from>1002</from> <to>40065</to>
   <obs>157.6684999999999661</obs> <adj>157.6769732995939819</adj> <stdev>15.5076770217733397</stdev>
   <qrr>659.512</qrr> <f>48.308</f> <std-residual>3.299</std-residual>
   <err-obs>115.630</err-obs> <err-adj>30.898</err-adj>
   </direction>
<direction> <from>1002</from> <to>90</to>
   <obs>349.5601700000000278</obs> <adj>349.5616963928169412</adj> <stdev>9.8254751952914479</stdev>
   <qrr>528.460</qrr> <f>60.698</f> <std-residual>0.664</std-residual>
   <err-obs>18.052</err-obs> <err-adj>2.788</err-adj>
   </direction>
<direction> <from>1002</from> <to>88</to>
   <obs>351.5140599999999154</obs> <adj>351.5138881703255151</adj> <stdev>10.2930522933247772</stdev>
   <qrr>519.053</qrr> <f>58.828</f> <std-residual>0.075</std-residual>
   <err-obs>-2.069</err-obs> <err-adj>-0.351</err-adj>
   </direction>
<direction> <from>1002</from> <to>80</to>
   <obs>352.0825899999999820</obs> <adj>352.0846692376321130</adj> <stdev>10.5585101795963237</stdev>
   <qrr>513.518</qrr> <f>57.766</f> <std-residual>0.918</std-residual>
   <err-obs>25.306</err-obs> <err-adj>4.514</err-adj>
   </direction>
<direction> <from>1002</from> <to>50</to>
   <obs>164.2202899999999772</obs> <adj>164.2177133504585527</adj> <stdev>10.1188035903835285</stdev>
   <qrr>522.610</qrr> <f>59.525</f> <std-residual>1.127</std-residual>
   <err-obs>-30.815</err-obs> <err-adj>-5.048</err-adj>
   </direction>
<direction> <from>1002</from> <to>70</to>
   <obs>354.2208600000000160</obs> <adj>354.2205867121285792</adj> <stdev>17.4559635028201399</stdev>
   <qrr>320.289</qrr> <f>30.176</f> <std-residual>0.153</std-residual>
   <err-obs>-5.333</err-obs> <err-adj>-2.600</err-adj>
   </direction>
<direction> <from>1002</from> <to>60</to>
   <obs>156.9936399999999992</obs> <adj>156.9903370434677754</adj> <stdev>20.6730555690309004</stdev>
   <qrr>472.625</qrr> <f>31.090</f> <std-residual>1.519</std-residual>
   <err-obs>-62.897</err-obs> <err-adj>-29.867</err-adj>
   </direction>
<distance> <from>1002</from> <to>4004</to>
   <obs>142.7584999999999980</obs> <adj>142.7586340445018038</adj> <stdev>1.0585971976455160</stdev>
   <qrr>7.879</qrr> <f>64.713</f> <std-residual>0.048</std-residual>
   <err-obs>0.153</err-obs> <err-adj>0.019</err-adj>
   </distance>
<distance> <from>1002</from> <to>40065</to>
   <obs>23.7434000000000012</obs> <adj>23.7407354880102375</adj> <stdev>1.0633487796090890</stdev>
   <qrr>7.869</qrr> <f>64.555</f> <std-residual>0.950</std-residual>
   <err-obs>-3.047</err-obs> <err-adj>-0.383</err-adj>
   </distance>
<distance> <from>1002</from> <to>90</to>
   <obs>94.2511999999999972</obs> <adj>94.2514496391495982</adj> <stdev>1.0595449885481538</stdev>
   <qrr>7.877</qrr> <f>64.682</f> <std-residual>0.089</std-residual>
   <err-obs>0.285</err-obs> <err-adj>0.036</err-adj>
   </distance>
<distance> <from>1002</from> <to>88</to>
   <obs>65.8563999999999936</obs> <adj>65.8561369020674050</adj> <stdev>1.0617485716621944</stdev>
   <qrr>7.873</qrr> <f>64.608</f> <std-residual>0.094</std-residual>
   <err-obs>-0.301</err-obs> <err-adj>-0.038</err-adj>
   </distance>
<distance> <from>1002</from> <to>80</to>
   <obs>57.8048000000000002</obs> <adj>57.8016504303901684</adj> <stdev>1.0622389671455559</stdev>
   <qrr>7.872</qrr> <f>64.592</f> <std-residual>1.123</std-residual>
   <err-obs>-3.601</err-obs> <err-adj>-0.451</err-adj>
   </distance>
<distance> <from>1002</from> <to>50</to>
   <obs>80.0943999999999932</obs> <adj>80.0924779113159957</adj> <stdev>1.0561469650967306</stdev>
   <qrr>7.885</qrr> <f>64.795</f> <std-residual>0.685</std-residual>
   <err-obs>-2.194</err-obs> <err-adj>-0.272</err-adj>
   </distance>
<distance> <from>1002</from> <to>70</to>
   <obs>19.4145000000000003</obs> <adj>19.4113200126498562</adj> <stdev>1.0634548200020491</stdev>
   <qrr>7.869</qrr> <f>64.552</f> <std-residual>1.134</std-residual>
   <err-obs>-3.637</err-obs> <err-adj>-0.457</err-adj>
   </distance>
<distance> <from>1002</from> <to>60</to>
   <obs>15.8393999999999995</obs> <adj>15.8375291245142442</adj> <stdev>1.0635739360174266</stdev>
   <qrr>7.869</qrr> <f>64.548</f> <std-residual>0.667</std-residual>
   <err-obs>-2.140</err-obs> <err-adj>-0.269</err-adj>
   </distance>
<direction> <from>1003</from> <to>40065</to>
   <obs>55.0072600000000023</obs> <adj>55.0066025069108449</adj> <stdev>15.6395163193901983</stdev>
   <qrr>380.406</qrr> <f>37.442</f> <std-residual>0.337</std-residual>
   <err-obs>-10.803</err-obs> <err-adj>-4.228</err-adj>
   </direction>
<direction> <from>1003</from> <to>4004</to>
   <obs>251.7631499999999676</obs> <adj>251.7611821693885190</adj> <stdev>10.8886765053044936</stdev>
   <qrr>506.437</qrr> <f>56.445</f> <std-residual>0.874</std-residual>
   <err-obs>-24.285</err-obs> <err-adj>-4.607</err-adj>
   </direction>
<direction> <from>1003</from> <to>50</to>
   <obs>256.5228500000000054</obs> <adj>256.5254780185339882</adj> <stdev>19.1504701234578931</stdev>
   <qrr>258.259</qrr> <f>23.398</f> <std-residual>1.635</std-residual>
   <err-obs>63.599</err-obs> <err-adj>37.319</err-adj>
   </direction>
<direction> <from>1003</from> <to>60</to>
   <obs>53.4411999999999949</obs> <adj>53.4468821764247437</adj> <stdev>13.0101825610744140</stdev>
   <qrr>730.735</qrr> <f>56.633</f> <std-residual>2.102</std-residual>
   <err-obs>69.984</err-obs> <err-adj>13.162</err-adj>
   </direction>
<direction> <from>1003</from> <to>70</to>
   <obs>48.9187099999999973</obs> <adj>48.9178643627460445</adj> <stdev>9.4198963114843277</stdev>
   <qrr>536.266</qrr> <f>62.320</f> <std-residual>0.365</std-residual>
   <err-obs>-9.856</err-obs> <err-adj>-1.399</err-adj>
   </direction>
<direction> <from>1003</from> <to>3</to>
   <obs>250.7854599999999721</obs> <adj>250.7839048614736157</adj> <stdev>11.2812064072469820</stdev>
   <qrr>497.734</qrr> <f>54.875</f> <std-residual>0.697</std-residual>
   <err-obs>-19.528</err-obs> <err-adj>-3.976</err-adj>
   </direction>
<direction> <from>1003</from> <to>80</to>
   <obs>45.7302499999999981</obs> <adj>45.7291260141682585</adj> <stdev>8.7328353835447583</stdev>
   <qrr>548.738</qrr> <f>65.069</f> <std-residual>0.480</std-residual>
   <err-obs>-12.802</err-obs> <err-adj>-1.562</err-adj>
   </direction>
<direction> <from>1003</from> <to>88</to>
   <obs>45.0797099999999915</obs> <adj>45.0780338130874867</adj> <stdev>8.6781895863897063</stdev>
   <qrr>549.689</qrr> <f>65.287</f> <std-residual>0.715</std-residual>
   <err-obs>-19.058</err-obs> <err-adj>-2.296</err-adj>
   </direction>
<direction> <from>1003</from> <to>90</to>
   <obs>42.8890200000000021</obs> <adj>42.8902722978406601</adj> <stdev>8.5722135304981926</stdev>
   <qrr>551.517</qrr> <f>65.711</f> <std-residual>0.533</std-residual>
   <err-obs>14.192</err-obs> <err-adj>1.669</err-adj>
   </direction>
<distance> <from>1003</from> <to>40065</to>
   <obs>28.3048999999999999</obs> <adj>28.3005385795954290</adj> <stdev>1.0326681532529498</stdev>
   <qrr>7.934</qrr> <f>65.578</f> <std-residual>1.548</std-residual>
   <err-obs>-4.948</err-obs> <err-adj>-0.586</err-adj>
   </distance>
<distance> <from>1003</from> <to>4004</to>
   <obs>90.8382000000000005</obs> <adj>90.8347606929298763</adj> <stdev>1.0303295026551331</stdev>
   <qrr>7.938</qrr> <f>65.656</f> <std-residual>1.221</std-residual>
   <err-obs>-3.899</err-obs> <err-adj>-0.460</err-adj>
   </distance>
<distance> <from>1003</from> <to>50</to>
   <obs>28.2390000000000008</obs> <adj>28.2328807280549547</adj> <stdev>1.0332317657174084</stdev>
   <qrr>11.182</qrr> <f>70.479</f> <std-residual>1.830</std-residual>
   <err-obs>-6.703</err-obs> <err-adj>-0.584</err-adj>
   </distance>
<distance> <from>1003</from> <to>60</to>
   <obs>36.1706000000000003</obs> <adj>36.1675612995504281</adj> <stdev>1.0317366522993030</stdev>
   <qrr>7.936</qrr> <f>65.609</f> <std-residual>1.079</std-residual>
   <err-obs>-3.446</err-obs> <err-adj>-0.408</err-adj>
   </distance>
<distance> <from>1003</from> <to>70</to>
   <obs>71.2240000000000038</obs> <adj>71.2227718565180368</adj> <stdev>1.0270199983724102</stdev>
   <qrr>7.945</qrr> <f>65.766</f> <std-residual>0.436</std-residual>
   <err-obs>-1.391</err-obs> <err-adj>-0.163</err-adj>
   </distance>
<distance> <from>1003</from> <to>3</to>
   <obs>152.6008999999999958</obs> <adj>152.5979031084924316</adj> <stdev>1.5937533272078446</stdev>
   <qrr>6.460</qrr> <f>46.875</f> <std-residual>1.179</std-residual>
   <err-obs>-4.175</err-obs> <err-adj>-1.178</err-adj>
   </distance>
<distance> <from>1003</from> <to>80</to>
   <obs>109.3764999999999930</obs> <adj>109.3743185511345928</adj> <stdev>1.0219273761992067</stdev>
   <qrr>7.956</qrr> <f>65.936</f> <std-residual>0.773</std-residual>
   <err-obs>-2.468</err-obs> <err-adj>-0.286</err-adj>
   </distance>
<distance> <from>1003</from> <to>88</to>
   <obs>117.3656000000000006</obs> <adj>117.3641913809072292</adj> <stdev>1.0207104394364439</stdev>
   <qrr>7.958</qrr> <f>65.976</f> <std-residual>0.499</std-residual>
   <err-obs>-1.593</err-obs> <err-adj>-0.184</err-adj>
   </distance>
<distance> <from>1003</from> <to>90</to>
   <obs>145.5050999999999988</obs> <adj>145.5060522711974897</adj> <stdev>1.0161879712005679</stdev>
   <qrr>7.967</qrr> <f>66.127</f> <std-residual>0.337</std-residual>
   <err-obs>1.076</err-obs> <err-adj>0.123</err-adj>
   </distance>
<direction> <from>1004</from> <to>4004</to>
   <obs>50.9294999999999902</obs> <adj>50.9296561426439141</adj> <stdev>20.1528089812324929</stdev>
   <qrr>218.864</qrr> <f>19.389</f> <std-residual>0.106</std-residual>
   <err-obs>4.459</err-obs> <err-adj>2.897</err-adj>
   </direction>
<direction> <from>1004</from> <to>88</to>
   <obs>241.4035000000000082</obs> <adj>241.4092217083594960</adj> <stdev>9.8018283086914124</stdev>
   <qrr>803.924</qrr> <f>67.327</f> <std-residual>2.018</std-residual>
   <err-obs>64.055</err-obs> <err-adj>6.838</err-adj>
   </direction>
<direction> <from>1004</from> <to>2</to>
   <obs>45.6058799999999991</obs> <adj>45.5974398394142568</adj> <stdev>11.6927895993553417</stdev>
   <qrr>488.279</qrr> <f>53.229</f> <std-residual>3.820</std-residual>
   <err-obs>-108.035</err-obs> <err-adj>-23.633</err-adj>
   </direction>
<direction> <from>1004</from> <to>3</to>
   <obs>46.4522400000000104</obs> <adj>46.4581340677541732</adj> <stdev>14.2718933728106538</stdev>
   <qrr>696.313</qrr> <f>52.427</f> <std-residual>2.234</std-residual>
   <err-obs>76.182</err-obs> <err-adj>17.241</err-adj>
   </direction>
<direction> <from>1004</from> <to>80</to>
   <obs>241.9004700000000128</obs> <adj>241.9010079425653430</adj> <stdev>9.8326702822653882</stdev>
   <qrr>528.319</qrr> <f>60.669</f> <std-residual>0.234</std-residual>
   <err-obs>6.364</err-obs> <err-adj>0.984</err-adj>
   </direction>
<direction> <from>1004</from> <to>70</to>
   <obs>244.0193099999999902</obs> <adj>244.0238815212066186</adj> <stdev>10.0762298885820076</stdev>
   <qrr>523.470</qrr> <f>59.695</f> <std-residual>1.998</std-residual>
   <err-obs>54.582</err-obs> <err-adj>8.867</err-adj>
   </direction>
<direction> <from>1004</from> <to>50</to>
   <obs>238.0752699999999891</obs> <adj>238.0742072500207200</adj> <stdev>18.3237702884084008</stdev>
   <qrr>289.239</qrr> <f>26.705</f> <std-residual>0.625</std-residual>
   <err-obs>-22.964</err-obs> <err-adj>-12.337</err-adj>
   </direction>
<direction> <from>1004</from> <to>60</to>
   <obs>245.8348799999999983</obs> <adj>245.8293659418610559</adj> <stdev>10.6266053834934269</stdev>
   <qrr>787.075</qrr> <f>64.578</f> <std-residual>1.965</std-residual>
   <err-obs>-63.052</err-obs> <err-adj>-7.911</err-adj>
   </direction>
<distance> <from>1004</from> <to>4004</to>
   <obs>31.3343999999999987</obs> <adj>31.3293646407512583</adj> <stdev>1.2514407712336966</stdev>
   <qrr>10.684</qrr> <f>64.245</f> <std-residual>1.541</std-residual>
   <err-obs>-5.773</err-obs> <err-adj>-0.738</err-adj>
   </distance>
<distance> <from>1004</from> <to>88</to>
   <obs>176.8931000000000040</obs> <adj>176.8847778497673460</adj> <stdev>1.2522405948939681</stdev>
   <qrr>7.432</qrr> <f>58.259</f> <std-residual>3.053</std-residual>
   <err-obs>-10.078</err-obs> <err-adj>-1.756</err-adj>
   </distance>
<distance> <from>1004</from> <to>2</to>
   <obs>154.0999999999999943</obs> <adj>154.0964792372936927</adj> <stdev>1.7243115031379632</stdev>
   <qrr>9.277</qrr> <f>50.734</f> <std-residual>1.156</std-residual>
   <err-obs>-4.649</err-obs> <err-adj>-1.128</err-adj>
   </distance>
<distance> <from>1004</from> <to>3</to>
   <obs>93.0062999999999960</obs> <adj>93.0025631501218157</adj> <stdev>1.7100970696505395</stdev>
   <qrr>9.326</qrr> <f>51.140</f> <std-residual>1.224</std-residual>
   <err-obs>-4.909</err-obs> <err-adj>-1.172</err-adj>
   </distance>
<distance> <from>1004</from> <to>80</to>
   <obs>168.9239000000000033</obs> <adj>168.9225120735216024</adj> <stdev>1.2525880953924564</stdev>
   <qrr>7.431</qrr> <f>58.247</f> <std-residual>0.509</std-residual>
   <err-obs>-1.681</err-obs> <err-adj>-0.293</err-adj>
   </distance>
<distance> <from>1004</from> <to>50</to>
   <obs>31.7042999999999999</obs> <adj>31.7080983815587416</adj> <stdev>1.2487735766904979</stdev>
   <qrr>10.691</qrr> <f>64.321</f> <std-residual>1.162</std-residual>
   <err-obs>4.352</err-obs> <err-adj>0.554</err-adj>
   </distance>
<distance> <from>1004</from> <to>60</to>
   <obs>95.7416999999999945</obs> <adj>95.7396248308195226</adj> <stdev>1.2538443737383873</stdev>
   <qrr>7.428</qrr> <f>58.205</f> <std-residual>0.761</std-residual>
   <err-obs>-2.514</err-obs> <err-adj>-0.439</err-adj>
   </distance>
<direction> <from>1005</from> <to>40065</to>
   <obs>301.9401799999999412</obs> <adj>301.9377703305930822</adj> <stdev>11.8416558749055234</stdev>
   <qrr>484.775</qrr> <f>52.633</f> <std-residual>1.094</std-residual>
   <err-obs>-31.067</err-obs> <err-adj>-6.970</err-adj>
   </direction>
<direction> <from>1005</from> <to>4004</to>
   <obs>281.3034699999999475</obs> <adj>281.3045685953262591</adj> <stdev>21.5638741521835904</stdev>
   <qrr>159.999</qrr> <f>13.745</f> <std-residual>0.869</std-residual>
   <err-obs>42.914</err-obs> <err-adj>31.928</err-adj>
   </direction>
<direction> <from>1005</from> <to>3</to>
   <obs>120.1867400000000004</obs> <adj>120.1858313067615143</adj> <stdev>21.2642459272907125</stdev>
   <qrr>172.832</qrr> <f>14.943</f> <std-residual>0.691</std-residual>
   <err-obs>-32.860</err-obs> <err-adj>-23.774</err-adj>
   </direction>
<direction> <from>1005</from> <to>2</to>
   <obs>109.8236899999999991</obs> <adj>109.8263506288776057</adj> <stdev>14.3937795917675189</stdev>
   <qrr>417.819</qrr> <f>42.425</f> <std-residual>1.302</std-residual>
   <err-obs>39.799</err-obs> <err-adj>13.193</err-adj>
   </direction>
<direction> <from>1005</from> <to>50</to>
   <obs>296.8980399999999236</obs> <adj>296.8963779536572929</adj> <stdev>12.0580715075121851</stdev>
   <qrr>479.603</qrr> <f>51.768</f> <std-residual>0.759</std-residual>
   <err-obs>-21.659</err-obs> <err-adj>-5.039</err-adj>
   </direction>
<direction> <from>1005</from> <to>1</to>
   <obs>107.3805600000000027</obs> <adj>107.3817811847840602</adj> <stdev>13.5736765397815784</stdev>
   <qrr>440.755</qrr> <f>45.705</f> <std-residual>0.582</std-residual>
   <err-obs>17.317</err-obs> <err-adj>5.105</err-adj>
   </direction>
<distance> <from>1005</from> <to>40065</to>
   <obs>145.2361999999999966</obs> <adj>145.2281946599263165</adj> <stdev>1.3188081650028536</stdev>
   <qrr>10.511</qrr> <f>62.320</f> <std-residual>2.469</std-residual>
   <err-obs>-9.330</err-obs> <err-adj>-1.325</err-adj>
   </distance>
<distance> <from>1005</from> <to>4004</to>
   <obs>27.9057999999999993</obs> <adj>27.9058229215814073</adj> <stdev>1.3499053304018831</stdev>
   <qrr>7.178</qrr> <f>55.003</f> <std-residual>0.009</std-residual>
   <err-obs>0.029</err-obs> <err-adj>0.006</err-adj>
   </distance>
<distance> <from>1005</from> <to>3</to>
   <obs>36.8218000000000032</obs> <adj>36.8201559025356673</adj> <stdev>1.6305915209312181</stdev>
   <qrr>6.341</qrr> <f>45.647</f> <std-residual>0.653</std-residual>
   <err-obs>-2.333</err-obs> <err-adj>-0.689</err-adj>
   </distance>
<distance> <from>1005</from> <to>2</to>
   <obs>97.1593000000000018</obs> <adj>97.1572697351053876</adj> <stdev>1.6570722315622934</stdev>
   <qrr>6.254</qrr> <f>44.764</f> <std-residual>0.812</std-residual>
   <err-obs>-2.922</err-obs> <err-adj>-0.891</err-adj>
   </distance>
<distance> <from>1005</from> <to>50</to>
   <obs>89.4232999999999976</obs> <adj>89.4234072945125007</adj> <stdev>1.3315463011128235</stdev>
   <qrr>7.227</qrr> <f>55.615</f> <std-residual>0.040</std-residual>
   <err-obs>0.134</err-obs> <err-adj>0.026</err-adj>
   </distance>
<distance> <from>1005</from> <to>1</to>
   <obs>158.9458999999999946</obs> <adj>158.9444790524053417</adj> <stdev>1.6527925896580777</stdev>
   <qrr>6.268</qrr> <f>44.907</f> <std-residual>0.568</std-residual>
   <err-obs>-2.040</err-obs> <err-adj>-0.619</err-adj>
   </distance>
<direction> <from>1006</from> <to>4004</to>
   <obs>101.9688799999999844</obs> <adj>101.9698529632430848</adj> <stdev>15.1137324552557963</stdev>
   <qrr>396.575</qrr> <f>39.545</f> <std-residual>0.489</std-residual>
   <err-obs>15.334</err-obs> <err-adj>5.604</err-adj>
   </direction>
<direction> <from>1006</from> <to>3031</to>
   <obs>309.9999300000000062</obs> <adj>309.9950463408753194</adj> <stdev>15.0091744371731046</stdev>
   <qrr>674.725</qrr> <f>49.969</f> <std-residual>1.880</std-residual>
   <err-obs>-65.142</err-obs> <err-adj>-16.305</err-adj>
   </direction>
<direction> <from>1006</from> <to>50</to>
   <obs>104.1482999999999919</obs> <adj>104.1495785756616215</adj> <stdev>12.9601565433772716</stdev>
   <qrr>457.034</qrr> <f>48.159</f> <std-residual>0.598</std-residual>
   <err-obs>17.485</err-obs> <err-adj>4.699</err-adj>
   </direction>
<direction> <from>1006</from> <to>1</to>
   <obs>312.0134199999999964</obs> <adj>312.0131899483050688</adj> <stdev>15.3602807278140983</stdev>
   <qrr>389.062</qrr> <f>38.559</f> <std-residual>0.117</std-residual>
   <err-obs>-3.696</err-obs> <err-adj>-1.395</err-adj>
   </direction>
<direction> <from>1006</from> <to>2</to>
   <obs>321.2846599999999171</obs> <adj>321.2863074134502313</adj> <stdev>21.9310678645820225</stdev>
   <qrr>144.028</qrr> <f>12.276</f> <std-residual>1.373</std-residual>
   <err-obs>71.488</err-obs> <err-adj>55.014</err-adj>
   </direction>
<direction> <from>1006</from> <to>3</to>
   <obs>91.4147199999999884</obs> <adj>91.4144425292875837</adj> <stdev>22.3343518300476127</stdev>
   <qrr>126.177</qrr> <f>10.663</f> <std-residual>0.247</std-residual>
   <err-obs>-13.744</err-obs> <err-adj>-10.969</err-adj>
   </direction>
<distance> <from>1006</from> <to>4004</to>
   <obs>90.9788000000000068</obs> <adj>90.9775847752571281</adj> <stdev>1.3110729866105648</stdev>
   <qrr>7.281</qrr> <f>56.298</f> <std-residual>0.450</std-residual>
   <err-obs>-1.502</err-obs> <err-adj>-0.287</err-adj>
   </distance>
<distance> <from>1006</from> <to>3031</to>
   <obs>156.5648999999999944</obs> <adj>156.5643110556684405</adj> <stdev>1.3109523402213625</stdev>
   <qrr>7.281</qrr> <f>56.302</f> <std-residual>0.218</std-residual>
   <err-obs>-0.728</err-obs> <err-adj>-0.139</err-adj>
   </distance>
<distance> <from>1006</from> <to>50</to>
   <obs>153.5637000000000114</obs> <adj>153.5633266171433320</adj> <stdev>1.3099889553967088</stdev>
   <qrr>7.284</qrr> <f>56.334</f> <std-residual>0.138</std-residual>
   <err-obs>-0.461</err-obs> <err-adj>-0.088</err-adj>
   </distance>
<distance> <from>1006</from> <to>1</to>
   <obs>94.4766999999999939</obs> <adj>94.4749320027413830</adj> <stdev>1.6529705944986772</stdev>
   <qrr>6.268</qrr> <f>44.901</f> <std-residual>0.706</std-residual>
   <err-obs>-2.539</err-obs> <err-adj>-0.771</err-adj>
   </distance>
<distance> <from>1006</from> <to>2</to>
   <obs>33.0409000000000006</obs> <adj>33.0394725988387634</adj> <stdev>1.6519798444129177</stdev>
   <qrr>6.271</qrr> <f>44.934</f> <std-residual>0.570</std-residual>
   <err-obs>-2.049</err-obs> <err-adj>-0.621</err-adj>
   </distance>
<distance> <from>1006</from> <to>3</to>
   <obs>29.7956000000000003</obs> <adj>29.7925399307567069</adj> <stdev>1.6496182994146771</stdev>
   <qrr>6.279</qrr> <f>45.013</f> <std-residual>1.221</std-residual>
   <err-obs>-4.386</err-obs> <err-adj>-1.326</err-adj>
   </distance>
<direction> <from>1007</from> <to>4004</to>
   <obs>271.8348199999999224</obs> <adj>271.8341228060506864</adj> <stdev>14.3600616079886088</stdev>
   <qrr>418.789</qrr> <f>42.560</f> <std-residual>0.341</std-residual>
   <err-obs>-10.405</err-obs> <err-adj>-3.433</err-adj>
   </direction>
<direction> <from>1007</from> <to>1</to>
   <obs>93.6058899999999880</obs> <adj>93.6049513812397436</adj> <stdev>22.1459052967585599</stdev>
   <qrr>134.559</qrr> <f>11.416</f> <std-residual>0.809</std-residual>
   <err-obs>-43.597</err-obs> <err-adj>-34.211</err-adj>
   </direction>
<direction> <from>1007</from> <to>3031</to>
   <obs>81.5581300000000056</obs> <adj>81.5591535262290819</adj> <stdev>15.3733766644312233</stdev>
   <qrr>388.659</qrr> <f>38.506</f> <std-residual>0.519</std-residual>
   <err-obs>16.459</err-obs> <err-adj>6.224</err-adj>
   </direction>
<direction> <from>1007</from> <to>3</to>
   <obs>269.3983799999999746</obs> <adj>269.3978423103839646</adj> <stdev>14.9544255329440734</stdev>
   <qrr>401.365</qrr> <f>40.182</f> <std-residual>0.268</std-residual>
   <err-obs>-8.373</err-obs> <err-adj>-2.996</err-adj>
   </direction>
<direction> <from>1007</from> <to>30</to>
   <obs>79.3635600000000068</obs> <adj>79.3652585685124023</adj> <stdev>13.5509691562713535</stdev>
   <qrr>441.371</qrr> <f>45.796</f> <std-residual>0.809</std-residual>
   <err-obs>24.052</err-obs> <err-adj>7.067</err-adj>
   </direction>
<direction> <from>1007</from> <to>2</to>
   <obs>257.7003999999999451</obs> <adj>257.6998514075839353</adj> <stdev>21.9990135422908111</stdev>
   <qrr>141.043</qrr> <f>12.004</f> <std-residual>0.462</std-residual>
   <err-obs>-24.310</err-obs> <err-adj>-18.824</err-adj>
   </direction>
<distance> <from>1007</from> <to>4004</to>
   <obs>154.3700000000000045</obs> <adj>154.3688830644816221</adj> <stdev>1.3471557909570298</stdev>
   <qrr>7.185</qrr> <f>55.095</f> <std-residual>0.417</std-residual>
   <err-obs>-1.399</err-obs> <err-adj>-0.282</err-adj>
   </distance>
<distance> <from>1007</from> <to>1</to>
   <obs>32.0529000000000011</obs> <adj>32.0504040894144637</adj> <stdev>1.6350456137301874</stdev>
   <qrr>6.327</qrr> <f>45.498</f> <std-residual>0.992</std-residual>
   <err-obs>-3.551</err-obs> <err-adj>-1.055</err-adj>
   </distance>
<distance> <from>1007</from> <to>3031</to>
   <obs>93.3963999999999999</obs> <adj>93.3945602276637601</adj> <stdev>1.3494446287578770</stdev>
   <qrr>7.179</qrr> <f>55.019</f> <std-residual>0.687</std-residual>
   <err-obs>-2.306</err-obs> <err-adj>-0.467</err-adj>
   </distance>
<distance> <from>1007</from> <to>3</to>
   <obs>92.7514000000000038</obs> <adj>92.7491917524708498</adj> <stdev>1.6613841177951376</stdev>
   <qrr>6.240</qrr> <f>44.621</f> <std-residual>0.884</std-residual>
   <err-obs>-3.185</err-obs> <err-adj>-0.977</err-adj>
   </distance>
<distance> <from>1007</from> <to>30</to>
   <obs>153.5937999999999874</obs> <adj>153.5915870086430175</adj> <stdev>1.6368351919774433</stdev>
   <qrr>6.321</qrr> <f>45.439</f> <std-residual>0.880</std-residual>
   <err-obs>-3.151</err-obs> <err-adj>-0.938</err-adj>
   </distance>
<distance> <from>1007</from> <to>2</to>
   <obs>32.4712000000000032</obs> <adj>32.4690938016498336</adj> <stdev>1.6476863754514817</stdev>
   <qrr>6.285</qrr> <f>45.077</f> <std-residual>0.840</std-residual>
   <err-obs>-3.016</err-obs> <err-adj>-0.910</err-adj>
   </distance>
<direction> <from>1008</from> <to>3</to>
   <obs>205.2362300000000062</obs> <adj>205.2372671573929495</adj> <stdev>13.7598055093788663</stdev>
   <qrr>435.668</qrr> <f>44.961</f> <std-residual>0.497</std-residual>
   <err-obs>14.879</err-obs> <err-adj>4.507</err-adj>
   </direction>
<direction> <from>1008</from> <to>29</to>
   <obs>17.6864899999999992</obs> <adj>17.6847792110065107</adj> <stdev>12.7542378795396321</stdev>
   <qrr>462.329</qrr> <f>48.983</f> <std-residual>0.796</std-residual>
   <err-obs>-23.127</err-obs> <err-adj>-6.019</err-adj>
   </direction>
<direction> <from>1008</from> <to>2</to>
   <obs>201.6784800000000075</obs> <adj>201.6797143259178426</adj> <stdev>14.5137954775456404</stdev>
   <qrr>414.350</qrr> <f>41.945</f> <std-residual>0.606</std-residual>
   <err-obs>18.618</err-obs> <err-adj>6.275</err-adj>
   </direction>
<direction> <from>1008</from> <to>30</to>
   <obs>21.9266199999999962</obs> <adj>21.9274129238726836</adj> <stdev>14.6649951135474002</stdev>
   <qrr>409.938</qrr> <f>41.340</f> <std-residual>0.392</std-residual>
   <err-obs>12.089</err-obs> <err-adj>4.160</err-adj>
   </direction>
<direction> <from>1008</from> <to>1</to>
   <obs>187.0330199999999934</obs> <adj>187.0314329825358755</adj> <stdev>21.1469054183237510</stdev>
   <qrr>177.808</qrr> <f>15.412</f> <std-residual>1.190</std-residual>
   <err-obs>-55.784</err-obs> <err-adj>-39.914</err-adj>
   </direction>
<direction> <from>1008</from> <to>3031</to>
   <obs>43.9719899999999910</obs> <adj>43.9722233992741209</adj> <stdev>21.7584465560855627</stdev>
   <qrr>151.570</qrr> <f>12.966</f> <std-residual>0.190</std-residual>
   <err-obs>9.624</err-obs> <err-adj>7.290</err-adj>
   </direction>
<distance> <from>1008</from> <to>3</to>
   <obs>160.6226000000000056</obs> <adj>160.6211011778453894</adj> <stdev>1.6466630443262593</stdev>
   <qrr>6.289</qrr> <f>45.111</f> <std-residual>0.598</std-residual>
   <err-obs>-2.145</err-obs> <err-adj>-0.646</err-adj>
   </distance>
<distance> <from>1008</from> <to>29</to>
   <obs>147.6820999999999913</obs> <adj>147.6796993166095149</adj> <stdev>1.6518917835006968</stdev>
   <qrr>6.271</qrr> <f>44.937</f> <std-residual>0.959</std-residual>
   <err-obs>-3.445</err-obs> <err-adj>-1.045</err-adj>
   </distance>
<distance> <from>1008</from> <to>2</to>
   <obs>99.9194999999999993</obs> <adj>99.9170471840533452</adj> <stdev>1.6363648238726560</stdev>
   <qrr>6.322</qrr> <f>45.455</f> <std-residual>0.975</std-residual>
   <err-obs>-3.492</err-obs> <err-adj>-1.039</err-adj>
   </distance>
<distance> <from>1008</from> <to>30</to>
   <obs>86.9484000000000066</obs> <adj>86.9464133602821363</adj> <stdev>1.6202662406765926</stdev>
   <qrr>6.375</qrr> <f>45.991</f> <std-residual>0.787</std-residual>
   <err-obs>-2.805</err-obs> <err-adj>-0.818</err-adj>
   </distance>
<distance> <from>1008</from> <to>1</to>
   <obs>39.6554000000000002</obs> <adj>39.6544569142063494</adj> <stdev>1.5878444243276442</stdev>
   <qrr>6.479</qrr> <f>47.072</f> <std-residual>0.371</std-residual>
   <err-obs>-1.310</err-obs> <err-adj>-0.367</err-adj>
   </distance>
<distance> <from>1008</from> <to>3031</to>
   <obs>29.1570000000000000</obs> <adj>29.1556340880180684</adj> <stdev>1.4207651229345932</stdev>
   <qrr>6.981</qrr> <f>52.641</f> <std-residual>0.517</std-residual>
   <err-obs>-1.761</err-obs> <err-adj>-0.395</err-adj>
   </distance>
<direction> <from>1009</from> <to>2</to>
   <obs>203.0183100000000138</obs> <adj>203.0193207247363318</adj> <stdev>12.4771655175881104</stdev>
   <qrr>469.320</qrr> <f>50.091</f> <std-residual>0.467</std-residual>
   <err-obs>13.460</err-obs> <err-adj>3.353</err-adj>
   </direction>
<direction> <from>1009</from> <to>30</to>
   <obs>44.6073399999999936</obs> <adj>44.6083353738486110</adj> <stdev>22.7066125134473928</stdev>
   <qrr>109.410</qrr> <f>9.174</f> <std-residual>0.952</std-residual>
   <err-obs>56.860</err-obs> <err-adj>46.907</err-adj>
   </direction>
<direction> <from>1009</from> <to>1</to>
   <obs>199.5113299999999867</obs> <adj>199.5106394697132544</adj> <stdev>14.2975048881684934</stdev>
   <qrr>420.581</qrr> <f>42.810</f> <std-residual>0.337</std-residual>
   <err-obs>-10.262</err-obs> <err-adj>-3.356</err-adj>
   </direction>
<direction> <from>1009</from> <to>29</to>
   <obs>20.1372399999999985</obs> <adj>20.1368905516698184</adj> <stdev>15.5406924922776994</stdev>
   <qrr>383.487</qrr> <f>37.837</f> <std-residual>0.178</std-residual>
   <err-obs>-5.695</err-obs> <err-adj>-2.201</err-adj>
   </direction>
<direction> <from>1009</from> <to>3031</to>
   <obs>185.2878100000000074</obs> <adj>185.2876488497273328</adj> <stdev>20.1773093878098315</stdev>
   <qrr>217.876</qrr> <f>19.291</f> <std-residual>0.109</std-residual>
   <err-obs>-4.623</err-obs> <err-adj>-3.011</err-adj>
   </direction>
<direction> <from>1009</from> <to>3028</to>
   <obs>15.2909400000000009</obs> <adj>15.2901350303046506</adj> <stdev>14.2430638581558462</stdev>
   <qrr>422.135</qrr> <f>43.028</f> <std-residual>0.392</std-residual>
   <err-obs>-11.918</err-obs> <err-adj>-3.868</err-adj>
   </direction>
<distance> <from>1009</from> <to>2</to>
   <obs>161.9145000000000039</obs> <adj>161.9120030897030915</adj> <stdev>1.6611319320850719</stdev>
   <qrr>6.241</qrr> <f>44.629</f> <std-residual>1.000</std-residual>
   <err-obs>-3.601</err-obs> <err-adj>-1.104</err-adj>
   </distance>
<distance> <from>1009</from> <to>30</to>
   <obs>27.5117000000000012</obs> <adj>27.5104398824517276</adj> <stdev>1.6244273547179162</stdev>
   <qrr>6.361</qrr> <f>45.852</f> <std-residual>0.500</std-residual>
   <err-obs>-1.783</err-obs> <err-adj>-0.523</err-adj>
   </distance>
<distance> <from>1009</from> <to>1</to>
   <obs>100.3414999999999964</obs> <adj>100.3401776496743594</adj> <stdev>1.6243666932179346</stdev>
   <qrr>6.361</qrr> <f>45.854</f> <std-residual>0.524</std-residual>
   <err-obs>-1.871</err-obs> <err-adj>-0.548</err-adj>
   </distance>
<distance> <from>1009</from> <to>29</to>
   <obs>85.8298000000000059</obs> <adj>85.8278986898923364</adj> <stdev>1.6269718312258461</stdev>
   <qrr>6.353</qrr> <f>45.768</f> <std-residual>0.754</std-residual>
   <err-obs>-2.694</err-obs> <err-adj>-0.792</err-adj>
   </distance>
<distance> <from>1009</from> <to>3031</to>
   <obs>39.7475999999999985</obs> <adj>39.7454500643018136</adj> <stdev>1.3144681392971462</stdev>
   <qrr>7.272</qrr> <f>56.184</f> <std-residual>0.797</std-residual>
   <err-obs>-2.661</err-obs> <err-adj>-0.511</err-adj>
   </distance>
<distance> <from>1009</from> <to>3028</to>
   <obs>148.5418999999999983</obs> <adj>148.5405082584054526</adj> <stdev>1.3118481891163094</stdev>
   <qrr>7.279</qrr> <f>56.272</f> <std-residual>0.516</std-residual>
   <err-obs>-1.721</err-obs> <err-adj>-0.329</err-adj>
   </distance>
<direction> <from>1010</from> <to>26</to>
   <obs>12.1781799999999976</obs> <adj>12.1773779142248273</adj> <stdev>13.7746009111980179</stdev>
   <qrr>435.260</qrr> <f>44.902</f> <std-residual>0.384</std-residual>
   <err-obs>-11.517</err-obs> <err-adj>-3.496</err-adj>
   </direction>
<direction> <from>1010</from> <to>1</to>
   <obs>200.3956900000000019</obs> <adj>200.3963111389344931</adj> <stdev>13.8550004016003783</stdev>
   <qrr>433.039</qrr> <f>44.580</f> <std-residual>0.298</std-residual>
   <err-obs>8.965</err-obs> <err-adj>2.753</err-adj>
   </direction>
<direction> <from>1010</from> <to>3028</to>
   <obs>15.4147300000000005</obs> <adj>15.4152248129697771</adj> <stdev>14.9114905516290950</stdev>
   <qrr>402.647</qrr> <f>40.354</f> <std-residual>0.247</std-residual>
   <err-obs>7.681</err-obs> <err-adj>2.732</err-adj>
   </direction>
<direction> <from>1010</from> <to>3031</to>
   <obs>196.7134700000000009</obs> <adj>196.7126788067149619</adj> <stdev>15.3035293739983782</stdev>
   <qrr>390.802</qrr> <f>38.786</f> <std-residual>0.400</std-residual>
   <err-obs>-12.653</err-obs> <err-adj>-4.741</err-adj>
   </direction>
<direction> <from>1010</from> <to>29</to>
   <obs>32.9367400000000004</obs> <adj>32.9375184444489548</adj> <stdev>21.7058823002896482</stdev>
   <qrr>153.855</qrr> <f>13.176</f> <std-residual>0.628</std-residual>
   <err-obs>31.623</err-obs> <err-adj>23.838</err-adj>
   </direction>
<direction> <from>1010</from> <to>30</to>
   <obs>178.7077699999999822</obs> <adj>178.7074688827069622</adj> <stdev>22.0256345554813961</stdev>
   <qrr>139.871</qrr> <f>11.897</f> <std-residual>0.255</std-residual>
   <err-obs>-13.455</err-obs> <err-adj>-10.444</err-adj>
   </direction>
<distance> <from>1010</from> <to>26</to>
   <obs>139.2684000000000140</obs> <adj>139.2657530259225780</adj> <stdev>1.6423760469246420</stdev>
   <qrr>6.303</qrr> <f>45.254</f> <std-residual>1.054</std-residual>
   <err-obs>-3.780</err-obs> <err-adj>-1.133</err-adj>
   </distance>
<distance> <from>1010</from> <to>1</to>
   <obs>152.8836000000000013</obs> <adj>152.8823380463866215</adj> <stdev>1.6656628284752695</stdev>
   <qrr>6.226</qrr> <f>44.478</f> <std-residual>0.506</std-residual>
   <err-obs>-1.824</err-obs> <err-adj>-0.562</err-adj>
   </distance>
<distance> <from>1010</from> <to>3028</to>
   <obs>95.7998000000000047</obs> <adj>95.7980873705483305</adj> <stdev>1.3362713472658097</stdev>
   <qrr>7.214</qrr> <f>55.458</f> <std-residual>0.638</std-residual>
   <err-obs>-2.137</err-obs> <err-adj>-0.424</err-adj>
   </distance>
<distance> <from>1010</from> <to>3031</to>
   <obs>91.0518000000000001</obs> <adj>91.0489879685017200</adj> <stdev>1.3413325812559738</stdev>
   <qrr>7.201</qrr> <f>55.289</f> <std-residual>1.048</std-residual>
   <err-obs>-3.515</err-obs> <err-adj>-0.703</err-adj>
   </distance>
<distance> <from>1010</from> <to>29</to>
   <obs>34.4979000000000013</obs> <adj>34.4958999444420513</adj> <stdev>1.5870332692447278</stdev>
   <qrr>6.481</qrr> <f>47.099</f> <std-residual>0.786</std-residual>
   <err-obs>-2.777</err-obs> <err-adj>-0.777</err-adj>
   </distance>
<distance> <from>1010</from> <to>30</to>
   <obs>32.7070000000000007</obs> <adj>32.7041995284772682</adj> <stdev>1.5796009583584136</stdev>
   <qrr>6.505</qrr> <f>47.347</f> <std-residual>1.098</std-residual>
   <err-obs>-3.875</err-obs> <err-adj>-1.074</err-adj>
   </distance>
<direction> <from>1012</from> <to>3031</to>
   <obs>206.4338499999999783</obs> <adj>206.4341940208780954</adj> <stdev>14.2914575446300542</stdev>
   <qrr>420.754</qrr> <f>42.834</f> <std-residual>0.168</std-residual>
   <err-obs>5.110</err-obs> <err-adj>1.670</err-adj>
   </direction>
<direction> <from>1012</from> <to>3028</to>
   <obs>35.8247199999999992</obs> <adj>35.8256911085560787</adj> <stdev>19.7406163279447888</stdev>
   <qrr>235.308</qrr> <f>21.038</f> <std-residual>0.633</std-residual>
   <err-obs>25.794</err-obs> <err-adj>16.082</err-adj>
   </direction>
<direction> <from>1012</from> <to>30</to>
   <obs>202.3309099999999887</obs> <adj>202.3339324277976630</adj> <stdev>15.4008881302210217</stdev>
   <qrr>387.813</qrr> <f>38.396</f> <std-residual>1.535</std-residual>
   <err-obs>48.710</err-obs> <err-adj>18.485</err-adj>
   </direction>
<direction> <from>1012</from> <to>26</to>
   <obs>22.7896999999999963</obs> <adj>22.7900860204517102</adj> <stdev>14.4665304896904914</stdev>
   <qrr>415.719</qrr> <f>42.134</f> <std-residual>0.189</std-residual>
   <err-obs>5.803</err-obs> <err-adj>1.943</err-adj>
   </direction>
<direction> <from>1012</from> <to>29</to>
   <obs>181.2096099999999694</obs> <adj>181.2075957253985052</adj> <stdev>22.2837746967563817</stdev>
   <qrr>128.433</qrr> <f>10.865</f> <std-residual>1.777</std-residual>
   <err-obs>-98.021</err-obs> <err-adj>-77.879</err-adj>
   </direction>
<direction> <from>1012</from> <to>23</to>
   <obs>19.0966799999999992</obs> <adj>19.0939706969178751</adj> <stdev>12.6222298047974917</stdev>
   <qrr>465.679</qrr> <f>49.511</f> <std-residual>1.255</std-residual>
   <err-obs>-36.362</err-obs> <err-adj>-9.269</err-adj>
   </direction>
<distance> <from>1012</from> <to>3031</to>
   <obs>149.1039000000000101</obs> <adj>149.1024408715497032</adj> <stdev>1.3373361725959048</stdev>
   <qrr>7.212</qrr> <f>55.422</f> <std-residual>0.543</std-residual>
   <err-obs>-1.821</err-obs> <err-adj>-0.362</err-adj>
   </distance>
<distance> <from>1012</from> <to>3028</to>
   <obs>38.9996000000000009</obs> <adj>38.9985829799074182</adj> <stdev>1.3345364347331896</stdev>
   <qrr>7.219</qrr> <f>55.515</f> <std-residual>0.379</std-residual>
   <err-obs>-1.268</err-obs> <err-adj>-0.251</err-adj>
   </distance>
<distance> <from>1012</from> <to>30</to>
   <obs>89.2253999999999934</obs> <adj>89.2229809795640136</adj> <stdev>1.6327555641708384</stdev>
   <qrr>6.334</qrr> <f>45.575</f> <std-residual>0.961</std-residual>
   <err-obs>-3.437</err-obs> <err-adj>-1.018</err-adj>
   </distance>
<distance> <from>1012</from> <to>26</to>
   <obs>81.3263000000000034</obs> <adj>81.3238763224714205</adj> <stdev>1.6189156454580185</stdev>
   <qrr>6.379</qrr> <f>46.036</f> <std-residual>0.960</std-residual>
   <err-obs>-3.419</err-obs> <err-adj>-0.996</err-adj>
   </distance>
<distance> <from>1012</from> <to>29</to>
   <obs>30.5000999999999998</obs> <adj>30.4980952955217681</adj> <stdev>1.6329632133601262</stdev>
   <qrr>6.333</qrr> <f>45.568</f> <std-residual>0.797</std-residual>
   <err-obs>-2.849</err-obs> <err-adj>-0.844</err-adj>
   </distance>
<distance> <from>1012</from> <to>23</to>
   <obs>124.1736999999999966</obs> <adj>124.1683230211430526</adj> <stdev>1.7394053322337075</stdev>
   <qrr>9.224</qrr> <f>50.303</f> <std-residual>1.770</std-residual>
   <err-obs>-7.141</err-obs> <err-adj>-1.764</err-adj>
   </distance>
<direction> <from>1013</from> <to>21</to>
   <obs>75.9874099999999970</obs> <adj>75.9859924932239181</adj> <stdev>13.9482789076638305</stdev>
   <qrr>430.446</qrr> <f>44.207</f> <std-residual>0.683</std-residual>
   <err-obs>-20.582</err-obs> <err-adj>-6.407</err-adj>
   </direction>
<direction> <from>1013</from> <to>30</to>
   <obs>263.0747900000000072</obs> <adj>263.0739127071438475</adj> <stdev>13.4892046714534644</stdev>
   <qrr>443.041</qrr> <f>46.043</f> <std-residual>0.417</std-residual>
   <err-obs>-12.376</err-obs> <err-adj>-3.603</err-adj>
   </direction>
<direction> <from>1013</from> <to>23</to>
   <obs>81.4260599999999926</obs> <adj>81.4282822787463090</adj> <stdev>15.1631716207699530</stdev>
   <qrr>395.078</qrr> <f>39.347</f> <std-residual>1.118</std-residual>
   <err-obs>35.156</err-obs> <err-adj>12.933</err-adj>
   </direction>
<direction> <from>1013</from> <to>29</to>
   <obs>258.0731699999999478</obs> <adj>258.0751469523881951</adj> <stdev>15.3085496544738042</stdev>
   <qrr>390.648</qrr> <f>38.766</f> <std-residual>1.000</std-residual>
   <err-obs>31.629</err-obs> <err-adj>11.860</err-adj>
   </direction>
<direction> <from>1013</from> <to>26</to>
   <obs>99.3724499999999864</obs> <adj>99.3720463556261961</adj> <stdev>21.7797318757478564</stdev>
   <qrr>150.643</qrr> <f>12.881</f> <std-residual>0.329</std-residual>
   <err-obs>-16.747</err-obs> <err-adj>-12.710</err-adj>
   </direction>
<direction> <from>1013</from> <to>3028</to>
   <obs>225.7159000000000049</obs> <adj>225.7143992128714842</adj> <stdev>22.4609581207377005</stdev>
   <qrr>120.505</qrr> <f>10.156</f> <std-residual>1.367</std-residual>
   <err-obs>-77.838</err-obs> <err-adj>-62.830</err-adj>
   </direction>
<distance> <from>1013</from> <to>21</to>
   <obs>126.7395000000000067</obs> <adj>126.7389871524978844</adj> <stdev>1.6121283296122275</stdev>
   <qrr>6.401</qrr> <f>46.262</f> <std-residual>0.203</std-residual>
   <err-obs>-0.721</err-obs> <err-adj>-0.208</err-adj>
   </distance>
<distance> <from>1013</from> <to>30</to>
   <obs>142.5949999999999989</obs> <adj>142.5926509018204058</adj> <stdev>1.6022166396866075</stdev>
   <qrr>6.433</qrr> <f>46.593</f> <std-residual>0.926</std-residual>
   <err-obs>-3.287</err-obs> <err-adj>-0.937</err-adj>
   </distance>
<distance> <from>1013</from> <to>23</to>
   <obs>70.9742999999999995</obs> <adj>70.9670831356353489</adj> <stdev>1.6225735876508922</stdev>
   <qrr>9.617</qrr> <f>53.641</f> <std-residual>2.327</std-residual>
   <err-obs>-9.192</err-obs> <err-adj>-1.976</err-adj>
   </distance>
<distance> <from>1013</from> <to>29</to>
   <obs>81.9836999999999989</obs> <adj>81.9832471631352746</adj> <stdev>1.5922509249865402</stdev>
   <qrr>6.465</qrr> <f>46.925</f> <std-residual>0.178</std-residual>
   <err-obs>-0.630</err-obs> <err-adj>-0.178</err-adj>
   </distance>
<distance> <from>1013</from> <to>26</to>
   <obs>29.6979000000000006</obs> <adj>29.6953197200609331</adj> <stdev>1.4441475712830121</stdev>
   <qrr>6.914</qrr> <f>51.862</f> <std-residual>0.981</std-residual>
   <err-obs>-3.359</err-obs> <err-adj>-0.778</err-adj>
   </distance>
<distance> <from>1013</from> <to>3028</to>
   <obs>22.4815000000000005</obs> <adj>22.4794840362988886</adj> <stdev>1.3758913011237619</stdev>
   <qrr>7.107</qrr> <f>54.137</f> <std-residual>0.756</std-residual>
   <err-obs>-2.553</err-obs> <err-adj>-0.537</err-adj>
   </distance>
<direction> <from>1014</from> <to>29</to>
   <obs>221.3926500000000033</obs> <adj>221.3941543230469620</adj> <stdev>13.8126856298067562</stdev>
   <qrr>434.210</qrr> <f>44.749</f> <std-residual>0.722</std-residual>
   <err-obs>21.653</err-obs> <err-adj>6.610</err-adj>
   </direction>
<direction> <from>1014</from> <to>3019</to>
   <obs>28.5368899999999996</obs> <adj>28.5356655045879819</adj> <stdev>14.4982574726045748</stdev>
   <qrr>414.801</qrr> <f>42.007</f> <std-residual>0.601</std-residual>
   <err-obs>-18.450</err-obs> <err-adj>-6.205</err-adj>
   </direction>
<direction> <from>1014</from> <to>3028</to>
   <obs>217.6215799999999945</obs> <adj>217.6220798010997157</adj> <stdev>16.5360218908062002</stdev>
   <qrr>351.560</qrr> <f>33.856</f> <std-residual>0.267</std-residual>
   <err-obs>8.885</err-obs> <err-adj>3.887</err-adj>
   </direction>
<direction> <from>1014</from> <to>21</to>
   <obs>30.6896799999999956</obs> <adj>30.6877262566396141</adj> <stdev>15.1926100085559632</stdev>
   <qrr>394.185</qrr> <f>39.230</f> <std-residual>0.984</std-residual>
   <err-obs>-30.978</err-obs> <err-adj>-11.440</err-adj>
   </direction>
<direction> <from>1014</from> <to>26</to>
   <obs>203.1480599999999583</obs> <adj>203.1476187560352287</adj> <stdev>23.0779372418373292</stdev>
   <qrr>92.409</qrr> <f>7.688</f> <std-residual>0.459</std-residual>
   <err-obs>-29.843</err-obs> <err-adj>-25.431</err-adj>
   </direction>
<direction> <from>1014</from> <to>23</to>
   <obs>43.1804599999999894</obs> <adj>43.1820753585904455</adj> <stdev>22.3572259810496590</stdev>
   <qrr>125.154</qrr> <f>10.571</f> <std-residual>1.444</std-residual>
   <err-obs>80.668</err-obs> <err-adj>64.515</err-adj>
   </direction>
<distance> <from>1014</from> <to>29</to>
   <obs>126.6169000000000011</obs> <adj>126.6147364597482721</adj> <stdev>1.6442378466907015</stdev>
   <qrr>6.296</qrr> <f>45.192</f> <std-residual>0.862</std-residual>
   <err-obs>-3.092</err-obs> <err-adj>-0.929</err-adj>
   </distance>
<distance> <from>1014</from> <to>3019</to>
   <obs>132.7695999999999970</obs> <adj>132.7674449572858464</adj> <stdev>1.3357640623546008</stdev>
   <qrr>7.216</qrr> <f>55.475</f> <std-residual>0.802</std-residual>
   <err-obs>-2.688</err-obs> <err-adj>-0.533</err-adj>
   </distance>
<distance> <from>1014</from> <to>3028</to>
   <obs>63.5427000000000035</obs> <adj>63.5394249354323080</adj> <stdev>1.3458636295602053</stdev>
   <qrr>7.189</qrr> <f>55.138</f> <std-residual>1.222</std-residual>
   <err-obs>-4.100</err-obs> <err-adj>-0.825</err-adj>
   </distance>
<distance> <from>1014</from> <to>21</to>
   <obs>80.6661000000000001</obs> <adj>80.6657733149813794</adj> <stdev>1.6595719598308851</stdev>
   <qrr>6.246</qrr> <f>44.681</f> <std-residual>0.131</std-residual>
   <err-obs>-0.471</err-obs> <err-adj>-0.144</err-adj>
   </distance>
<distance> <from>1014</from> <to>26</to>
   <obs>20.4480000000000004</obs> <adj>20.4456505048966299</adj> <stdev>1.5762193801159210</stdev>
   <qrr>6.516</qrr> <f>47.459</f> <std-residual>0.920</std-residual>
   <err-obs>-3.245</err-obs> <err-adj>-0.896</err-adj>
   </distance>
<distance> <from>1014</from> <to>23</to>
   <obs>25.0035999999999987</obs> <adj>24.9991753103985879</adj> <stdev>1.5917921474993291</stdev>
   <qrr>6.466</qrr> <f>46.940</f> <std-residual>1.740</std-residual>
   <err-obs>-6.159</err-obs> <err-adj>-1.734</err-adj>
   </distance>
<direction> <from>1015</from> <to>21</to>
   <obs>19.3236199999999982</obs> <adj>19.3251698707329354</adj> <stdev>20.0725511230614195</stdev>
   <qrr>222.093</qrr> <f>19.710</f> <std-residual>1.040</std-residual>
   <err-obs>43.616</err-obs> <err-adj>28.117</err-adj>
   </direction>
<direction> <from>1015</from> <to>3028</to>
   <obs>199.3107100000000003</obs> <adj>199.3101197480964970</adj> <stdev>14.9160736694386067</stdev>
   <qrr>402.511</qrr> <f>40.336</f> <std-residual>0.294</std-residual>
   <err-obs>-9.165</err-obs> <err-adj>-3.263</err-adj>
   </direction>
<direction> <from>1015</from> <to>3019</to>
   <obs>11.1350800000000003</obs> <adj>11.1344597026336825</adj> <stdev>14.5272751045277566</stdev>
   <qrr>413.958</qrr> <f>41.891</f> <std-residual>0.305</std-residual>
   <err-obs>-9.365</err-obs> <err-adj>-3.162</err-adj>
   </direction>
<direction> <from>1015</from> <to>26</to>
   <obs>195.9227599999999825</obs> <adj>195.9233585944804759</adj> <stdev>16.0570064147976517</stdev>
   <qrr>367.173</qrr> <f>35.772</f> <std-residual>0.312</std-residual>
   <err-obs>10.189</err-obs> <err-adj>4.203</err-adj>
   </direction>
<direction> <from>1015</from> <to>17</to>
   <obs>8.7800499999999992</obs> <adj>8.7787913335098846</adj> <stdev>13.5495861592121045</stdev>
   <qrr>441.409</qrr> <f>45.802</f> <std-residual>0.599</std-residual>
   <err-obs>-17.822</err-obs> <err-adj>-5.235</err-adj>
   </direction>
<direction> <from>1015</from> <to>23</to>
   <obs>176.1339199999999892</obs> <adj>176.1342407505464962</adj> <stdev>23.2183231228644829</stdev>
   <qrr>85.909</qrr> <f>7.127</f> <std-residual>0.346</std-residual>
   <err-obs>23.335</err-obs> <err-adj>20.127</err-adj>
   </direction>
<distance> <from>1015</from> <to>21</to>
   <obs>39.2693999999999974</obs> <adj>39.2688356582203326</adj> <stdev>1.6088094881821271</stdev>
   <qrr>6.412</qrr> <f>46.373</f> <std-residual>0.223</std-residual>
   <err-obs>-0.792</err-obs> <err-adj>-0.228</err-adj>
   </distance>
<distance> <from>1015</from> <to>3028</to>
   <obs>105.6015000000000015</obs> <adj>105.5984199771814076</adj> <stdev>1.3579143119039265</stdev>
   <qrr>7.156</qrr> <f>54.736</f> <std-residual>1.151</std-residual>
   <err-obs>-3.874</err-obs> <err-adj>-0.794</err-adj>
   </distance>
<distance> <from>1015</from> <to>3019</to>
   <obs>90.9215999999999980</obs> <adj>90.9196140577975314</adj> <stdev>1.3385839092328324</stdev>
   <qrr>7.208</qrr> <f>55.381</f> <std-residual>0.740</std-residual>
   <err-obs>-2.480</err-obs> <err-adj>-0.494</err-adj>
   </distance>
<distance> <from>1015</from> <to>26</to>
   <obs>61.9498999999999995</obs> <adj>61.9471645495347332</adj> <stdev>1.6315116760475830</stdev>
   <qrr>6.338</qrr> <f>45.616</f> <std-residual>1.087</std-residual>
   <err-obs>-3.884</err-obs> <err-adj>-1.149</err-adj>
   </distance>
<distance> <from>1015</from> <to>17</to>
   <obs>146.6311000000000035</obs> <adj>146.6304623515278820</adj> <stdev>1.6838576564488057</stdev>
   <qrr>6.165</qrr> <f>43.871</f> <std-residual>0.257</std-residual>
   <err-obs>-0.931</err-obs> <err-adj>-0.293</err-adj>
   </distance>
<distance> <from>1015</from> <to>23</to>
   <obs>20.1097000000000001</obs> <adj>20.1110248809207803</adj> <stdev>1.6422649433751957</stdev>
   <qrr>6.303</qrr> <f>45.258</f> <std-residual>0.528</std-residual>
   <err-obs>1.892</err-obs> <err-adj>0.567</err-adj>
   </distance>
<direction> <from>1016</from> <to>26</to>
   <obs>137.8245300000000100</obs> <adj>137.8181388300270953</adj> <stdev>14.7094820234521695</stdev>
   <qrr>683.631</qrr> <f>50.968</f> <std-residual>2.444</std-residual>
   <err-obs>-84.140</err-obs> <err-adj>-20.228</err-adj>
   </direction>
<direction> <from>1016</from> <to>15</to>
   <obs>341.0092200000000275</obs> <adj>341.0119244779674545</adj> <stdev>12.7705871904725043</stdev>
   <qrr>461.912</qrr> <f>48.918</f> <std-residual>1.258</std-residual>
   <err-obs>36.594</err-obs> <err-adj>9.549</err-adj>
   </direction>
<direction> <from>1016</from> <to>17</to>
   <obs>342.0461099999999419</obs> <adj>342.0459254934791034</adj> <stdev>14.0958341332782311</stdev>
   <qrr>426.307</qrr> <f>43.617</f> <std-residual>0.089</std-residual>
   <err-obs>-2.705</err-obs> <err-adj>-0.860</err-adj>
   </direction>
<direction> <from>1016</from> <to>23</to>
   <obs>136.8806599999999776</obs> <adj>136.8822222589550108</adj> <stdev>15.2464831138367227</stdev>
   <qrr>392.545</qrr> <f>39.014</f> <std-residual>0.789</std-residual>
   <err-obs>24.874</err-obs> <err-adj>9.251</err-adj>
   </direction>
<direction> <from>1016</from> <to>3019</to>
   <obs>347.1142699999999763</obs> <adj>347.1141339316680501</adj> <stdev>21.3262831947675551</stdev>
   <qrr>170.190</qrr> <f>14.695</f> <std-residual>0.104</std-residual>
   <err-obs>-4.997</err-obs> <err-adj>-3.636</err-adj>
   </direction>
<direction> <from>1016</from> <to>21</to>
   <obs>130.8616600000000005</obs> <adj>130.8621521504115321</adj> <stdev>22.7058562184978250</stdev>
   <qrr>109.444</qrr> <f>9.177</f> <std-residual>0.470</std-residual>
   <err-obs>28.105</err-obs> <err-adj>23.184</err-adj>
   </direction>
<distance> <from>1016</from> <to>26</to>
   <obs>123.9677999999999969</obs> <adj>123.9665808681334482</adj> <stdev>1.6742085091734120</stdev>
   <qrr>6.197</qrr> <f>44.193</f> <std-residual>0.490</std-residual>
   <err-obs>-1.771</err-obs> <err-adj>-0.551</err-adj>
   </distance>
<distance> <from>1016</from> <to>15</to>
   <obs>144.9643000000000086</obs> <adj>144.9614997606218765</adj> <stdev>1.7197755654253428</stdev>
   <qrr>6.042</qrr> <f>42.674</f> <std-residual>1.139</std-residual>
   <err-obs>-4.171</err-obs> <err-adj>-1.371</err-adj>
   </distance>
<distance> <from>1016</from> <to>17</to>
   <obs>83.8369000000000000</obs> <adj>83.8345536470145021</adj> <stdev>1.6933342499368789</stdev>
   <qrr>6.133</qrr> <f>43.556</f> <std-residual>0.947</std-residual>
   <err-obs>-3.443</err-obs> <err-adj>-1.097</err-adj>
   </distance>
<distance> <from>1016</from> <to>23</to>
   <obs>80.7617000000000047</obs> <adj>80.7518706624509406</adj> <stdev>1.7381203262889975</stdev>
   <qrr>9.229</qrr> <f>50.339</f> <std-residual>3.236</std-residual>
   <err-obs>-13.047</err-obs> <err-adj>-3.218</err-adj>
   </distance>
<distance> <from>1016</from> <to>3019</to>
   <obs>28.0964999999999989</obs> <adj>28.0938079132282148</adj> <stdev>1.4329384522973314</stdev>
   <qrr>6.947</qrr> <f>52.235</f> <std-residual>1.021</std-residual>
   <err-obs>-3.488</err-obs> <err-adj>-0.796</err-adj>
   </distance>
<distance> <from>1016</from> <to>21</to>
   <obs>24.5511000000000017</obs> <adj>24.5515067609182438</adj> <stdev>1.6660657001053885</stdev>
   <qrr>6.224</qrr> <f>44.464</f> <std-residual>0.163</std-residual>
   <err-obs>0.588</err-obs> <err-adj>0.181</err-adj>
   </distance>
<direction> <from>1017</from> <to>23</to>
   <obs>204.1881700000000137</obs> <adj>204.1893215334684726</adj> <stdev>12.3317019682706750</stdev>
   <qrr>472.929</qrr> <f>50.673</f> <std-residual>0.530</std-residual>
   <err-obs>15.218</err-obs> <err-adj>3.703</err-adj>
   </direction>
<direction> <from>1017</from> <to>13</to>
   <obs>7.5722699999999996</obs> <adj>7.5720536152808142</adj> <stdev>13.6697285886641531</stdev>
   <qrr>438.139</qrr> <f>45.321</f> <std-residual>0.103</std-residual>
   <err-obs>-3.087</err-obs> <err-adj>-0.923</err-adj>
   </direction>
<direction> <from>1017</from> <to>21</to>
   <obs>203.1059899999999914</obs> <adj>203.1060867682320463</adj> <stdev>14.2204497663752480</stdev>
   <qrr>422.779</qrr> <f>43.118</f> <std-residual>0.047</std-residual>
   <err-obs>1.431</err-obs> <err-adj>0.463</err-adj>
   </direction>
<direction> <from>1017</from> <to>15</to>
   <obs>7.9248099999999999</obs> <adj>7.9217938010971274</adj> <stdev>14.3099010405298515</stdev>
   <qrr>420.227</qrr> <f>42.760</f> <std-residual>1.471</std-residual>
   <err-obs>-44.860</err-obs> <err-adj>-14.698</err-adj>
   </direction>
<direction> <from>1017</from> <to>3019</to>
   <obs>197.7229999999999848</obs> <adj>197.7231610951295409</adj> <stdev>21.8309366876072559</stdev>
   <qrr>148.410</qrr> <f>12.676</f> <std-residual>0.132</std-residual>
   <err-obs>6.784</err-obs> <err-adj>5.173</err-adj>
   </direction>
<direction> <from>1017</from> <to>17</to>
   <obs>12.1788600000000002</obs> <adj>12.1806831867919563</adj> <stdev>21.4312328342004328</stdev>
   <qrr>165.702</qrr> <f>14.275</f> <std-residual>1.416</std-residual>
   <err-obs>68.767</err-obs> <err-adj>50.536</err-adj>
   </direction>
<distance> <from>1017</from> <to>23</to>
   <obs>133.7452999999999861</obs> <adj>133.7315901211128448</adj> <stdev>1.7743294559160419</stdev>
   <qrr>9.102</qrr> <f>49.305</f> <std-residual>4.544</std-residual>
   <err-obs>-18.452</err-obs> <err-adj>-4.742</err-adj>
   </distance>
<distance> <from>1017</from> <to>13</to>
   <obs>150.1878000000000100</obs> <adj>150.1840835803161838</adj> <stdev>1.7079868166423080</stdev>
   <qrr>6.083</qrr> <f>43.067</f> <std-residual>1.507</std-residual>
   <err-obs>-5.499</err-obs> <err-adj>-1.782</err-adj>
   </distance>
<distance> <from>1017</from> <to>21</to>
   <obs>77.4012000000000029</obs> <adj>77.4004308762012130</adj> <stdev>1.6910805729908591</stdev>
   <qrr>6.140</qrr> <f>43.631</f> <std-residual>0.310</std-residual>
   <err-obs>-1.127</err-obs> <err-adj>-0.358</err-adj>
   </distance>
<distance> <from>1017</from> <to>15</to>
   <obs>91.9693999999999932</obs> <adj>91.9663236579877150</adj> <stdev>1.6891125571854775</stdev>
   <qrr>6.147</qrr> <f>43.696</f> <std-residual>1.241</std-residual>
   <err-obs>-4.504</err-obs> <err-adj>-1.428</err-adj>
   </distance>
<distance> <from>1017</from> <to>3019</to>
   <obs>25.3153000000000006</obs> <adj>25.3156842489387763</adj> <stdev>1.4465913048258974</stdev>
   <qrr>6.907</qrr> <f>51.780</f> <std-residual>0.146</std-residual>
   <err-obs>0.501</err-obs> <err-adj>0.116</err-adj>
   </distance>
<distance> <from>1017</from> <to>17</to>
   <obs>30.9204000000000008</obs> <adj>30.9172528901844466</adj> <stdev>1.6734332609018994</stdev>
   <qrr>6.200</qrr> <f>44.219</f> <std-residual>1.264</std-residual>
   <err-obs>-4.569</err-obs> <err-adj>-1.422</err-adj>
   </distance>
<direction> <from>1018</from> <to>15</to>
   <obs>185.2759599999999978</obs> <adj>185.2776408889964159</adj> <stdev>20.3889410968226628</stdev>
   <qrr>209.291</qrr> <f>18.444</f> <std-residual>1.162</std-residual>
   <err-obs>50.196</err-obs> <err-adj>33.387</err-adj>
   </direction>
<direction> <from>1018</from> <to>21</to>
   <obs>384.1334899999999948</obs> <adj>384.1309417789665872</adj> <stdev>13.9383933974623346</stdev>
   <qrr>430.721</qrr> <f>44.246</f> <std-residual>1.228</std-residual>
   <err-obs>-36.976</err-obs> <err-adj>-11.494</err-adj>
   </direction>
<direction> <from>1018</from> <to>13</to>
   <obs>185.5259899999999789</obs> <adj>185.5308349065741425</adj> <stdev>15.5953113773355430</stdev>
   <qrr>656.786</qrr> <f>48.016</f> <std-residual>1.890</std-residual>
   <err-obs>66.390</err-obs> <err-adj>17.941</err-adj>
   </direction>
<direction> <from>1018</from> <to>3019</to>
   <obs>383.9405399999999418</obs> <adj>383.9397839183742462</adj> <stdev>15.4114017992214301</stdev>
   <qrr>387.489</qrr> <f>38.354</f> <std-residual>0.384</std-residual>
   <err-obs>-12.195</err-obs> <err-adj>-4.634</err-adj>
   </direction>
<direction> <from>1018</from> <to>3011</to>
   <obs>186.2985999999999649</obs> <adj>186.2938270088381500</adj> <stdev>15.3463726929038931</stdev>
   <qrr>664.489</qrr> <f>48.845</f> <std-residual>1.852</std-residual>
   <err-obs>-64.647</err-obs> <err-adj>-16.917</err-adj>
   </direction>
<direction> <from>1018</from> <to>17</to>
   <obs>382.7016199999999344</obs> <adj>382.7038858002618440</adj> <stdev>27.4774137476747384</stdev>
   <qrr>144.992</qrr> <f>8.409</f> <std-residual>1.882</std-residual>
   <err-obs>140.644</err-obs> <err-adj>117.986</err-adj>
   </direction>
<distance> <from>1018</from> <to>15</to>
   <obs>41.8001999999999967</obs> <adj>41.7991025748950804</adj> <stdev>1.6715204739447542</stdev>
   <qrr>6.206</qrr> <f>44.283</f> <std-residual>0.441</std-residual>
   <err-obs>-1.591</err-obs> <err-adj>-0.494</err-adj>
   </distance>
<distance> <from>1018</from> <to>21</to>
   <obs>127.4543000000000035</obs> <adj>127.4525257665165867</adj> <stdev>1.6869749794103122</stdev>
   <qrr>6.154</qrr> <f>43.768</f> <std-residual>0.715</std-residual>
   <err-obs>-2.595</err-obs> <err-adj>-0.820</err-adj>
   </distance>
<distance> <from>1018</from> <to>13</to>
   <obs>100.0198000000000036</obs> <adj>100.0198745794673130</adj> <stdev>1.6840013439141348</stdev>
   <qrr>6.164</qrr> <f>43.867</f> <std-residual>0.030</std-residual>
   <err-obs>0.109</err-obs> <err-adj>0.034</err-adj>
   </distance>
<distance> <from>1018</from> <to>3019</to>
   <obs>75.2349999999999994</obs> <adj>75.2343765219509493</adj> <stdev>1.3770036442131521</stdev>
   <qrr>7.104</qrr> <f>54.100</f> <std-residual>0.234</std-residual>
   <err-obs>-0.790</err-obs> <err-adj>-0.166</err-adj>
   </distance>
<distance> <from>1018</from> <to>3011</to>
   <obs>156.7848999999999933</obs> <adj>156.7823320749714071</adj> <stdev>1.3761049782264856</stdev>
   <qrr>7.106</qrr> <f>54.130</f> <std-residual>0.963</std-residual>
   <err-obs>-3.252</err-obs> <err-adj>-0.684</err-adj>
   </distance>
<distance> <from>1018</from> <to>17</to>
   <obs>19.3662999999999990</obs> <adj>19.3648756583765547</adj> <stdev>1.6678311695030168</stdev>
   <qrr>6.218</qrr> <f>44.406</f> <std-residual>0.571</std-residual>
   <err-obs>-2.061</err-obs> <err-adj>-0.637</err-adj>
   </distance>
<direction> <from>1019</from> <to>9</to>
   <obs>192.5381099999999890</obs> <adj>192.5394446155718526</adj> <stdev>13.4264768354058344</stdev>
   <qrr>444.730</qrr> <f>46.294</f> <std-residual>0.633</std-residual>
   <err-obs>18.756</err-obs> <err-adj>5.410</err-adj>
   </direction>
<direction> <from>1019</from> <to>3019</to>
   <obs>389.0128000000000270</obs> <adj>389.0123528263421235</adj> <stdev>14.4883642314337013</stdev>
   <qrr>415.087</qrr> <f>42.047</f> <std-residual>0.219</std-residual>
   <err-obs>-6.733</err-obs> <err-adj>-2.261</err-adj>
   </direction>
<direction> <from>1019</from> <to>3011</to>
   <obs>192.6302899999999738</obs> <adj>192.6321069575086256</adj> <stdev>14.8163421708267826</stdev>
   <qrr>405.476</qrr> <f>40.735</f> <std-residual>0.902</std-residual>
   <err-obs>28.007</err-obs> <err-adj>9.837</err-adj>
   </direction>
<direction> <from>1019</from> <to>17</to>
   <obs>388.8962700000000154</obs> <adj>388.8936680966779136</adj> <stdev>14.8808699830025599</stdev>
   <qrr>403.560</qrr> <f>40.477</f> <std-residual>1.295</std-residual>
   <err-obs>-40.296</err-obs> <err-adj>-14.277</err-adj>
   </direction>
<direction> <from>1019</from> <to>13</to>
   <obs>192.9363099999999918</obs> <adj>192.9354155916057039</adj> <stdev>21.9346265545375552</stdev>
   <qrr>143.872</qrr> <f>12.261</f> <std-residual>0.746</std-residual>
   <err-obs>-38.854</err-obs> <err-adj>-29.910</err-adj>
   </direction>
<direction> <from>1019</from> <to>15</to>
   <obs>388.0218199999999911</obs> <adj>388.0226119122937121</adj> <stdev>22.5035451762497232</stdev>
   <qrr>118.590</qrr> <f>9.986</f> <std-residual>0.727</std-residual>
   <err-obs>41.736</err-obs> <err-adj>33.817</err-adj>
   </direction>
<distance> <from>1019</from> <to>9</to>
   <obs>149.8462000000000103</obs> <adj>149.8437837580003986</adj> <stdev>1.6901699829096211</stdev>
   <qrr>6.143</qrr> <f>43.661</f> <std-residual>0.975</std-residual>
   <err-obs>-3.540</err-obs> <err-adj>-1.124</err-adj>
   </distance>
<distance> <from>1019</from> <to>3019</to>
   <obs>145.3514000000000124</obs> <adj>145.3505776674757328</adj> <stdev>1.3768449754361756</stdev>
   <qrr>7.104</qrr> <f>54.105</f> <std-residual>0.309</std-residual>
   <err-obs>-1.042</err-obs> <err-adj>-0.219</err-adj>
   </distance>
<distance> <from>1019</from> <to>3011</to>
   <obs>86.7210000000000036</obs> <adj>86.7191663181305472</adj> <stdev>1.3764264783922557</stdev>
   <qrr>7.105</qrr> <f>54.119</f> <std-residual>0.688</std-residual>
   <err-obs>-2.323</err-obs> <err-adj>-0.489</err-adj>
   </distance>
<distance> <from>1019</from> <to>17</to>
   <obs>89.4793999999999983</obs> <adj>89.4765677131183708</adj> <stdev>1.6840815676249030</stdev>
   <qrr>6.164</qrr> <f>43.864</f> <std-residual>1.141</std-residual>
   <err-obs>-4.135</err-obs> <err-adj>-1.303</err-adj>
   </distance>
<distance> <from>1019</from> <to>13</to>
   <obs>29.9390999999999998</obs> <adj>29.9373900526603798</adj> <stdev>1.6688578876414741</stdev>
   <qrr>6.215</qrr> <f>44.371</f> <std-residual>0.686</std-residual>
   <err-obs>-2.476</err-obs> <err-adj>-0.766</err-adj>
   </distance>
<distance> <from>1019</from> <to>15</to>
   <obs>28.3295999999999992</obs> <adj>28.3272838090301491</adj> <stdev>1.6717079936796220</stdev>
   <qrr>6.205</qrr> <f>44.276</f> <std-residual>0.930</std-residual>
   <err-obs>-3.359</err-obs> <err-adj>-1.043</err-adj>
   </distance>
<direction> <from>1020</from> <to>7</to>
   <obs>332.6889800000000150</obs> <adj>332.6911966570889945</adj> <stdev>12.4099290237132323</stdev>
   <qrr>470.994</qrr> <f>50.360</f> <std-residual>1.021</std-residual>
   <err-obs>29.415</err-obs> <err-adj>7.248</err-adj>
   </direction>
<direction> <from>1020</from> <to>17</to>
   <obs>132.7521199999999908</obs> <adj>132.7507703926474676</adj> <stdev>13.7690000065944318</stdev>
   <qrr>435.415</qrr> <f>44.924</f> <std-residual>0.647</std-residual>
   <err-obs>-19.372</err-obs> <err-adj>-5.876</err-adj>
   </direction>
<direction> <from>1020</from> <to>9</to>
   <obs>332.9180799999999181</obs> <adj>332.9173159293784465</adj> <stdev>14.0063661360570517</stdev>
   <qrr>428.822</qrr> <f>43.975</f> <std-residual>0.369</std-residual>
   <err-obs>-11.136</err-obs> <err-adj>-3.495</err-adj>
   </direction>
<direction> <from>1020</from> <to>15</to>
   <obs>133.9837899999999991</obs> <adj>133.9830257313054460</adj> <stdev>14.4158704966980800</stdev>
   <qrr>417.183</qrr> <f>42.337</f> <std-residual>0.374</std-residual>
   <err-obs>-11.450</err-obs> <err-adj>-3.807</err-adj>
   </direction>
<direction> <from>1020</from> <to>3011</to>
   <obs>330.0401200000000017</obs> <adj>330.0400488005042234</adj> <stdev>22.3497946372969949</stdev>
   <qrr>125.487</qrr> <f>10.601</f> <std-residual>0.064</std-residual>
   <err-obs>-3.546</err-obs> <err-adj>-2.834</err-adj>
   </direction>
<direction> <from>1020</from> <to>13</to>
   <obs>137.2525400000000104</obs> <adj>137.2532724890753855</adj> <stdev>21.5226605346954543</stdev>
   <qrr>161.775</qrr> <f>13.909</f> <std-residual>0.576</std-residual>
   <err-obs>28.299</err-obs> <err-adj>20.974</err-adj>
   </direction>
<distance> <from>1020</from> <to>7</to>
   <obs>144.8457999999999970</obs> <adj>144.8405886984824917</adj> <stdev>1.7740994088393465</stdev>
   <qrr>9.103</qrr> <f>49.311</f> <std-residual>1.727</std-residual>
   <err-obs>-7.013</err-obs> <err-adj>-1.802</err-adj>
   </distance>
<distance> <from>1020</from> <to>17</to>
   <obs>151.3366000000000042</obs> <adj>151.3340409257122019</adj> <stdev>1.7106508647619219</stdev>
   <qrr>6.074</qrr> <f>42.978</f> <std-residual>1.038</std-residual>
   <err-obs>-3.792</err-obs> <err-adj>-1.233</err-adj>
   </distance>
<distance> <from>1020</from> <to>9</to>
   <obs>87.8977000000000004</obs> <adj>87.8946415559494625</adj> <stdev>1.6971151596569387</stdev>
   <qrr>6.120</qrr> <f>43.429</f> <std-residual>1.236</std-residual>
   <err-obs>-4.498</err-obs> <err-adj>-1.439</err-adj>
   </distance>
<distance> <from>1020</from> <to>15</to>
   <obs>90.2254999999999967</obs> <adj>90.2227161216833196</adj> <stdev>1.6905399550571381</stdev>
   <qrr>6.142</qrr> <f>43.649</f> <std-residual>1.123</std-residual>
   <err-obs>-4.079</err-obs> <err-adj>-1.295</err-adj>
   </distance>
<distance> <from>1020</from> <to>3011</to>
   <obs>24.8050999999999995</obs> <adj>24.8050853980007346</adj> <stdev>1.4467592673716347</stdev>
   <qrr>6.907</qrr> <f>51.775</f> <std-residual>0.006</std-residual>
   <err-obs>-0.019</err-obs> <err-adj>-0.004</err-adj>
   </distance>
<distance> <from>1020</from> <to>13</to>
   <obs>32.0683999999999969</obs> <adj>32.0669622494668332</adj> <stdev>1.6824400725391189</stdev>
   <qrr>6.169</qrr> <f>43.919</f> <std-residual>0.579</std-residual>
   <err-obs>-2.097</err-obs> <err-adj>-0.660</err-adj>
   </distance>
<direction> <from>1021</from> <to>15</to>
   <obs>43.6512400000000014</obs> <adj>43.6521104046424782</adj> <stdev>12.4494411576429069</stdev>
   <qrr>470.011</qrr> <f>50.202</f> <std-residual>0.401</std-residual>
   <err-obs>11.574</err-obs> <err-adj>2.870</err-adj>
   </direction>
<direction> <from>1021</from> <to>5</to>
   <obs>245.6161199999999951</obs> <adj>245.6145092960876752</adj> <stdev>13.8829799521354431</stdev>
   <qrr>432.263</qrr> <f>44.468</f> <std-residual>0.775</std-residual>
   <err-obs>-23.289</err-obs> <err-adj>-7.182</err-adj>
   </direction>
<direction> <from>1021</from> <to>13</to>
   <obs>43.3541799999999995</obs> <adj>43.3541237847907510</adj> <stdev>13.9542963628498988</stdev>
   <qrr>430.278</qrr> <f>44.183</f> <std-residual>0.027</std-residual>
   <err-obs>-0.817</err-obs> <err-adj>-0.254</err-adj>
   </direction>
<direction> <from>1021</from> <to>7</to>
   <obs>247.6682700000000068</obs> <adj>247.6687832077113285</adj> <stdev>14.5937234337698900</stdev>
   <qrr>412.023</qrr> <f>41.625</f> <std-residual>0.253</std-residual>
   <err-obs>7.785</err-obs> <err-adj>2.653</err-adj>
   </direction>
<direction> <from>1021</from> <to>3011</to>
   <obs>38.8928699999999949</obs> <adj>38.8927513388140440</adj> <stdev>20.6785224601825952</stdev>
   <qrr>197.399</qrr> <f>17.286</f> <std-residual>0.084</std-residual>
   <err-obs>-3.757</err-obs> <err-adj>-2.570</err-adj>
   </direction>
<direction> <from>1021</from> <to>9</to>
   <obs>254.2579599999999971</obs> <adj>254.2583619679537037</adj> <stdev>22.1319661722298271</stdev>
   <qrr>135.176</qrr> <f>11.472</f> <std-residual>0.346</std-residual>
   <err-obs>18.585</err-obs> <err-adj>14.566</err-adj>
   </direction>
<distance> <from>1021</from> <to>15</to>
   <obs>149.1030000000000086</obs> <adj>149.1010592435700346</adj> <stdev>1.7091704406920907</stdev>
   <qrr>6.079</qrr> <f>43.028</f> <std-residual>0.787</std-residual>
   <err-obs>-2.873</err-obs> <err-adj>-0.933</err-adj>
   </distance>
<distance> <from>1021</from> <to>5</to>
   <obs>147.7239999999999895</obs> <adj>147.7212975108486432</adj> <stdev>1.6861259259500743</stdev>
   <qrr>6.157</qrr> <f>43.796</f> <std-residual>1.089</std-residual>
   <err-obs>-3.950</err-obs> <err-adj>-1.248</err-adj>
   </distance>
<distance> <from>1021</from> <to>13</to>
   <obs>90.8842999999999961</obs> <adj>90.8822690198655323</adj> <stdev>1.6846253706720993</stdev>
   <qrr>6.162</qrr> <f>43.846</f> <std-residual>0.818</std-residual>
   <err-obs>-2.966</err-obs> <err-adj>-0.935</err-adj>
   </distance>
<distance> <from>1021</from> <to>7</to>
   <obs>86.0610999999999962</obs> <adj>86.0593959671391957</adj> <stdev>1.6846281029623982</stdev>
   <qrr>6.162</qrr> <f>43.846</f> <std-residual>0.686</std-residual>
   <err-obs>-2.489</err-obs> <err-adj>-0.785</err-adj>
   </distance>
<distance> <from>1021</from> <to>3011</to>
   <obs>34.2368000000000023</obs> <adj>34.2346268402885556</adj> <stdev>1.4119559710138054</stdev>
   <qrr>7.006</qrr> <f>52.935</f> <std-residual>0.821</std-residual>
   <err-obs>-2.792</err-obs> <err-adj>-0.618</err-adj>
   </distance>
<distance> <from>1021</from> <to>9</to>
   <obs>29.3515000000000015</obs> <adj>29.3499291658189776</adj> <stdev>1.6639126931186301</stdev>
   <qrr>6.231</qrr> <f>44.536</f> <std-residual>0.629</std-residual>
   <err-obs>-2.269</err-obs> <err-adj>-0.698</err-adj>
   </distance>
<direction> <from>1022</from> <to>7</to>
   <obs>69.5778999999999996</obs> <adj>69.5755848555113232</adj> <stdev>26.3872245028882340</stdev>
   <qrr>203.714</qrr> <f>12.043</f> <std-residual>1.622</std-residual>
   <err-obs>-102.282</err-obs> <err-adj>-79.130</err-adj>
   </direction>
<direction> <from>1022</from> <to>13</to>
   <obs>263.9925099999999247</obs> <adj>263.9895154413250680</adj> <stdev>13.5808383103375867</stdev>
   <qrr>440.561</qrr> <f>45.677</f> <std-residual>1.427</std-residual>
   <err-obs>-42.482</err-obs> <err-adj>-12.537</err-adj>
   </direction>
<direction> <from>1022</from> <to>5</to>
   <obs>64.2443600000000004</obs> <adj>64.2489063857549922</adj> <stdev>15.9059482564487293</stdev>
   <qrr>647.001</qrr> <f>46.980</f> <std-residual>1.787</std-residual>
   <err-obs>63.242</err-obs> <err-adj>17.778</err-adj>
   </direction>
<direction> <from>1022</from> <to>3011</to>
   <obs>263.1615400000000022</obs> <adj>263.1628436641816506</adj> <stdev>14.5823617643852899</stdev>
   <qrr>412.355</qrr> <f>41.671</f> <std-residual>0.642</std-residual>
   <err-obs>19.759</err-obs> <err-adj>6.723</err-adj>
   </direction>
<direction> <from>1022</from> <to>3004</to>
   <obs>63.1193099999999987</obs> <adj>63.1200859030861139</adj> <stdev>14.9141915968100029</stdev>
   <qrr>402.567</qrr> <f>40.343</f> <std-residual>0.387</std-residual>
   <err-obs>12.046</err-obs> <err-adj>4.287</err-adj>
   </direction>
<direction> <from>1022</from> <to>9</to>
   <obs>258.9193899999999644</obs> <adj>258.9187555183054315</adj> <stdev>21.5333029117255528</stdev>
   <qrr>161.317</qrr> <f>13.867</f> <std-residual>0.500</std-residual>
   <err-obs>-24.582</err-obs> <err-adj>-18.237</err-adj>
   </direction>
<distance> <from>1022</from> <to>7</to>
   <obs>25.1514999999999986</obs> <adj>25.1493974401531730</adj> <stdev>1.6718067318257397</stdev>
   <qrr>6.205</qrr> <f>44.273</f> <std-residual>0.844</std-residual>
   <err-obs>-3.050</err-obs> <err-adj>-0.947</err-adj>
   </distance>
<distance> <from>1022</from> <to>13</to>
   <obs>151.7753999999999905</obs> <adj>151.7737781092628779</adj> <stdev>1.7007146701214260</stdev>
   <qrr>6.108</qrr> <f>43.310</f> <std-residual>0.656</std-residual>
   <err-obs>-2.390</err-obs> <err-adj>-0.768</err-adj>
   </distance>
<distance> <from>1022</from> <to>5</to>
   <obs>86.7968999999999937</obs> <adj>86.7947812136218317</adj> <stdev>1.6662974152247574</stdev>
   <qrr>6.223</qrr> <f>44.457</f> <std-residual>0.849</std-residual>
   <err-obs>-3.064</err-obs> <err-adj>-0.945</err-adj>
   </distance>
<distance> <from>1022</from> <to>3011</to>
   <obs>95.0155000000000030</obs> <adj>95.0128979317852185</adj> <stdev>1.3644228673358594</stdev>
   <qrr>7.138</qrr> <f>54.519</f> <std-residual>0.974</std-residual>
   <err-obs>-3.281</err-obs> <err-adj>-0.679</err-adj>
   </distance>
<distance> <from>1022</from> <to>3004</to>
   <obs>141.9257000000000062</obs> <adj>141.9228895989407420</adj> <stdev>1.3644204503047814</stdev>
   <qrr>7.138</qrr> <f>54.519</f> <std-residual>1.052</std-residual>
   <err-obs>-3.543</err-obs> <err-adj>-0.733</err-adj>
   </distance>
<distance> <from>1022</from> <to>9</to>
   <obs>31.9972999999999992</obs> <adj>31.9951286181654808</adj> <stdev>1.6607253060769271</stdev>
   <qrr>6.242</qrr> <f>44.642</f> <std-residual>0.869</std-residual>
   <err-obs>-3.131</err-obs> <err-adj>-0.959</err-adj>
   </distance>
<direction> <from>1023</from> <to>3011</to>
   <obs>33.6439799999999991</obs> <adj>33.6432068935861679</adj> <stdev>14.1708359959018182</stdev>
   <qrr>424.187</qrr> <f>43.317</f> <std-residual>0.375</std-residual>
   <err-obs>-11.391</err-obs> <err-adj>-3.660</err-adj>
   </direction>
<direction> <from>1023</from> <to>300</to>
   <obs>234.6286599999999964</obs> <adj>234.6245602253550828</adj> <stdev>12.4110248932104916</stdev>
   <qrr>470.966</qrr> <f>50.356</f> <std-residual>1.889</std-residual>
   <err-obs>-54.406</err-obs> <err-adj>-13.409</err-adj>
   </direction>
<direction> <from>1023</from> <to>9</to>
   <obs>31.4362199999999987</obs> <adj>31.4384658457463431</adj> <stdev>14.7998129486847816</stdev>
   <qrr>405.966</qrr> <f>40.801</f> <std-residual>1.115</std-residual>
   <err-obs>34.576</err-obs> <err-adj>12.117</err-adj>
   </direction>
<direction> <from>1023</from> <to>3004</to>
   <obs>235.7476599999999962</obs> <adj>235.7478384907652469</adj> <stdev>14.5656487886294403</stdev>
   <qrr>412.842</qrr> <f>41.737</f> <std-residual>0.088</std-residual>
   <err-obs>2.702</err-obs> <err-adj>0.917</err-adj>
   </direction>
<direction> <from>1023</from> <to>7</to>
   <obs>24.4351899999999951</obs> <adj>24.4354718786788609</adj> <stdev>22.3125653389334637</stdev>
   <qrr>127.149</qrr> <f>10.750</f> <std-residual>0.250</std-residual>
   <err-obs>13.856</err-obs> <err-adj>11.037</err-adj>
   </direction>
<direction> <from>1023</from> <to>5</to>
   <obs>240.7825299999999800</obs> <adj>240.7846966658682675</adj> <stdev>21.1875725886273543</stdev>
   <qrr>176.087</qrr> <f>15.250</f> <std-residual>1.633</std-residual>
   <err-obs>76.903</err-obs> <err-adj>55.237</err-adj>
   </direction>
<distance> <from>1023</from> <to>3011</to>
   <obs>147.9268999999999892</obs> <adj>147.9233215711144567</adj> <stdev>1.3176185312076520</stdev>
   <qrr>7.264</qrr> <f>56.079</f> <std-residual>1.328</std-residual>
   <err-obs>-4.434</err-obs> <err-adj>-0.855</err-adj>
   </distance>
<distance> <from>1023</from> <to>300</to>
   <obs>152.6214999999999975</obs> <adj>152.6182738650703357</adj> <stdev>1.3173492514131144</stdev>
   <qrr>7.265</qrr> <f>56.088</f> <std-residual>1.197</std-residual>
   <err-obs>-3.997</err-obs> <err-adj>-0.771</err-adj>
   </distance>
<distance> <from>1023</from> <to>9</to>
   <obs>84.9200000000000017</obs> <adj>84.9179201654057749</adj> <stdev>1.6743501101257583</stdev>
   <qrr>6.197</qrr> <f>44.188</f> <std-residual>0.836</std-residual>
   <err-obs>-3.021</err-obs> <err-adj>-0.941</err-adj>
   </distance>
<distance> <from>1023</from> <to>3004</to>
   <obs>89.0451999999999941</obs> <adj>89.0428269484680612</adj> <stdev>1.3171421493920596</stdev>
   <qrr>7.265</qrr> <f>56.095</f> <std-residual>0.880</std-residual>
   <err-obs>-2.940</err-obs> <err-adj>-0.567</err-adj>
   </distance>
<distance> <from>1023</from> <to>7</to>
   <obs>28.2276999999999987</obs> <adj>28.2255277806961864</adj> <stdev>1.6731772941131402</stdev>
   <qrr>6.200</qrr> <f>44.227</f> <std-residual>0.872</std-residual>
   <err-obs>-3.153</err-obs> <err-adj>-0.981</err-adj>
   </distance>
<distance> <from>1023</from> <to>5</to>
   <obs>34.0531999999999968</obs> <adj>34.0518192572936940</adj> <stdev>1.6503293168065460</stdev>
   <qrr>6.276</qrr> <f>44.989</f> <std-residual>0.551</std-residual>
   <err-obs>-1.980</err-obs> <err-adj>-0.599</err-adj>
   </distance>
<direction> <from>1024</from> <to>3004</to>
   <obs>372.6755899999999997</obs> <adj>372.6762328094013697</adj> <stdev>21.3260311393366671</stdev>
   <qrr>170.200</qrr> <f>14.696</f> <std-residual>0.493</std-residual>
   <err-obs>23.605</err-obs> <err-adj>17.177</err-adj>
   </direction>
<direction> <from>1024</from> <to>9</to>
   <obs>162.3491699999999867</obs> <adj>162.3490083758381957</adj> <stdev>13.6234015383312972</stdev>
   <qrr>439.403</qrr> <f>45.506</f> <std-residual>0.077</std-residual>
   <err-obs>-2.299</err-obs> <err-adj>-0.683</err-adj>
   </direction>
<direction> <from>1024</from> <to>300</to>
   <obs>366.2607600000000048</obs> <adj>366.2612342759605326</adj> <stdev>11.8345030735305166</stdev>
   <qrr>484.945</qrr> <f>52.662</f> <std-residual>0.215</std-residual>
   <err-obs>6.113</err-obs> <err-adj>1.370</err-adj>
   </direction>
<direction> <from>1024</from> <to>7</to>
   <obs>160.4824899999999843</obs> <adj>160.4799211370115302</adj> <stdev>14.4543759213788334</stdev>
   <qrr>416.071</qrr> <f>42.182</f> <std-residual>1.259</std-residual>
   <err-obs>-38.588</err-obs> <err-adj>-12.899</err-adj>
   </direction>
<direction> <from>1024</from> <to>200</to>
   <obs>365.2316500000000019</obs> <adj>365.2319735900561000</adj> <stdev>11.6531406278267120</stdev>
   <qrr>489.204</qrr> <f>53.387</f> <std-residual>0.146</std-residual>
   <err-obs>4.134</err-obs> <err-adj>0.898</err-adj>
   </direction>
<direction> <from>1024</from> <to>5</to>
   <obs>153.1570800000000077</obs> <adj>153.1583698117322285</adj> <stdev>22.3519937903249186</stdev>
   <qrr>125.388</qrr> <f>10.592</f> <std-residual>1.152</std-residual>
   <err-obs>64.291</err-obs> <err-adj>51.393</err-adj>
   </direction>
<distance> <from>1024</from> <to>3004</to>
   <obs>28.1817999999999991</obs> <adj>28.1774293656555699</adj> <stdev>1.3135067314986233</stdev>
   <qrr>7.275</qrr> <f>56.216</f> <std-residual>1.620</std-residual>
   <err-obs>-5.407</err-obs> <err-adj>-1.037</err-adj>
   </distance>
<distance> <from>1024</from> <to>9</to>
   <obs>145.9970999999999890</obs> <adj>145.9941081225838673</adj> <stdev>1.6715315304745071</stdev>
   <qrr>6.206</qrr> <f>44.282</f> <std-residual>1.201</std-residual>
   <err-obs>-4.339</err-obs> <err-adj>-1.347</err-adj>
   </distance>
<distance> <from>1024</from> <to>300</to>
   <obs>91.5824999999999960</obs> <adj>91.5800180167402260</adj> <stdev>1.3128075905746681</stdev>
   <qrr>7.277</qrr> <f>56.240</f> <std-residual>0.920</std-residual>
   <err-obs>-3.070</err-obs> <err-adj>-0.588</err-adj>
   </distance>
<distance> <from>1024</from> <to>7</to>
   <obs>89.1474000000000046</obs> <adj>89.1453274769209258</adj> <stdev>1.6718671796324491</stdev>
   <qrr>6.205</qrr> <f>44.271</f> <std-residual>0.832</std-residual>
   <err-obs>-3.006</err-obs> <err-adj>-0.934</err-adj>
   </distance>
<distance> <from>1024</from> <to>200</to>
   <obs>153.9456000000000131</obs> <adj>153.9459365437290899</adj> <stdev>1.3121882892734076</stdev>
   <qrr>7.278</qrr> <f>56.260</f> <std-residual>0.125</std-residual>
   <err-obs>0.416</err-obs> <err-adj>0.080</err-adj>
   </distance>
<distance> <from>1024</from> <to>5</to>
   <obs>27.6426000000000016</obs> <adj>27.6402713939928901</adj> <stdev>1.6522085296334010</stdev>
   <qrr>6.270</qrr> <f>44.926</f> <std-residual>0.930</std-residual>
   <err-obs>-3.342</err-obs> <err-adj>-1.014</err-adj>
   </distance>
<direction> <from>1025</from> <to>3001</to>
   <obs>73.6568900000000042</obs> <adj>73.6535178829269768</adj> <stdev>12.0381140447350230</stdev>
   <qrr>480.084</qrr> <f>51.848</f> <std-residual>1.539</std-residual>
   <err-obs>-43.900</err-obs> <err-adj>-10.179</err-adj>
   </direction>
<direction> <from>1025</from> <to>7</to>
   <obs>269.9946699999999851</obs> <adj>269.9873870249126071</adj> <stdev>12.8780961498926345</stdev>
   <qrr>734.155</qrr> <f>57.073</f> <std-residual>2.688</std-residual>
   <err-obs>-89.282</err-obs> <err-adj>-16.452</err-adj>
   </direction>
<direction> <from>1025</from> <to>200</to>
   <obs>74.9611100000000050</obs> <adj>74.9598386359656672</adj> <stdev>13.0246897503331400</stdev>
   <qrr>455.357</qrr> <f>47.901</f> <std-residual>0.596</std-residual>
   <err-obs>-17.450</err-obs> <err-adj>-4.736</err-adj>
   </direction>
<direction> <from>1025</from> <to>5</to>
   <obs>268.3981299999999806</obs> <adj>268.4018440824371510</adj> <stdev>14.9237719733660619</stdev>
   <qrr>402.281</qrr> <f>40.305</f> <std-residual>1.852</std-residual>
   <err-obs>57.703</err-obs> <err-adj>20.563</err-adj>
   </direction>
<direction> <from>1025</from> <to>300</to>
   <obs>80.2217600000000033</obs> <adj>80.2274729882240507</adj> <stdev>21.7142733155657481</stdev>
   <qrr>428.490</qrr> <f>27.619</f> <std-residual>2.760</std-residual>
   <err-obs>119.995</err-obs> <err-adj>62.866</err-adj>
   </direction>
<direction> <from>1025</from> <to>3004</to>
   <obs>262.9723799999999301</obs> <adj>262.9752883209483798</adj> <stdev>23.1847511363778835</stdev>
   <qrr>362.467</qrr> <f>22.717</f> <std-residual>1.528</std-residual>
   <err-obs>72.213</err-obs> <err-adj>43.130</err-adj>
   </direction>
<distance> <from>1025</from> <to>3001</to>
   <obs>157.0751999999999953</obs> <adj>157.0729485833074079</adj> <stdev>1.2741666424293441</stdev>
   <qrr>7.376</qrr> <f>57.528</f> <std-residual>0.829</std-residual>
   <err-obs>-2.747</err-obs> <err-adj>-0.496</err-adj>
   </distance>
<distance> <from>1025</from> <to>7</to>
   <obs>147.7977999999999952</obs> <adj>147.7951260559599973</adj> <stdev>1.6921409023089260</stdev>
   <qrr>6.137</qrr> <f>43.595</f> <std-residual>1.079</std-residual>
   <err-obs>-3.922</err-obs> <err-adj>-1.248</err-adj>
   </distance>
<distance> <from>1025</from> <to>200</to>
   <obs>95.3161999999999949</obs> <adj>95.3156105644705605</adj> <stdev>1.2733909065077564</stdev>
   <qrr>7.378</qrr> <f>57.554</f> <std-residual>0.217</std-residual>
   <err-obs>-0.719</err-obs> <err-adj>-0.130</err-adj>
   </distance>
<distance> <from>1025</from> <to>5</to>
   <obs>86.0929000000000002</obs> <adj>86.0899055974015823</adj> <stdev>1.6675251196155025</stdev>
   <qrr>6.219</qrr> <f>44.416</f> <std-residual>1.201</std-residual>
   <err-obs>-4.333</err-obs> <err-adj>-1.339</err-adj>
   </distance>
<distance> <from>1025</from> <to>300</to>
   <obs>33.0960999999999999</obs> <adj>33.0933549483063132</adj> <stdev>1.2680395668690609</stdev>
   <qrr>7.392</qrr> <f>57.732</f> <std-residual>1.010</std-residual>
   <err-obs>-3.342</err-obs> <err-adj>-0.597</err-adj>
   </distance>
<distance> <from>1025</from> <to>3004</to>
   <obs>31.1053999999999995</obs> <adj>31.1032048671360499</adj> <stdev>1.2721867126613817</stdev>
   <qrr>7.382</qrr> <f>57.594</f> <std-residual>0.808</std-residual>
   <err-obs>-2.676</err-obs> <err-adj>-0.481</err-adj>
   </distance>
<direction> <from>1026</from> <to>5</to>
   <obs>125.3048500000000018</obs> <adj>125.3032225632927208</adj> <stdev>12.4680726943527809</stdev>
   <qrr>469.547</qrr> <f>50.128</f> <std-residual>0.751</std-residual>
   <err-obs>-21.662</err-obs> <err-adj>-5.388</err-adj>
   </direction>
<direction> <from>1026</from> <to>3004</to>
   <obs>125.1096899999999863</obs> <adj>125.1083982267984709</adj> <stdev>12.1965444843005919</stdev>
   <qrr>476.244</qrr> <f>51.214</f> <std-residual>0.592</std-residual>
   <err-obs>-16.953</err-obs> <err-adj>-4.035</err-adj>
   </direction>
<direction> <from>1026</from> <to>3001</to>
   <obs>327.0340299999999729</obs> <adj>327.0316663430594986</adj> <stdev>12.9464416434369873</stdev>
   <qrr>457.390</qrr> <f>48.214</f> <std-residual>1.105</std-residual>
   <err-obs>-32.298</err-obs> <err-adj>-8.662</err-adj>
   </direction>
<direction> <from>1026</from> <to>300</to>
   <obs>123.1425299999999936</obs> <adj>123.1450756072875947</adj> <stdev>19.7872301596553086</stdev>
   <qrr>233.466</qrr> <f>20.851</f> <std-residual>1.666</std-residual>
   <err-obs>68.147</err-obs> <err-adj>42.691</err-adj>
   </direction>
<direction> <from>1026</from> <to>200</to>
   <obs>329.3742099999999482</obs> <adj>329.3769472595615753</adj> <stdev>20.4410629899761460</stdev>
   <qrr>207.163</qrr> <f>18.236</f> <std-residual>1.902</std-residual>
   <err-obs>82.582</err-obs> <err-adj>55.209</err-adj>
   </direction>
<distance> <from>1026</from> <to>5</to>
   <obs>149.1516000000000020</obs> <adj>149.1490235812520382</adj> <stdev>1.7448949377855134</stdev>
   <qrr>5.955</qrr> <f>41.837</f> <std-residual>1.056</std-residual>
   <err-obs>-3.894</err-obs> <err-adj>-1.317</err-adj>
   </distance>
<distance> <from>1026</from> <to>3004</to>
   <obs>93.9887999999999977</obs> <adj>93.9869909710721174</adj> <stdev>1.3690260956082834</stdev>
   <qrr>7.126</qrr> <f>54.366</f> <std-residual>0.678</std-residual>
   <err-obs>-2.285</err-obs> <err-adj>-0.476</err-adj>
   </distance>
<distance> <from>1026</from> <to>3001</to>
   <obs>93.8486000000000047</obs> <adj>93.8458766875023684</adj> <stdev>1.3691401458689005</stdev>
   <qrr>7.125</qrr> <f>54.362</f> <std-residual>1.020</std-residual>
   <err-obs>-3.440</err-obs> <err-adj>-0.716</err-adj>
   </distance>
<distance> <from>1026</from> <to>300</to>
   <obs>30.3991000000000007</obs> <adj>30.3996424224820423</adj> <stdev>1.3680809088507639</stdev>
   <qrr>7.128</qrr> <f>54.397</f> <std-residual>0.203</std-residual>
   <err-obs>0.685</err-obs> <err-adj>0.142</err-adj>
   </distance>
<distance> <from>1026</from> <to>200</to>
   <obs>32.0709999999999980</obs> <adj>32.0705720957918743</adj> <stdev>1.3681917300788591</stdev>
   <qrr>7.128</qrr> <f>54.394</f> <std-residual>0.160</std-residual>
   <err-obs>-0.540</err-obs> <err-adj>-0.112</err-adj>
   </distance>

</observations>

</gama-local-adjustment>
