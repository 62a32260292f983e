<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Fix horizontal network

Ghilani (2010): Adjustment Computations. Spatial Data Analysis. 5th
Edition. Ex. 16.2, pp. 307/528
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
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>3</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>1</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>6</distances>
   <directions>0</directions>
   <angles>11</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>1</azimuths>
</observations-summary>

<project-equations>
   <equations>18</equations>
   <unknowns>6</unknowns>
   <degrees-of-freedom>12</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>1.4920546e+00</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>3.5261578e-01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.353</ratio>
   <lower>0.606</lower>
   <upper>1.395</upper>
   <failed/>

   <confidence-scale>2.1788128e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>Q</id> <x>1000.000000</x> <y>1000.000000</y> </point>
</fixed>

<approximate>
   <point> <id>R</id> <x>1003.060000</x> <y>2640.010000</y> </point>
   <point> <id>S</id> <x>2323.070000</x> <y>2638.470000</y> </point>
   <point> <id>T</id> <x>2661.750000</x> <y>1096.070000</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>R</id> <x>1003.0571511050980007</x> <y>2640.0050759878408826</y> </point>
   <point> <id>S</id> <x>2323.0626484624090153</x> <y>2638.4742039682464565</y> </point>
   <point> <id>T</id> <x>2661.7386089225628893</x> <y>1096.0867085219113051</y> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>6</dim> <band>5</band>
<flt>1.3205965e-04</flt> <flt>-6.6564681e-02</flt> <flt>9.7709084e-04</flt>
<flt>-4.9410368e-02</flt> <flt>2.4162045e-03</flt> <flt>-3.1637936e-02</flt>
<flt>3.5675414e+01</flt> <flt>-5.1946393e-01</flt> <flt>2.6484934e+01</flt>
<flt>-1.2947204e+00</flt> <flt>1.6960652e+01</flt> <flt>3.0141441e+01</flt>
<flt>7.2825766e+00</flt> <flt>9.1581627e+00</flt> <flt>1.2369053e+01</flt>
<flt>4.3519328e+01</flt> <flt>-1.1225495e+01</flt> <flt>3.1689917e+01</flt>
<flt>3.4818758e+01</flt> <flt>-1.1714975e+01</flt> <flt>5.2881995e+01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
<ind>3</ind>
<ind>4</ind>
<ind>5</ind>
<ind>6</ind>
</original-index>

</coordinates>

<observations>

<distance> <from>Q</from> <to>R</to>
   <obs>1640.0160000000000764</obs> <adj>1640.0079254170384502</adj> <stdev>5.9729003230202551</stdev>
   <qrr>389.076</qrr> <f>34.851</f> <std-residual>1.161</std-residual>
   <err-obs>-14.029</err-obs> <err-adj>-5.955</err-adj>
   </distance>
<distance> <from>R</from> <to>S</to>
   <obs>1320.0009999999999764</obs> <adj>1320.0063850373746845</adj> <stdev>5.4916098386213665</stdev>
   <qrr>333.453</qrr> <f>35.109</f> <std-residual>0.836</std-residual>
   <err-obs>9.302</err-obs> <err-adj>3.917</err-adj>
   </distance>
<distance> <from>S</from> <to>T</to>
   <obs>1579.1230000000000473</obs> <adj>1579.1328608768894810</adj> <stdev>5.5957112702009093</stdev>
   <qrr>373.170</qrr> <f>36.523</f> <std-residual>1.448</std-residual>
   <err-obs>16.515</err-obs> <err-adj>6.655</err-adj>
   </distance>
<distance> <from>T</from> <to>Q</to>
   <obs>1664.5239999999998872</obs> <adj>1664.5143014218467670</adj> <stdev>6.0190499730466227</stdev>
   <qrr>384.625</qrr> <f>34.347</f> <std-residual>1.402</std-residual>
   <err-obs>-17.046</err-obs> <err-adj>-7.347</err-adj>
   </distance>
<distance> <from>Q</from> <to>S</to>
   <obs>2105.9619999999999891</obs> <adj>2105.9659277290888895</adj> <stdev>5.5785214785520356</stdev>
   <qrr>590.715</qrr> <f>45.447</f> <std-residual>0.458</std-residual>
   <err-obs>5.592</err-obs> <err-adj>1.664</err-adj>
   </distance>
<distance> <from>R</from> <to>T</to>
   <obs>2266.0349999999998545</obs> <adj>2266.0335619327979657</adj> <stdev>5.7954635832406254</stdev>
   <qrr>629.870</qrr> <f>45.215</f> <std-residual>0.162</std-residual>
   <err-obs>-2.055</err-obs> <err-adj>-0.617</err-adj>
   </distance>
