<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Cube-1
</description>

<network-general-parameters
   gama-local-version="2.11"
   gama-local-algorithm="envelope"
   gama-local-compiler="GNU C/C++ 8.3"
   axes-xy="ne"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>8</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>1</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>0</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>14</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>42</equations>
   <unknowns>24</unknowns>
   <degrees-of-freedom>18</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>1.6591523e+04</sum-of-squares>
   <disconnected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>3.0360357e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>3.036</ratio>
   <lower>0.676</lower>
   <upper>1.323</upper>
   <failed/>

   <confidence-scale>2.1009220e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>A</id> <x>0.000000</x> <y>0.000000</y> <z>0.000000</z> </point>
</fixed>

<approximate>
   <point> <id>B</id> <x>100.010000</x> <y>0.010000</y> <z>-0.000000</z> </point>
   <point> <id>C</id> <x>100.000000</x> <y>100.000000</y> <z>-0.010000</z> </point>
   <point> <id>D</id> <x>-0.000000</x> <y>100.010000</y> <z>0.000000</z> </point>
   <point> <id>E</id> <x>-0.000000</x> <y>-0.000000</y> <z>99.990000</z> </point>
   <point> <id>F</id> <x>100.010000</x> <y>-0.000000</y> <z>99.990000</z> </point>
   <point> <id>G</id> <x>100.020000</x> <y>100.000000</y> <z>100.020000</z> </point>
   <point> <id>H</id> <x>0.010000</x> <y>100.010000</y> <z>100.000000</z> </point>
   <point> <id>S</id> <x>60.010000</x> <y>35.000000</y> <z>54.990000</z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>B</id> <x>100.0069818181818135</x> <y>0.0092781818181809</y> <z>-0.0018527272727257</z> </point>
   <point> <id>C</id> <x>100.0033999999999992</x> <y>100.0001400000000018</y> <z>-0.0008199999999979</z> </point>
   <point> <id>D</id> <x>0.0026136363636360</x> <y>100.0093813636363649</y> <z>0.0022195454545463</z> </point>
   <point> <id>E</id> <x>-0.0030181818181846</x> <y>-0.0053018181818173</y> <z>99.9935872727272681</z> </point>
   <point> <id>F</id> <x>100.0130386363636319</x> <y>0.0003688636363613</y> <z>99.9901070454545504</z> </point>
   <point> <id>G</id> <x>100.0179545454545433</x> <y>99.9967654545454536</y> <z>100.0196581818181869</z> </point>
   <point> <id>H</id> <x>0.0115386363636353</x> <y>100.0125188636363589</y> <z>100.0035570454545422</z> </point>
   <point> <id>S</id> <x>60.0082636363636368</x> <y>35.0018563636363638</y> <z>54.9953945454545448</z> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>24</dim> <band>23</band>
