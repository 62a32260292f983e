<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Free trilateration network "Sattenhausen" with 5cm-blunder

Höpke W (1980): Fehlerlehre und Ausgleichungsrechnung. de Gruyter,
Ex. 35.5, pp. 120-123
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
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>8</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>8</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>27</distances>
   <directions>0</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>27</equations>
   <unknowns>16</unknowns>
   <degrees-of-freedom>14</degrees-of-freedom>
   <defect>3</defect>
   <sum-of-squares>3.4364412e+02</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>4.9543928e+00</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>4.954</ratio>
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
   <point> <id>20</id> <X>3579041.404217</X> <Y>5707194.403921</Y> </point>
   <point> <id>75</id> <X>3575403.285332</X> <Y>5707682.656477</Y> </point>
   <point> <id>86</id> <X>3575322.020264</X> <Y>5708700.955380</Y> </point>
   <point> <id>87</id> <X>3576581.785705</X> <Y>5709938.099514</Y> </point>
   <point> <id>1006</id> <X>3578284.291981</X> <Y>5708758.627489</Y> </point>
   <point> <id>1011</id> <X>3577052.328740</X> <Y>5708103.206962</Y> </point>
   <point> <id>1059</id> <X>3576852.960629</X> <Y>5706633.576379</Y> </point>
   <point> <id>1087</id> <X>3576213.669131</X> <Y>5709199.931878</Y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>20</id> <X>3579041.4042169158346951</X> <Y>5707194.4039207706227899</Y> </point>
   <point> <id>75</id> <X>3575403.2853325768373907</X> <Y>5707682.6564771067351103</Y> </point>
   <point> <id>86</id> <X>3575322.0202641189098358</X> <Y>5708700.9553800486028194</Y> </point>
   <point> <id>87</id> <X>3576581.7857039598748088</X> <Y>5709938.0995138185098767</Y> </point>
   <point> <id>1006</id> <X>3578284.2919811313040555</X> <Y>5708758.6274882610887289</Y> </point>
   <point> <id>1011</id> <X>3577052.3287402852438390</X> <Y>5708103.2069619502872229</Y> </point>
   <point> <id>1059</id> <X>3576852.9606297723948956</X> <Y>5706633.5763802826404572</Y> </point>
   <point> <id>1087</id> <X>3576213.6691312384791672</X> <Y>5709199.9318777592852712</Y> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>16</dim> <band>15</band>
