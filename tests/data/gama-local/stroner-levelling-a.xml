<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>Levelling - demo A </description>

<network-general-parameters
   gama-local-version="2.02"
   gama-local-algorithm="envelope"
   gama-local-compiler="g++ 6.3"
   axes-xy="sw"
   angles="right-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>7</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>7</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>1</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>0</distances>
   <directions>0</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>15</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>15</equations>
   <unknowns>7</unknowns>
   <degrees-of-freedom>8</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>3.3680920e+01</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>3.0000000e+00</apriori>
   <aposteriori>2.0518565e+00</aposteriori>
   <used>apriori</used>

   <probability>0.950</probability>
   <ratio>0.684</ratio>
   <lower>0.522</lower>
   <upper>1.480</upper>
   <passed/>

   <confidence-scale>1.9599640e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>51</id> <z>234.314500</z> </point>
</fixed>

<approximate>
   <point> <id>1</id> <Z>250.692400</Z> </point>
   <point> <id>11</id> <Z>249.811900</Z> </point>
   <point> <id>17</id> <Z>244.779200</Z> </point>
   <point> <id>32</id> <Z>253.631100</Z> </point>
   <point> <id>34</id> <Z>267.919900</Z> </point>
   <point> <id>38</id> <Z>268.293300</Z> </point>
   <point> <id>43</id> <Z>236.318800</Z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>1</id> <Z>250.6962377763539962</Z> </point>
   <point> <id>11</id> <Z>249.8106300937259903</Z> </point>
   <point> <id>17</id> <Z>244.7769807699725959</Z> </point>
   <point> <id>32</id> <Z>253.6317554477260785</Z> </point>
   <point> <id>34</id> <Z>267.9199288778169148</Z> </point>
   <point> <id>38</id> <Z>268.2926289418810484</Z> </point>
   <point> <id>43</id> <Z>236.3185878269286206</Z> </point>
</adjusted>

<orientation-shifts>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>7</dim> <band>6</band>
<flt>4.4203214e+00</flt> <flt>9.2101812e-01</flt> <flt>1.1569248e+00</flt>
<flt>3.2769408e-01</flt> <flt>4.8762949e-01</flt> <flt>1.8326204e+00</flt>
<flt>5.1496217e-01</flt> <flt>4.3906158e+00</flt> <flt>1.1856937e+00</flt>
<flt>3.3584275e-01</flt> <flt>4.9975523e-01</flt> <flt>1.4916998e+00</flt>
<flt>5.2776759e-01</flt> <flt>3.0058834e+00</flt> <flt>8.5140384e-01</flt>
<flt>1.2669427e+00</flt> <flt>7.2934725e-01</flt> <flt>1.3379576e+00</flt>
<flt>3.8741041e+00</flt> <flt>1.5980125e+00</flt> <flt>2.0658454e-01</flt>
<flt>1.6071008e+00</flt> <flt>4.1553895e+00</flt> <flt>3.0741085e-01</flt>
<flt>9.8283346e-01</flt> <flt>4.1981813e+00</flt> <flt>3.2464189e-01</flt>
<flt>3.7367776e+00</flt> </cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>3</ind>
<ind>1</ind>
<ind>4</ind>
<ind>6</ind>
<ind>5</ind>
<ind>2</ind>
<ind>7</ind>
</original-index>

</coordinates>

<observations>

<height-diff> <from>51</from> <to>11</to>
   <obs>15.4974000000000007</obs> <adj>15.4961300937259718</adj> <stdev>2.0953796353660077</stdev>
   <qrr>0.557</qrr> <f>31.674</f> <std-residual>0.567</std-residual>
   <err-obs>-2.382</err-obs> <err-adj>-1.112</err-adj>
   </height-diff>
<height-diff> <from>51</from> <to>38</to>
   <obs>33.9787999999999997</obs> <adj>33.9781289418810459</adj> <stdev>2.0489463844645162</stdev>
   <qrr>0.463</qrr> <f>29.140</f> <std-residual>0.329</std-residual>
   <err-obs>-1.348</err-obs> <err-adj>-0.677</err-adj>
   </height-diff>
<height-diff> <from>51</from> <to>1</to>
   <obs>16.3779000000000003</obs> <adj>16.3817377763539866</adj> <stdev>2.1024560402078269</stdev>
   <qrr>0.671</qrr> <f>34.987</f> <std-residual>1.562</std-residual>
   <err-obs>6.647</err-obs> <err-adj>2.810</err-adj>
   </height-diff>
