<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Fix trilateration network

Weiss et al (2010): Detection of erroneous values in the measurement of local geodetic networks. Acta Montanistica Slovaca Rocník 15 (2010), císlo 1, pp. 62-70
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
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>5</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>4</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>24</distances>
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
   <equations>24</equations>
   <unknowns>10</unknowns>
   <degrees-of-freedom>14</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>2.6234286e+03</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+03</apriori>
   <aposteriori>1.3688965e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>0.014</ratio>
   <lower>0.634</lower>
   <upper>1.366</upper>
   <failed/>

   <confidence-scale>2.1447867e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>1</id> <x>4506.299000</x> <y>9001.123000</y> </point>
   <point> <id>2</id> <x>2798.622000</x> <y>9502.490000</y> </point>
   <point> <id>3</id> <x>3803.973000</x> <y>9894.233000</y> </point>
   <point> <id>8</id> <x>4904.569000</x> <y>9413.376000</y> </point>
</fixed>

<approximate>
   <point> <id>4</id> <x>3299.964382</x> <y>9100.828858</y> </point>
   <point> <id>5</id> <x>3697.822291</x> <y>9400.539437</y> </point>
   <point> <id>6</id> <x>3080.318424</x> <y>9775.894331</y> </point>
   <point> <id>7</id> <x>4393.216051</x> <y>9842.561809</y> </point>
   <point> <id>9</id> <x>4251.049479</x> <y>9546.229762</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>4</id> <x>3299.9643823471342330</x> <y>9100.8288579678919632</y> </point>
   <point> <id>5</id> <x>3697.8222908657576227</x> <y>9400.5394375085015781</y> </point>
   <point> <id>6</id> <x>3080.3184238563703730</x> <y>9775.8943290236857138</y> </point>
   <point> <id>7</id> <x>4393.2160486184557158</x> <y>9842.5618070863929461</y> </point>
   <point> <id>9</id> <x>4251.0494791294158858</x> <y>9546.2297629203549150</y> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>10</dim> <band>9</band>
<flt>5.6520780e+01</flt> <flt>1.3860547e+01</flt> <flt>1.0038249e+01</flt>
<flt>-1.0346960e+01</flt> <flt>8.6855844e+00</flt> <flt>1.3790613e+01</flt>
<flt>5.4514729e+00</flt> <flt>-7.7272562e+00</flt> <flt>1.4490948e+01</flt>
<flt>-1.3050133e+01</flt> <flt>1.2567093e+02</flt> <flt>-4.5439809e+00</flt>
<flt>2.8179249e+01</flt> <flt>9.7153874e+00</flt> <flt>4.5730810e+01</flt>
<flt>-5.9577518e+00</flt> <flt>7.6132100e+00</flt> <flt>-5.9095833e+00</flt>
<flt>1.4875430e+01</flt> <flt>4.4931508e+01</flt> <flt>-1.5560290e+00</flt>
<flt>1.7105553e+01</flt> <flt>1.2379741e+01</flt> <flt>1.0324826e+01</flt>
<flt>-1.1838280e+01</flt> <flt>2.0034283e+01</flt> <flt>-1.4318570e+01</flt>
<flt>1.4558671e+02</flt> <flt>1.5958673e+01</flt> <flt>2.6182549e+01</flt>
<flt>-1.7943612e+01</flt> <flt>1.7808195e+01</flt> <flt>-1.0888269e+01</flt>
<flt>2.2566695e+01</flt> <flt>8.5356241e+01</flt> <flt>1.7129559e+01</flt>
<flt>2.4737523e+00</flt> <flt>-3.6183188e+00</flt> <flt>2.6959315e+01</flt>
<flt>3.2991835e+00</flt> <flt>1.4242210e+02</flt> <flt>-4.4337274e-01</flt>
<flt>6.4996167e-02</flt> <flt>1.1736449e+01</flt> <flt>4.4462544e+00</flt>
<flt>6.6798623e+01</flt> <flt>-1.2671821e+01</flt> <flt>1.0001632e+01</flt>
<flt>-2.0866310e+01</flt> <flt>7.7184580e+01</flt> <flt>-1.4859679e+01</flt>
<flt>3.6337653e+01</flt> <flt>5.3024698e+01</flt> <flt>-1.4664810e+01</flt>
<flt>1.0325399e+02</flt> </cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>1</ind>
<ind>2</ind>
<ind>7</ind>
<ind>8</ind>
<ind>3</ind>
<ind>4</ind>
<ind>9</ind>
<ind>10</ind>
<ind>5</ind>
<ind>6</ind>
</original-index>

