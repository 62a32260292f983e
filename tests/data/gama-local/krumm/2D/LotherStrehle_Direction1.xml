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
   <point> <id>10</id> <x>1000.000000</x> <y>1000.000000</y> </point>
   <point> <id>20</id> <x>1432.482000</x> <y>1588.776000</y> </point>
</fixed>

<approximate>
   <point> <id>30</id> <x>1497.376872</x> <y>999.983083</y> </point>
   <point> <id>40</id> <x>1439.745278</x> <y>640.258231</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>30</id> <x>1497.3768711144011831</x> <y>999.9830843389654547</y> </point>
   <point> <id>40</id> <x>1439.7452774006214895</x> <y>640.2582314142639461</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>10</id> <approx>59.668006</approx> <adj>59.668006</adj> </orientation>
   <orientation> <id>20</id> <approx>259.667618</approx> <adj>259.667618</adj> </orientation>
   <orientation> <id>30</id> <approx>106.987964</approx> <adj>106.987964</adj> </orientation>
   <orientation> <id>40</id> <approx>156.350250</approx> <adj>156.350250</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>8</dim> <band>7</band>
<flt>1.4659226e+02</flt> <flt>-5.9212682e+01</flt> <flt>1.8025029e+02</flt>
<flt>6.9086303e+01</flt> <flt>-4.7921873e+01</flt> <flt>-9.4728712e+01</flt>
<flt>-1.1096891e+02</flt> <flt>-9.4042811e+01</flt> <flt>1.2254664e+02</flt>
<flt>-9.5833463e+01</flt> <flt>1.2134767e+01</flt> <flt>7.8458197e+01</flt>
<flt>4.7354020e+01</flt> <flt>1.0941616e+02</flt> <flt>7.8868835e+01</flt>
<flt>2.7689246e+02</flt> <flt>6.0560856e+01</flt> <flt>-8.8867125e+01</flt>
<flt>-1.2978558e+02</flt> <flt>-1.7883027e+02</flt> <flt>-1.7981206e+02</flt>
<flt>1.8059350e+02</flt> <flt>4.3062322e+01</flt> <flt>-3.7363055e+01</flt>
<flt>-2.9567184e+01</flt> <flt>1.4028007e+01</flt> <flt>1.2049551e+02</flt>
<flt>4.0097763e+01</flt> <flt>8.0429676e+01</flt> <flt>8.0231692e+01</flt>
<flt>1.1811477e+02</flt> <flt>8.3764142e+01</flt> <flt>7.6832475e+01</flt>
<flt>1.9588421e+02</flt> <flt>1.2553836e+02</flt> <flt>1.9569030e+02</flt>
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
   <obs>0.0000000000000000</obs> <adj>0.0001474109773137</adj> <stdev>10.9770446768568153</stdev>
   <qrr>0.250</qrr> <f>13.398</f> <std-residual>0.233</std-residual>
   <err-obs>5.896</err-obs> <err-adj>4.422</err-adj>
   </direction>
<direction> <from>10</from> <to>30</to>
   <obs>59.6693999999999960</obs> <adj>59.6701709724350735</adj> <stdev>10.9735244991444585</stdev>
   <qrr>0.250</qrr> <f>13.426</f> <std-residual>1.215</std-residual>
   <err-obs>30.778</err-obs> <err-adj>23.068</err-adj>
   </direction>
<direction> <from>10</from> <to>40</to>
   <obs>103.3195000000000050</obs> <adj>103.3185816165876219</adj> <stdev>10.9723050749812483</stdev>
   <qrr>0.251</qrr> <f>13.436</f> <std-residual>1.447</std-residual>
   <err-obs>-36.639</err-obs> <err-adj>-27.455</err-adj>
   </direction>
<direction> <from>20</from> <to>10</to>
   <obs>0.0000000000000000</obs> <adj>399.9997593553866864</adj> <stdev>10.8680618577387627</stdev>
   <qrr>0.265</qrr> <f>14.258</f> <std-residual>0.369</std-residual>
   <err-obs>-9.087</err-obs> <err-adj>-6.680</err-adj>
   </direction>
<direction> <from>20</from> <to>30</to>
   <obs>352.6791999999999803</obs> <adj>352.6792050917368897</adj> <stdev>9.4050498479381250</stdev>
   <qrr>0.449</qrr> <f>25.800</f> <std-residual>0.006</std-residual>
   <err-obs>0.113</err-obs> <err-adj>0.062</err-adj>
   </direction>
<direction> <from>20</from> <to>40</to>
   <obs>359.1798999999999751</obs> <adj>359.1801355528763793</adj> <stdev>8.2823248217067693</stdev>
   <qrr>0.573</qrr> <f>34.658</f> <std-residual>0.245</std-residual>
   <err-obs>4.111</err-obs> <err-adj>1.755</err-adj>
   </direction>
<direction> <from>30</from> <to>20</to>
   <obs>0.0000000000000000</obs> <adj>399.9995513193723582</adj> <stdev>10.8126246615371961</stdev>
   <qrr>0.272</qrr> <f>14.695</f> <std-residual>0.678</std-residual>
   <err-obs>-16.477</err-obs> <err-adj>-11.990</err-adj>
   </direction>
<direction> <from>30</from> <to>40</to>
   <obs>217.1001999999999725</obs> <adj>217.1013195361476562</adj> <stdev>10.9767388776607806</stdev>
   <qrr>0.250</qrr> <f>13.401</f> <std-residual>1.766</std-residual>
   <err-obs>44.772</err-obs> <err-adj>33.576</err-adj>
   </direction>
<direction> <from>30</from> <to>10</to>
   <obs>306.9907999999999788</obs> <adj>306.9901291444799654</adj> <stdev>10.7959192306497975</stdev>
   <qrr>0.275</qrr> <f>14.827</f> <std-residual>1.010</std-residual>
   <err-obs>-24.434</err-obs> <err-adj>-17.725</err-adj>
   </direction>
<direction> <from>40</from> <to>10</to>
   <obs>0.0000000000000000</obs> <adj>0.0008260868684277</adj> <stdev>10.8119306307482947</stdev>
   <qrr>0.272</qrr> <f>14.701</f> <std-residual>1.249</std-residual>
   <err-obs>30.326</err-obs> <err-adj>22.065</err-adj>
   </direction>
<direction> <from>40</from> <to>20</to>
   <obs>55.8622000000000014</obs> <adj>55.8627680787478766</adj> <stdev>8.8597564841526530</stdev>
   <qrr>0.511</qrr> <f>30.102</f> <std-residual>0.627</std-residual>
   <err-obs>11.108</err-obs> <err-adj>5.427</err-adj>
   </direction>
<direction> <from>40</from> <to>30</to>
   <obs>66.4650000000000034</obs> <adj>66.4636058343836993</adj> <stdev>9.9743500431846641</stdev>
   <qrr>0.381</qrr> <f>21.309</f> <std-residual>1.782</std-residual>
   <err-obs>-36.614</err-obs> <err-adj>-22.673</err-adj>
   </direction>

</observations>

</gama-local-adjustment>
