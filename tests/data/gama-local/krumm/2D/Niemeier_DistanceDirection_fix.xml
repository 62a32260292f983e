<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Fix Distance-Direction network

Niemeier W (2008): Ausgleichungsrechnung, 2. Auflage. Walter de Gruyter, pp. 156-162/278-281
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
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>2</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>4</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>7</distances>
   <directions>7</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>14</equations>
   <unknowns>6</unknowns>
   <degrees-of-freedom>8</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>7.4714807e+00</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>9.6640317e-01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.966</ratio>
   <lower>0.522</lower>
   <upper>1.480</upper>
   <passed/>

   <confidence-scale>2.3060041e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>104</id> <x>40686.792000</x> <y>26816.143000</y> </point>
   <point> <id>106</id> <x>41932.838000</x> <y>28872.552000</y> </point>
   <point> <id>113</id> <x>42242.231000</x> <y>27492.007000</y> </point>
   <point> <id>280</id> <x>40350.846000</x> <y>28835.979000</y> </point>
</fixed>

<approximate>
   <point> <id>Z108</id> <x>40759.376930</x> <y>27816.116640</y> </point>
   <point> <id>Z110</id> <x>41373.019266</x> <y>27904.004210</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>Z108</id> <x>40759.3769302267610328</x> <y>27816.1166401319205761</y> </point>
   <point> <id>Z110</id> <x>41373.0192659680687939</x> <y>27904.0042092665753444</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>Z108</id> <approx>94.900011</approx> <adj>94.900011</adj> </orientation>
   <orientation> <id>Z110</id> <approx>102.050042</approx> <adj>102.050042</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>6</dim> <band>5</band>
<flt>9.7783649e+00</flt> <flt>-1.2012591e+00</flt> <flt>3.4787461e+00</flt>
<flt>1.0503721e-01</flt> <flt>6.6222009e-01</flt> <flt>2.6855360e-01</flt>
<flt>9.0613758e+00</flt> <flt>-2.6331026e-01</flt> <flt>2.6875398e+00</flt>
<flt>-5.2200345e-01</flt> <flt>-2.0152712e+00</flt> <flt>9.7079943e+00</flt>
<flt>1.2721179e+00</flt> <flt>2.2748137e-01</flt> <flt>9.2840471e-01</flt>
<flt>8.3484931e+00</flt> <flt>-1.2638201e-01</flt> <flt>2.5638067e-01</flt>
<flt>7.8494233e+00</flt> <flt>1.1618053e-01</flt> <flt>6.4473913e+00</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>2</ind>
<ind>3</ind>
<ind>5</ind>
<ind>6</ind>
<ind>1</ind>
<ind>4</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>Z108</from> <to>280</to>
   <obs>370.6444000000000187</obs> <adj>370.6446952742923031</adj> <stdev>3.5093160887688333</stdev>
   <qrr>11.814</qrr> <f>27.374</f> <std-residual>0.889</std-residual>
   <err-obs>6.249</err-obs> <err-adj>3.296</err-adj>
   </direction>
<direction> <from>Z108</from> <to>104</to>
   <obs>199.5131000000000370</obs> <adj>199.5129422636106824</adj> <stdev>3.3060019083995131</stdev>
   <qrr>13.297</qrr> <f>31.581</f> <std-residual>0.448</std-residual>
   <err-obs>-2.966</err-obs> <err-adj>-1.388</err-adj>
   </direction>
<direction> <from>Z108</from> <to>113</to>
   <obs>108.5994000000000028</obs> <adj>108.5992624620970872</adj> <stdev>2.9984916173654548</stdev>
   <qrr>15.373</qrr> <f>37.945</f> <std-residual>0.363</std-residual>
   <err-obs>-2.237</err-obs> <err-adj>-0.861</err-adj>
   </direction>
<direction> <from>Z110</from> <to>106</to>
   <obs>35.4146000000000001</obs> <adj>35.4142954270505399</adj> <stdev>3.3013403254541922</stdev>
   <qrr>13.330</qrr> <f>31.678</f> <std-residual>0.863</std-residual>
   <err-obs>-5.712</err-obs> <err-adj>-2.666</err-adj>
   </direction>