<height-diff> <from>51</from> <to>17</to>
   <obs>10.4647000000000006</obs> <adj>10.4624807699725810</adj> <stdev>1.7337483696520983</stdev>
   <qrr>0.835</qrr> <f>46.549</f> <std-residual>0.810</std-residual>
   <err-obs>-3.107</err-obs> <err-adj>-0.888</err-adj>
   </height-diff>
<height-diff> <from>51</from> <to>34</to>
   <obs>33.6054000000000030</obs> <adj>33.6054288778169195</adj> <stdev>2.0384772504212689</stdev>
   <qrr>0.602</qrr> <f>34.126</f> <std-residual>0.012</std-residual>
   <err-obs>0.051</err-obs> <err-adj>0.022</err-adj>
   </height-diff>
<height-diff> <from>51</from> <to>32</to>
   <obs>19.3166000000000011</obs> <adj>19.3172554477260654</adj> <stdev>1.9682744000427923</stdev>
   <qrr>0.474</qrr> <f>30.995</f> <std-residual>0.317</std-residual>
   <err-obs>1.251</err-obs> <err-adj>0.596</err-adj>
   </height-diff>
<height-diff> <from>51</from> <to>43</to>
   <obs>2.0043000000000002</obs> <adj>2.0040878269286204</adj> <stdev>1.9330746386964162</stdev>
   <qrr>0.554</qrr> <f>34.542</f> <std-residual>0.095</std-residual>
   <err-obs>-0.371</err-obs> <err-adj>-0.159</err-adj>
   </height-diff>
<height-diff> <from>11</from> <to>38</to>
   <obs>18.4828000000000010</obs> <adj>18.4819988481550723</adj> <stdev>2.3675720520959578</stdev>
   <qrr>0.699</qrr> <f>31.362</f> <std-residual>0.319</std-residual>
   <err-obs>-1.515</err-obs> <err-adj>-0.714</err-adj>
   </height-diff>
<height-diff> <from>38</from> <to>1</to>
   <obs>-17.5950999999999986</obs> <adj>-17.5963911655270593</adj> <stdev>2.2255924647213519</stdev>
   <qrr>0.422</qrr> <f>24.753</f> <std-residual>0.663</std-residual>
   <err-obs>-2.977</err-obs> <err-adj>-1.685</err-adj>
   </height-diff>
<height-diff> <from>1</from> <to>17</to>
   <obs>-5.9218000000000002</obs> <adj>-5.9192570063814038</adj> <stdev>2.2610518077115613</stdev>
   <qrr>0.720</qrr> <f>33.590</f> <std-residual>0.999</std-residual>
   <err-obs>4.549</err-obs> <err-adj>2.006</err-adj>
   </height-diff>
<height-diff> <from>17</from> <to>34</to>
   <obs>23.1418999999999997</obs> <adj>23.1429481078443402</adj> <stdev>2.1511363266185315</stdev>
   <qrr>0.580</qrr> <f>31.445</f> <std-residual>0.459</std-residual>
   <err-obs>1.977</err-obs> <err-adj>0.929</err-adj>
   </height-diff>
<height-diff> <from>34</from> <to>32</to>
   <obs>-14.2891999999999992</obs> <adj>-14.2881734300908541</adj> <stdev>2.1985151135845098</stdev>
   <qrr>0.505</qrr> <f>28.208</f> <std-residual>0.482</std-residual>
   <err-obs>2.118</err-obs> <err-adj>1.092</err-adj>
   </height-diff>
<height-diff> <from>32</from> <to>43</to>
   <obs>-17.3146999999999984</obs> <adj>-17.3131676207974472</adj> <stdev>2.0968261782589011</stdev>
   <qrr>0.407</qrr> <f>26.161</f> <std-residual>0.800</std-residual>
   <err-obs>3.370</err-obs> <err-adj>1.837</err-adj>
   </height-diff>
<height-diff> <from>11</from> <to>17</to>
   <obs>-5.0328999999999997</obs> <adj>-5.0336493237533899</adj> <stdev>2.2416761331469104</stdev>
   <qrr>0.672</qrr> <f>32.625</f> <std-residual>0.305</std-residual>
   <err-obs>-1.372</err-obs> <err-adj>-0.623</err-adj>
   </height-diff>
<height-diff> <from>17</from> <to>43</to>
   <obs>-8.4571000000000005</obs> <adj>-8.4583929430439611</adj> <stdev>2.0166174196250259</stdev>
   <qrr>0.415</qrr> <f>27.807</f> <std-residual>0.669</std-residual>
   <err-obs>-2.700</err-obs> <err-adj>-1.407</err-adj>
   </height-diff>

</observations>

</gama-local-adjustment>
