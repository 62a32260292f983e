<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Dynamic direction network with approximate orientations

G. Lother und J. Strehle (2007): Grundlagen der Ausgleichungsrechnung
nach der Methode der kleinsten Quadrate. Hochschule München, Fakultät
für Geoinformation, Bachelorstudiengang Geoinformatik und
Satellitenpositionierung, pp. 11-17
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
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>4</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>12</directions>
   <angles>0</angles>
   <xyz-coords>8</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>20</equations>
   <unknowns>12</unknowns>
   <degrees-of-freedom>8</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>9.2271513e+02</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>1.0739618e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>1.074</ratio>
   <lower>0.522</lower>
   <upper>1.480</upper>
   <passed/>

   <confidence-scale>2.3060041e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
</fixed>

<approximate>
   <point> <id>10</id> <x>1000.000000</x> <y>1000.000000</y> </point>
   <point> <id>20</id> <x>1432.482000</x> <y>1588.776000</y> </point>
   <point> <id>30</id> <x>1497.402000</x> <y>1000.000000</y> </point>
   <point> <id>40</id> <x>1439.767000</x> <y>640.258000</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>10</id> <x>1000.0065464733116869</x> <y>999.9991118294751686</y> </point>
   <point> <id>20</id> <x>1432.4828054396348307</x> <y>1588.7819414710518231</y> </point>
   <point> <id>30</id> <x>1497.3934324121346435</x> <y>999.9946142054167240</y> </point>
   <point> <id>40</id> <x>1439.7682156749190199</x> <y>640.2583324940562761</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>10</id> <approx>59.669400</approx> <adj>59.669204</adj> </orientation>
   <orientation> <id>20</id> <approx>259.668840</approx> <adj>259.668947</adj> </orientation>
   <orientation> <id>30</id> <approx>106.990800</approx> <adj>106.989549</adj> </orientation>
   <orientation> <id>40</id> <approx>156.351140</approx> <adj>156.351633</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>12</dim> <band>11</band>
<flt>6.8503840e+01</flt> <flt>3.7258423e+00</flt> <flt>1.4395610e+01</flt>
<flt>2.1229744e+01</flt> <flt>1.3944639e+01</flt> <flt>-5.0474717e-01</flt>
<flt>1.8495303e+01</flt> <flt>-2.4450839e+01</flt> <flt>-7.7813498e+00</flt>
<flt>-1.1345512e+01</flt> <flt>-2.9084414e+00</flt> <flt>2.2742425e+00</flt>
<flt>6.7325623e+01</flt> <flt>-2.5314446e+01</flt> <flt>8.3542806e+00</flt>
<flt>9.5424692e-01</flt> <flt>2.2097211e+01</flt> <flt>2.0634356e+01</flt>
<flt>1.7562277e+01</flt> <flt>-5.4619899e+01</flt> <flt>-3.6017205e+01</flt>
<flt>-3.9010868e+01</flt> <flt>-3.9548850e+01</flt> <flt>8.8643828e+01</flt>
<flt>-1.1880510e+00</flt> <flt>2.2616560e+01</flt> <flt>1.5013053e+01</flt>
<flt>-1.0316607e+01</flt> <flt>1.1489444e+01</flt> <flt>5.5219492e+01</flt>
<flt>6.7838944e+01</flt> <flt>6.0618024e+01</flt> <flt>5.7909408e+01</flt>
<flt>9.6907569e+01</flt> <flt>-1.0287343e+01</flt> <flt>1.2667781e+01</flt>
<flt>-9.7543503e+00</flt> <flt>-2.5902390e+00</flt> <flt>1.5983191e+01</flt>
<flt>1.1657657e+01</flt> <flt>2.8722555e+00</flt> <flt>7.0080947e+00</flt>
<flt>4.3184496e+01</flt> <flt>-2.8947257e+00</flt> <flt>3.5593696e+01</flt>
<flt>1.2227821e+01</flt> <flt>-3.4056412e+00</flt> <flt>-9.8012020e+00</flt>
<flt>-5.7036467e+00</flt> <flt>-1.7528017e+00</flt> <flt>5.9690762e+01</flt>
<flt>-1.1613580e+01</flt> <flt>2.0883638e+01</flt> <flt>2.0326094e+01</flt>
<flt>1.6205188e+01</flt> <flt>3.2851783e+01</flt> <flt>1.6837202e+01</flt>
<flt>7.1566999e+01</flt> <flt>7.3357376e-01</flt> <flt>-4.4032501e+01</flt>
<flt>-4.6692231e+01</flt> <flt>-5.2005936e+01</flt> <flt>-5.8430849e+01</flt>
<flt>7.9483715e+01</flt> <flt>1.8310614e+01</flt> <flt>8.1543601e+00</flt>
<flt>3.2868293e+00</flt> <flt>1.5703553e+01</flt> <flt>1.2696705e+02</flt>
<flt>7.0144082e+01</flt> <flt>7.6571745e+01</flt> <flt>7.5415399e+01</flt>
<flt>1.1862367e+02</flt> <flt>7.2063823e+01</flt> <flt>6.8703194e+01</flt>
<flt>1.2325254e+02</flt> <flt>7.8388378e+01</flt> <flt>1.2751820e+02</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>2</ind>
<ind>3</ind>
<ind>4</ind>
<ind>5</ind>
<ind>6</ind>
<ind>7</ind>
<ind>8</ind>
<ind>9</ind>
<ind>1</ind>
<ind>10</ind>
<ind>11</ind>
<ind>12</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>10</from> <to>20</to>
   <obs>0.0000000000000000</obs> <adj>0.0005898035506069</adj> <stdev>8.5440217954384394</stdev>
   <qrr>0.367</qrr> <f>20.444</f> <std-residual>0.906</std-residual>
   <err-obs>16.067</err-obs> <err-adj>10.169</err-adj>
   </direction>
