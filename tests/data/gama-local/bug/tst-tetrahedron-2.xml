<?xml version="1.0" ?>

<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Tetrahedron
</description>

<network-general-parameters
   gama-local-version="1.13a"
   gama-local-algorithm="gso"
   gama-local-compiler="GNU g++"
   epoch="0.0000000"
   axes-xy="ne"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>2</count-xyz> <count-xy>0</count-xy> <count-z>2</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>1</count-xyz> <count-xy>0</count-xy> <count-z>1</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>2</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>1</distances>
   <directions>12</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>3</h-diffs>
   <z-angles>12</z-angles>
   <s-dists>6</s-dists>
   <vectors>2</vectors>
</observations-summary>

<project-equations>
   <equations>40</equations>
   <unknowns>12</unknowns>
   <degrees-of-freedom>29</degrees-of-freedom>
   <defect>1</defect>
   <sum-of-squares>9.6254381e+04</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>5.7611775e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>5.761</ratio>
   <lower>0.744</lower>
   <upper>1.256</upper>
   <failed/>

   <confidence-scale>2.0452297e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>1</id> <x>0.000000</x> <y>0.000000</y> </point>
   <point> <id>3</id> <x>1500.000000</x> <y>2598.076000</y> </point>
</fixed>

<approximate>
   <point> <id>1</id> <Z>0.000000</Z> </point>
   <point> <id>2</id> <X>3000.000000</X> <Y>0.000000</Y> <Z>0.000000</Z> </point>
   <point> <id>3</id> <z>0.091591</z> </point>
   <point> <id>4</id> <x>1500.009623</x> <y>865.994523</y> <z>2449.497614</z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>1</id> <Z>-0.0175628442137136</Z> </point>
   <point> <id>2</id> <X>3000.0091937056299685</X> <Y>0.0344674371036129</Y> <Z>0.0175628442137136</Z> </point>
   <point> <id>3</id> <z>0.0915910665158295</z> </point>
   <point> <id>4</id> <x>1500.0096236251272330</x> <y>865.9945229154363915</y> <z>2449.4976133147119981</z> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>1</id> <approx>0.001317</approx> <adj>0.001317</adj> </orientation>
   <orientation> <id>2</id> <approx>399.999985</approx> <adj>399.999985</adj> </orientation>
   <orientation> <id>3</id> <approx>0.000131</approx> <adj>0.000131</adj> </orientation>
   <orientation> <id>4</id> <approx>0.002432</approx> <adj>0.002432</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>12</dim> <band>11</band>
