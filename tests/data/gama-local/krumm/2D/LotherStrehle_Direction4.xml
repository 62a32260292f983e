<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Free direction network with approximate orientations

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
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>3</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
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
   <unknowns>12</unknowns>
   <degrees-of-freedom>4</degrees-of-freedom>
   <defect>4</defect>
   <sum-of-squares>6.4264526e+02</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>1.2675224e+01</aposteriori>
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
</fixed>

<approximate>
   <point> <id>10</id> <X>1000.000000</X> <Y>1000.000000</Y> </point>
   <point> <id>20</id> <X>1432.482000</X> <Y>1588.776000</Y> </point>
   <point> <id>30</id> <X>1497.402000</X> <Y>1000.000000</Y> </point>
   <point> <id>40</id> <x>1439.767000</x> <y>640.258000</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>10</id> <X>1000.0114486625155905</X> <Y>999.9982598966588512</Y> </point>
   <point> <id>20</id> <X>1432.4823987530137401</X> <Y>1588.7857158761198662</Y> </point>
   <point> <id>30</id> <X>1497.3901525844707976</X> <Y>999.9920242272213500</Y> </point>
   <point> <id>40</id> <x>1439.7660715009626529</x> <y>640.2646086342826948</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>10</id> <approx>59.669400</approx> <adj>59.669373</adj> </orientation>
   <orientation> <id>20</id> <approx>259.668840</approx> <adj>259.668985</adj> </orientation>
   <orientation> <id>30</id> <approx>106.990800</approx> <adj>106.989331</adj> </orientation>
   <orientation> <id>40</id> <approx>156.351140</approx> <adj>156.351617</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>12</dim> <band>11</band>
<flt>2.8436316e+01</flt> <flt>1.0220227e+00</flt> <flt>-1.7640027e+00</flt>
<flt>-2.3828691e+01</flt> <flt>-2.6672313e+01</flt> <flt>2.2806668e+01</flt>
<flt>-2.6560174e+01</flt> <flt>-3.7726589e+01</flt> <flt>-2.4551936e-01</flt>
<flt>4.8805243e+00</flt> <flt>2.5507807e+01</flt> <flt>1.2840402e+01</flt>
<flt>1.0895889e+01</flt> <flt>9.0002957e+00</flt> <flt>-1.8558082e+00</flt>
<flt>-1.0022318e+01</flt> <flt>-9.0400811e+00</flt> <flt>-9.0545143e+00</flt>
<flt>-3.6788865e+00</flt> <flt>-1.0660812e+01</flt> <flt>1.0202588e+01</flt>
<flt>-3.0641836e+00</flt> <flt>1.1548410e+00</flt> <flt>7.6745237e+00</flt>
<flt>6.4402830e-01</flt> <flt>-5.9105210e+00</flt> <flt>-9.6443240e+00</flt>
<flt>-5.1130547e+00</flt> <flt>4.0142689e-01</flt> <flt>-8.8755489e+00</flt>
<flt>8.0665211e+00</flt> <flt>-4.9050767e+00</flt> <flt>-2.1782576e-01</flt>
<flt>2.0059629e+01</flt> <flt>2.3184663e+01</flt> <flt>-1.8203821e+01</flt>
<flt>2.3001996e+01</flt> <flt>3.1827419e+01</flt> <flt>1.1860579e+00</flt>
<flt>-5.0125364e+00</flt> <flt>-2.1008324e+01</flt> <flt>-1.0823641e+01</flt>
<flt>3.2582834e+01</flt> <flt>-1.3162344e+01</flt> <flt>3.1673229e+01</flt>
<flt>3.7325163e+01</flt> <flt>9.1210683e+00</flt> <flt>-1.2947045e+01</flt>
<flt>-2.0602730e+01</flt> <flt>-1.2622576e+01</flt> <flt>2.7243902e+01</flt>
<flt>-1.3947482e+01</flt> <flt>-2.8148532e+01</flt> <flt>9.4747538e+00</flt>
<flt>-5.1900521e+00</flt> <flt>2.4072507e+01</flt> <flt>9.6688002e+00</flt>
<flt>8.0734576e+01</flt> <flt>2.1929098e+01</flt> <flt>-7.9706057e+00</flt>
<flt>-2.3223534e+01</flt> <flt>-4.8159554e+01</flt> <flt>-6.7145488e+01</flt>
<flt>1.8233074e+02</flt> <flt>4.4258384e+01</flt> <flt>-5.0287100e+00</flt>
<flt>-3.6481823e+01</flt> <flt>2.4569466e+01</flt> <flt>7.9864613e+01</flt>
<flt>-6.1945623e+00</flt> <flt>9.1322499e+00</flt> <flt>2.4199904e+01</flt>
<flt>6.6158889e+01</flt> <flt>6.8041843e+00</flt> <flt>1.5138243e+01</flt>
<flt>9.3919064e+01</flt> <flt>3.8838554e+01</flt> <flt>1.2425592e+02</flt>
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
   <obs>0.0000000000000000</obs> <adj>0.0001474048959861</adj> <stdev>10.9769774424155475</stdev>
   <qrr>0.250</qrr> <f>13.398</f> <std-residual>0.233</std-residual>
   <err-obs>5.896</err-obs> <err-adj>4.422</err-adj>
   </direction>
