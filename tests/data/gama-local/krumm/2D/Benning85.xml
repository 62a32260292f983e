<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Free Distance-Direction network with given approximate orientations

Benning (2011): Statistik in Geodäsie, Geoinformation und Bauwesen,
Wichmann. Ex. 8-5, pp. 273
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
   <distances>5</distances>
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
   <equations>12</equations>
   <unknowns>11</unknowns>
   <degrees-of-freedom>4</degrees-of-freedom>
   <defect>3</defect>
   <sum-of-squares>6.2765731e+01</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>3.9612413e+00</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.396</ratio>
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
   <point> <id>1</id> <X>0.001798</X> <Y>1000.003120</Y> </point>
   <point> <id>2</id> <X>1000.013460</X> <Y>999.998578</Y> </point>
   <point> <id>3</id> <X>-0.007567</X> <Y>-0.018377</Y> </point>
   <point> <id>4</id> <X>999.992310</X> <Y>0.016679</Y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>1</id> <X>0.0017973672157457</X> <Y>1000.0031198244928419</Y> </point>
   <point> <id>2</id> <X>1000.0134600404776393</X> <Y>999.9985779874223226</Y> </point>
   <point> <id>3</id> <X>-0.0075670772641998</X> <Y>-0.0183772321826612</Y> </point>
   <point> <id>4</id> <X>999.9923096695708864</X> <Y>0.0166794202675154</Y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>1</id> <approx>350.000267</approx> <adj>350.000267</adj> </orientation>
   <orientation> <id>2</id> <approx>299.998262</approx> <adj>299.998262</adj> </orientation>
   <orientation> <id>3</id> <approx>99.999169</approx> <adj>99.999169</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>11</dim> <band>10</band>
<flt>1.2499678e+01</flt> <flt>-1.3263676e+00</flt> <flt>-1.1957365e+01</flt>
<flt>-2.2719500e+00</flt> <flt>-8.2573336e-01</flt> <flt>1.8686963e+00</flt>
<flt>2.8342015e-01</flt> <flt>1.7296213e+00</flt> <flt>6.6721882e+00</flt>
<flt>-6.3270705e+00</flt> <flt>1.1777619e+00</flt> <flt>4.5629775e+00</flt>
<flt>3.2950151e+00</flt> <flt>-1.2592996e+00</flt> <flt>-1.1712164e+00</flt>
<flt>-2.5943142e+00</flt> <flt>-7.9743117e-01</flt> <flt>-7.0936366e-01</flt>
<flt>-9.7267795e-01</flt> <flt>2.2259644e+00</flt> <flt>9.8261153e-01</flt>
<flt>1.4562801e+01</flt> <flt>5.7530695e-01</flt> <flt>-5.0432940e-01</flt>
<flt>-6.8961919e-01</flt> <flt>-2.1011070e+00</flt> <flt>-3.1807029e+00</flt>
<flt>-6.2448678e+00</flt> <flt>7.9036818e+00</flt> <flt>-1.2261366e+00</flt>
<flt>4.1348636e+00</flt> <flt>6.4601407e-01</flt> <flt>-4.3727028e-01</flt>
<flt>1.0506290e+00</flt> <flt>-2.4382937e+00</flt> <flt>-1.6452545e+00</flt>
<flt>5.6515402e-01</flt> <flt>-5.6621879e-01</flt> <flt>3.2320126e+00</flt>
<flt>-1.5893685e-01</flt> <flt>-1.9019498e+00</flt> <flt>6.8413913e-01</flt>
<flt>-8.2501611e-01</flt> <flt>-2.1650850e-02</flt> <flt>-9.9321919e-01</flt>
<flt>3.7733506e+00</flt> <flt>-1.0201403e+00</flt> <flt>-7.4176617e-01</flt>
<flt>1.4000060e+00</flt> <flt>-6.4937663e-01</flt> <flt>-1.0309480e+00</flt>
<flt>3.7196367e+00</flt> <flt>7.6694244e-01</flt> <flt>3.9769571e-01</flt>
<flt>-1.5549605e+00</flt> <flt>1.0415939e+00</flt> <flt>3.8894235e+00</flt>
<flt>1.2179264e+00</flt> <flt>-2.1417418e+00</flt> <flt>6.1455525e-01</flt>
<flt>1.1579369e+01</flt> <flt>-3.4616893e+00</flt> <flt>6.5412914e-01</flt>
<flt>1.2311193e+01</flt> <flt>-6.8496856e-01</flt> <flt>6.0649657e+00</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>2</ind>
<ind>3</ind>
<ind>9</ind>
<ind>10</ind>
<ind>6</ind>
<ind>7</ind>
<ind>4</ind>
<ind>5</ind>
<ind>1</ind>
<ind>8</ind>
<ind>11</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>1</from> <to>4</to>
   <obs>0.0000000000000000</obs> <adj>0.0001371198637141</adj> <stdev>3.0130837941938471</stdev>
   <qrr>0.421</qrr> <f>23.936</f> <std-residual>0.533</std-residual>
   <err-obs>3.254</err-obs> <err-adj>1.883</err-adj>
   </direction>