<direction> <from>Z110</from> <to>Z108</to>
   <obs>292.9943000000000097</obs> <adj>292.9937831979911493</adj> <stdev>3.7957130944519117</stdev>
   <qrr>9.573</qrr> <f>21.447</f> <std-residual>1.728</std-residual>
   <err-obs>-13.496</err-obs> <err-adj>-8.328</err-adj>
   </direction>
<direction> <from>Z110</from> <to>104</to>
   <obs>237.8762999999999863</obs> <adj>237.8765919040980350</adj> <stdev>2.8459460314718283</stdev>
   <qrr>16.328</qrr> <f>41.102</f> <std-residual>0.748</std-residual>
   <err-obs>4.469</err-obs> <err-adj>1.550</err-adj>
   </direction>
<direction> <from>Z110</from> <to>113</to>
   <obs>130.2278000000000020</obs> <adj>130.2283294708603023</adj> <stdev>3.0923142977530276</stdev>
   <qrr>14.761</qrr> <f>36.004</f> <std-residual>1.426</std-residual>
   <err-obs>8.967</err-obs> <err-adj>3.673</err-adj>
   </direction>
<distance> <from>Z108</from> <to>280</to>
   <obs>1098.6430000000000291</obs> <adj>1098.6431422566777201</adj> <stdev>2.8863818436772855</stdev>
   <qrr>16.079</qrr> <f>40.265</f> <std-residual>0.037</std-residual>
   <err-obs>0.221</err-obs> <err-adj>0.079</err-adj>
   </distance>
<distance> <from>Z108</from> <to>104</to>
   <obs>1002.5979999999999563</obs> <adj>1002.6045347267832994</adj> <stdev>3.0395083296173819</stdev>
   <qrr>15.108</qrr> <f>37.096</f> <std-residual>1.740</std-residual>
   <err-obs>10.813</err-obs> <err-adj>4.279</err-adj>
   </distance>
<distance> <from>Z108</from> <to>113</to>
   <obs>1517.8620000000000800</obs> <adj>1517.8614070690077824</adj> <stdev>3.0404760572951854</stdev>
   <qrr>15.102</qrr> <f>37.076</f> <std-residual>0.158</std-residual>
   <err-obs>-0.982</err-obs> <err-adj>-0.389</err-adj>
   </distance>
<distance> <from>Z110</from> <to>106</to>
   <obs>1118.6890000000000782</obs> <adj>1118.6964905226604969</adj> <stdev>2.7543849914579250</stdev>
   <qrr>16.877</qrr> <f>42.997</f> <std-residual>1.887</std-residual>
   <err-obs>11.096</err-obs> <err-adj>3.605</err-adj>
   </distance>
<distance> <from>Z110</from> <to>Z108</to>
   <obs>619.9049999999999727</obs> <adj>619.9041385750292648</adj> <stdev>3.5291105572210917</stdev>
   <qrr>11.664</qrr> <f>26.964</f> <std-residual>0.261</std-residual>
   <err-obs>-1.846</err-obs> <err-adj>-0.985</err-adj>
   </distance>
<distance> <from>Z110</from> <to>104</to>
   <obs>1286.2149999999999181</obs> <adj>1286.2153284675712257</adj> <stdev>2.7545225838719274</stdev>
   <qrr>16.876</qrr> <f>42.994</f> <std-residual>0.083</std-residual>
   <err-obs>0.487</err-obs> <err-adj>0.158</err-adj>
   </distance>
<distance> <from>Z110</from> <to>113</to>
   <obs>961.9109999999999445</obs> <adj>961.9099433014720262</adj> <stdev>3.2316099346830556</stdev>
   <qrr>13.818</qrr> <f>33.121</f> <std-residual>0.294</std-residual>
   <err-obs>-1.912</err-obs> <err-adj>-0.855</err-adj>
   </distance>

</observations>

</gama-local-adjustment>
