<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Fix trilateration network

Benning (2011): Statistik in Geodäsie, Geoinformation und Bauwesen,
Wichmann. Ex. 8-8, pp. 285-291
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
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>5</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>5</distances>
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
   <equations>5</equations>
   <unknowns>2</unknowns>
   <degrees-of-freedom>3</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>3.0339430e+02</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>2.0000000e+01</apriori>
   <aposteriori>1.0056413e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.503</ratio>
   <lower>0.268</lower>
   <upper>1.765</upper>
   <passed/>

   <confidence-scale>3.1824491e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>1</id> <x>3000.000000</x> <y>2000.000000</y> </point>
   <point> <id>2</id> <x>1000.000000</x> <y>2000.000000</y> </point>
   <point> <id>3</id> <x>3000.000000</x> <y>2100.000000</y> </point>
   <point> <id>4</id> <x>1000.000000</x> <y>2100.000000</y> </point>
   <point> <id>5</id> <x>2000.000000</x> <y>1000.000000</y> </point>
</fixed>

<approximate>
   <point> <id>6</id> <x>2000.000000</x> <y>2000.000000</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>6</id> <x>2000.0000000000000000</x> <y>1999.9975728305535085</y> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>2</dim> <band>1</band>
<flt>2.5408644e+01</flt> <flt>1.0665235e-14</flt> <flt>9.9167717e+01</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
</original-index>

</coordinates>

<observations>

<distance> <from>6</from> <to>1</to>
   <obs>1000.0000000000000000</obs> <adj>1000.0000000000000000</adj> <stdev>5.0406987592709518</stdev>
   <qrr>0.749</qrr> <f>49.876</f> <std-residual>0.000</std-residual>
   <err-obs>0.000</err-obs> <err-adj>0.000</err-adj>
   </distance>
<distance> <from>6</from> <to>2</to>
   <obs>1000.0000000000000000</obs> <adj>1000.0000000000000000</adj> <stdev>5.0406987592709518</stdev>
   <qrr>0.749</qrr> <f>49.876</f> <std-residual>0.000</std-residual>
   <err-obs>-0.000</err-obs> <err-adj>-0.000</err-adj>
   </distance>
<distance> <from>6</from> <to>3</to>
   <obs>1005.0000000000000000</obs> <adj>1004.9878036244756458</adj> <stdev>5.1126247501877149</stdev>
   <qrr>0.742</qrr> <f>49.161</f> <std-residual>1.408</std-residual>
   <err-obs>-16.447</err-obs> <err-adj>-4.251</err-adj>
   </distance>
<distance> <from>6</from> <to>4</to>
   <obs>1005.0000000000000000</obs> <adj>1004.9878036244756458</adj> <stdev>5.1126247501877149</stdev>
   <qrr>0.742</qrr> <f>49.161</f> <std-residual>1.408</std-residual>
   <err-obs>-16.447</err-obs> <err-adj>-4.251</err-adj>
   </distance>
<distance> <from>6</from> <to>5</to>
   <obs>1000.0000000000000000</obs> <adj>999.9975728305535085</adj> <stdev>9.9582989153701007</stdev>
   <qrr>0.019</qrr> <f>0.976</f> <std-residual>1.732</std-residual>
   </distance>

</observations>

</gama-local-adjustment>