<direction> <from>1</from> <to>3</to>
   <obs>50.0009999999999906</obs> <adj>50.0008628801362747</adj> <stdev>3.0130837941938471</stdev>
   <qrr>0.421</qrr> <f>23.936</f> <std-residual>0.533</std-residual>
   <err-obs>-3.254</err-obs> <err-adj>-1.883</err-adj>
   </direction>
<direction> <from>2</from> <to>4</to>
   <obs>0.0000000000000000</obs> <adj>399.9996084443613995</adj> <stdev>3.0628190407986446</stdev>
   <qrr>0.402</qrr> <f>22.680</f> <std-residual>1.559</std-residual>
   <err-obs>-9.736</err-obs> <err-adj>-5.821</err-adj>
   </direction>
<direction> <from>2</from> <to>3</to>
   <obs>49.9979999999999976</obs> <adj>49.9983915556386123</adj> <stdev>3.0628190407986438</stdev>
   <qrr>0.402</qrr> <f>22.680</f> <std-residual>1.559</std-residual>
   <err-obs>9.736</err-obs> <err-adj>5.821</err-adj>
   </direction>
<direction> <from>3</from> <to>1</to>
   <obs>0.0000000000000000</obs> <adj>399.9997648194914746</adj> <stdev>3.2164625078113063</stdev>
   <qrr>0.341</qrr> <f>18.802</f> <std-residual>1.017</std-residual>
   <err-obs>-6.903</err-obs> <err-adj>-4.551</err-adj>
   </direction>
<direction> <from>3</from> <to>2</to>
   <obs>49.9990000000000023</obs> <adj>49.9992982833373816</adj> <stdev>2.9674159648896925</stdev>
   <qrr>0.439</qrr> <f>25.089</f> <std-residual>1.137</std-residual>
   <err-obs>6.797</err-obs> <err-adj>3.814</err-adj>
   </direction>
<direction> <from>3</from> <to>4</to>
   <obs>99.9969999999999999</obs> <adj>99.9969368971711532</adj> <stdev>2.7706751779156180</stdev>
   <qrr>0.511</qrr> <f>30.055</f> <std-residual>0.223</std-residual>
   <err-obs>-1.235</err-obs> <err-adj>-0.604</err-adj>
   </direction>
<distance> <from>1</from> <to>3</to>
   <obs>1000.0199999999999818</obs> <adj>1000.0214971005208326</adj> <stdev>3.6776347468588373</stdev>
   <qrr>0.138</qrr> <f>7.160</f> <std-residual>1.017</std-residual>
   <err-obs>10.843</err-obs> <err-adj>9.346</err-adj>
   </distance>
<distance> <from>1</from> <to>4</to>
   <obs>1414.2000000000000455</obs> <adj>1414.1972654785613486</adj> <stdev>3.3571115417778357</stdev>
   <qrr>0.282</qrr> <f>15.251</f> <std-residual>1.300</std-residual>
   <err-obs>-9.705</err-obs> <err-adj>-6.971</err-adj>
   </distance>
<distance> <from>2</from> <to>4</to>
   <obs>999.9800000000000182</obs> <adj>999.9818987908279269</adj> <stdev>3.5917582767728744</stdev>
   <qrr>0.178</qrr> <f>9.327</f> <std-residual>1.137</std-residual>
   <err-obs>10.676</err-obs> <err-adj>8.778</err-adj>
   </distance>
<distance> <from>2</from> <to>3</to>
   <obs>1414.2400000000000091</obs> <adj>1414.2404199443292327</adj> <stdev>3.6514598374743343</stdev>
   <qrr>0.150</qrr> <f>7.820</f> <std-residual>0.273</std-residual>
   <err-obs>2.794</err-obs> <err-adj>2.374</err-adj>
   </distance>
<distance> <from>3</from> <to>4</to>
   <obs>1000.0000000000000000</obs> <adj>999.9998773613195908</adj> <stdev>3.2795552612679719</stdev>
   <qrr>0.315</qrr> <f>17.209</f> <std-residual>0.055</std-residual>
   <err-obs>-0.390</err-obs> <err-adj>-0.267</err-adj>
   </distance>

</observations>

</gama-local-adjustment>
