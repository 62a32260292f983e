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
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>4</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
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
   <point> <id>40</id> <X>1439.767000</X> <Y>640.258000</Y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>10</id> <X>1000.0100898926056061</X> <Y>999.9964867298100444</Y> </point>
   <point> <id>20</id> <X>1432.4832621361940710</X> <Y>1588.7864594886527811</Y> </point>
   <point> <id>30</id> <X>1497.3910705403975498</X> <Y>999.9900461259863960</Y> </point>
   <point> <id>40</id> <X>1439.7665774308027267</X> <Y>640.2610076555508840</Y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>10</id> <approx>59.669400</approx> <adj>59.669347</adj> </orientation>
   <orientation> <id>20</id> <approx>259.668840</approx> <adj>259.668959</adj> </orientation>
   <orientation> <id>30</id> <approx>106.990800</approx> <adj>106.989305</adj> </orientation>
   <orientation> <id>40</id> <approx>156.351140</approx> <adj>156.351591</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>12</dim> <band>11</band>
<flt>3.5278924e+01</flt> <flt>1.1734222e+01</flt> <flt>-4.2777739e+00</flt>
<flt>-2.7363061e+01</flt> <flt>-1.2667665e+01</flt> <flt>1.5343273e+01</flt>
<flt>-1.8333485e+01</flt> <flt>2.8556603e-01</flt> <flt>-5.0751514e+00</flt>
<flt>-8.1274251e+00</flt> <flt>1.0850078e+01</flt> <flt>1.7206744e+01</flt>
<flt>3.4048042e+01</flt> <flt>1.4463629e+01</flt> <flt>-2.4398982e+01</flt>
<flt>-1.0967188e+01</flt> <flt>1.3889337e+01</flt> <flt>-1.5230663e+01</flt>
<flt>-2.3538398e+01</flt> <flt>-2.8282937e+01</flt> <flt>7.7917607e+00</flt>
<flt>7.8593793e+00</flt> <flt>2.2741431e+00</flt> <flt>1.0482512e+01</flt>
<flt>-4.1128809e+00</flt> <flt>-5.8373771e+00</flt> <flt>4.6252094e-01</flt>
<flt>-3.6736136e-01</flt> <flt>-1.0813269e+01</flt> <flt>-1.3944352e+01</flt>
<flt>8.6677642e+00</flt> <flt>-2.0892497e+00</flt> <flt>-7.9233309e+00</flt>
<flt>3.6346459e+01</flt> <flt>1.4808904e+01</flt> <flt>-3.5528482e+01</flt>
<flt>1.6667038e+01</flt> <flt>2.3581005e+01</flt> <flt>1.4598867e+01</flt>
<flt>1.6583365e+00</flt> <flt>-2.0823213e+01</flt> <flt>-7.7275930e+00</flt>
<flt>1.6526353e+01</flt> <flt>-9.8273524e+00</flt> <flt>1.9786884e+00</flt>
<flt>5.9856361e+00</flt> <flt>7.9550732e+00</flt> <flt>-4.6630087e+00</flt>
<flt>-1.5348663e+00</flt> <flt>6.5832375e+00</flt> <flt>5.9447028e+01</flt>
<flt>-5.9784417e+00</flt> <flt>-3.7807883e+01</flt> <flt>-2.4483338e+00</flt>
<flt>-3.1514514e+00</flt> <flt>3.3577105e+01</flt> <flt>-1.7183301e+00</flt>
<flt>1.6722158e+01</flt> <flt>4.5420669e+00</flt> <flt>1.1064430e+01</flt>
<flt>4.1226696e+00</flt> <flt>-7.2259624e+00</flt> <flt>-1.5866650e+01</flt>
<flt>3.7765275e+01</flt> <flt>1.6132404e+01</flt> <flt>-6.2986458e+00</flt>
<flt>-2.0613272e+01</flt> <flt>7.1717800e+00</flt> <flt>7.8896602e+01</flt>
<flt>-8.7619359e+00</flt> <flt>-9.4602063e-01</flt> <flt>-6.9103874e-02</flt>
<flt>6.1992153e+01</flt> <flt>-4.8734486e+00</flt> <flt>-1.0730128e+01</flt>
<flt>7.4730534e+01</flt> <flt>5.4592872e+00</flt> <flt>7.6685919e+01</flt>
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
