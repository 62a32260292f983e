<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Tetrahedron
</description>

<network-general-parameters
   gama-local-version="1.18b"
   gama-local-algorithm="gso"
   gama-local-compiler="g++ 5.4.0"
   axes-xy="ne"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>3</count-xyz> <count-xy>0</count-xy> <count-z>1</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>2</count-xyz> <count-xy>0</count-xy> <count-z>1</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>1</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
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
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>40</equations>
   <unknowns>14</unknowns>
   <degrees-of-freedom>27</degrees-of-freedom>
   <defect>1</defect>
   <sum-of-squares>9.6197833e+04</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>5.9689888e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>5.969</ratio>
   <lower>0.735</lower>
   <upper>1.265</upper>
   <failed/>

   <confidence-scale>2.0518305e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>1</id> <x>0.000000</x> <y>0.000000</y> </point>
</fixed>

<approximate>
   <point> <id>1</id> <Z>0.000000</Z> </point>
   <point> <id>2</id> <X>3000.000000</X> <Y>0.000000</Y> <Z>0.000000</Z> </point>
   <point> <id>3</id> <X>1500.000000</X> <Y>2598.076000</Y> <Z>0.000000</Z> </point>
   <point> <id>4</id> <x>1500.009634</x> <y>865.993728</y> <z>2449.467192</z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>1</id> <Z>-0.0481890340317265</Z> </point>
   <point> <id>2</id> <X>3000.0091583753542182</X> <Y>0.0314726894331622</Y> <Z>-0.0129034191987782</Z> </point>
   <point> <id>3</id> <X>1500.0011345710054229</X> <Y>2598.0731081360859207</Y> <Z>0.0610924532305046</Z> </point>
   <point> <id>4</id> <x>1500.0096342399419882</x> <y>865.9937283657513944</y> <z>2449.4671915913627345</z> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>1</id> <approx>0.001270</approx> <adj>0.001270</adj> </orientation>
   <orientation> <id>2</id> <approx>399.999933</approx> <adj>399.999933</adj> </orientation>
   <orientation> <id>3</id> <approx>0.000093</approx> <adj>0.000093</adj> </orientation>
   <orientation> <id>4</id> <approx>0.002386</approx> <adj>0.002386</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>14</dim> <band>1</band>
<flt>8.3590486e+01</flt> <flt>-3.1437559e+00</flt> <flt>3.7190261e+02</flt>
<flt>1.9005750e+02</flt> <flt>2.2441543e+03</flt> <flt>-3.3544899e+01</flt>
<flt>1.0843641e+02</flt> <flt>6.0868569e+00</flt> <flt>7.0001625e+02</flt>
<flt>-1.8828225e+02</flt> <flt>5.2733135e+02</flt> <flt>-5.1867356e+00</flt>
<flt>8.6059798e+01</flt> <flt>-3.0138031e-01</flt> <flt>5.3237978e+02</flt>
<flt>6.2194422e+01</flt> <flt>5.7642318e+02</flt> <flt>6.0792119e+00</flt>
<flt>3.8826524e+02</flt> <flt>1.1370958e+01</flt> <flt>3.4755476e+02</flt>
<flt>5.0063576e+01</flt> <flt>4.2745509e+02</flt> <flt>5.3141816e+01</flt>
<flt>3.7016826e+02</flt> <flt>4.8422700e+01</flt> <flt>3.6296934e+02</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>8</ind>
<ind>2</ind>
<ind>3</ind>
<ind>9</ind>
<ind>4</ind>
<ind>5</ind>
<ind>10</ind>
<ind>6</ind>
<ind>7</ind>
<ind>11</ind>
<ind>1</ind>
<ind>12</ind>
<ind>13</ind>
<ind>14</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>1</from> <to>2</to>
   <obs>0.0000620000000000</obs> <adj>399.9993979462764742</adj> <stdev>18.5105214061750019</stdev>
   <qrr>0.164</qrr> <f>39.194</f> <std-residual>0.275</std-residual>
   <err-obs>-10.536</err-obs> <err-adj>-3.896</err-adj>
   </direction>
<direction> <from>1</from> <to>3</to>
   <obs>66.6666139999999956</obs> <adj>66.6653429648422247</adj> <stdev>18.1418989851379777</stdev>
   <qrr>0.168</qrr> <f>40.405</f> <std-residual>0.520</std-residual>
   <err-obs>-19.711</err-obs> <err-adj>-7.000</err-adj>
   </direction>
<direction> <from>1</from> <to>4</to>
   <obs>33.3289430000000024</obs> <adj>33.3308780888813132</adj> <stdev>18.6028922461957009</stdev>
   <qrr>0.163</qrr> <f>38.890</f> <std-residual>0.803</std-residual>
   <err-obs>30.884</err-obs> <err-adj>11.533</err-adj>
   </direction>