<direction> <from>10</from> <to>30</to>
   <obs>59.6693999999999960</obs> <adj>59.6697794184990329</adj> <stdev>8.4139154554443447</stdev>
   <qrr>0.386</qrr> <f>21.655</f> <std-residual>0.568</std-residual>
   <err-obs>9.824</err-obs> <err-adj>6.030</err-adj>
   </direction>
<direction> <from>10</from> <to>40</to>
   <obs>103.3195000000000050</obs> <adj>103.3185307779503574</adj> <stdev>8.6448036585596917</stdev>
   <qrr>0.352</qrr> <f>19.505</f> <std-residual>1.521</std-residual>
   <err-obs>-27.530</err-obs> <err-adj>-17.838</err-adj>
   </direction>
<direction> <from>20</from> <to>10</to>
   <obs>0.0000000000000000</obs> <adj>0.0003327689441717</adj> <stdev>8.0982364610936592</stdev>
   <qrr>0.431</qrr> <f>24.595</f> <std-residual>0.472</std-residual>
   <err-obs>7.714</err-obs> <err-adj>4.386</err-adj>
   </direction>
<direction> <from>20</from> <to>30</to>
   <obs>352.6791999999999803</obs> <adj>352.6787851286528621</adj> <stdev>7.3845548078280956</stdev>
   <qrr>0.527</qrr> <f>31.240</f> <std-residual>0.532</std-residual>
   <err-obs>-7.869</err-obs> <err-adj>-3.721</err-adj>
   </direction>
<direction> <from>20</from> <to>40</to>
   <obs>359.1798999999999751</obs> <adj>359.1799821024029029</adj> <stdev>6.8120589052152116</stdev>
   <qrr>0.598</qrr> <f>36.571</f> <std-residual>0.099</std-residual>
   <err-obs>1.374</err-obs> <err-adj>0.553</err-adj>
   </direction>
<direction> <from>30</from> <to>20</to>
   <obs>0.0000000000000000</obs> <adj>399.9993872652246978</adj> <stdev>8.7949782267277676</stdev>
   <qrr>0.329</qrr> <f>18.107</f> <std-residual>0.994</std-residual>
   <err-obs>-18.604</err-obs> <err-adj>-12.477</err-adj>
   </direction>
<direction> <from>30</from> <to>40</to>
   <obs>217.1001999999999725</obs> <adj>217.1014882143109332</adj> <stdev>9.0339377231813653</stdev>
   <qrr>0.292</qrr> <f>15.882</f> <std-residual>2.218</std-residual>
   <err-obs>44.054</err-obs> <err-adj>31.172</err-adj>
   </direction>
<direction> <from>30</from> <to>10</to>
   <obs>306.9907999999999788</obs> <adj>306.9901245204643487</adj> <stdev>8.6586450554602159</stdev>
   <qrr>0.350</qrr> <f>19.377</f> <std-residual>1.063</std-residual>
   <err-obs>-19.300</err-obs> <err-adj>-12.545</err-adj>
   </direction>