</coordinates>

<observations>

<distance> <from>4</from> <to>6</to>
   <obs>709.9270000000000209</obs> <adj>709.8998079258144571</adj> <stdev>13.2682084018594058</stdev>
   <qrr>0.761</qrr> <f>25.661</f> <std-residual>2.278</std-residual>
   <err-obs>-60.782</err-obs> <err-adj>-33.590</err-adj>
   </distance>
<distance> <from>2</from> <to>6</to>
   <obs>392.5500000000000114</obs> <adj>392.5592978676723988</adj> <stdev>9.7936201027037413</stdev>
   <qrr>0.088</qrr> <f>7.637</f> <std-residual>2.288</std-residual>
   <err-obs>63.289</err-obs> <err-adj>53.991</err-adj>
   </distance>
<distance> <from>2</from> <to>4</to>
   <obs>642.4089999999999918</obs> <adj>642.3985191110249389</adj> <stdev>9.8529783772675135</stdev>
   <qrr>0.782</qrr> <f>36.872</f> <std-residual>0.866</std-residual>
   <err-obs>-17.425</err-obs> <err-adj>-6.944</err-adj>
   </distance>
<distance> <from>3</from> <to>4</to>
   <obs>939.9410000000000309</obs> <adj>939.9546900048209181</adj> <stdev>9.6562139360919979</stdev>
   <qrr>0.702</qrr> <f>35.606</f> <std-residual>1.193</std-residual>
   <err-obs>23.388</err-obs> <err-adj>9.698</err-adj>
   </distance>
<distance> <from>3</from> <to>9</to>
   <obs>566.5549999999999500</obs> <adj>566.5541732338280099</adj> <stdev>7.5999805568865080</stdev>
   <qrr>0.492</qrr> <f>37.928</f> <std-residual>0.086</std-residual>
   <err-obs>-1.345</err-obs> <err-adj>-0.518</err-adj>
   </distance>
<distance> <from>4</from> <to>9</to>
   <obs>1050.2039999999999509</obs> <adj>1050.2118012352725600</adj> <stdev>9.3782412447648422</stdev>
   <qrr>0.631</qrr> <f>34.679</f> <std-residual>0.718</std-residual>
   <err-obs>13.607</err-obs> <err-adj>5.806</err-adj>
   </distance>
<distance> <from>1</from> <to>4</to>
   <obs>1210.4780000000000655</obs> <adj>1210.4480442632795985</adj> <stdev>7.6984166432244550</stdev>
   <qrr>0.484</qrr> <f>37.124</f> <std-residual>3.146</std-residual>
   <err-obs>-49.542</err-obs> <err-adj>-19.586</err-adj>
   </distance>
<distance> <from>1</from> <to>5</to>
   <obs>901.7549999999999955</obs> <adj>901.7583266954160308</adj> <stdev>7.9651098557855660</stdev>
   <qrr>0.461</qrr> <f>34.946</f> <std-residual>0.358</std-residual>
   <err-obs>5.768</err-obs> <err-adj>2.441</err-adj>
   </distance>
<distance> <from>5</from> <to>8</to>
   <obs>1206.8060000000000400</obs> <adj>1206.8149805761124753</adj> <stdev>6.7064145598806952</stdev>
   <qrr>0.760</qrr> <f>51.009</f> <std-residual>0.753</std-residual>
   <err-obs>11.817</err-obs> <err-adj>2.836</err-adj>
   </distance>
<distance> <from>4</from> <to>8</to>
   <obs>1634.7470000000000709</obs> <adj>1634.7604396318561157</adj> <stdev>7.3379997815775573</stdev>
   <qrr>1.013</qrr> <f>52.985</f> <std-residual>0.976</std-residual>
   <err-obs>17.253</err-obs> <err-adj>3.814</err-adj>
   </distance>
<distance> <from>4</from> <to>5</to>
   <obs>498.1070000000000277</obs> <adj>498.1137890676998836</adj> <stdev>10.1772245694556158</stdev>
   <qrr>1.047</qrr> <f>41.224</f> <std-residual>0.485</std-residual>
   <err-obs>10.372</err-obs> <err-adj>3.583</err-adj>
   </distance>
<distance> <from>2</from> <to>5</to>
   <obs>904.9619999999999891</obs> <adj>904.9613694989396890</adj> <stdev>6.7720475046348092</stdev>
   <qrr>1.155</qrr> <f>58.189</f> <std-residual>0.043</std-residual>
   <err-obs>-0.764</err-obs> <err-adj>-0.134</err-adj>
   </distance>