<slope-distance> <from>1</from> <to>2</to>
   <obs>3000.0050000000001091</obs> <adj>3000.0091583753542182</adj> <stdev>19.2847766180365063</stdev>
   <qrr>0.280</qrr> <f>47.890</f> <std-residual>0.132</std-residual>
   <err-obs>5.708</err-obs> <err-adj>1.550</err-adj>
   </slope-distance>
<slope-distance> <from>1</from> <to>3</to>
   <obs>2999.9870000000000800</obs> <adj>2999.9978798206352621</adj> <stdev>20.1852757560075560</stdev>
   <qrr>0.270</qrr> <f>45.457</f> <std-residual>0.351</std-residual>
   <err-obs>15.487</err-obs> <err-adj>4.607</err-adj>
   </slope-distance>
<slope-distance> <from>1</from> <to>4</to>
   <obs>3000.0369999999998072</obs> <adj>3000.0166065419975894</adj> <stdev>19.6054938132529273</stdev>
   <qrr>0.277</qrr> <f>47.023</f> <std-residual>0.650</std-residual>
   <err-obs>-28.350</err-obs> <err-adj>-7.957</err-adj>
   </slope-distance>
<distance> <from>1</from> <to>2</to>
   <obs>3000.0059999999998581</obs> <adj>3000.0091583753542182</adj> <stdev>19.2847766180365099</stdev>
   <qrr>0.056</qrr> <f>19.229</f> <std-residual>0.224</std-residual>
   <err-obs>9.086</err-obs> <err-adj>5.928</err-adj>
   </distance>
<zenith-angle> <from>1</from> <to>2</to>
   <obs>99.9988299999999981</obs><adj>99.9992512159972335</adj> <stdev>3.6632167834993101</stdev>
   <qrr>0.529</qrr> <f>91.593</f> <std-residual>0.097</std-residual>
   <err-obs>4.242</err-obs> <err-adj>0.030</err-adj>
   </zenith-angle>
<zenith-angle> <from>1</from> <to>3</to>
   <obs>99.9966079999999948</obs><adj>99.9976809746736848</adj> <stdev>3.2243127022113773</stdev>
   <qrr>0.530</qrr> <f>92.600</f> <std-residual>0.247</std-residual>
   <err-obs>10.789</err-obs> <err-adj>0.059</err-adj>
   </zenith-angle>
<zenith-angle> <from>1</from> <to>4</to>
   <obs>39.1810850000000030</obs><adj>39.1822112452658828</adj> <stdev>5.2415867968726166</stdev>
   <qrr>0.525</qrr> <f>87.971</f> <std-residual>0.260</std-residual>
   <err-obs>11.428</err-obs> <err-adj>0.165</err-adj>
   </zenith-angle>
<direction> <from>2</from> <to>1</to>
   <obs>199.9997589999999832</obs> <adj>200.0007350229902841</adj> <stdev>18.0334354823913472</stdev>
   <qrr>0.169</qrr> <f>40.761</f> <std-residual>0.398</std-residual>
   <err-obs>15.037</err-obs> <err-adj>5.277</err-adj>
   </direction>
<direction> <from>2</from> <to>3</to>
   <obs>133.3334570000000099</obs> <adj>133.3339148054316183</adj> <stdev>18.3940483188555781</stdev>
   <qrr>0.165</qrr> <f>39.576</f> <std-residual>0.189</std-residual>
   <err-obs>7.211</err-obs> <err-adj>2.633</err-adj>
   </direction>
<direction> <from>2</from> <to>4</to>
   <obs>166.6701689999999587</obs> <adj>166.6687351715780494</adj> <stdev>18.9004246990659652</stdev>
   <qrr>0.160</qrr> <f>37.913</f> <std-residual>0.601</std-residual>
   <err-obs>-23.332</err-obs> <err-adj>-8.994</err-adj>
   </direction>
<slope-distance> <from>2</from> <to>3</to>
   <obs>2999.9920000000001892</obs> <adj>2999.9740682894971542</adj> <stdev>32.7242960603068695</stdev>
   <qrr>0.084</qrr> <f>11.574</f> <std-residual>1.038</std-residual>
   <err-obs>-82.221</err-obs> <err-adj>-64.289</err-adj>
   </slope-distance>
<slope-distance> <from>2</from> <to>4</to>
   <obs>2999.9699999999997999</obs> <adj>2999.9736557694773182</adj> <stdev>24.7539586891667582</stdev>
   <qrr>0.212</qrr> <f>33.111</f> <std-residual>0.133</std-residual>
   <err-obs>6.616</err-obs> <err-adj>2.960</err-adj>
   </slope-distance>