<direction> <from>10</from> <to>30</to>
   <obs>59.6693999999999960</obs> <adj>59.6701709889616581</adj> <stdev>10.9734644209919434</stdev>
   <qrr>0.250</qrr> <f>13.426</f> <std-residual>1.215</std-residual>
   <err-obs>30.779</err-obs> <err-adj>23.069</err-adj>
   </direction>
<direction> <from>10</from> <to>40</to>
   <obs>103.3195000000000050</obs> <adj>103.3185816061423594</adj> <stdev>10.9722428930383931</stdev>
   <qrr>0.251</qrr> <f>13.436</f> <std-residual>1.447</std-residual>
   <err-obs>-36.639</err-obs> <err-adj>-27.455</err-adj>
   </direction>
<direction> <from>20</from> <to>10</to>
   <obs>0.0000000000000000</obs> <adj>399.9997593516424672</adj> <stdev>10.8679711791030247</stdev>
   <qrr>0.265</qrr> <f>14.258</f> <std-residual>0.369</std-residual>
   <err-obs>-9.087</err-obs> <err-adj>-6.680</err-adj>
   </direction>
<direction> <from>20</from> <to>30</to>
   <obs>352.6791999999999803</obs> <adj>352.6792051257431240</adj> <stdev>9.4051006340571526</stdev>
   <qrr>0.449</qrr> <f>25.799</f> <std-residual>0.006</std-residual>
   <err-obs>0.114</err-obs> <err-adj>0.063</err-adj>
   </direction>
<direction> <from>20</from> <to>40</to>
   <obs>359.1798999999999751</obs> <adj>359.1801355226144210</adj> <stdev>8.2822802792861179</stdev>
   <qrr>0.573</qrr> <f>34.658</f> <std-residual>0.245</std-residual>
   <err-obs>4.110</err-obs> <err-adj>1.755</err-adj>
   </direction>
<direction> <from>30</from> <to>20</to>
   <obs>0.0000000000000000</obs> <adj>399.9995513324842591</adj> <stdev>10.8125745503793684</stdev>
   <qrr>0.272</qrr> <f>14.695</f> <std-residual>0.678</std-residual>
   <err-obs>-16.476</err-obs> <err-adj>-11.990</err-adj>
   </direction>
<direction> <from>30</from> <to>40</to>
   <obs>217.1001999999999725</obs> <adj>217.1013195250664864</adj> <stdev>10.9766704170042821</stdev>
   <qrr>0.250</qrr> <f>13.401</f> <std-residual>1.766</std-residual>
   <err-obs>44.771</err-obs> <err-adj>33.576</err-adj>
   </direction>
<direction> <from>30</from> <to>10</to>
   <obs>306.9907999999999788</obs> <adj>306.9901291424491774</adj> <stdev>10.7958340873104763</stdev>
   <qrr>0.275</qrr> <f>14.827</f> <std-residual>1.010</std-residual>
   <err-obs>-24.434</err-obs> <err-adj>-17.725</err-adj>
   </direction>
<direction> <from>40</from> <to>10</to>
   <obs>0.0000000000000000</obs> <adj>0.0008260882792989</adj> <stdev>10.8118455405571563</stdev>
   <qrr>0.272</qrr> <f>14.701</f> <std-residual>1.249</std-residual>
   <err-obs>30.325</err-obs> <err-adj>22.065</err-adj>
   </direction>
<direction> <from>40</from> <to>20</to>
   <obs>55.8622000000000014</obs> <adj>55.8627680580049173</adj> <stdev>8.8596262649360398</stdev>
   <qrr>0.511</qrr> <f>30.103</f> <std-residual>0.627</std-residual>
   <err-obs>11.107</err-obs> <err-adj>5.426</err-adj>
   </direction>
<direction> <from>40</from> <to>30</to>
   <obs>66.4650000000000034</obs> <adj>66.4636058537157908</adj> <stdev>9.9742919218342649</stdev>
   <qrr>0.381</qrr> <f>21.309</f> <std-residual>1.782</std-residual>
   <err-obs>-36.614</err-obs> <err-adj>-22.673</err-adj>
   </direction>

</observations>

</gama-local-adjustment>