<flt>5.6980987e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.8435025e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.1786848e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.0110937e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.1786848e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.3407291e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.1786848e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.1786848e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.6980987e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.8435025e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.1786848e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.0110937e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.1786848e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.3407291e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.1786848e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.1786848e+00</flt> <flt>0.0000000e+00</flt> <flt>5.6980987e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.8435025e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.1786848e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.0110937e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.1786848e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>1.3407291e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.1786848e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.1786848e+00</flt>
<flt>7.3740101e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.6870051e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.5305076e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.6870051e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.6870051e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.6870051e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.6870051e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>7.3740101e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.6870051e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.5305076e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.6870051e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.6870051e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.6870051e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.6870051e+00</flt> <flt>0.0000000e+00</flt> <flt>7.3740101e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.6870051e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.5305076e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.6870051e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.6870051e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.6870051e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.6870051e+00</flt>
<flt>8.9661259e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.0221873e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>6.6617478e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.6814582e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>6.6617478e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.3573696e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>8.9661259e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.0221873e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>6.6617478e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.6814582e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>6.6617478e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.3573696e+00</flt> <flt>0.0000000e+00</flt> <flt>8.9661259e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.0221873e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>6.6617478e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.6814582e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>6.6617478e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.3573696e+00</flt>
<flt>9.3851038e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.0221873e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.1842316e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.0221873e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.0221873e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>9.3851038e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.0221873e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>3.1842316e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.0221873e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.0221873e+00</flt> <flt>0.0000000e+00</flt> <flt>9.3851038e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.0221873e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>3.1842316e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.0221873e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.0221873e+00</flt>
<flt>1.0118315e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.6814582e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.5095587e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.3573696e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.0118315e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.6814582e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.5095587e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.3573696e+00</flt> <flt>0.0000000e+00</flt> <flt>1.0118315e+01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.6814582e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>5.5095587e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.3573696e+00</flt>
<flt>5.1953253e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.6814582e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.6814582e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>5.1953253e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.6814582e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>2.6814582e+00</flt> <flt>0.0000000e+00</flt> <flt>5.1953253e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.6814582e+00</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>2.6814582e+00</flt>
<flt>1.0118315e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.3573696e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>1.0118315e+01</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.3573696e+00</flt> <flt>0.0000000e+00</flt> <flt>1.0118315e+01</flt>
<flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt> <flt>4.3573696e+00</flt>
<flt>4.3573696e+00</flt> <flt>0.0000000e+00</flt> <flt>0.0000000e+00</flt>
<flt>4.3573696e+00</flt> <flt>0.0000000e+00</flt> <flt>4.3573696e+00</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>4</ind>
<ind>5</ind>
<ind>6</ind>
<ind>7</ind>
<ind>8</ind>
<ind>9</ind>
<ind>10</ind>
<ind>11</ind>
<ind>12</ind>
<ind>13</ind>
<ind>14</ind>
<ind>15</ind>
<ind>16</ind>
<ind>17</ind>
<ind>18</ind>
<ind>19</ind>
<ind>20</ind>
<ind>21</ind>
<ind>22</ind>
<ind>23</ind>
<ind>24</ind>
<ind>1</ind>
<ind>2</ind>
<ind>3</ind>
</original-index>

</coordinates>

<observations>

<dx> <from>A</from> <to>S</to>
   <obs>60.0069999999999979</obs> <adj>60.0082636363636368</adj> <stdev>2.0874313414204884</stdev>
   <qrr>0.005</qrr> <f>31.245</f> <std-residual>0.573</std-residual>
   <err-obs>2.397</err-obs> <err-adj>1.133</err-adj>
   </dx>
<dy> <from>A</from> <to>S</to>
   <obs>35.0052999999999983</obs> <adj>35.0018563636363638</adj> <stdev>2.0874313414204884</stdev>
   <qrr>0.005</qrr> <f>31.245</f> <std-residual>1.562</std-residual>
   <err-obs>-6.531</err-obs> <err-adj>-3.087</err-adj>
   </dy>
<dz> <from>A</from> <to>S</to>
   <obs>54.9953000000000003</obs> <adj>54.9953945454545448</adj> <stdev>2.0874313414204884</stdev>
   <qrr>0.005</qrr> <f>31.245</f> <std-residual>0.043</std-residual>
   <err-obs>0.179</err-obs> <err-adj>0.085</err-adj>
   </dz>
<dx> <from>B</from> <to>S</to>
   <obs>-39.9973999999999990</obs> <adj>-39.9987181818181838</adj> <stdev>2.3870690636049443</stdev>
   <qrr>0.004</qrr> <f>21.375</f> <std-residual>0.703</std-residual>
   <err-obs>-3.452</err-obs> <err-adj>-2.134</err-adj>
   </dx>
<dy> <from>B</from> <to>S</to>
   <obs>34.9928000000000026</obs> <adj>34.9925781818181818</adj> <stdev>2.3870690636049443</stdev>
   <qrr>0.004</qrr> <f>21.375</f> <std-residual>0.118</std-residual>
   <err-obs>-0.581</err-obs> <err-adj>-0.359</err-adj>
   </dy>
<dz> <from>B</from> <to>S</to>
   <obs>54.9975999999999985</obs> <adj>54.9972472727272716</adj> <stdev>2.3870690636049443</stdev>
   <qrr>0.004</qrr> <f>21.375</f> <std-residual>0.188</std-residual>
   <err-obs>-0.924</err-obs> <err-adj>-0.571</err-adj>
   </dz>
<dx> <from>C</from> <to>S</to>
   <obs>-39.9909999999999997</obs> <adj>-39.9951363636363624</adj> <stdev>2.0874313414204888</stdev>
   <qrr>0.005</qrr> <f>31.245</f> <std-residual>1.876</std-residual>
   <err-obs>-7.845</err-obs> <err-adj>-3.708</err-adj>
   </dx>
