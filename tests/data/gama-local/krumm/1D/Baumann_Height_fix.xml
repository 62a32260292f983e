<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Fix height network: Final solution (Baumann (1995))

Baumann Eberhard (1995): Vermessungskunde, Lehr- und Übungsbuch für
Ingenieure. Band 2: Punktbestimmung nach Höhe und Lage. Fünfte,
bearbeitete und erweiterte Auflage. Bonn. Chapter 13.4.2, pp. 32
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
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>9</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>5</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>0</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>20</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>20</equations>
   <unknowns>9</unknowns>
   <degrees-of-freedom>11</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>2.1529599e+00</sum-of-squares>
   <disconnected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>4.4240663e-01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.442</ratio>
   <lower>0.589</lower>
   <upper>1.412</upper>
   <failed/>

   <confidence-scale>2.2009852e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>4</id> <z>226.578000</z> </point>
   <point> <id>6</id> <z>213.951000</z> </point>
   <point> <id>8</id> <z>209.124000</z> </point>
   <point> <id>9</id> <z>203.771000</z> </point>
   <point> <id>14</id> <z>197.862000</z> </point>
</fixed>

<approximate>
   <point> <id>1</id> <z>199.295000</z> </point>
   <point> <id>2</id> <z>199.910000</z> </point>
   <point> <id>3</id> <z>207.640000</z> </point>
   <point> <id>5</id> <z>218.380000</z> </point>
   <point> <id>7</id> <z>212.900000</z> </point>
   <point> <id>10</id> <z>210.880000</z> </point>
   <point> <id>11</id> <z>211.380000</z> </point>
   <point> <id>12</id> <z>204.400000</z> </point>
   <point> <id>13</id> <z>199.890000</z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>1</id> <z>199.2892349206036613</z> </point>
   <point> <id>2</id> <z>199.9129333333116847</z> </point>
   <point> <id>3</id> <z>207.6425499999613749</z> </point>
   <point> <id>5</id> <z>218.3765257515089218</z> </point>
   <point> <id>7</id> <z>212.9009666826564455</z> </point>
   <point> <id>10</id> <z>210.8825736634288148</z> </point>
   <point> <id>11</id> <z>211.3773284526541829</z> </point>
   <point> <id>12</id> <z>204.4083800354235905</z> </point>
   <point> <id>13</id> <z>199.8866962472278601</z> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>9</dim> <band>8</band>
<flt>5.4864753e-01</flt> <flt>2.5350868e-01</flt> <flt>6.7105253e-02</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.5350868e-01</flt> <flt>6.7105253e-02</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.7680919e-01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.1150225e-01</flt> <flt>1.0639355e-02</flt> <flt>3.5021195e-02</flt>
<flt>1.1481305e-02</flt> <flt>1.5515282e-03</flt> <flt>3.5297255e-03</flt>
<flt>7.0688051e-02</flt> <flt>3.6957780e-02</flt> <flt>1.2116192e-02</flt>
<flt>1.6373239e-03</flt> <flt>3.7249105e-03</flt> <flt>1.2165264e-01</flt>
<flt>3.9882449e-02</flt> <flt>5.3895222e-03</flt> <flt>1.2261159e-02</flt>
<flt>9.6490472e-02</flt> <flt>1.3039258e-02</flt> <flt>2.9664302e-02</flt>
<flt>1.6196822e-01</flt> <flt>3.5747662e-02</flt> <flt>8.1325905e-02</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
<ind>3</ind>
<ind>4</ind>
<ind>5</ind>
<ind>6</ind>
<ind>7</ind>
<ind>9</ind>
<ind>8</ind>
</original-index>

</coordinates>

<observations>

<height-diff> <from>1</from> <to>2</to>
   <obs>0.6235000000000001</obs> <adj>0.6236984127080450</adj> <stdev>0.5432668335731712</stdev>
   <qrr>0.992</qrr> <f>22.336</f> <std-residual>0.450</std-residual>
   <err-obs>0.500</err-obs> <err-adj>0.302</err-adj>
   </height-diff>
<height-diff> <from>1</from> <to>2</to>
   <obs>0.6240000000000000</obs> <adj>0.6236984127080450</adj> <stdev>0.5432668335731713</stdev>
   <qrr>2.292</qrr> <f>37.006</f> <std-residual>0.450</std-residual>
   <err-obs>-0.500</err-obs> <err-adj>-0.198</err-adj>
   </height-diff>
<height-diff> <from>2</from> <to>3</to>
   <obs>7.7291999999999996</obs> <adj>7.7296166666496884</adj> <stdev>0.6293706113893295</stdev>
   <qrr>2.976</qrr> <f>36.379</f> <std-residual>0.546</std-residual>
   <err-obs>0.700</err-obs> <err-adj>0.283</err-adj>
   </height-diff>
<height-diff> <from>5</from> <to>4</to>
   <obs>8.2020999999999997</obs> <adj>8.2014742484910830</adj> <stdev>0.3339195283536958</stdev>
   <qrr>3.230</qrr> <f>61.281</f> <std-residual>0.787</std-residual>
   <err-obs>-0.736</err-obs> <err-adj>-0.110</err-adj>
   </height-diff>
<height-diff> <from>6</from> <to>5</to>
   <obs>4.4253999999999998</obs> <adj>4.4255257515089266</adj> <stdev>0.3339195283536958</stdev>
   <qrr>0.330</qrr> <f>20.439</f> <std-residual>0.495</std-residual>
   <err-obs>0.343</err-obs> <err-adj>0.217</err-adj>
   </height-diff>
