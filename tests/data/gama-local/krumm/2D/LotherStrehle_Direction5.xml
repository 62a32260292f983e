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
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>1</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>3</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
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
   <unknowns>6</unknowns>
   <degrees-of-freedom>6</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>1.5754544e+03</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>1.6204189e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>1.620</ratio>
   <lower>0.454</lower>
   <upper>1.552</upper>
   <failed/>

   <confidence-scale>2.4469118e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>20</id> <x>1432.482000</x> <y>1588.776000</y> </point>
   <point> <id>30</id> <x>1497.402000</x> <y>1000.000000</y> </point>
   <point> <id>40</id> <x>1439.767000</x> <y>640.258000</y> </point>
</fixed>

<approximate>
   <point> <id>10</id> <x>1000.000000</x> <y>1000.000000</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>10</id> <x>1000.0142080350351534</x> <y>1000.0030927043758311</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>10</id> <approx>59.669400</approx> <adj>59.668957</adj> </orientation>
   <orientation> <id>20</id> <approx>259.668840</approx> <adj>259.669344</adj> </orientation>
   <orientation> <id>30</id> <approx>106.990800</approx> <adj>106.989477</adj> </orientation>
   <orientation> <id>40</id> <approx>156.351140</approx> <adj>156.350780</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>6</dim> <band>5</band>
<flt>1.6646470e+02</flt> <flt>3.3503416e+01</flt> <flt>-2.9344452e+01</flt>
<flt>-4.4731773e+01</flt> <flt>-1.4293561e+01</flt> <flt>2.9680881e+01</flt>
<flt>1.3399550e+02</flt> <flt>-1.1886585e+02</flt> <flt>-3.0885447e+01</flt>
<flt>-5.7166493e+01</flt> <flt>-3.0813908e+01</flt> <flt>1.9297065e+02</flt>
<flt>2.7310087e+01</flt> <flt>5.0711731e+01</flt> <flt>2.7423587e+01</flt>
<flt>1.0330835e+02</flt> <flt>1.3176657e+01</flt> <flt>-1.6496792e+00</flt>
<flt>1.1191418e+02</flt> <flt>1.3146136e+01</flt> <flt>1.0345237e+02</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>2</ind>
<ind>3</ind>
<ind>1</ind>
<ind>4</ind>
<ind>5</ind>
<ind>6</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>10</from> <to>20</to>
   <obs>0.0000000000000000</obs> <adj>0.0002599286988330</adj> <stdev>13.0827410544668847</stdev>
   <qrr>0.348</qrr> <f>19.263</f> <std-residual>0.272</std-residual>
   <err-obs>7.466</err-obs> <err-adj>4.867</err-adj>
   </direction>
<direction> <from>10</from> <to>30</to>
   <obs>59.6693999999999960</obs> <adj>59.6693525047589048</adj> <stdev>10.4019568028147802</stdev>
   <qrr>0.588</qrr> <f>35.807</f> <std-residual>0.038</std-residual>
   <err-obs>-0.808</err-obs> <err-adj>-0.333</err-adj>
   </direction>
<direction> <from>10</from> <to>40</to>
   <obs>103.3195000000000050</obs> <adj>103.3192875665422719</adj> <stdev>13.1062312121439284</stdev>
   <qrr>0.346</qrr> <f>19.118</f> <std-residual>0.223</std-residual>
   <err-obs>-6.143</err-obs> <err-adj>-4.019</err-adj>
   </direction>
<direction> <from>20</from> <to>10</to>
   <obs>0.0000000000000000</obs> <adj>0.0006476111909057</adj> <stdev>12.2742691179781751</stdev>
   <qrr>0.426</qrr> <f>24.252</f> <std-residual>0.612</std-residual>
   <err-obs>15.194</err-obs> <err-adj>8.718</err-adj>
   </direction>
<direction> <from>20</from> <to>30</to>
   <obs>352.6791999999999803</obs> <adj>352.6780480277278684</adj> <stdev>10.1640716524111223</stdev>
   <qrr>0.607</qrr> <f>37.275</f> <std-residual>0.913</std-residual>
   <err-obs>-18.992</err-obs> <err-adj>-7.472</err-adj>
   </direction>
<direction> <from>20</from> <to>40</to>
   <obs>359.1798999999999751</obs> <adj>359.1804043610811732</adj> <stdev>10.1640716524111223</stdev>
   <qrr>0.607</qrr> <f>37.275</f> <std-residual>0.400</std-residual>
   <err-obs>8.315</err-obs> <err-adj>3.272</err-adj>
   </direction>
<direction> <from>30</from> <to>20</to>
   <obs>0.0000000000000000</obs> <adj>399.9981807553231192</adj> <stdev>10.5789498789777312</stdev>
   <qrr>0.574</qrr> <f>34.715</f> <std-residual>1.482</std-residual>
   <err-obs>-31.706</err-obs> <err-adj>-13.514</err-adj>
   </direction>
<direction> <from>30</from> <to>40</to>
   <obs>217.1001999999999725</obs> <adj>217.1029463298307576</adj> <stdev>10.5789498789777312</stdev>
   <qrr>0.574</qrr> <f>34.715</f> <std-residual>2.237</std-residual>
   <err-obs>47.864</err-obs> <err-adj>20.400</err-adj>
   </direction>
<direction> <from>30</from> <to>10</to>
   <obs>306.9907999999999788</obs> <adj>306.9898729148461030</adj> <stdev>13.6044475935943421</stdev>
   <qrr>0.295</qrr> <f>16.044</f> <std-residual>1.053</std-residual>
   <err-obs>-31.412</err-obs> <err-adj>-22.142</err-adj>
   </direction>
<direction> <from>40</from> <to>10</to>
   <obs>0.0000000000000000</obs> <adj>0.0011108449173105</adj> <stdev>12.2977137390280724</stdev>
   <qrr>0.424</qrr> <f>24.108</f> <std-residual>1.053</std-residual>
   <err-obs>26.197</err-obs> <err-adj>15.088</err-adj>
   </direction>
<direction> <from>40</from> <to>20</to>
   <obs>55.8622000000000014</obs> <adj>55.8618399569641824</adj> <stdev>10.1711539542954092</stdev>
   <qrr>0.606</qrr> <f>37.231</f> <std-residual>0.285</std-residual>
   <err-obs>-5.941</err-obs> <err-adj>-2.341</err-adj>
   </direction>
<direction> <from>40</from> <to>30</to>
   <obs>66.4650000000000034</obs> <adj>66.4642491981185088</adj> <stdev>10.1711539542954092</stdev>
   <qrr>0.606</qrr> <f>37.231</f> <std-residual>0.595</std-residual>
   <err-obs>-12.389</err-obs> <err-adj>-4.881</err-adj>
   </direction>

</observations>

</gama-local-adjustment>