<dy> <from>C</from> <to>S</to>
   <obs>-65.0014999999999930</obs> <adj>-64.9982836363636380</adj> <stdev>2.0874313414204888</stdev>
   <qrr>0.005</qrr> <f>31.245</f> <std-residual>1.459</std-residual>
   <err-obs>6.100</err-obs> <err-adj>2.884</err-adj>
   </dy>
<dz> <from>C</from> <to>S</to>
   <obs>54.9973000000000027</obs> <adj>54.9962145454545421</adj> <stdev>2.0874313414204888</stdev>
   <qrr>0.005</qrr> <f>31.245</f> <std-residual>0.492</std-residual>
   <err-obs>-2.059</err-obs> <err-adj>-0.973</err-adj>
   </dz>
<dx> <from>D</from> <to>S</to>
   <obs>60.0061999999999998</obs> <adj>60.0056500000000028</adj> <stdev>2.1468014144614420</stdev>
   <qrr>0.005</qrr> <f>29.289</f> <std-residual>0.256</std-residual>
   <err-obs>-1.100</err-obs> <err-adj>-0.550</err-adj>
   </dx>
<dy> <from>D</from> <to>S</to>
   <obs>-65.0097999999999985</obs> <adj>-65.0075250000000011</adj> <stdev>2.1468014144614420</stdev>
   <qrr>0.005</qrr> <f>29.289</f> <std-residual>1.060</std-residual>
   <err-obs>4.550</err-obs> <err-adj>2.275</err-adj>
   </dy>
<dz> <from>D</from> <to>S</to>
   <obs>54.9893000000000001</obs> <adj>54.9931750000000008</adj> <stdev>2.1468014144614420</stdev>
   <qrr>0.005</qrr> <f>29.289</f> <std-residual>1.805</std-residual>
   <err-obs>7.750</err-obs> <err-adj>3.875</err-adj>
   </dz>
<dx> <from>E</from> <to>S</to>
   <obs>60.0103000000000009</obs> <adj>60.0112818181818213</adj> <stdev>2.3870690636049443</stdev>
   <qrr>0.004</qrr> <f>21.375</f> <std-residual>0.523</std-residual>
   <err-obs>2.571</err-obs> <err-adj>1.590</err-adj>
   </dx>
<dy> <from>E</from> <to>S</to>
   <obs>35.0097999999999985</obs> <adj>35.0071581818181770</adj> <stdev>2.3870690636049443</stdev>
   <qrr>0.004</qrr> <f>21.375</f> <std-residual>1.408</std-residual>
   <err-obs>-6.919</err-obs> <err-adj>-4.277</err-adj>
   </dy>
<dz> <from>E</from> <to>S</to>
   <obs>-44.9975999999999985</obs> <adj>-44.9981927272727233</adj> <stdev>2.3870690636049443</stdev>
   <qrr>0.004</qrr> <f>21.375</f> <std-residual>0.316</std-residual>
   <err-obs>-1.552</err-obs> <err-adj>-0.960</err-adj>
   </dz>
<dx> <from>F</from> <to>S</to>
   <obs>-40.0041999999999973</obs> <adj>-40.0047749999999951</adj> <stdev>2.4001969484642425</stdev>
   <qrr>0.004</qrr> <f>20.943</f> <std-residual>0.309</std-residual>
   <err-obs>-1.533</err-obs> <err-adj>-0.958</err-adj>
   </dx>
<dy> <from>F</from> <to>S</to>
   <obs>35.0035999999999987</obs> <adj>35.0014875000000032</adj> <stdev>2.4001969484642425</stdev>
   <qrr>0.004</qrr> <f>20.943</f> <std-residual>1.136</std-residual>
   <err-obs>-5.633</err-obs> <err-adj>-3.521</err-adj>
   </dy>
<dz> <from>F</from> <to>S</to>
   <obs>-44.9915999999999983</obs> <adj>-44.9947124999999986</adj> <stdev>2.4001969484642425</stdev>
   <qrr>0.004</qrr> <f>20.943</f> <std-residual>1.674</std-residual>
   <err-obs>-8.300</err-obs> <err-adj>-5.188</err-adj>
   </dz>
<dx> <from>G</from> <to>S</to>
   <obs>-40.0129000000000019</obs> <adj>-40.0096909090909065</adj> <stdev>2.0468948352285072</stdev>
   <qrr>0.005</qrr> <f>32.580</f> <std-residual>1.431</std-residual>
   <err-obs>5.883</err-obs> <err-adj>2.674</err-adj>
   </dx>