<flt>6.8820581e+01</flt> <flt>-4.9950655e+00</flt> <flt>1.8932915e+01</flt>
<flt>-6.8820581e+01</flt> <flt>1.8121748e+01</flt> <flt>2.4350338e+01</flt>
<flt>2.0803420e+00</flt> <flt>3.3854161e+01</flt> <flt>6.8333389e-02</flt>
<flt>1.6933558e+00</flt> <flt>3.3469154e+00</flt> <flt>1.7028982e+00</flt>
<flt>3.4638177e+02</flt> <flt>1.7015302e+02</flt> <flt>4.9950655e+00</flt>
<flt>-5.4690836e+00</flt> <flt>5.0755772e+01</flt> <flt>2.1198325e+01</flt>
<flt>-3.4229288e+01</flt> <flt>1.1175959e+01</flt> <flt>7.3187170e+01</flt>
<flt>3.3455230e+01</flt> <flt>3.9272923e+01</flt> <flt>1.3918786e+03</flt>
<flt>-1.8932915e+01</flt> <flt>9.0869896e-01</flt> <flt>1.5331746e+01</flt>
<flt>1.6580680e+02</flt> <flt>7.0481335e+01</flt> <flt>1.1510900e+02</flt>
<flt>2.9768335e+02</flt> <flt>6.1529493e+01</flt> <flt>1.5810929e+02</flt>
<flt>6.8820581e+01</flt> <flt>-1.8121748e+01</flt> <flt>-2.4350338e+01</flt>
<flt>-2.0803420e+00</flt> <flt>-3.3854161e+01</flt> <flt>-6.8333389e-02</flt>
<flt>-1.6933558e+00</flt> <flt>-3.3469154e+00</flt> <flt>-1.7028982e+00</flt>
<flt>1.7884624e+02</flt> <flt>-3.5564992e+00</flt> <flt>-2.8789693e+01</flt>
<flt>4.0958748e+01</flt> <flt>-2.7725879e+00</flt> <flt>2.7953885e+00</flt>
<flt>-7.3863605e-01</flt> <flt>-2.3860863e-01</flt> <flt>4.8909376e+02</flt>
<flt>6.1926449e+01</flt> <flt>-5.7896769e+01</flt> <flt>-2.2305262e+01</flt>
<flt>-2.7059795e+01</flt> <flt>6.3573028e+01</flt> <flt>4.7360008e+00</flt>
<flt>4.9815222e+02</flt> <flt>-9.7745509e-01</flt> <flt>6.0791363e+01</flt>
<flt>-1.8867390e+01</flt> <flt>1.4750080e+01</flt> <flt>1.8891591e+01</flt>
<flt>3.6595390e+02</flt> <flt>8.4284091e+00</flt> <flt>1.4413459e+01</flt>
<flt>-6.6973207e+00</flt> <flt>5.3816316e+00</flt> <flt>3.0372632e+02</flt>
<flt>2.0712473e+01</flt> <flt>2.0230780e+00</flt> <flt>1.2898320e+01</flt>
<flt>3.6356469e+02</flt> <flt>1.1696499e+01</flt> <flt>3.6069168e+01</flt>
<flt>2.9978168e+02</flt> <flt>8.5780296e+00</flt> <flt>3.0694947e+02</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>6</ind>
<ind>2</ind>
<ind>3</ind>
<ind>7</ind>
<ind>8</ind>
<ind>4</ind>
<ind>5</ind>
<ind>9</ind>
<ind>1</ind>
<ind>10</ind>
<ind>11</ind>
<ind>12</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>1</from> <to>2</to>
   <obs>0.0000620000000000</obs> <adj>399.9994146395870303</adj> <stdev>17.8199638975902346</stdev>
   <qrr>0.164</qrr> <f>39.351</f> <std-residual>0.277</std-residual>
   <err-obs>-10.240</err-obs> <err-adj>-3.767</err-adj>
   </direction>
<direction> <from>1</from> <to>3</to>
   <obs>66.6666139999999956</obs> <adj>66.6653476419931508</adj> <stdev>17.4277456089860827</stdev>
   <qrr>0.169</qrr> <f>40.686</f> <std-residual>0.535</std-residual>
   <err-obs>-19.537</err-obs> <err-adj>-6.874</err-adj>
   </direction>
<direction> <from>1</from> <to>4</to>
   <obs>33.3289430000000024</obs> <adj>33.3308567184198097</adj> <stdev>17.7925283831885288</stdev>
   <qrr>0.165</qrr> <f>39.444</f> <std-residual>0.818</std-residual>
   <err-obs>30.218</err-obs> <err-adj>11.081</err-adj>
   </direction>
<slope-distance> <from>1</from> <to>2</to>
   <obs>3000.0050000000001091</obs> <adj>3000.0091937056299685</adj> <stdev>18.6113345100425747</stdev>
   <qrr>0.280</qrr> <f>47.896</f> <std-residual>0.138</std-residual>
   <err-obs>5.757</err-obs> <err-adj>1.563</err-adj>
   </slope-distance>
<slope-distance> <from>1</from> <to>3</to>
   <obs>2999.9870000000000800</obs> <adj>2999.9998188970130286</adj> <stdev>0.0004439220619601</stdev>
   <qrr>0.384</qrr> <f>99.999</f> <std-residual>0.359</std-residual>
   <err-obs>12.819</err-obs> <err-adj>0.000</err-adj>
   </slope-distance>
<slope-distance> <from>1</from> <to>4</to>
   <obs>3000.0369999999998072</obs> <adj>3000.0166637566562713</adj> <stdev>18.9149698626015130</stdev>
   <qrr>0.277</qrr> <f>47.046</f> <std-residual>0.671</std-residual>
   <err-obs>-28.261</err-obs> <err-adj>-7.925</err-adj>
   </slope-distance>
