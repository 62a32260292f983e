<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
# Octave simulated data

Ax =   0; Ay =   0; Az = 100;
Bx = 400; By =   0; Bz = 150;
Cx =   0; Cy = 300; Cz = 200;
Zx = 400; Zy = 300; Zz = 160;

dZA = sqrt((Zx - Ax)^2 + (Zy - Ay)^2);
dirZA = atan2((Zy - Ay),(Zx - Ax))/pi*200;

zenithZA = atan2((Zz     - Az    ),dZA)/pi*200 + 100
zenithZA = atan2((Zz+1.0 - Az    ),dZA)/pi*200 + 100
zenithZA = atan2((Zz     - Az-1.5),dZA)/pi*200 + 100
zenithZA = atan2((Zz+1.4 - Az-1.1),dZA)/pi*200 + 100

sAZ = sqrt((Zx - Ax)^2 + (Zy - Ay)^2 + (Zz     - Az    )^2)
sAZ = sqrt((Zx - Ax)^2 + (Zy - Ay)^2 + (Zz     - Az-2.1)^2)
sAZ = sqrt((Zx - Ax)^2 + (Zy - Ay)^2 + (Zz+2.2 - Az    )^2)
sAZ = sqrt((Zx - Ax)^2 + (Zy - Ay)^2 + (Zz+2.4 - Az-2.3)^2)
</description>

<network-general-parameters
   gama-local-version="2.16.3"
   gama-local-algorithm="envelope"
   gama-local-compiler="GNU C/C++ 11.2"
   axes-xy="en"
   angles="right-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>1</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>3</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>3</distances>
   <directions>3</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>1</h-diffs>
   <z-angles>4</z-angles>
   <s-dists>4</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>15</equations>
   <unknowns>4</unknowns>
   <degrees-of-freedom>11</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>1.3303357e-18</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>3.4776373e-10</aposteriori>
   <used>apriori</used>

   <probability>0.950</probability>
   <!-- no test for apriori standard deviation -->
   <ratio>1.000</ratio>
   <lower>0.000</lower>
   <upper>0.000</upper>
   <failed/>

   <confidence-scale>1.9599640e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>A</id> <x>0.000000</x> <y>0.000000</y> <z>100.000000</z> </point>
   <point> <id>B</id> <x>400.000000</x> <y>0.000000</y> <z>150.000000</z> </point>
   <point> <id>C</id> <x>0.000000</x> <y>300.000000</y> <z>200.000000</z> </point>
</fixed>

<approximate>
   <point> <id>Z</id> <x>400.000000</x> <y>300.000000</y> <z>160.000000</z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>Z</id> <x>400.0000000000000000</x> <y>300.0000000000000000</y> <z>159.9999999999999147</z> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>Z</id> <approx>200.000000</approx> <adj>200.000000</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>4</dim> <band>3</band>
<flt>1.1627547e+01</flt> <flt>-1.0029340e+01</flt> <flt>6.9578586e-02</flt>
<flt>-1.9911735e+01</flt> <flt>1.7477995e+01</flt> <flt>5.2183940e-02</flt>
<flt>2.4854935e+01</flt> <flt>2.6369265e+00</flt> <flt>-2.1532342e-02</flt>
<flt>5.2780115e+01</flt> </cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>3</ind>
<ind>4</ind>
<ind>1</ind>
<ind>2</ind>
</original-index>

</coordinates>

<observations>

<height-diff> <from>A</from> <to>Z</to>
   <obs>60.0000000000000000</obs> <adj>59.9999999999999218</adj> <stdev>1.6238616047855363</stdev>
   <qrr>0.014</qrr> <f>18.807</f> <std-residual>0.000</std-residual>
   <err-obs>-0.000</err-obs> <err-adj>-0.000</err-adj>
   </height-diff>
<direction> <from>Z</from> <to>C</to>
   <obs>0.0000000000000000</obs> <adj>0.0000000000000010</adj> <stdev>4.2351716694890502</stdev>
   <qrr>0.181</qrr> <f>29.414</f> <std-residual>0.000</std-residual>
   <err-obs>0.000</err-obs> <err-adj>0.000</err-adj>
   </direction>
<direction> <from>Z</from> <to>A</to>
   <obs>40.9665529398266912</obs> <adj>40.9665529398266912</adj> <stdev>3.5002344551270004</stdev>
   <qrr>0.237</qrr> <f>41.663</f> <std-residual>0.000</std-residual>
   <err-obs>0.000</err-obs> <err-adj>0.000</err-adj>
   </direction>
