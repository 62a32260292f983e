<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Fix direction network with approximate orientations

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
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>2</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>2</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>12</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>12</equations>
   <unknowns>8</unknowns>
   <degrees-of-freedom>4</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>6.4265309e+02</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>1.2675302e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>1.268</ratio>
   <lower>0.348</lower>
   <upper>1.669</upper>
   <passed/>

   <confidence-scale>2.7764450e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>30</id> <x>1497.402000</x> <y>1000.000000</y> </point>
   <point> <id>40</id> <x>1439.767000</x> <y>640.258000</y> </point>
</fixed>

<approximate>
   <point> <id>10</id> <x>1000.001277</x> <y>1000.017805</y> </point>
   <point> <id>20</id> <x>1432.505067</x> <y>1588.821265</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>10</id> <x>1000.0012779963602725</x> <y>1000.0178050443475968</y> </point>
   <point> <id>20</id> <x>1432.5050688433682353</x> <y>1588.8212662278021980</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>10</id> <approx>59.667892</approx> <adj>59.667892</adj> </orientation>
   <orientation> <id>20</id> <approx>259.667504</approx> <adj>259.667504</adj> </orientation>
   <orientation> <id>30</id> <approx>106.987850</approx> <adj>106.987850</adj> </orientation>
   <orientation> <id>40</id> <approx>156.350137</approx> <adj>156.350137</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>8</dim> <band>7</band>
<flt>3.0861275e+02</flt> <flt>4.2214985e+01</flt> <flt>7.0451067e+01</flt>
<flt>4.6451352e+02</flt> <flt>5.9637650e+01</flt> <flt>3.8683755e+01</flt>
<flt>-1.1149544e+01</flt> <flt>7.5744219e+01</flt> <flt>1.1996031e+02</flt>
<flt>-6.6030638e+01</flt> <flt>9.2120523e+01</flt> <flt>-1.0599987e+02</flt>
<flt>-7.2182268e+01</flt> <flt>-7.8304646e+01</flt> <flt>-3.9623666e+01</flt>
<flt>1.7508072e+02</flt> <flt>6.9112238e+01</flt> <flt>1.1165241e+02</flt>
<flt>1.4640712e+02</flt> <flt>8.7800017e+01</flt> <flt>7.4796309e+01</flt>
<flt>1.0962635e+03</flt> <flt>1.2403212e+02</flt> <flt>7.5274608e+01</flt>
<flt>-5.7707469e+01</flt> <flt>9.6804801e+01</flt> <flt>1.9525551e+02</flt>
<flt>1.1138378e+02</flt> <flt>8.0111973e+01</flt> <flt>6.9510373e+01</flt>
<flt>1.8592680e+02</flt> <flt>7.9972452e+01</flt> <flt>6.2637170e+01</flt>
<flt>1.2048880e+02</flt> <flt>3.9739335e+01</flt> <flt>9.9487659e+01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>2</ind>
<ind>3</ind>
<ind>4</ind>
<ind>5</ind>
<ind>1</ind>
<ind>6</ind>
<ind>7</ind>
<ind>8</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>10</from> <to>20</to>
   <obs>0.0000000000000000</obs> <adj>0.0001474109769935</adj> <stdev>10.9770446768024836</stdev>
   <qrr>0.250</qrr> <f>13.398</f> <std-residual>0.233</std-residual>
   <err-obs>5.896</err-obs> <err-adj>4.422</err-adj>
   </direction>
<direction> <from>10</from> <to>30</to>
   <obs>59.6693999999999960</obs> <adj>59.6701709724358409</adj> <stdev>10.9735244994487964</stdev>
   <qrr>0.250</qrr> <f>13.426</f> <std-residual>1.215</std-residual>
   <err-obs>30.778</err-obs> <err-adj>23.068</err-adj>
   </direction>
<direction> <from>10</from> <to>40</to>
   <obs>103.3195000000000050</obs> <adj>103.3185816165871671</adj> <stdev>10.9723050751790812</stdev>
   <qrr>0.251</qrr> <f>13.436</f> <std-residual>1.447</std-residual>
   <err-obs>-36.639</err-obs> <err-adj>-27.455</err-adj>
   </direction>
<direction> <from>20</from> <to>10</to>
   <obs>0.0000000000000000</obs> <adj>399.9997593553861748</adj> <stdev>10.8680618564883513</stdev>
   <qrr>0.265</qrr> <f>14.258</f> <std-residual>0.369</std-residual>
   <err-obs>-9.087</err-obs> <err-adj>-6.680</err-adj>
   </direction>
<direction> <from>20</from> <to>30</to>
   <obs>352.6791999999999803</obs> <adj>352.6792050917374013</adj> <stdev>9.4050498532005413</stdev>
   <qrr>0.449</qrr> <f>25.800</f> <std-residual>0.006</std-residual>
   <err-obs>0.113</err-obs> <err-adj>0.062</err-adj>
   </direction>
<direction> <from>20</from> <to>40</to>
   <obs>359.1798999999999751</obs> <adj>359.1801355528763793</adj> <stdev>8.2823248218687304</stdev>
   <qrr>0.573</qrr> <f>34.658</f> <std-residual>0.245</std-residual>
   <err-obs>4.111</err-obs> <err-adj>1.755</err-adj>
   </direction>
<direction> <from>30</from> <to>20</to>
   <obs>0.0000000000000000</obs> <adj>399.9995513193725856</adj> <stdev>10.8126246622196014</stdev>
   <qrr>0.272</qrr> <f>14.695</f> <std-residual>0.678</std-residual>
   <err-obs>-16.477</err-obs> <err-adj>-11.990</err-adj>
   </direction>
<direction> <from>30</from> <to>40</to>
   <obs>217.1001999999999725</obs> <adj>217.1013195361471162</adj> <stdev>10.9767388775490993</stdev>
   <qrr>0.250</qrr> <f>13.401</f> <std-residual>1.766</std-residual>
   <err-obs>44.772</err-obs> <err-adj>33.576</err-adj>
   </direction>
<direction> <from>30</from> <to>10</to>
   <obs>306.9907999999999788</obs> <adj>306.9901291444802496</adj> <stdev>10.7959192296553219</stdev>
   <qrr>0.275</qrr> <f>14.827</f> <std-residual>1.010</std-residual>
   <err-obs>-24.434</err-obs> <err-adj>-17.725</err-adj>
   </direction>
<direction> <from>40</from> <to>10</to>
   <obs>0.0000000000000000</obs> <adj>0.0008260868680824</adj> <stdev>10.8119306297137783</stdev>
   <qrr>0.272</qrr> <f>14.701</f> <std-residual>1.249</std-residual>
   <err-obs>30.326</err-obs> <err-adj>22.065</err-adj>
   </direction>
<direction> <from>40</from> <to>20</to>
   <obs>55.8622000000000014</obs> <adj>55.8627680787481822</adj> <stdev>8.8597564804322371</stdev>
   <qrr>0.511</qrr> <f>30.102</f> <std-residual>0.627</std-residual>
   <err-obs>11.108</err-obs> <err-adj>5.427</err-adj>
   </direction>
<direction> <from>40</from> <to>30</to>
   <obs>66.4650000000000034</obs> <adj>66.4636058343837419</adj> <stdev>9.9743500434589549</stdev>
   <qrr>0.381</qrr> <f>21.309</f> <std-residual>1.782</std-residual>
   <err-obs>-36.614</err-obs> <err-adj>-22.673</err-adj>
   </direction>

</observations>

</gama-local-adjustment>