<distance> <from>1</from> <to>2</to>
   <obs>3000.0059999999998581</obs> <adj>3000.0091937056299685</adj> <stdev>18.6113345100425782</stdev>
   <qrr>0.056</qrr> <f>19.238</f> <std-residual>0.235</std-residual>
   <err-obs>9.184</err-obs> <err-adj>5.990</err-adj>
   </distance>
<zenith-angle> <from>1</from> <to>2</to>
   <obs>99.9988299999999839</obs><adj>99.9992546097409587</adj> <stdev>3.5208541142210867</stdev>
   <qrr>0.529</qrr> <f>91.628</f> <std-residual>0.101</std-residual>
   <err-obs>4.276</err-obs> <err-adj>0.030</err-adj>
   </zenith-angle>
<zenith-angle> <from>1</from> <to>3</to>
   <obs>99.9966079999999948</obs><adj>99.9976836819329122</adj> <stdev>3.0855695616386454</stdev>
   <qrr>0.530</qrr> <f>92.663</f> <std-residual>0.256</std-residual>
   <err-obs>10.815</err-obs> <err-adj>0.058</err-adj>
   </zenith-angle>
<zenith-angle> <from>1</from> <to>4</to>
   <obs>39.1810850000000030</obs><adj>39.1822204809317967</adj> <stdev>4.9959948548037438</stdev>
   <qrr>0.525</qrr> <f>88.121</f> <std-residual>0.272</std-residual>
   <err-obs>11.517</err-obs> <err-adj>0.163</err-adj>
   </zenith-angle>
<direction> <from>2</from> <to>1</to>
   <obs>199.9997589999999832</obs> <adj>200.0007462328178747</adj> <stdev>17.3176938600718948</stdev>
   <qrr>0.170</qrr> <f>41.060</f> <std-residual>0.416</std-residual>
   <err-obs>15.127</err-obs> <err-adj>5.255</err-adj>
   </direction>
<direction> <from>2</from> <to>3</to>
   <obs>133.3334570000000099</obs> <adj>133.3338850563841333</adj> <stdev>17.5356250979196915</stdev>
   <qrr>0.167</qrr> <f>40.318</f> <std-residual>0.182</std-residual>
   <err-obs>6.649</err-obs> <err-adj>2.368</err-adj>
   </direction>
<direction> <from>2</from> <to>4</to>
   <obs>166.6701689999999587</obs> <adj>166.6687537107979153</adj> <stdev>18.1869895630854401</stdev>
   <qrr>0.160</qrr> <f>38.102</f> <std-residual>0.613</std-residual>
   <err-obs>-22.943</err-obs> <err-adj>-8.791</err-adj>
   </direction>
<slope-distance> <from>2</from> <to>3</to>
   <obs>2999.9920000000001892</obs> <adj>2999.9745650021964138</adj> <stdev>31.3551614167576886</stdev>
   <qrr>0.088</qrr> <f>12.218</f> <std-residual>1.019</std-residual>
   <err-obs>-75.993</err-obs> <err-adj>-58.558</err-adj>
   </slope-distance>
<slope-distance> <from>2</from> <to>4</to>
   <obs>2999.9699999999997999</obs> <adj>2999.9730072761503834</adj> <stdev>23.3586801199719325</stdev>
   <qrr>0.220</qrr> <f>34.605</f> <std-residual>0.111</std-residual>
   <err-obs>5.254</err-obs> <err-adj>2.247</err-adj>
   </slope-distance>
<zenith-angle> <from>2</from> <to>1</to>
   <obs>100.0011669999999953</obs><adj>100.0007453902590271</adj> <stdev>3.5208541142210867</stdev>
   <qrr>0.529</qrr> <f>91.628</f> <std-residual>0.101</std-residual>
   <err-obs>-4.246</err-obs> <err-adj>-0.030</err-adj>
   </zenith-angle>
<zenith-angle> <from>2</from> <to>3</to>
   <obs>99.9978109999999987</obs><adj>99.9984290558761302</adj> <stdev>3.5756131686330357</stdev>
   <qrr>0.529</qrr> <f>91.498</f> <std-residual>0.147</std-residual>
   <err-obs>6.226</err-obs> <err-adj>0.045</err-adj>
   </zenith-angle>