<direction> <from>40</from> <to>10</to>
   <obs>0.0000000000000000</obs> <adj>0.0009597688485899</adj> <stdev>8.4409338806442573</stdev>
   <qrr>0.382</qrr> <f>21.404</f> <std-residual>1.445</std-residual>
   <err-obs>25.108</err-obs> <err-adj>15.510</err-adj>
   </direction>
<direction> <from>40</from> <to>20</to>
   <obs>55.8622000000000014</obs> <adj>55.8626681279076394</adj> <stdev>7.2625511174014949</stdev>
   <qrr>0.543</qrr> <f>32.376</f> <std-residual>0.592</std-residual>
   <err-obs>8.626</err-obs> <err-adj>3.945</err-adj>
   </direction>
<direction> <from>40</from> <to>30</to>
   <obs>66.4650000000000034</obs> <adj>66.4635721032437772</adj> <stdev>8.1112206600599102</stdev>
   <qrr>0.430</qrr> <f>24.474</f> <std-residual>2.029</std-residual>
   <err-obs>-33.239</err-obs> <err-adj>-18.960</err-adj>
   </direction>
<coordinate-x> <id>10</id>
   <obs>1000.0000000000000000</obs><adj>1000.0065464733116869</adj> <stdev>8.2767046317038453</stdev>
   <qrr>0.406</qrr> <f>22.933</f> <std-residual>0.957</std-residual>
   <err-obs>16.122</err-obs> <err-adj>9.575</err-adj>
   </coordinate-x>
<coordinate-y> <id>10</id>
   <obs>1000.0000000000000000</obs> <adj>999.9991118294751686</adj> <stdev>8.2052192363904268</stdev>
   <qrr>0.416</qrr> <f>23.599</f> <std-residual>0.128</std-residual>
   <err-obs>2.134</err-obs> <err-adj>1.245</err-adj>
   </coordinate-y>
<coordinate-x> <id>20</id>
   <obs>1432.4819999999999709</obs><adj>1432.4828054396348307</adj> <stdev>9.4150851383572860</stdev>
   <qrr>0.231</qrr> <f>12.333</f> <std-residual>0.156</std-residual>
   <err-obs>3.480</err-obs> <err-adj>2.674</err-adj>
   </coordinate-x>
<coordinate-y> <id>20</id>
   <obs>1588.7760000000000673</obs> <adj>1588.7819414710518231</adj> <stdev>9.8441642142023724</stdev>
   <qrr>0.160</qrr> <f>8.338</f> <std-residual>1.384</std-residual>
   <err-obs>-37.179</err-obs> <err-adj>-31.238</err-adj>
   </coordinate-y>
<coordinate-x> <id>30</id>
   <obs>1497.4020000000000437</obs><adj>1497.3934324121346435</adj> <stdev>6.5714911378588940</stdev>
   <qrr>0.626</qrr> <f>38.811</f> <std-residual>1.009</std-residual>
   <err-obs>-13.695</err-obs> <err-adj>-5.128</err-adj>
   </coordinate-x>
<coordinate-y> <id>30</id>
   <obs>1000.0000000000000000</obs> <adj>999.9946142054167240</adj> <stdev>7.7259796737102953</stdev>
   <qrr>0.482</qrr> <f>28.061</f> <std-residual>0.722</std-residual>
   <err-obs>11.163</err-obs> <err-adj>5.777</err-adj>
   </coordinate-y>
<coordinate-x> <id>40</id>
   <obs>1439.7670000000000528</obs><adj>1439.7682156749190199</adj> <stdev>8.4597280980255878</stdev>
   <qrr>0.380</qrr> <f>21.229</f> <std-residual>0.184</std-residual>
   <err-obs>3.203</err-obs> <err-adj>1.988</err-adj>
   </coordinate-x>
<coordinate-y> <id>40</id>
   <obs>640.2580000000000382</obs> <adj>640.2583324940562761</adj> <stdev>8.9153640083317960</stdev>
   <qrr>0.311</qrr> <f>16.986</f> <std-residual>0.056</std-residual>
   <err-obs>-1.070</err-obs> <err-adj>-0.737</err-adj>
   </coordinate-y>

</observations>

</gama-local-adjustment>