<height-diff> <from>7</from> <to>6</to>
   <obs>1.0502000000000000</obs> <adj>1.0500333173435452</adj> <stdev>0.2658722451688695</stdev>
   <qrr>0.239</qrr> <f>22.415</f> <std-residual>0.771</std-residual>
   <err-obs>-0.419</err-obs> <err-adj>-0.252</err-adj>
   </height-diff>
<height-diff> <from>8</from> <to>7</to>
   <obs>3.7782000000000000</obs> <adj>3.7769666826564530</adj> <stdev>0.2658722451688695</stdev>
   <qrr>1.239</qrr> <f>52.489</f> <std-residual>2.505</std-residual>
   <err-obs>-1.593</err-obs> <err-adj>-0.360</err-adj>
   </height-diff>
<height-diff> <from>3</from> <to>8</to>
   <obs>1.4813000000000001</obs> <adj>1.4814500000386095</adj> <stdev>0.5261265953891775</stdev>
   <qrr>0.386</qrr> <f>11.359</f> <std-residual>0.546</std-residual>
   <err-obs>0.700</err-obs> <err-adj>0.550</err-adj>
   </height-diff>
<height-diff> <from>9</from> <to>8</to>
   <obs>5.3522999999999996</obs> <adj>5.3530000000000086</adj> <stdev>0.0000000000000000</stdev>
   <qrr>2.400</qrr> <f>100.000</f> <std-residual>1.021</std-residual>
   <err-obs>0.700</err-obs> <err-adj>0.000</err-adj>
   </height-diff>
<height-diff> <from>10</from> <to>5</to>
   <obs>7.4945000000000004</obs> <adj>7.4939520880800972</adj> <stdev>0.4038718896155212</stdev>
   <qrr>0.967</qrr> <f>31.957</f> <std-residual>1.260</std-residual>
   <err-obs>-1.020</err-obs> <err-adj>-0.472</err-adj>
   </height-diff>
<height-diff> <from>10</from> <to>7</to>
   <obs>2.0179000000000000</obs> <adj>2.0183930192276254</adj> <stdev>0.3441295293975405</stdev>
   <qrr>0.395</qrr> <f>22.214</f> <std-residual>1.773</std-residual>
   <err-obs>1.248</err-obs> <err-adj>0.755</err-adj>
   </height-diff>
<height-diff> <from>10</from> <to>11</to>
   <obs>0.4950000000000000</obs> <adj>0.4947547892253661</adj> <stdev>0.3719922260496700</stdev>
   <qrr>0.593</qrr> <f>26.254</f> <std-residual>0.720</std-residual>
   <err-obs>-0.538</err-obs> <err-adj>-0.292</err-adj>
   </height-diff>
<height-diff> <from>8</from> <to>11</to>
   <obs>2.2530000000000001</obs> <adj>2.2533284526541939</adj> <stdev>0.3106291549515641</stdev>
   <qrr>0.507</qrr> <f>29.787</f> <std-residual>1.043</std-residual>
   <err-obs>0.648</err-obs> <err-adj>0.319</err-adj>
   </height-diff>
<height-diff> <from>13</from> <to>11</to>
   <obs>11.4908000000000001</obs> <adj>11.4906322054263370</adj> <stdev>0.3442205296071303</stdev>
   <qrr>0.595</qrr> <f>28.973</f> <std-residual>0.492</std-residual>
   <err-obs>-0.339</err-obs> <err-adj>-0.171</err-adj>
   </height-diff>
<height-diff> <from>12</from> <to>8</to>
   <obs>4.7157999999999998</obs> <adj>4.7156199645763976</adj> <stdev>0.4024527550383372</stdev>
   <qrr>1.572</qrr> <f>41.280</f> <std-residual>0.325</std-residual>
   <err-obs>-0.275</err-obs> <err-adj>-0.095</err-adj>
   </height-diff>
<height-diff> <from>2</from> <to>9</to>
   <obs>3.8582000000000001</obs> <adj>3.8580666666882895</adj> <stdev>0.5034964530602497</stdev>
   <qrr>0.305</qrr> <f>10.026</f> <std-residual>0.546</std-residual>
   <err-obs>-0.700</err-obs> <err-adj>-0.567</err-adj>
   </height-diff>
<height-diff> <from>9</from> <to>12</to>
   <obs>0.6374000000000000</obs> <adj>0.6373800354236111</adj> <stdev>0.4024527550383371</stdev>
   <qrr>2.172</qrr> <f>47.479</f> <std-residual>0.031</std-residual>
   <err-obs>-0.028</err-obs> <err-adj>-0.008</err-adj>
   </height-diff>
<height-diff> <from>13</from> <to>12</to>
   <obs>4.5217999999999998</obs> <adj>4.5216837881957463</adj> <stdev>0.4144861880585698</stdev>
   <qrr>0.822</qrr> <f>28.144</f> <std-residual>0.290</std-residual>
   <err-obs>-0.240</err-obs> <err-adj>-0.124</err-adj>
   </height-diff>
<height-diff> <from>14</from> <to>13</to>
   <obs>2.0246000000000000</obs> <adj>2.0246962472278565</adj> <stdev>0.2851769706162421</stdev>
   <qrr>0.784</qrr> <f>41.156</f> <std-residual>0.246</std-residual>
   <err-obs>0.147</err-obs> <err-adj>0.051</err-adj>
   </height-diff>
<height-diff> <from>14</from> <to>13</to>
   <obs>2.0251000000000001</obs> <adj>2.0246962472278565</adj> <stdev>0.2851769706162421</stdev>
   <qrr>0.984</qrr> <f>45.521</f> <std-residual>0.920</std-residual>
   <err-obs>-0.574</err-obs> <err-adj>-0.170</err-adj>
   </height-diff>

</observations>

</gama-local-adjustment>