<dy> <from>G</from> <to>S</to>
   <obs>-64.9980000000000047</obs> <adj>-64.9949090909090899</adj> <stdev>2.0468948352285072</stdev>
   <qrr>0.005</qrr> <f>32.580</f> <std-residual>1.378</std-residual>
   <err-obs>5.667</err-obs> <err-adj>2.576</err-adj>
   </dy>
<dz> <from>G</from> <to>S</to>
   <obs>-45.0262000000000029</obs> <adj>-45.0242636363636350</adj> <stdev>2.0468948352285072</stdev>
   <qrr>0.005</qrr> <f>32.580</f> <std-residual>0.864</std-residual>
   <err-obs>3.550</err-obs> <err-adj>1.614</err-adj>
   </dz>
<dx> <from>H</from> <to>S</to>
   <obs>59.9956000000000031</obs> <adj>59.9967250000000050</adj> <stdev>2.4001969484642429</stdev>
   <qrr>0.004</qrr> <f>20.943</f> <std-residual>0.605</std-residual>
   <err-obs>3.000</err-obs> <err-adj>1.875</err-adj>
   </dx>
<dy> <from>H</from> <to>S</to>
   <obs>-65.0104999999999933</obs> <adj>-65.0106624999999951</adj> <stdev>2.4001969484642429</stdev>
   <qrr>0.004</qrr> <f>20.943</f> <std-residual>0.087</std-residual>
   <err-obs>-0.433</err-obs> <err-adj>-0.271</err-adj>
   </dy>
<dz> <from>H</from> <to>S</to>
   <obs>-45.0073999999999970</obs> <adj>-45.0081624999999974</adj> <stdev>2.4001969484642429</stdev>
   <qrr>0.004</qrr> <f>20.943</f> <std-residual>0.410</std-residual>
   <err-obs>-2.033</err-obs> <err-adj>-1.271</err-adj>
   </dz>
<dx> <from>A</from> <to>G</to>
   <obs>100.0178999999999974</obs> <adj>100.0179545454545433</adj> <stdev>2.2793256236092216</stdev>
   <qrr>0.004</qrr> <f>24.924</f> <std-residual>0.027</std-residual>
   <err-obs>0.125</err-obs> <err-adj>0.070</err-adj>
   </dx>
<dy> <from>A</from> <to>G</to>
   <obs>99.9930999999999983</obs> <adj>99.9967654545454536</adj> <stdev>2.2793256236092216</stdev>
   <qrr>0.004</qrr> <f>24.924</f> <std-residual>1.828</std-residual>
   <err-obs>8.400</err-obs> <err-adj>4.735</err-adj>
   </dy>
<dz> <from>A</from> <to>G</to>
   <obs>100.0194000000000045</obs> <adj>100.0196581818181869</adj> <stdev>2.2793256236092216</stdev>
   <qrr>0.004</qrr> <f>24.924</f> <std-residual>0.129</std-residual>
   <err-obs>0.592</err-obs> <err-adj>0.333</err-adj>
   </dz>
<dx> <from>D</from> <to>H</to>
   <obs>0.0078000000000000</obs> <adj>0.0089249999999993</adj> <stdev>2.4001969484642429</stdev>
   <qrr>0.004</qrr> <f>20.943</f> <std-residual>0.605</std-residual>
   <err-obs>3.000</err-obs> <err-adj>1.875</err-adj>
   </dx>
<dy> <from>D</from> <to>H</to>
   <obs>0.0033000000000000</obs> <adj>0.0031374999999975</adj> <stdev>2.4001969484642429</stdev>
   <qrr>0.004</qrr> <f>20.943</f> <std-residual>0.087</std-residual>
   <err-obs>-0.433</err-obs> <err-adj>-0.271</err-adj>
   </dy>
<dz> <from>D</from> <to>H</to>
   <obs>100.0020999999999987</obs> <adj>100.0013374999999911</adj> <stdev>2.4001969484642429</stdev>
   <qrr>0.004</qrr> <f>20.943</f> <std-residual>0.410</std-residual>
   <err-obs>-2.033</err-obs> <err-adj>-1.271</err-adj>
   </dz>