<zenith-angle> <from>2</from> <to>1</to>
   <obs>100.0011669999999810</obs><adj>100.0007487840027522</adj> <stdev>3.6632167834993101</stdev>
   <qrr>0.529</qrr> <f>91.593</f> <std-residual>0.096</std-residual>
   <err-obs>-4.212</err-obs> <err-adj>-0.030</err-adj>
   </zenith-angle>
<zenith-angle> <from>2</from> <to>3</to>
   <obs>99.9978110000000129</obs><adj>99.9984297587221249</adj> <stdev>3.7084700739149596</stdev>
   <qrr>0.529</qrr> <f>91.489</f> <std-residual>0.143</std-residual>
   <err-obs>6.233</err-obs> <err-adj>0.045</err-adj>
   </zenith-angle>
<zenith-angle> <from>2</from> <to>4</to>
   <obs>39.1810279999999977</obs><adj>39.1822191991887436</adj> <stdev>6.1560725789233937</stdev>
   <qrr>0.522</qrr> <f>85.872</f> <std-residual>0.276</std-residual>
   <err-obs>12.155</err-obs> <err-adj>0.243</err-adj>
   </zenith-angle>
<direction> <from>3</from> <to>1</to>
   <obs>266.6665429999999901</obs> <adj>266.6665199078158821</adj> <stdev>18.0541495903731928</stdev>
   <qrr>0.169</qrr> <f>40.693</f> <std-residual>0.009</std-residual>
   <err-obs>-0.356</err-obs> <err-adj>-0.125</err-adj>
   </direction>
<direction> <from>3</from> <to>2</to>
   <obs>333.3334879999999885</obs> <adj>333.3337546716914517</adj> <stdev>18.2399517048185835</stdev>
   <qrr>0.167</qrr> <f>40.083</f> <std-residual>0.109</std-residual>
   <err-obs>4.160</err-obs> <err-adj>1.494</err-adj>
   </direction>
<direction> <from>3</from> <to>4</to>
   <obs>300.0004629999999679</obs> <adj>300.0002194204926127</adj> <stdev>18.6067903830424477</stdev>
   <qrr>0.163</qrr> <f>38.878</f> <std-residual>0.101</std-residual>
   <err-obs>-3.889</err-obs> <err-adj>-1.453</err-adj>
   </direction>
<slope-distance> <from>3</from> <to>4</to>
   <obs>2999.9899999999997817</obs> <adj>2999.9482021042422275</adj> <stdev>23.7698457496582805</stdev>
   <qrr>0.226</qrr> <f>35.771</f> <std-residual>1.474</std-residual>
   <err-obs>-71.150</err-obs> <err-adj>-29.353</err-adj>
   </slope-distance>
<zenith-angle> <from>3</from> <to>1</to>
   <obs>100.0033880000000011</obs><adj>100.0023190253263152</adj> <stdev>3.2243127022113773</stdev>
   <qrr>0.530</qrr> <f>92.600</f> <std-residual>0.246</std-residual>
   <err-obs>-10.749</err-obs> <err-adj>-0.059</err-adj>
   </zenith-angle>
<zenith-angle> <from>3</from> <to>2</to>
   <obs>100.0020619999999809</obs><adj>100.0015702412778609</adj> <stdev>3.7084700739149596</stdev>
   <qrr>0.529</qrr> <f>91.489</f> <std-residual>0.113</std-residual>
   <err-obs>-4.953</err-obs> <err-adj>-0.036</err-adj>
   </zenith-angle>
<zenith-angle> <from>3</from> <to>4</to>
   <obs>39.1852370000000008</obs><adj>39.1841750579345032</adj> <stdev>5.8292127634457769</stdev>
   <qrr>0.523</qrr> <f>86.622</f> <std-residual>0.246</std-residual>
   <err-obs>-10.813</err-obs> <err-adj>-0.194</err-adj>
   </zenith-angle>
<direction> <from>4</from> <to>1</to>
   <obs>233.3271259999999927</obs> <adj>233.3297618684597694</adj> <stdev>19.9464892084598624</stdev>
   <qrr>0.148</qrr> <f>34.477</f> <std-residual>1.146</std-residual>
   <err-obs>46.189</err-obs> <err-adj>19.830</err-adj>
   </direction>
<direction> <from>4</from> <to>2</to>
   <obs>366.6680979999999863</obs> <adj>366.6662818744428023</adj> <stdev>21.1029672803064940</stdev>
   <qrr>0.135</qrr> <f>30.678</f> <std-residual>0.828</std-residual>
   <err-obs>-34.963</err-obs> <err-adj>-16.802</err-adj>
   </direction>
