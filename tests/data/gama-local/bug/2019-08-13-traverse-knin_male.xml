<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>vyrovnani site, zdrojovy soubor automaticky generovan programem KOKES</description>

<network-general-parameters
   gama-local-version="2.06.01"
   gama-local-algorithm="envelope"
   gama-local-compiler="GNU C/C++ 7.4"
   axes-xy="sw"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>3</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>3</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>10</distances>
   <directions>8</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>18</equations>
   <unknowns>10</unknowns>
   <degrees-of-freedom>8</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>3.9912466e+03</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>2.2336200e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>2.234</ratio>
   <lower>0.522</lower>
   <upper>1.480</upper>
   <failed/>

   <confidence-scale>2.3060041e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>4253</id> <x>1075177.191000</x> <y>759010.685000</y> </point>
   <point> <id>4254</id> <x>1075248.205000</x> <y>758998.005000</y> </point>
   <point> <id>4264</id> <x>1075210.370000</x> <y>758839.942000</y> </point>
</fixed>

<approximate>
   <point> <id>4261</id> <x>1075235.719980</x> <y>758960.554235</y> </point>
   <point> <id>4262</id> <x>1075233.687986</x> <y>758904.055564</y> </point>
   <point> <id>4263</id> <x>1075216.997259</x> <y>758863.736783</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>4261</id> <x>1075235.7251903659198433</x> <y>758960.5533048791112378</y> </point>
   <point> <id>4262</id> <x>1075233.6925021046772599</x> <y>758904.0489875227212906</y> </point>
   <point> <id>4263</id> <x>1075216.9983638799749315</x> <y>758863.7323080635396764</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>4254</id> <approx>188.752296</approx> <adj>188.752137</adj> </orientation>
   <orientation> <id>4261</id> <approx>79.519948</approx> <adj>79.523894</adj> </orientation>
   <orientation> <id>4262</id> <approx>97.713825</approx> <adj>97.710663</adj> </orientation>
   <orientation> <id>4263</id> <approx>75.013288</approx> <adj>75.007484</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>10</dim> <band>9</band>
<flt>6.2440404e+00</flt> <flt>1.4061663e+01</flt> <flt>5.8549395e+00</flt>
<flt>1.0676565e+01</flt> <flt>2.2608658e+00</flt> <flt>4.9685676e+00</flt>
<flt>1.1904475e+01</flt> <flt>1.0400162e+01</flt> <flt>-9.8019755e+00</flt>
<flt>-1.9185419e+01</flt> <flt>4.5750052e+01</flt> <flt>1.1831080e+01</flt>
<flt>2.9378527e+01</flt> <flt>4.7488088e+00</flt> <flt>1.4959209e+01</flt>
<flt>-9.1034624e+00</flt> <flt>-1.8341170e+01</flt> <flt>-1.6739942e+01</flt>
<flt>-1.4732443e+01</flt> <flt>8.4486762e+00</flt> <flt>1.4998559e+01</flt>
<flt>3.1659525e+00</flt> <flt>5.8666757e+00</flt> <flt>1.4616245e+01</flt>
<flt>2.8569328e+01</flt> <flt>3.8271287e+00</flt> <flt>-2.9144430e+01</flt>
<flt>6.2798730e+01</flt> <flt>6.3374022e+00</flt> <flt>3.1790795e+01</flt>
<flt>6.7512746e+00</flt> <flt>2.4306590e+01</flt> <flt>4.5695209e+01</flt>
<flt>5.9385249e+01</flt> <flt>4.9614758e+00</flt> <flt>1.2215864e+01</flt>
<flt>5.1843016e+00</flt> <flt>9.9554394e+00</flt> <flt>4.7127961e-01</flt>
<flt>-2.3655561e+01</flt> <flt>4.5993509e+01</flt> <flt>-1.4080370e-01</flt>
<flt>1.5064256e+00</flt> <flt>4.8129538e+00</flt> <flt>1.0541367e+01</flt>
<flt>3.6347887e+02</flt> <flt>1.2632511e+02</flt> <flt>-3.2290432e+01</flt>
<flt>-1.0918650e+02</flt> <flt>4.6912991e+02</flt> <flt>3.1761205e+01</flt>
<flt>-1.8022124e+02</flt> <flt>4.0470202e+02</flt> <flt>1.0223750e+02</flt>
<flt>7.5259074e+02</flt> </cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>2</ind>
<ind>3</ind>
<ind>5</ind>
<ind>6</ind>
<ind>8</ind>
<ind>9</ind>
<ind>1</ind>
<ind>4</ind>
<ind>7</ind>
<ind>10</ind>
</original-index>

</coordinates>

<observations>

<distance> <from>4253</from> <to>4254</to>
   <obs>72.1500000000000057</obs> <adj>72.1371651508190155</adj> <stdev>0.0000000000000000</stdev>
   <qrr>0.287</qrr> <f>100.000</f> <std-residual>1.072</std-residual>
   <err-obs>-12.835</err-obs> <err-adj>-0.000</err-adj>
   </distance>
<distance> <from>4254</from> <to>4253</to>
   <obs>72.1500000000000057</obs> <adj>72.1371651508190155</adj> <stdev>0.0000000000000000</stdev>
   <qrr>0.287</qrr> <f>100.000</f> <std-residual>1.072</std-residual>
   <err-obs>-12.835</err-obs> <err-adj>-0.000</err-adj>
   </distance>
<direction> <from>4254</from> <to>4253</to>
   <obs>399.9990000000000236</obs> <adj>399.9991584448853814</adj> <stdev>19.0651217793567227</stdev>
   <qrr>0.270</qrr> <f>14.602</f> <std-residual>0.136</std-residual>
   <err-obs>5.853</err-obs> <err-adj>4.268</err-adj>
   </direction>
