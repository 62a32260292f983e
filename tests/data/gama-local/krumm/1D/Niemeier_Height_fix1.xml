<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Fix height network

Niemeier W (2008): Ausgleichungsrechnung, 2. Auflage. Walter de
Gruyter, pp. 153-156/268-269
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
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>1</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>0</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>9</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>9</equations>
   <unknowns>5</unknowns>
   <degrees-of-freedom>4</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>4.6081731e+01</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>3.3941763e+00</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>3.394</ratio>
   <lower>0.348</lower>
   <upper>1.669</upper>
   <failed/>

   <confidence-scale>2.7764450e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>6</id> <z>67.228000</z> </point>
</fixed>

<approximate>
   <point> <id>1</id> <z>68.927000</z> </point>
   <point> <id>2</id> <z>60.712000</z> </point>
   <point> <id>3</id> <z>63.193000</z> </point>
   <point> <id>4</id> <z>56.286000</z> </point>
   <point> <id>5</id> <z>44.324000</z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>1</id> <z>68.9234684478750523</z> </point>
   <point> <id>2</id> <z>60.7152536911847491</z> </point>
   <point> <id>3</id> <z>63.1937645497387948</z> </point>
   <point> <id>4</id> <z>56.2838217968924894</z> </point>
   <point> <id>5</id> <z>44.3225537251617041</z> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>5</dim> <band>4</band>
<flt>9.7472747e+00</flt> <flt>5.6923754e+00</flt> <flt>3.7327666e+00</flt>
<flt>3.9499261e+00</flt> <flt>2.5392042e+00</flt> <flt>6.7399193e+00</flt>
<flt>3.6603889e+00</flt> <flt>4.3420590e+00</flt> <flt>2.6761188e+00</flt>
<flt>3.8731621e+00</flt> <flt>3.1892813e+00</flt> <flt>2.2736224e+00</flt>
<flt>6.8944593e+00</flt> <flt>3.5672984e+00</flt> <flt>5.2994217e+00</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
<ind>3</ind>
<ind>4</ind>
<ind>5</ind>
</original-index>

</coordinates>

<observations>

<height-diff> <from>1</from> <to>2</to>
   <obs>-8.2059999999999995</obs> <adj>-8.2082147566902979</adj> <stdev>2.2588588464787644</stdev>
   <qrr>0.178</qrr> <f>15.556</f> <std-residual>1.546</std-residual>
   <err-obs>-7.719</err-obs> <err-adj>-5.504</err-adj>
   </height-diff>
<height-diff> <from>1</from> <to>3</to>
   <obs>-5.7340000000000000</obs> <adj>-5.7297038981362505</adj> <stdev>2.4809078171101948</stdev>
   <qrr>0.671</qrr> <f>33.409</f> <std-residual>1.546</std-residual>
   <err-obs>7.719</err-obs> <err-adj>3.423</err-adj>
   </height-diff>
<height-diff> <from>2</from> <to>3</to>
   <obs>2.4809999999999999</obs> <adj>2.4785108585540465</adj> <stdev>1.8144706109957984</stdev>
   <qrr>0.165</qrr> <f>20.349</f> <std-residual>1.807</std-residual>
   <err-obs>-6.809</err-obs> <err-adj>-4.320</err-adj>
   </height-diff>
<height-diff> <from>2</from> <to>4</to>
   <obs>-4.4329999999999998</obs> <adj>-4.4314318942922615</adj> <stdev>2.2249181081525085</stdev>
   <qrr>0.370</qrr> <f>26.712</f> <std-residual>0.759</std-residual>
   <err-obs>3.388</err-obs> <err-adj>1.820</err-adj>
   </height-diff>
<height-diff> <from>3</from> <to>4</to>
   <obs>-6.9089999999999998</obs> <adj>-6.9099427528463080</adj> <stdev>2.0950080953753187</stdev>
   <qrr>0.619</qrr> <f>38.276</f> <std-residual>0.353</std-residual>
   <err-obs>-1.523</err-obs> <err-adj>-0.580</err-adj>
   </height-diff>
<height-diff> <from>3</from> <to>5</to>
   <obs>-18.8719999999999999</obs> <adj>-18.8712108245770906</adj> <stdev>2.1506601665072460</stdev>
   <qrr>0.697</qrr> <f>39.555</f> <std-residual>0.278</std-residual>
   <err-obs>1.243</err-obs> <err-adj>0.454</err-adj>
   </height-diff>
<height-diff> <from>3</from> <to>6</to>
   <obs>4.0350000000000001</obs> <adj>4.0342354502611979</adj> <stdev>1.9680350952363668</stdev>
   <qrr>0.104</qrr> <f>12.640</f> <std-residual>0.697</std-residual>
   <err-obs>-3.228</err-obs> <err-adj>-2.464</err-adj>
   </height-diff>
<height-diff> <from>4</from> <to>5</to>
   <obs>-11.9619999999999997</obs> <adj>-11.9612680717307835</adj> <stdev>2.2492852765293350</stdev>
   <qrr>0.280</qrr> <f>21.870</f> <std-residual>0.407</std-residual>
   <err-obs>1.879</err-obs> <err-adj>1.147</err-adj>
   </height-diff>
<height-diff> <from>5</from> <to>6</to>
   <obs>22.9039999999999999</obs> <adj>22.9054462748382903</adj> <stdev>2.3020472939355070</stdev>
   <qrr>0.373</qrr> <f>25.703</f> <std-residual>0.697</std-residual>
   <err-obs>3.228</err-obs> <err-adj>1.782</err-adj>
   </height-diff>

</observations>

</gama-local-adjustment>