<zenith-angle> <from>2</from> <to>4</to>
   <obs>39.1810279999999977</obs><adj>39.1822013735110417</adj> <stdev>5.7239886664057433</stdev>
   <qrr>0.523</qrr> <f>86.390</f> <std-residual>0.282</std-residual>
   <err-obs>11.955</err-obs> <err-adj>0.221</err-adj>
   </zenith-angle>
<direction> <from>3</from> <to>1</to>
   <obs>266.6665429999999901</obs> <adj>266.6665329634668069</adj> <stdev>17.3142044919644960</stdev>
   <qrr>0.170</qrr> <f>41.072</f> <std-residual>0.004</std-residual>
   <err-obs>-0.154</err-obs> <err-adj>-0.053</err-adj>
   </direction>
<direction> <from>3</from> <to>2</to>
   <obs>333.3334879999999316</obs> <adj>333.3337387846269735</adj> <stdev>17.5622358127167359</stdev>
   <qrr>0.167</qrr> <f>40.228</f> <std-residual>0.106</std-residual>
   <err-obs>3.902</err-obs> <err-adj>1.394</err-adj>
   </direction>
<direction> <from>3</from> <to>4</to>
   <obs>300.0004629999999679</obs> <adj>300.0002222519061092</adj> <stdev>17.8639696962387475</stdev>
   <qrr>0.164</qrr> <f>39.201</f> <std-residual>0.103</std-residual>
   <err-obs>-3.819</err-obs> <err-adj>-1.412</err-adj>
   </direction>
<slope-distance> <from>3</from> <to>4</to>
   <obs>2999.9899999999997817</obs> <adj>2999.9493504354013567</adj> <stdev>21.1758679342249501</stdev>
   <qrr>0.249</qrr> <f>40.716</f> <std-residual>1.413</std-residual>
   <err-obs>-62.679</err-obs> <err-adj>-22.029</err-adj>
   </slope-distance>
<zenith-angle> <from>3</from> <to>1</to>
   <obs>100.0033880000000011</obs><adj>100.0023163180671020</adj> <stdev>3.0855695616386454</stdev>
   <qrr>0.530</qrr> <f>92.663</f> <std-residual>0.256</std-residual>
   <err-obs>-10.775</err-obs> <err-adj>-0.058</err-adj>
   </zenith-angle>
<zenith-angle> <from>3</from> <to>2</to>
   <obs>100.0020619999999809</obs><adj>100.0015709441238698</adj> <stdev>3.5756131686330357</stdev>
   <qrr>0.529</qrr> <f>91.498</f> <std-residual>0.117</std-residual>
   <err-obs>-4.946</err-obs> <err-adj>-0.036</err-adj>
   </zenith-angle>
<zenith-angle> <from>3</from> <to>4</to>
   <obs>39.1852370000000008</obs><adj>39.1842123514437759</adj> <stdev>4.8046594841079342</stdev>
   <qrr>0.526</qrr> <f>88.576</f> <std-residual>0.245</std-residual>
   <err-obs>-10.382</err-obs> <err-adj>-0.135</err-adj>
   </zenith-angle>
<direction> <from>4</from> <to>1</to>
   <obs>233.3271259999999927</obs> <adj>233.3297414629466573</adj> <stdev>18.8788411911410421</stdev>
   <qrr>0.153</qrr> <f>35.747</f> <std-residual>1.162</std-residual>
   <err-obs>44.545</err-obs> <err-adj>18.390</err-adj>
   </direction>
<direction> <from>4</from> <to>2</to>
   <obs>366.6680979999999863</obs> <adj>366.6663068620939612</adj> <stdev>20.2780463795243016</stdev>
   <qrr>0.136</qrr> <f>30.985</f> <std-residual>0.842</std-residual>
   <err-obs>-34.202</err-obs> <err-adj>-16.291</err-adj>
   </direction>
<direction> <from>4</from> <to>3</to>
   <obs>99.9987459999999828</obs> <adj>99.9979216749593434</adj> <stdev>19.2234186865750907</stdev>
   <qrr>0.149</qrr> <f>34.574</f> <std-residual>0.371</std-residual>
   <err-obs>-14.413</err-obs> <err-adj>-6.169</err-adj>
   </direction>