<angle> <from>Q</from> <left>R</left> <right>S</right>
   <obs>43.1267592592592592</obs><adj>43.1266195220621285</adj> <stdev>1.9716581161232964</stdev>
   <qrr>121.151</qrr> <f>54.709</f> <std-residual>0.360</std-residual>
   <err-obs>-1.758</err-obs> <err-adj>-0.361</err-adj>
   </angle>
<angle> <from>Q</from> <left>S</left> <right>T</right>
   <obs>53.0779012345678964</obs><adj>53.0776756537484928</adj> <stdev>2.1443428065741146</stdev>
   <qrr>115.434</qrr> <f>50.742</f> <std-residual>0.595</std-residual>
   <err-obs>-2.978</err-obs> <err-adj>-0.723</err-adj>
   </angle>
<angle> <from>Q</from> <left>T</left> <right>R</right>
   <obs>303.7952160493826455</obs><adj>303.7957048241893290</adj> <stdev>2.7439391687234349</stdev>
   <qrr>123.869</qrr> <f>42.699</f> <std-residual>1.245</std-residual>
   <err-obs>7.277</err-obs> <err-adj>2.389</err-adj>
   </angle>
<angle> <from>R</from> <left>Q</left> <right>S</right>
   <obs>299.9547530864197142</obs><adj>299.9551588969149520</adj> <stdev>2.4689304589125678</stdev>
   <qrr>161.404</qrr> <f>51.733</f> <std-residual>0.906</std-residual>
   <err-obs>5.291</err-obs> <err-adj>1.233</err-adj>
   </angle>
<angle> <from>S</from> <left>R</left> <right>T</right>
   <obs>286.1656790123456631</obs><adj>286.1657120824249319</adj> <stdev>2.7241748655173592</stdev>
   <qrr>150.744</qrr> <f>46.743</f> <std-residual>0.076</std-residual>
   <err-obs>0.462</err-obs> <err-adj>0.131</err-adj>
   </angle>
<angle> <from>T</from> <left>S</left> <right>Q</right>
   <obs>310.0837037037037476</obs><adj>310.0834241964707303</adj> <stdev>2.6822540717283636</stdev>
   <qrr>135.039</qrr> <f>45.232</f> <std-residual>0.682</std-residual>
   <err-obs>-3.993</err-obs> <err-adj>-1.198</err-adj>
   </angle>
<angle> <from>R</from> <left>S</left> <right>T</right>
   <obs>47.6453703703703724</obs><adj>47.6458582623342508</adj> <stdev>1.9810152131837058</stdev>
   <qrr>144.573</qrr> <f>57.669</f> <std-residual>1.151</std-residual>
   <err-obs>5.944</err-obs> <err-adj>1.065</err-adj>
   </angle>
<angle> <from>R</from> <left>S</left> <right>Q</right>
   <obs>100.0452777777777840</obs><adj>100.0448411030850480</adj> <stdev>2.4689304589125682</stdev>
   <qrr>143.877</qrr> <f>49.587</f> <std-residual>1.032</std-residual>
   <err-obs>-5.855</err-obs> <err-adj>-1.488</err-adj>
   </angle>
<angle> <from>S</from> <left>Q</left> <right>R</right>
   <obs>56.8287037037037024</obs><adj>56.8285393748528094</adj> <stdev>2.2588071831399921</stdev>
   <qrr>135.100</qrr> <f>51.733</f> <std-residual>0.401</std-residual>
   <err-obs>-2.142</err-obs> <err-adj>-0.499</err-adj>
   </angle>
<angle> <from>S</from> <left>T</left> <right>Q</right>
   <obs>57.0049999999999955</obs><adj>57.0057485427222375</adj> <stdev>2.2963159015091850</stdev>
   <qrr>110.007</qrr> <f>47.251</f> <std-residual>2.024</std-residual>
   <err-obs>10.371</err-obs> <err-adj>2.886</err-adj>
   </angle>
<angle> <from>T</from> <left>R</left> <right>S</right>
   <obs>38.5202777777777783</obs><adj>38.5198538200906810</adj> <stdev>1.8750679536519799</stdev>
   <qrr>124.139</qrr> <f>56.927</f> <std-residual>1.079</std-residual>
   <err-obs>-5.205</err-obs> <err-adj>-0.966</err-adj>
   </angle>
<azimuth> <from>Q</from> <to>R</to>
   <obs>0.1186728395061728</obs> <adj>0.1186728395061728</adj> <stdev>0.0010883203033409</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </azimuth>

</observations>

</gama-local-adjustment>