<dx> <from>A</from> <to>B</to>
   <obs>100.0083000000000055</obs> <adj>100.0069818181818135</adj> <stdev>2.3870690636049443</stdev>
   <qrr>0.004</qrr> <f>21.375</f> <std-residual>0.703</std-residual>
   <err-obs>-3.452</err-obs> <err-adj>-2.134</err-adj>
   </dx>
<dy> <from>A</from> <to>B</to>
   <obs>0.0095000000000000</obs> <adj>0.0092781818181809</adj> <stdev>2.3870690636049443</stdev>
   <qrr>0.004</qrr> <f>21.375</f> <std-residual>0.118</std-residual>
   <err-obs>-0.581</err-obs> <err-adj>-0.359</err-adj>
   </dy>
<dz> <from>A</from> <to>B</to>
   <obs>-0.0015000000000000</obs> <adj>-0.0018527272727257</adj> <stdev>2.3870690636049443</stdev>
   <qrr>0.004</qrr> <f>21.375</f> <std-residual>0.188</std-residual>
   <err-obs>-0.924</err-obs> <err-adj>-0.571</err-adj>
   </dz>
<dx> <from>C</from> <to>G</to>
   <obs>0.0114000000000000</obs> <adj>0.0145545454545450</adj> <stdev>2.2793256236092221</stdev>
   <qrr>0.004</qrr> <f>24.924</f> <std-residual>1.573</std-residual>
   <err-obs>7.229</err-obs> <err-adj>4.075</err-adj>
   </dx>
<dy> <from>C</from> <to>G</to>
   <obs>-0.0028000000000000</obs> <adj>-0.0033745454545415</adj> <stdev>2.2793256236092221</stdev>
   <qrr>0.004</qrr> <f>24.924</f> <std-residual>0.286</std-residual>
   <err-obs>-1.317</err-obs> <err-adj>-0.742</err-adj>
   </dy>
<dz> <from>C</from> <to>G</to>
   <obs>100.0187999999999988</obs> <adj>100.0204781818181914</adj> <stdev>2.2793256236092221</stdev>
   <qrr>0.004</qrr> <f>24.924</f> <std-residual>0.837</std-residual>
   <err-obs>3.846</err-obs> <err-adj>2.168</err-adj>
   </dz>
<dx> <from>E</from> <to>C</to>
   <obs>100.0074000000000041</obs> <adj>100.0064181818181908</adj> <stdev>2.3870690636049439</stdev>
   <qrr>0.004</qrr> <f>21.375</f> <std-residual>0.523</std-residual>
   <err-obs>-2.571</err-obs> <err-adj>-1.590</err-adj>
   </dx>
<dy> <from>E</from> <to>C</to>
   <obs>100.0027999999999935</obs> <adj>100.0054418181818079</adj> <stdev>2.3870690636049439</stdev>
   <qrr>0.004</qrr> <f>21.375</f> <std-residual>1.408</std-residual>
   <err-obs>6.919</err-obs> <err-adj>4.277</err-adj>
   </dy>
<dz> <from>E</from> <to>C</to>
   <obs>-99.9950000000000045</obs> <adj>-99.9944072727272726</adj> <stdev>2.3870690636049439</stdev>
   <qrr>0.004</qrr> <f>21.375</f> <std-residual>0.316</std-residual>
   <err-obs>1.552</err-obs> <err-adj>0.960</err-adj>
   </dz>
<dx> <from>F</from> <to>D</to>
   <obs>-100.0109999999999957</obs> <adj>-100.0104249999999979</adj> <stdev>2.4001969484642429</stdev>
   <qrr>0.004</qrr> <f>20.943</f> <std-residual>0.309</std-residual>
   <err-obs>1.533</err-obs> <err-adj>0.958</err-adj>
   </dx>
<dy> <from>F</from> <to>D</to>
   <obs>100.0069000000000017</obs> <adj>100.0090124999999972</adj> <stdev>2.4001969484642429</stdev>
   <qrr>0.004</qrr> <f>20.943</f> <std-residual>1.136</std-residual>
   <err-obs>5.633</err-obs> <err-adj>3.521</err-adj>
   </dy>
<dz> <from>F</from> <to>D</to>
   <obs>-99.9909999999999997</obs> <adj>-99.9878874999999994</adj> <stdev>2.4001969484642429</stdev>
   <qrr>0.004</qrr> <f>20.943</f> <std-residual>1.674</std-residual>
   <err-obs>8.300</err-obs> <err-adj>5.188</err-adj>
   </dz>

</observations>

</gama-local-adjustment>