<flt>4.3739012e+00</flt> <flt>-2.0388247e+00</flt> <flt>-1.0277347e+00</flt>
<flt>-1.0226552e+00</flt> <flt>-2.6122544e-01</flt> <flt>-9.5014272e-01</flt>
<flt>3.8360306e-01</flt> <flt>4.0409209e-01</flt> <flt>-9.1444015e-01</flt>
<flt>1.8325330e+00</flt> <flt>-9.9579190e-01</flt> <flt>1.3175723e+00</flt>
<flt>-1.6067191e+00</flt> <flt>3.4590453e-01</flt> <flt>4.8407072e-02</flt>
<flt>1.1152065e-01</flt> <flt>7.0193859e+00</flt> <flt>1.3651759e+00</flt>
<flt>7.7583764e-01</flt> <flt>-2.8979085e-01</flt> <flt>1.3213250e+00</flt>
<flt>-2.3614105e+00</flt> <flt>-6.3584988e-01</flt> <flt>4.7368111e-01</flt>
<flt>-3.3496061e+00</flt> <flt>1.4808025e+00</flt> <flt>-2.9516985e+00</flt>
<flt>2.2658555e+00</flt> <flt>-1.8266537e+00</flt> <flt>-8.9548896e-01</flt>
<flt>-3.5274037e-01</flt> <flt>5.3608210e+00</flt> <flt>-1.7033654e-01</flt>
<flt>-1.0729482e+00</flt> <flt>-1.1853973e-01</flt> <flt>-1.2441652e+00</flt>
<flt>7.0589936e-02</flt> <flt>-1.1206095e-01</flt> <flt>-1.0701125e-01</flt>
<flt>6.6662518e-02</flt> <flt>-7.1720125e-01</flt> <flt>-1.1701075e+00</flt>
<flt>2.6506859e-01</flt> <flt>-8.0046701e-01</flt> <flt>-5.8774568e-01</flt>
<flt>7.0083602e+00</flt> <flt>3.7133729e-01</flt> <flt>-1.1445964e+00</flt>
<flt>2.2676773e+00</flt> <flt>-2.2804047e+00</flt> <flt>-9.3948930e-02</flt>
<flt>1.6512332e-03</flt> <flt>-6.6995831e-01</flt> <flt>-1.8415088e+00</flt>
<flt>-4.1723624e-01</flt> <flt>-1.2507443e+00</flt> <flt>-2.6487942e-01</flt>
<flt>-1.2685948e+00</flt> <flt>4.4628466e+00</flt> <flt>4.9848725e-02</flt>
<flt>-1.1628024e+00</flt> <flt>-3.9169714e-01</flt> <flt>-4.9836850e-01</flt>
<flt>-3.5904314e-01</flt> <flt>-3.4986713e-01</flt> <flt>4.0641522e-01</flt>
<flt>-6.9862827e-01</flt> <flt>3.8854144e-01</flt> <flt>-4.1900660e-01</flt>
<flt>-1.7561153e-01</flt> <flt>5.7493371e+00</flt> <flt>6.9959309e-01</flt>
<flt>-1.1203715e+00</flt> <flt>4.8936156e-01</flt> <flt>-3.2491471e-01</flt>
<flt>5.2405155e-01</flt> <flt>-1.8011991e+00</flt> <flt>-7.1842335e-01</flt>
<flt>-8.9427804e-01</flt> <flt>2.4250874e-02</flt> <flt>-1.7853024e+00</flt>
<flt>7.8021191e+00</flt> <flt>-6.3725038e-01</flt> <flt>-1.4881277e+00</flt>
<flt>-2.3346165e-01</flt> <flt>-2.0133798e+00</flt> <flt>3.8690347e-01</flt>
<flt>3.1459388e-01</flt> <flt>2.6682919e-02</flt> <flt>-2.5918409e+00</flt>
<flt>-1.4873424e-01</flt> <flt>5.1249812e+00</flt> <flt>5.0061022e-01</flt>
<flt>-8.8404068e-01</flt> <flt>4.4439759e-01</flt> <flt>1.1824958e-01</flt>
<flt>-3.0693549e-01</flt> <flt>-1.4256830e-01</flt> <flt>-8.3806830e-02</flt>
<flt>-1.7999572e-01</flt> <flt>4.1109715e+00</flt> <flt>-4.4685214e-01</flt>
<flt>3.2217392e-03</flt> <flt>-8.2573061e-01</flt> <flt>-5.4235626e-01</flt>
<flt>-4.2869235e-01</flt> <flt>-5.5883962e-01</flt> <flt>3.3157114e-01</flt>
<flt>7.1723019e+00</flt> <flt>-8.7965221e-01</flt> <flt>-1.1113129e+00</flt>
<flt>6.8404877e-01</flt> <flt>-4.8596503e-01</flt> <flt>-4.9056140e-01</flt>
<flt>-1.0181136e+00</flt> <flt>5.7607475e+00</flt> <flt>-1.2888621e+00</flt>
<flt>-1.6916312e+00</flt> <flt>-2.0408954e-01</flt> <flt>-7.7996171e-01</flt>
<flt>5.9331051e-01</flt> <flt>7.4662982e+00</flt> <flt>-2.6659617e-01</flt>
<flt>3.9649379e-01</flt> <flt>9.8749913e-01</flt> <flt>-2.7532220e-01</flt>
<flt>6.0879679e+00</flt> <flt>-8.0558460e-01</flt> <flt>-6.9311949e-01</flt>
<flt>-4.3512841e-01</flt> <flt>4.4896359e+00</flt> <flt>4.1216902e-01</flt>
<flt>-2.8592028e-01</flt> <flt>5.7948283e+00</flt> <flt>3.1081758e-01</flt>
<flt>5.1659894e+00</flt> </cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>13</ind>
<ind>14</ind>
<ind>9</ind>
<ind>10</ind>
<ind>1</ind>
<ind>2</ind>
<ind>5</ind>
<ind>6</ind>
<ind>3</ind>
<ind>4</ind>
<ind>11</ind>
<ind>12</ind>
<ind>15</ind>
<ind>16</ind>
<ind>7</ind>
<ind>8</ind>
</original-index>

</coordinates>

<observations>

<distance> <from>86</from> <to>1006</to>
   <obs>2962.8319999999998799</obs> <adj>2962.8330694587211838</adj> <stdev>3.0971916197013596</stdev>
   <qrr>0.609</qrr> <f>37.486</f> <std-residual>0.277</std-residual>
   <err-obs>1.756</err-obs> <err-adj>0.686</err-adj>
   </distance>
<distance> <from>86</from> <to>87</to>
   <obs>1765.6569999999999254</obs> <adj>1765.6541482238305889</adj> <stdev>3.8420480427508319</stdev>
   <qrr>0.399</qrr> <f>22.452</f> <std-residual>0.912</std-residual>
   <err-obs>-7.154</err-obs> <err-adj>-4.302</err-adj>
   </distance>