<direction> <from>4</from> <to>3</to>
   <obs>99.9987459999999970</obs> <adj>99.9979262570974328</adj> <stdev>20.2519053137312000</stdev>
   <qrr>0.145</qrr> <f>33.473</f> <std-residual>0.361</std-residual>
   <err-obs>-14.706</err-obs> <err-adj>-6.509</err-adj>
   </direction>
<zenith-angle> <from>4</from> <to>1</to>
   <obs>160.8190219999999897</obs><adj>160.8177887547341243</adj> <stdev>5.2415867968726166</stdev>
   <qrr>0.525</qrr> <f>87.971</f> <std-residual>0.285</std-residual>
   <err-obs>-12.514</err-obs> <err-adj>-0.181</err-adj>
   </zenith-angle>
<zenith-angle> <from>4</from> <to>2</to>
   <obs>160.8186689999999999</obs><adj>160.8177808008112777</adj> <stdev>6.1560725789233937</stdev>
   <qrr>0.522</qrr> <f>85.872</f> <std-residual>0.206</std-residual>
   <err-obs>-9.063</err-obs> <err-adj>-0.181</err-adj>
   </zenith-angle>
<zenith-angle> <from>4</from> <to>3</to>
   <obs>160.8143579999999986</obs><adj>160.8158249420654897</adj> <stdev>5.8292127634457769</stdev>
   <qrr>0.523</qrr> <f>86.622</f> <std-residual>0.340</std-residual>
   <err-obs>14.937</err-obs> <err-adj>0.267</err-adj>
   </zenith-angle>
<height-diff> <from>1</from> <to>2</to>
   <obs>0.0610000000000000</obs> <adj>0.0352856148329483</adj> <stdev>17.2625024033223973</stdev>
   <qrr>0.068</qrr> <f>25.845</f> <std-residual>1.646</std-residual>
   <err-obs>-57.129</err-obs> <err-adj>-31.415</err-adj>
   </height-diff>
<height-diff> <from>2</from> <to>3</to>
   <obs>0.1000000000000000</obs> <adj>0.0739958724292828</adj> <stdev>17.4757524441647760</stdev>
   <qrr>0.066</qrr> <f>24.929</f> <std-residual>1.691</std-residual>
   <err-obs>-59.583</err-obs> <err-adj>-33.578</err-adj>
   </height-diff>
<height-diff> <from>3</from> <to>1</to>
   <obs>-0.1600000000000000</obs> <adj>-0.1092814872622311</adj> <stdev>15.1942147201790014</stdev>
   <qrr>0.087</qrr> <f>34.730</f> <std-residual>2.876</std-residual>
   <err-obs>88.362</err-obs> <err-adj>37.644</err-adj>
   </height-diff>
<dx> <from>1</from> <to>4</to>
   <obs>1500.0129999999999200</obs> <adj>1500.0096342399419882</adj> <stdev>23.0733564364894193</stdev>
   <qrr>0.101</qrr> <f>22.689</f> <std-residual>0.178</std-residual>
   </dx>
<dy> <from>1</from> <to>4</to>
   <obs>866.0309999999999491</obs> <adj>865.9937283657513944</adj> <stdev>24.4488591380577027</stdev>
   <qrr>0.072</qrr> <f>16.391</f> <std-residual>2.323</std-residual>
   </dy>
<dz> <from>1</from> <to>4</to>
   <obs>2449.4879999999998290</obs> <adj>2449.5153806253943003</adj> <stdev>20.6210622392856848</stdev>
   <qrr>0.111</qrr> <f>27.965</f> <std-residual>1.379</std-residual>
   </dz>
<dx> <from>1</from> <to>3</to>
   <obs>1499.9900000000000091</obs> <adj>1500.0011345710054229</adj> <stdev>26.4578201349556039</stdev>
   <qrr>0.044</qrr> <f>9.521</f> <std-residual>0.894</std-residual>
   </dx>
<dy> <from>1</from> <to>3</to>
   <obs>2598.0720000000001164</obs> <adj>2598.0731081360859207</adj> <stdev>22.5251924125055893</stdev>
   <qrr>0.108</qrr> <f>24.526</f> <std-residual>0.057</std-residual>
   </dy>
<dz> <from>1</from> <to>3</to>
   <obs>0.0060000000000000</obs> <adj>0.1092814872622311</adj> <stdev>17.5313426439962150</stdev>
   <qrr>0.174</qrr> <f>42.399</f> <std-residual>4.151</std-residual>
   </dz>

</observations>

</gama-local-adjustment>