<direction> <from>Z</from> <to>B</to>
   <obs>100.0000000000000000</obs> <adj>100.0000000000000000</adj> <stdev>4.5423380787976280</stdev>
   <qrr>0.154</qrr> <f>24.294</f> <std-residual>0.000</std-residual>
   <err-obs>-0.000</err-obs> <err-adj>-0.000</err-adj>
   </direction>
<distance> <from>Z</from> <to>B</to>
   <obs>300.0000000000000000</obs> <adj>300.0000000000000000</adj> <stdev>4.1806692203510618</stdev>
   <qrr>0.075</qrr> <f>16.387</f> <std-residual>0.000</std-residual>
   <err-obs>0.000</err-obs> <err-adj>0.000</err-adj>
   </distance>
<distance> <from>Z</from> <to>A</to>
   <obs>500.0000000000000000</obs> <adj>500.0000000000000000</adj> <stdev>2.0262137171957155</stdev>
   <qrr>0.209</qrr> <f>59.476</f> <std-residual>0.000</std-residual>
   <err-obs>0.000</err-obs> <err-adj>0.000</err-adj>
   </distance>
<distance> <from>Z</from> <to>C</to>
   <obs>400.0000000000000000</obs> <adj>400.0000000000000000</adj> <stdev>3.4099188990005818</stdev>
   <qrr>0.134</qrr> <f>31.802</f> <std-residual>0.000</std-residual>
   <err-obs>0.000</err-obs> <err-adj>0.000</err-adj>
   </distance>
<zenith-angle> <from>Z</from> <to>A</to>
   <obs>107.6030815695898895</obs><adj>107.6030815695899179</adj> <stdev>2.0529425366302263</stdev>
   <qrr>0.448</qrr> <f>70.672</f> <std-residual>0.000</std-residual>
   <err-obs>0.000</err-obs> <err-adj>0.000</err-adj>
   </zenith-angle>
<zenith-angle> <from>Z</from> <to>A</to>
   <obs>107.6030815695899605</obs><adj>107.6030815695899179</adj> <stdev>2.0529425366302263</stdev>
   <qrr>0.448</qrr> <f>70.672</f> <std-residual>0.000</std-residual>
   <err-obs>-0.000</err-obs> <err-adj>-0.000</err-adj>
   </zenith-angle>
<zenith-angle> <from>Z</from> <to>A</to>
   <obs>107.6030815695898752</obs><adj>107.6030815695899179</adj> <stdev>2.0529425366302263</stdev>
   <qrr>0.448</qrr> <f>70.672</f> <std-residual>0.000</std-residual>
   <err-obs>0.000</err-obs> <err-adj>0.000</err-adj>
   </zenith-angle>
<zenith-angle> <from>Z</from> <to>A</to>
   <obs>107.6030815695898895</obs><adj>107.6030815695899179</adj> <stdev>2.0529425366302263</stdev>
   <qrr>0.448</qrr> <f>70.672</f> <std-residual>0.000</std-residual>
   <err-obs>0.000</err-obs> <err-adj>0.000</err-adj>
   </zenith-angle>
<slope-distance> <from>A</from> <to>Z</to>
   <obs>503.5871324805668792</obs> <adj>503.5871324805668792</adj> <stdev>2.0261469435269333</stdev>
   <qrr>0.599</qrr> <f>74.673</f> <std-residual>0.000</std-residual>
   <err-obs>-0.000</err-obs> <err-adj>-0.000</err-adj>
   </slope-distance>
<slope-distance> <from>A</from> <to>Z</to>
   <obs>503.5871324805668792</obs> <adj>503.5871324805668792</adj> <stdev>2.0261469435269333</stdev>
   <qrr>0.599</qrr> <f>74.673</f> <std-residual>0.000</std-residual>
   <err-obs>-0.000</err-obs> <err-adj>-0.000</err-adj>
   </slope-distance>
<slope-distance> <from>A</from> <to>Z</to>
   <obs>503.5871324805668223</obs> <adj>503.5871324805668792</adj> <stdev>2.0261469435269333</stdev>
   <qrr>0.599</qrr> <f>74.673</f> <std-residual>0.000</std-residual>
   <err-obs>0.000</err-obs> <err-adj>0.000</err-adj>
   </slope-distance>
<slope-distance> <from>A</from> <to>Z</to>
   <obs>503.5871324805668792</obs> <adj>503.5871324805668792</adj> <stdev>2.0261469435269333</stdev>
   <qrr>0.599</qrr> <f>74.673</f> <std-residual>0.000</std-residual>
   <err-obs>-0.000</err-obs> <err-adj>-0.000</err-adj>
   </slope-distance>

</observations>

</gama-local-adjustment>