<distance> <from>86</from> <to>1087</to>
   <obs>1021.7680000000000291</obs> <adj>1021.7706432971709773</adj> <stdev>3.3864126420203942</stdev>
   <qrr>0.533</qrr> <f>31.648</f> <std-residual>0.731</std-residual>
   <err-obs>4.961</err-obs> <err-adj>2.318</err-adj>
   </distance>
<distance> <from>86</from> <to>75</to>
   <obs>1021.5359999999999445</obs> <adj>1021.5364247465724929</adj> <stdev>3.8688774249613247</stdev>
   <qrr>0.390</qrr> <f>21.910</f> <std-residual>0.137</std-residual>
   <err-obs>1.089</err-obs> <err-adj>0.664</err-adj>
   </distance>
<distance> <from>86</from> <to>1011</to>
   <obs>1830.6459999999999582</obs> <adj>1830.6475887052604321</adj> <stdev>3.1957299014790266</stdev>
   <qrr>0.584</qrr> <f>35.497</f> <std-residual>0.420</std-residual>
   <err-obs>2.721</err-obs> <err-adj>1.132</err-adj>
   </distance>
<distance> <from>86</from> <to>20</to>
   <obs>4012.9209999999998217</obs> <adj>4012.9184252581922010</adj> <stdev>2.9909873940057579</stdev>
   <qrr>0.636</qrr> <f>39.630</f> <std-residual>0.652</std-residual>
   <err-obs>-4.051</err-obs> <err-adj>-1.477</err-adj>
   </distance>
<distance> <from>86</from> <to>1059</to>
   <obs>2572.5160000000000764</obs> <adj>2572.5151762156456243</adj> <stdev>3.4047102390032422</stdev>
   <qrr>0.528</qrr> <f>31.279</f> <std-residual>0.229</std-residual>
   <err-obs>-1.561</err-obs> <err-adj>-0.737</err-adj>
   </distance>
<distance> <from>1087</from> <to>87</to>
   <obs>824.8630000000000564</obs> <adj>824.8643949384553480</adj> <stdev>3.5135558396462732</stdev>
   <qrr>0.497</qrr> <f>29.082</f> <std-residual>0.399</std-residual>
   <err-obs>2.806</err-obs> <err-adj>1.411</err-adj>
   </distance>
<distance> <from>1087</from> <to>20</to>
   <obs>3466.7220000000002074</obs> <adj>3466.7316165279662528</adj> <stdev>3.1818852919645746</stdev>
   <qrr>0.588</qrr> <f>35.776</f> <std-residual>2.532</std-residual>
   <err-obs>16.368</err-obs> <err-adj>6.751</err-adj>
   </distance>
<distance> <from>1087</from> <to>1059</to>
   <obs>2644.7890000000002146</obs> <adj>2644.7824408685642084</adj> <stdev>3.1912148526283466</stdev>
   <qrr>0.585</qrr> <f>35.588</f> <std-residual>1.731</std-residual>
   <err-obs>-11.210</err-obs> <err-adj>-4.651</err-adj>
   </distance>
<distance> <from>1087</from> <to>75</to>
   <obs>1720.1300000000001091</obs> <adj>1720.1298039857108506</adj> <stdev>3.6677301425969131</stdev>
   <qrr>0.452</qrr> <f>25.970</f> <std-residual>0.059</std-residual>
   <err-obs>-0.434</err-obs> <err-adj>-0.238</err-adj>
   </distance>
<distance> <from>1087</from> <to>1006</to>
   <obs>2117.1340000000000146</obs> <adj>2117.1274290151227433</adj> <stdev>3.3434172580765562</stdev>
   <qrr>0.545</qrr> <f>32.516</f> <std-residual>1.797</std-residual>
   <err-obs>-12.066</err-obs> <err-adj>-5.495</err-adj>
   </distance>
<distance> <from>1087</from> <to>1011</to>
   <obs>1380.6330000000000382</obs> <adj>1380.6358972599000481</adj> <stdev>3.2693420932099948</stdev>
   <qrr>0.565</qrr> <f>34.011</f> <std-residual>0.778</std-residual>
   <err-obs>5.132</err-obs> <err-adj>2.235</err-adj>
   </distance>
<distance> <from>1006</from> <to>75</to>
   <obs>3075.3730000000000473</obs> <adj>3075.3719979641414284</adj> <stdev>3.2430411901630469</stdev>
   <qrr>0.572</qrr> <f>34.542</f> <std-residual>0.268</std-residual>
   <err-obs>-1.753</err-obs> <err-adj>-0.751</err-adj>
   </distance>
<distance> <from>1006</from> <to>20</to>
   <obs>1737.8240000000000691</obs> <adj>1737.8188359748887706</adj> <stdev>3.8890905234801640</stdev>
   <qrr>0.384</qrr> <f>21.502</f> <std-residual>1.682</std-residual>
   <err-obs>-13.455</err-obs> <err-adj>-8.291</err-adj>
   </distance>
