<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Free trilateration network

Strang G and K Borre (1997): Linear Algebra, Geodesy, and GPS. Ex. 12.4, pp. 411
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
   <distances>6</distances>
   <directions>0</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>6</equations>
   <unknowns>8</unknowns>
   <degrees-of-freedom>1</degrees-of-freedom>
   <defect>3</defect>
   <sum-of-squares>1.3838288e+02</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>1.1763625e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>1.176</ratio>
   <lower>0.031</lower>
   <upper>2.241</upper>
   <passed/>

   <confidence-scale>1.2706205e+01</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
</fixed>

<approximate>
   <point> <id>1</id> <X>170.703204</X> <Y>270.721332</Y> </point>
   <point> <id>2</id> <X>99.991211</X> <Y>99.997140</Y> </point>
   <point> <id>3</id> <X>241.433319</X> <Y>99.982998</Y> </point>
   <point> <id>P</id> <X>170.712265</X> <Y>170.718529</Y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>1</id> <X>170.7032034345560589</X> <Y>270.7213321518183875</Y> </point>
   <point> <id>2</id> <X>99.9912116206736101</X> <Y>99.9971400218531272</Y> </point>
   <point> <id>3</id> <X>241.4333185331115885</X> <Y>99.9829979811823506</Y> </point>
   <point> <id>P</id> <X>170.7122664116587032</X> <Y>170.7185298451460653</Y> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>8</dim> <band>7</band>
<flt>6.5569409e+01</flt> <flt>-8.2981261e-04</flt> <flt>5.1772656e+00</flt>
<flt>4.1169636e+01</flt> <flt>5.1949585e+00</flt> <flt>-4.1175193e+01</flt>
<flt>-7.5941633e+01</flt> <flt>6.3864041e-03</flt> <flt>3.0390602e+01</flt>
<flt>-7.2618440e+00</flt> <flt>-1.2769111e+01</flt> <flt>7.2592304e+00</flt>
<flt>-1.2765206e+01</flt> <flt>3.4434829e-03</flt> <flt>-4.8562839e+00</flt>
<flt>4.1024469e+01</flt> <flt>7.1779570e+00</flt> <flt>-2.5947297e+01</flt>
<flt>1.4928192e+01</flt> <flt>-2.0254438e+01</flt> <flt>-1.4844305e+01</flt>
<flt>4.9770868e+01</flt> <flt>-1.4921445e+01</flt> <flt>-1.6193025e+01</flt>
<flt>-3.3426148e+01</flt> <flt>-2.0808731e+01</flt> <flt>4.1021756e+01</flt>
<flt>-7.1836901e+00</flt> <flt>-2.0269418e+01</flt> <flt>1.4845905e+01</flt>
<flt>4.9772046e+01</flt> <flt>3.3430691e+01</flt> <flt>-2.0813815e+01</flt>
<flt>1.1646549e+02</flt> <flt>-7.9868242e-03</flt> <flt>4.6478830e+01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
<ind>5</ind>
<ind>6</ind>
<ind>7</ind>
<ind>8</ind>
<ind>3</ind>
<ind>4</ind>
</original-index>

</coordinates>

<observations>

<distance> <from>1</from> <to>P</to>
   <obs>100.0100000000000051</obs> <adj>100.0028027173485583</adj> <stdev>9.3049448113598316</stdev>
   <qrr>0.374</qrr> <f>20.901</f> <std-residual>1.000</std-residual>
   <err-obs>-19.227</err-obs> <err-adj>-12.030</err-adj>
   </distance>
<distance> <from>2</from> <to>P</to>
   <obs>100.0199999999999960</obs> <adj>100.0149117346392416</adj> <stdev>10.6062449116426389</stdev>
   <qrr>0.187</qrr> <f>9.839</f> <std-residual>1.000</std-residual>
   <err-obs>-27.196</err-obs> <err-adj>-22.108</err-adj>
   </distance>
<distance> <from>3</from> <to>P</to>
   <obs>100.0300000000000011</obs> <adj>100.0249103035992704</adj> <stdev>10.6055582623271789</stdev>
   <qrr>0.187</qrr> <f>9.844</f> <std-residual>1.000</std-residual>
   <err-obs>-27.189</err-obs> <err-adj>-22.099</err-adj>
   </distance>
<distance> <from>1</from> <to>2</to>
   <obs>184.7849999999999966</obs> <adj>184.7888945924940458</adj> <stdev>11.1002263406019708</stdev>
   <qrr>0.110</qrr> <f>5.639</f> <std-residual>1.000</std-residual>
   <err-obs>35.532</err-obs> <err-adj>31.637</err-adj>
   </distance>
<distance> <from>2</from> <to>3</to>
   <obs>141.4399999999999977</obs> <adj>141.4421076194315390</adj> <stdev>11.5732802540610038</stdev>
   <qrr>0.032</qrr> <f>1.618</f> <std-residual>1.000</std-residual>
   </distance>
<distance> <from>1</from> <to>3</to>
   <obs>184.8050000000000068</obs> <adj>184.8088957199265963</adj> <stdev>11.0998307086508952</stdev>
   <qrr>0.110</qrr> <f>5.643</f> <std-residual>1.000</std-residual>
   <err-obs>35.522</err-obs> <err-adj>31.626</err-adj>
   </distance>

</observations>

</gama-local-adjustment>
