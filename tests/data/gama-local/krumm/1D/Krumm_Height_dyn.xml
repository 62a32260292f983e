<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Dynamic height network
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
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>5</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>0</directions>
   <angles>0</angles>
   <xyz-coords>2</xyz-coords>
   <h-diffs>5</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>7</equations>
   <unknowns>5</unknowns>
   <degrees-of-freedom>2</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>1.0531343e+00</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+03</apriori>
   <aposteriori>7.2564948e-01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.001</ratio>
   <lower>0.159</lower>
   <upper>1.921</upper>
   <failed/>

   <confidence-scale>4.3026527e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
</fixed>

<approximate>
   <point> <id>2</id> <z>107.754100</z> </point>
   <point> <id>3</id> <z>103.453500</z> </point>
   <point> <id>6</id> <z>105.640000</z> </point>
   <point> <id>7</id> <z>115.711000</z> </point>
   <point> <id>8</id> <z>112.885000</z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>2</id> <z>107.7541000000030067</z> </point>
   <point> <id>3</id> <z>103.4534999999961684</z> </point>
   <point> <id>6</id> <z>105.6363955223848592</z> </point>
   <point> <id>7</id> <z>115.7072283582066632</z> </point>
   <point> <id>8</id> <z>112.8826265671650191</z> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>5</dim> <band>4</band>
<flt>1.3164179e-09</flt> <flt>-7.8985074e-10</flt> <flt>-6.3266651e-10</flt>
<flt>-3.8117175e-10</flt> <flt>5.2420940e-10</flt> <flt>1.8956418e-09</flt>
<flt>1.6952319e-09</flt> <flt>1.3745761e-09</flt> <flt>2.2021510e-10</flt>
<flt>1.8469147e-01</flt> <flt>5.8944086e-02</flt> <flt>2.7507240e-02</flt>
<flt>1.5325462e-01</flt> <flt>7.1518824e-02</flt> <flt>2.2996053e-01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>3</ind>
<ind>4</ind>
<ind>5</ind>
<ind>2</ind>
</original-index>

</coordinates>

<observations>

<height-diff> <from>2</from> <to>8</to>
   <obs>5.1280000000000001</obs> <adj>5.1285265671620195</adj> <stdev>0.4795419954058509</stdev>
   <qrr>0.263</qrr> <f>21.014</f> <std-residual>1.414</std-residual>
   <err-obs>1.400</err-obs> <err-adj>0.873</err-adj>
   </height-diff>
<height-diff> <from>3</from> <to>6</to>
   <obs>2.1829999999999998</obs> <adj>2.1828955223886841</adj> <stdev>0.4297574513894400</stdev>
   <qrr>0.149</qrr> <f>16.245</f> <std-residual>0.373</std-residual>
   <err-obs>-0.350</err-obs> <err-adj>-0.246</err-adj>
   </height-diff>
<height-diff> <from>3</from> <to>7</to>
   <obs>12.2539999999999996</obs> <adj>12.2537283582104912</adj> <stdev>0.3914774856284965</stdev>
   <qrr>0.209</qrr> <f>23.705</f> <std-residual>0.819</std-residual>
   <err-obs>-0.650</err-obs> <err-adj>-0.378</err-adj>
   </height-diff>
<height-diff> <from>6</from> <to>7</to>
   <obs>10.0709999999999997</obs> <adj>10.0708328358218058</adj> <stdev>0.4691033129674538</stdev>
   <qrr>0.382</qrr> <f>27.724</f> <std-residual>0.373</std-residual>
   <err-obs>-0.350</err-obs> <err-adj>-0.183</err-adj>
   </height-diff>
<height-diff> <from>8</from> <to>7</to>
   <obs>2.8239999999999998</obs> <adj>2.8246017910416374</adj> <stdev>0.4900790755092068</stdev>
   <qrr>0.344</qrr> <f>24.492</f> <std-residual>1.414</std-residual>
   <err-obs>1.400</err-obs> <err-adj>0.798</err-adj>
   </height-diff>
<coordinate-z> <id>2</id>
   <obs>107.7540999999999940</obs> <adj>107.7541000000030067</adj> <stdev>0.0000362824737176</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </coordinate-z>
<coordinate-z> <id>3</id>
   <obs>103.4535000000000053</obs> <adj>103.4534999999961684</adj> <stdev>0.0000435389685043</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </coordinate-z>

</observations>

</gama-local-adjustment>