<distance> <from>1006</from> <to>1059</to>
   <obs>2562.1340000000000146</obs> <adj>2562.1381010603759023</adj> <stdev>3.6891381427672729</stdev>
   <qrr>0.446</qrr> <f>25.538</f> <std-residual>1.240</std-residual>
   <err-obs>9.205</err-obs> <err-adj>5.104</err-adj>
   </distance>
<distance> <from>1006</from> <to>1011</to>
   <obs>1395.4590000000000600</obs> <adj>1395.4603158476572844</adj> <stdev>3.3813805669609733</stdev>
   <qrr>0.534</qrr> <f>31.750</f> <std-residual>0.363</std-residual>
   <err-obs>2.463</err-obs> <err-adj>1.147</err-adj>
   </distance>
<distance> <from>1006</from> <to>87</to>
   <obs>2071.1539999999999964</obs> <adj>2071.1547221004707353</adj> <stdev>3.6547296348043252</stdev>
   <qrr>0.456</qrr> <f>26.233</f> <std-residual>0.216</std-residual>
   <err-obs>1.584</err-obs> <err-adj>0.862</err-adj>
   </distance>
<distance> <from>1011</from> <to>87</to>
   <obs>1894.2629999999999200</obs> <adj>1894.2654053576729893</adj> <stdev>3.3690987840866096</stdev>
   <qrr>0.538</qrr> <f>31.998</f> <std-residual>0.662</std-residual>
   <err-obs>4.475</err-obs> <err-adj>2.069</err-adj>
   </distance>
<distance> <from>1011</from> <to>75</to>
   <obs>1701.8240000000000691</obs> <adj>1701.8245711029740050</adj> <stdev>3.3853447748993548</stdev>
   <qrr>0.533</qrr> <f>31.670</f> <std-residual>0.158</std-residual>
   <err-obs>1.071</err-obs> <err-adj>0.500</err-adj>
   </distance>
<distance> <from>1011</from> <to>1059</to>
   <obs>1483.0879999999999654</obs> <adj>1483.0919358093483424</adj> <stdev>3.4160020674731539</stdev>
   <qrr>0.525</qrr> <f>31.051</f> <std-residual>1.097</std-residual>
   <err-obs>7.502</err-obs> <err-adj>3.567</err-adj>
   </distance>
<distance> <from>1011</from> <to>20</to>
   <obs>2186.8530000000000655</obs> <adj>2186.8571556896167749</adj> <stdev>2.9869831886434342</stdev>
   <qrr>0.637</qrr> <f>39.710</f> <std-residual>1.051</std-residual>
   <err-obs>6.529</err-obs> <err-adj>2.373</err-adj>
   </distance>
<distance> <from>1059</from> <to>20</to>
   <obs>2259.1669999999999163</obs> <adj>2259.1619827447038915</adj> <stdev>4.0485912610220396</stdev>
   <qrr>0.332</qrr> <f>18.283</f> <std-residual>1.757</std-residual>
   <err-obs>-15.102</err-obs> <err-adj>-10.085</err-adj>
   </distance>
<distance> <from>1059</from> <to>75</to>
   <obs>1789.4490000000000691</obs> <adj>1789.4489422309325164</adj> <stdev>3.6164727815763378</stdev>
   <qrr>0.467</qrr> <f>27.005</f> <std-residual>0.017</std-residual>
   <err-obs>-0.124</err-obs> <err-adj>-0.066</err-adj>
   </distance>
<distance> <from>1059</from> <to>87</to>
   <obs>3315.6300000000001091</obs> <adj>3315.6310078871033511</adj> <stdev>3.1197285032882811</stdev>
   <qrr>0.603</qrr> <f>37.031</f> <std-residual>0.262</std-residual>
   <err-obs>1.670</err-obs> <err-adj>0.662</err-adj>
   </distance>
<distance> <from>20</from> <to>87</to>
   <obs>3684.7820000000001528</obs> <adj>3684.7779765660229714</adj> <stdev>3.4361631319093879</stdev>
   <qrr>0.519</qrr> <f>30.644</f> <std-residual>1.127</std-residual>
   <err-obs>-7.753</err-obs> <err-adj>-3.729</err-adj>
   </distance>
<distance> <from>20</from> <to>75</to>
   <obs>3670.7350000000001273</obs> <adj>3670.7355632562171195</adj> <stdev>3.3360977730494223</stdev>
   <qrr>0.547</qrr> <f>32.664</f> <std-residual>0.154</std-residual>
   <err-obs>1.031</err-obs> <err-adj>0.467</err-adj>
   </distance>

</observations>

</gama-local-adjustment>