<distance> <from>4254</from> <to>4261</to>
   <obs>39.4799999999999969</obs> <adj>39.4762598089797692</adj> <stdev>7.0877645885918774</stdev>
   <qrr>0.169</qrr> <f>38.941</f> <std-residual>0.407</std-residual>
   <err-obs>-5.963</err-obs> <err-adj>-2.223</err-adj>
   </distance>
<direction> <from>4254</from> <to>4261</to>
   <obs>90.7710000000000008</obs> <adj>90.7708415551146572</adj> <stdev>19.0651217793567156</stdev>
   <qrr>0.270</qrr> <f>14.602</f> <std-residual>0.136</std-residual>
   <err-obs>-5.853</err-obs> <err-adj>-4.268</err-adj>
   </direction>
<distance> <from>4261</from> <to>4254</to>
   <obs>39.4900000000000020</obs> <adj>39.4762598089797692</adj> <stdev>7.0877645885918792</stdev>
   <qrr>0.169</qrr> <f>38.941</f> <std-residual>1.495</std-residual>
   <err-obs>-21.908</err-obs> <err-adj>-8.168</err-adj>
   </distance>
<direction> <from>4261</from> <to>4254</to>
   <obs>399.9990000000000236</obs> <adj>399.9990849094076566</adj> <stdev>20.5165997584176019</stdev>
   <qrr>0.155</qrr> <f>8.100</f> <std-residual>0.096</std-residual>
   <err-obs>5.462</err-obs> <err-adj>4.613</err-adj>
   </direction>
<distance> <from>4261</from> <to>4262</to>
   <obs>56.5499999999999972</obs> <adj>56.5408675316348805</adj> <stdev>7.0853356379388144</stdev>
   <qrr>0.178</qrr> <f>39.956</f> <std-residual>0.968</std-residual>
   <err-obs>-14.281</err-obs> <err-adj>-5.149</err-adj>
   </distance>
<direction> <from>4261</from> <to>4262</to>
   <obs>218.1870000000000118</obs> <adj>218.1869150905923789</adj> <stdev>20.5165997584175983</stdev>
   <qrr>0.155</qrr> <f>8.100</f> <std-residual>0.096</std-residual>
   <err-obs>-5.462</err-obs> <err-adj>-4.613</err-adj>
   </direction>
<distance> <from>4262</from> <to>4261</to>
   <obs>56.5499999999999972</obs> <adj>56.5408675316348805</adj> <stdev>7.0853356379388135</stdev>
   <qrr>0.178</qrr> <f>39.956</f> <std-residual>0.968</std-residual>
   <err-obs>-14.281</err-obs> <err-adj>-5.149</err-adj>
   </distance>
<direction> <from>4262</from> <to>4261</to>
   <obs>0.0000000000000000</obs> <adj>0.0001457675550202</adj> <stdev>21.7876466447037096</stdev>
   <qrr>0.048</qrr> <f>2.407</f> <std-residual>0.299</std-residual>
   </direction>
<distance> <from>4262</from> <to>4263</to>
   <obs>43.6400000000000006</obs> <adj>43.6363252123705649</adj> <stdev>7.0881168081705583</stdev>
   <qrr>0.172</qrr> <f>39.184</f> <std-residual>0.397</std-residual>
   <err-obs>-5.832</err-obs> <err-adj>-2.157</err-adj>
   </distance>
<direction> <from>4262</from> <to>4263</to>
   <obs>177.2969999999999686</obs> <adj>177.2968542324449572</adj> <stdev>21.7876466447037167</stdev>
   <qrr>0.048</qrr> <f>2.407</f> <std-residual>0.299</std-residual>
   </direction>
<distance> <from>4263</from> <to>4262</to>
   <obs>43.6499999999999986</obs> <adj>43.6363252123705649</adj> <stdev>7.0881168081705574</stdev>
   <qrr>0.172</qrr> <f>39.184</f> <std-residual>1.478</std-residual>
   <err-obs>-21.701</err-obs> <err-adj>-8.026</err-adj>
   </distance>
<direction> <from>4263</from> <to>4262</to>
   <obs>0.0000000000000000</obs> <adj>0.0000333767898990</adj> <stdev>22.2550820378317873</stdev>
   <qrr>0.006</qrr> <f>0.313</f> <std-residual>0.189</std-residual>
   </direction>
<distance> <from>4263</from> <to>4264</to>
   <obs>24.6999999999999993</obs> <adj>24.6964361872279454</adj> <stdev>7.0252769421578067</stdev>
   <qrr>0.164</qrr> <f>38.617</f> <std-residual>0.394</std-residual>
   <err-obs>-5.718</err-obs> <err-adj>-2.155</err-adj>
   </distance>
<direction> <from>4263</from> <to>4264</to>
   <obs>207.6939999999999884</obs> <adj>207.6939666232100876</adj> <stdev>22.2550820378317837</stdev>
   <qrr>0.006</qrr> <f>0.313</f> <std-residual>0.189</std-residual>
   </direction>
<distance> <from>4264</from> <to>4263</to>
   <obs>24.7100000000000009</obs> <adj>24.6964361872279454</adj> <stdev>7.0252769421578067</stdev>
   <qrr>0.164</qrr> <f>38.617</f> <std-residual>1.501</std-residual>
   <err-obs>-21.764</err-obs> <err-adj>-8.200</err-adj>
   </distance>

</observations>

</gama-local-adjustment>