<distance> <from>2</from> <to>7</to>
   <obs>1630.4539999999999509</obs> <adj>1630.4536221139203462</adj> <stdev>8.5100081315833123</stdev>
   <qrr>0.714</qrr> <f>40.726</f> <std-residual>0.033</std-residual>
   <err-obs>-0.583</err-obs> <err-adj>-0.205</err-adj>
   </distance>
<distance> <from>1</from> <to>7</to>
   <obs>849.0049999999999955</obs> <adj>849.0035453189415193</adj> <stdev>8.5822349637019535</stdev>
   <qrr>0.407</qrr> <f>29.905</f> <std-residual>0.167</std-residual>
   <err-obs>-2.860</err-obs> <err-adj>-1.405</err-adj>
   </distance>
<distance> <from>1</from> <to>9</to>
   <obs>601.9059999999999491</obs> <adj>601.9083824687706965</adj> <stdev>9.1080799870756888</stdev>
   <qrr>0.757</qrr> <f>39.261</f> <std-residual>0.200</std-residual>
   <err-obs>3.775</err-obs> <err-adj>1.393</err-adj>
   </distance>
<distance> <from>8</from> <to>9</to>
   <obs>666.8740000000000236</obs> <adj>666.8867118791739586</adj> <stdev>7.0208507825874396</stdev>
   <qrr>1.037</qrr> <f>55.017</f> <std-residual>0.912</std-residual>
   <err-obs>15.937</err-obs> <err-adj>3.225</err-adj>
   </distance>
<distance> <from>7</from> <to>8</to>
   <obs>667.5950000000000273</obs> <adj>667.5944112191281192</adj> <stdev>7.6558002223730943</stdev>
   <qrr>0.287</qrr> <f>27.799</f> <std-residual>0.080</std-residual>
   <err-obs>-1.230</err-obs> <err-adj>-0.641</err-adj>
   </distance>
<distance> <from>5</from> <to>7</to>
   <obs>823.9900000000000091</obs> <adj>823.9880178307640790</adj> <stdev>10.2295906584636835</stdev>
   <qrr>1.042</qrr> <f>40.922</f> <std-residual>0.142</std-residual>
   <err-obs>-3.045</err-obs> <err-adj>-1.063</err-adj>
   </distance>
<distance> <from>5</from> <to>6</to>
   <obs>722.6309999999999718</obs> <adj>722.6356760885279300</adj> <stdev>11.0634791975928053</stdev>
   <qrr>0.647</qrr> <f>29.116</f> <std-residual>0.425</std-residual>
   <err-obs>9.398</err-obs> <err-adj>4.722</err-adj>
   </distance>
<distance> <from>6</from> <to>9</to>
   <obs>1193.0360000000000582</obs> <adj>1193.0452701822218842</adj> <stdev>9.2389172602787504</stdev>
   <qrr>0.244</qrr> <f>19.332</f> <std-residual>1.370</std-residual>
   <err-obs>26.542</err-obs> <err-adj>17.272</err-adj>
   </distance>
<distance> <from>5</from> <to>9</to>
   <obs>572.0940000000000509</obs> <adj>572.0891475572014997</adj> <stdev>7.9321278709182508</stdev>
   <qrr>0.364</qrr> <f>30.742</f> <std-residual>0.587</std-residual>
   <err-obs>-9.326</err-obs> <err-adj>-4.473</err-adj>
   </distance>
<distance> <from>3</from> <to>5</to>
   <obs>504.9680000000000177</obs> <adj>504.9765407375381869</adj> <stdev>11.9070793529248196</stdev>
   <qrr>0.943</qrr> <f>33.287</f> <std-residual>0.642</std-residual>
   <err-obs>15.390</err-obs> <err-adj>6.850</err-adj>
   </distance>
<distance> <from>3</from> <to>7</to>
   <obs>591.5059999999999718</obs> <adj>591.5042540187574787</adj> <stdev>8.0419172665935843</stdev>
   <qrr>1.255</qrr> <f>53.556</f> <std-residual>0.114</std-residual>
   <err-obs>-2.226</err-obs> <err-adj>-0.480</err-adj>
   </distance>
<distance> <from>7</from> <to>9</to>
   <obs>328.6669999999999732</obs> <adj>328.6700684271443720</adj> <stdev>9.9866669308826257</stdev>
   <qrr>0.368</qrr> <f>23.100</f> <std-residual>0.370</std-residual>
   <err-obs>7.509</err-obs> <err-adj>4.441</err-adj>
   </distance>

</observations>

</gama-local-adjustment>