<zenith-angle> <from>4</from> <to>1</to>
   <obs>160.8190219999999897</obs><adj>160.8177795190682104</adj> <stdev>4.9959948548037438</stdev>
   <qrr>0.525</qrr> <f>88.121</f> <std-residual>0.298</std-residual>
   <err-obs>-12.603</err-obs> <err-adj>-0.178</err-adj>
   </zenith-angle>
<zenith-angle> <from>4</from> <to>2</to>
   <obs>160.8186689999999999</obs><adj>160.8177986264889512</adj> <stdev>5.7239886664057433</stdev>
   <qrr>0.523</qrr> <f>86.390</f> <std-residual>0.209</std-residual>
   <err-obs>-8.868</err-obs> <err-adj>-0.164</err-adj>
   </zenith-angle>
<zenith-angle> <from>4</from> <to>3</to>
   <obs>160.8143579999999986</obs><adj>160.8157876485562383</adj> <stdev>4.8046594841079342</stdev>
   <qrr>0.526</qrr> <f>88.576</f> <std-residual>0.342</std-residual>
   <err-obs>14.486</err-obs> <err-adj>0.189</err-adj>
   </zenith-angle>
<height-diff> <from>1</from> <to>2</to>
   <obs>0.0610000000000000</obs> <adj>0.0351256884274271</adj> <stdev>16.5916341293975442</stdev>
   <qrr>0.069</qrr> <f>26.156</f> <std-residual>1.708</std-residual>
   <err-obs>-56.903</err-obs> <err-adj>-31.028</err-adj>
   </height-diff>
<height-diff> <from>2</from> <to>3</to>
   <obs>0.1000000000000000</obs> <adj>0.0740282223021159</adj> <stdev>16.8496384395022538</stdev>
   <qrr>0.067</qrr> <f>25.008</f> <std-residual>1.747</std-residual>
   <err-obs>-59.348</err-obs> <err-adj>-33.376</err-adj>
   </height-diff>
<height-diff> <from>3</from> <to>1</to>
   <obs>-0.1600000000000000</obs> <adj>-0.1091539107295430</adj> <stdev>14.5404031268838043</stdev>
   <qrr>0.088</qrr> <f>35.286</f> <std-residual>2.968</std-residual>
   <err-obs>87.484</err-obs> <err-adj>36.638</err-adj>
   </height-diff>
<dx> <from>1</from> <to>4</to>
   <obs>1500.0129999999999200</obs> <adj>1500.0096236251272330</adj> <stdev>22.1154643811045730</stdev>
   <qrr>0.103</qrr> <f>23.226</f> <std-residual>0.183</std-residual>
   </dx>
<dy> <from>1</from> <to>4</to>
   <obs>866.0309999999999491</obs> <adj>865.9945229154363915</adj> <stdev>22.6798986511072300</stdev>
   <qrr>0.085</qrr> <f>19.643</f> <std-residual>2.171</std-residual>
   </dy>
<dz> <from>1</from> <to>4</to>
   <obs>2449.4879999999998290</obs> <adj>2449.5151761589254420</adj> <stdev>19.8240865239001494</stdev>
   <qrr>0.112</qrr> <f>28.251</f> <std-residual>1.412</std-residual>
   </dz>
<dx> <from>1</from> <to>3</to>
   <obs>1499.9900000000000091</obs> <adj>1500.0000000000000000</adj> <stdev>0.0000000000000000</stdev>
   <qrr>0.240</qrr> <f>100.000</f> <std-residual>0.354</std-residual>
   </dx>
<dy> <from>1</from> <to>3</to>
   <obs>2598.0720000000001164</obs> <adj>2598.0760000000000218</adj> <stdev>0.0000000000000000</stdev>
   <qrr>0.250</qrr> <f>100.000</f> <std-residual>0.139</std-residual>
   </dy>
<dz> <from>1</from> <to>3</to>
   <obs>0.0060000000000000</obs> <adj>0.1091539107295430</adj> <stdev>15.3962659171587042</stdev>
   <qrr>0.189</qrr> <f>47.590</f> <std-residual>4.123</std-residual>
   </dz>

</observations>

</gama-local-adjustment>
