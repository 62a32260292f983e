<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>vyrovnani site, zdrojovy soubor automaticky generovan programem KOKES</description>

<network-general-parameters
   gama-local-version="2.07"
   gama-local-algorithm="envelope"
   gama-local-compiler="GNU C/C++ 7.4"
   axes-xy="sw"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>0</count-xyz> <count-xy>22</count-xy> <count-z>0</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>0</count-xyz> <count-xy>7</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>56</distances>
   <directions>68</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>0</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>124</equations>
   <unknowns>68</unknowns>
   <degrees-of-freedom>56</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>1.1983731e+05</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+01</apriori>
   <aposteriori>4.6259614e+01</aposteriori>
   <used>aposteriori</used>

   <probability>0.950</probability>
   <ratio>4.626</ratio>
   <lower>0.815</lower>
   <upper>1.184</upper>
   <failed/>

   <confidence-scale>2.0032407e+00</confidence-scale>
</standard-deviation>

</network-processing-summary>

<coordinates>

<fixed>
   <point> <id>164000000509</id> <x>1074002.685000</x> <y>756844.876000</y> </point>
   <point> <id>164000000513</id> <x>1074335.361000</x> <y>757355.882000</y> </point>
   <point> <id>000921030280</id> <x>1074287.810000</x> <y>757251.410000</y> </point>
   <point> <id>000921030350</id> <x>1075766.380000</x> <y>757949.450000</y> </point>
   <point> <id>000921032150</id> <x>1074593.480000</x> <y>757371.140000</y> </point>
   <point> <id>000921032160</id> <x>1074680.660000</x> <y>756499.600000</y> </point>
   <point> <id>000921032161</id> <x>1074530.810000</x> <y>756993.590000</y> </point>
</fixed>

<approximate>
   <point> <id>4340</id> <x>1074133.271460</x> <y>756965.917239</y> </point>
   <point> <id>4341</id> <x>1074226.782958</x> <y>757022.647638</y> </point>
   <point> <id>4342</id> <x>1074021.261338</x> <y>757013.928199</y> </point>
   <point> <id>4343</id> <x>1074013.126781</x> <y>756936.887454</y> </point>
   <point> <id>4344</id> <x>1074038.573794</x> <y>756854.013286</y> </point>
   <point> <id>4345</id> <x>1074153.192081</x> <y>756839.708914</y> </point>
   <point> <id>4347</id> <x>1074084.090992</x> <y>756762.589881</y> </point>
   <point> <id>4360</id> <x>1074245.384878</x> <y>756796.118949</y> </point>
   <point> <id>4361</id> <x>1074330.866031</x> <y>756717.578449</y> </point>
   <point> <id>4362</id> <x>1074361.287657</x> <y>756717.936546</y> </point>
   <point> <id>4363</id> <x>1074252.270303</x> <y>756628.145751</y> </point>
   <point> <id>4364</id> <x>1074238.132837</x> <y>756657.092181</y> </point>
   <point> <id>4365</id> <x>1074227.019083</x> <y>756679.641492</y> </point>
   <point> <id>4366</id> <x>1074201.643259</x> <y>756708.254597</y> </point>
   <point> <id>4367</id> <x>1074164.549424</x> <y>756729.545426</y> </point>
   <point> <id>4368</id> <x>1074146.576102</x> <y>756804.896177</y> </point>
   <point> <id>4422</id> <x>1074312.941924</x> <y>757117.951504</y> </point>
   <point> <id>4424</id> <x>1074316.286695</x> <y>757009.770361</y> </point>
   <point> <id>4425</id> <x>1074420.613873</x> <y>756683.118615</y> </point>
   <point> <id>4426</id> <x>1074446.428601</x> <y>756819.638645</y> </point>
   <point> <id>4427</id> <x>1074460.002191</x> <y>756720.872476</y> </point>
   <point> <id>4428</id> <x>1074476.052009</x> <y>756998.587801</y> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>4340</id> <x>1074133.2714246511459351</x> <y>756965.9172467938624322</y> </point>
   <point> <id>4341</id> <x>1074226.7829360265750438</x> <y>757022.6476481539430097</y> </point>
   <point> <id>4342</id> <x>1074021.2613079464063048</x> <y>757013.9282116629183292</y> </point>
   <point> <id>4343</id> <x>1074013.1267448661383241</x> <y>756936.8874646470649168</y> </point>
   <point> <id>4344</id> <x>1074038.5737528977915645</x> <y>756854.0132971884449944</y> </point>
   <point> <id>4345</id> <x>1074153.1920570728834718</x> <y>756839.7089233744191006</y> </point>
   <point> <id>4347</id> <x>1074084.0909856376238167</x> <y>756762.5898801530711353</y> </point>
   <point> <id>4360</id> <x>1074245.3848416712135077</x> <y>756796.1189558266196400</y> </point>
   <point> <id>4361</id> <x>1074330.8660079268738627</x> <y>756717.5784535226412117</y> </point>
   <point> <id>4362</id> <x>1074361.2876461409032345</x> <y>756717.9365516353864223</y> </point>
   <point> <id>4363</id> <x>1074252.2702854634262621</x> <y>756628.1457547458121553</y> </point>
   <point> <id>4364</id> <x>1074238.1328200139105320</x> <y>756657.0921825789846480</y> </point>
   <point> <id>4365</id> <x>1074227.0190660576336086</x> <y>756679.6414922488620505</y> </point>
   <point> <id>4366</id> <x>1074201.6432447964325547</x> <y>756708.2545954339439049</y> </point>
   <point> <id>4367</id> <x>1074164.5494130949955434</x> <y>756729.5454231615876779</y> </point>
   <point> <id>4368</id> <x>1074146.5760970150586218</x> <y>756804.8961734927725047</y> </point>
   <point> <id>4422</id> <x>1074312.9419196587987244</x> <y>757117.9515081283170730</y> </point>
   <point> <id>4424</id> <x>1074316.2866872244048864</x> <y>757009.7703665782464668</y> </point>
   <point> <id>4425</id> <x>1074420.6138691089581698</x> <y>756683.1186197292990983</y> </point>
   <point> <id>4426</id> <x>1074446.4285930551122874</x> <y>756819.6386456858599558</y> </point>
   <point> <id>4427</id> <x>1074460.0021874425001442</x> <y>756720.8724801790667698</y> </point>
   <point> <id>4428</id> <x>1074476.0520051745697856</x> <y>756998.5878052499610931</y> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>4422</id> <approx>334.151308</approx> <adj>334.151307</adj> </orientation>
   <orientation> <id>4424</id> <approx>339.482573</approx> <adj>339.482572</adj> </orientation>
   <orientation> <id>4341</id> <approx>390.904240</approx> <adj>390.904238</adj> </orientation>
   <orientation> <id>4340</id> <approx>34.716014</approx> <adj>34.716011</adj> </orientation>
   <orientation> <id>4344</id> <approx>55.294450</approx> <adj>55.294447</adj> </orientation>
   <orientation> <id>4344</id> <approx>118.963350</approx> <adj>118.963348</adj> </orientation>
   <orientation> <id>4362</id> <approx>361.823670</approx> <adj>361.823670</adj> </orientation>
   <orientation> <id>4425</id> <approx>166.217358</approx> <adj>166.217357</adj> </orientation>
   <orientation> <id>4426</id> <approx>340.221966</approx> <adj>340.221965</adj> </orientation>
   <orientation> <id>4428</id> <approx>324.769546</approx> <adj>324.769546</adj> </orientation>
   <orientation> <id>4343</id> <approx>93.300456</approx> <adj>93.300453</adj> </orientation>
   <orientation> <id>4342</id> <approx>374.218250</approx> <adj>374.218246</adj> </orientation>
   <orientation> <id>4361</id> <approx>152.690604</approx> <adj>152.690606</adj> </orientation>
   <orientation> <id>4363</id> <approx>54.099724</approx> <adj>54.099726</adj> </orientation>
   <orientation> <id>4364</id> <approx>328.922767</approx> <adj>328.922768</adj> </orientation>
   <orientation> <id>4365</id> <approx>329.152774</approx> <adj>329.152773</adj> </orientation>
   <orientation> <id>4366</id> <approx>346.186732</approx> <adj>346.186731</adj> </orientation>
   <orientation> <id>4367</id> <approx>366.827618</approx> <adj>366.827616</adj> </orientation>
   <orientation> <id>4347</id> <approx>375.191375</approx> <adj>375.191373</adj> </orientation>
   <orientation> <id>4360</id> <approx>171.876581</approx> <adj>171.876585</adj> </orientation>
   <orientation> <id>4345</id> <approx>192.095864</approx> <adj>192.095866</adj> </orientation>
   <orientation> <id>000921030280</id> <approx>330.651152</approx> <adj>330.651151</adj> </orientation>
   <orientation> <id>000921032161</id> <approx>318.745566</approx> <adj>318.745566</adj> </orientation>
   <orientation> <id>164000000509</id> <approx>15.871946</approx> <adj>15.871944</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>68</dim> <band>67</band>
<flt>2.2867236e+02</flt> <flt>9.7352043e+00</flt> <flt>1.5935177e+02</flt>
<flt>-5.8721450e+01</flt> <flt>1.9145888e+02</flt> <flt>6.6508345e+01</flt>
<flt>1.5226271e+02</flt> <flt>4.1080700e+01</flt> <flt>1.1290317e+02</flt>
<flt>1.1634297e+01</flt> <flt>8.8462958e+01</flt> <flt>-2.9689898e+01</flt>
<flt>-1.4374671e+01</flt> <flt>-2.5349895e+01</flt> <flt>5.8357946e+01</flt>
<flt>-4.5606736e+01</flt> <flt>3.0477812e+01</flt> <flt>-4.5368713e+01</flt>
<flt>3.5109973e+01</flt> <flt>-4.6671245e+01</flt> <flt>5.9559715e+00</flt>
<flt>-5.5945913e+01</flt> <flt>7.5697237e+00</flt> <flt>-5.5517391e+01</flt>
<flt>8.3977936e+00</flt> <flt>-5.5377161e+01</flt> <flt>5.5958558e+00</flt>
<flt>-5.0272161e+01</flt> <flt>-3.7466747e+00</flt> <flt>-4.1665583e+01</flt>
<flt>-6.5605651e+00</flt> <flt>-3.6891091e+01</flt> <flt>2.8396411e+01</flt>
<flt>-3.1591288e+01</flt> <flt>4.4407349e+01</flt> <flt>-4.8336414e+01</flt>
<flt>1.9860916e+01</flt> <flt>-3.5478515e+01</flt> <flt>1.3763702e+01</flt>
<flt>-2.1437102e+01</flt> <flt>1.8034692e+01</flt> <flt>-3.3573230e+01</flt>
<flt>8.0903886e+00</flt> <flt>-1.9402403e+00</flt> <flt>6.4687000e+01</flt>
<flt>5.1953322e+00</flt> <flt>-8.7130504e+01</flt> <flt>-2.5661815e+02</flt>
<flt>-3.3707577e+02</flt> <flt>-2.8916849e+02</flt> <flt>2.6013776e-01</flt>
<flt>3.0794476e+01</flt> <flt>2.3428382e+01</flt> <flt>1.2559115e+01</flt>
<flt>-3.1907686e+02</flt> <flt>-2.4719398e+02</flt> <flt>-6.4011978e+01</flt>
<flt>-4.6763746e+01</flt> <flt>-2.6375740e+01</flt> <flt>-2.0934137e+01</flt>
<flt>-3.1685154e+01</flt> <flt>-6.1396280e+01</flt> <flt>-1.1758567e+02</flt>
<flt>-1.3632368e+02</flt> <flt>-2.0642399e+02</flt> <flt>2.0682134e+01</flt>
<flt>4.6190178e+00</flt> <flt>-2.1965337e+02</flt> <flt>1.5475735e+02</flt>
<flt>-3.9674489e+01</flt> <flt>1.4421685e+02</flt> <flt>-4.8177190e+01</flt>
<flt>1.0942436e+02</flt> <flt>-2.1681199e+01</flt> <flt>7.7620287e+01</flt>
<flt>2.2394180e+01</flt> <flt>2.4382601e+01</flt> <flt>1.1735807e+01</flt>
<flt>5.7557200e+01</flt> <flt>2.2966729e+01</flt> <flt>3.4737174e+01</flt>
<flt>7.3659071e+00</flt> <flt>7.4915874e+01</flt> <flt>4.4504024e+00</flt>
<flt>8.3113385e+01</flt> <flt>-2.1265534e+01</flt> <flt>8.1639148e+01</flt>
<flt>1.5432486e+01</flt> <flt>8.8789904e+01</flt> <flt>1.5422015e+01</flt>
<flt>8.4756004e+01</flt> <flt>1.5054820e+01</flt> <flt>8.0545722e+01</flt>
<flt>1.5848055e+01</flt> <flt>7.2140359e+01</flt> <flt>2.0505422e+01</flt>
<flt>6.0164235e+01</flt> <flt>1.0025607e+01</flt> <flt>5.3850818e+01</flt>
<flt>-9.8218706e+00</flt> <flt>6.0162186e+01</flt> <flt>-1.7523051e+01</flt>
<flt>1.3202424e+02</flt> <flt>-1.3550150e+01</flt> <flt>6.7619396e+01</flt>
<flt>-6.3050961e+00</flt> <flt>3.6304333e+01</flt> <flt>-9.0052293e+00</flt>
<flt>6.2877714e+01</flt> <flt>-3.4678384e+00</flt> <flt>1.9065230e+00</flt>
<flt>-3.2834011e+01</flt> <flt>-4.5734388e+01</flt> <flt>1.6979655e+01</flt>
<flt>2.8420083e+02</flt> <flt>3.5945505e+02</flt> <flt>2.2667166e+02</flt>
<flt>-5.3988698e+01</flt> <flt>-7.6638165e+01</flt> <flt>-3.3074546e+01</flt>
<flt>-1.2816306e+01</flt> <flt>2.1931389e+02</flt> <flt>2.9041372e+02</flt>
<flt>7.2819105e+00</flt> <flt>2.9621334e+01</flt> <flt>4.5323192e+01</flt>
<flt>6.9216653e+01</flt> <flt>1.0152669e+02</flt> <flt>1.4270161e+02</flt>
<flt>1.9473637e+02</flt> <flt>5.4296104e+01</flt> <flt>1.3023275e+02</flt>
<flt>1.3888878e+00</flt> <flt>-6.1109485e+00</flt> <flt>2.6768486e+02</flt>
<flt>2.7312142e+02</flt> <flt>-4.2545069e+01</flt> <flt>1.3969955e+02</flt>
<flt>2.3144243e+01</flt> <flt>1.0302447e+02</flt> <flt>1.9862928e+01</flt>
<flt>6.6982413e+01</flt> <flt>7.1369394e-01</flt> <flt>5.7129084e+01</flt>
<flt>-3.2967531e+01</flt> <flt>-1.4522989e+01</flt> <flt>-2.4389277e+01</flt>
<flt>4.0459274e+01</flt> <flt>-4.4060598e+01</flt> <flt>2.3409138e+01</flt>
<flt>-4.1409803e+01</flt> <flt>3.8234851e+01</flt> <flt>-4.2304789e+01</flt>
<flt>3.9867273e+00</flt> <flt>-5.2828176e+01</flt> <flt>4.8612124e+00</flt>
<flt>-5.2623725e+01</flt> <flt>5.3360705e+00</flt> <flt>-5.2531979e+01</flt>
<flt>2.7402267e+00</flt> <flt>-4.7978471e+01</flt> <flt>-5.4882968e+00</flt>
<flt>-4.0062236e+01</flt> <flt>-6.8104596e+00</flt> <flt>-3.5780448e+01</flt>
<flt>4.5995368e+01</flt> <flt>-3.3172652e+01</flt> <flt>6.8949438e+01</flt>
<flt>-3.6704812e+01</flt> <flt>2.1157400e+01</flt> <flt>-3.1639585e+01</flt>
<flt>1.5279704e+01</flt> <flt>-1.9795954e+01</flt> <flt>1.9793814e+01</flt>
<flt>-3.0216966e+01</flt> <flt>9.0460883e+00</flt> <flt>-2.0015658e+00</flt>
<flt>9.7710997e+01</flt> <flt>-3.3073436e+01</flt> <flt>-2.6088025e+02</flt>
<flt>-3.8115888e+02</flt> <flt>-3.4585664e+02</flt> <flt>-2.5247479e+02</flt>
<flt>-1.5643552e+01</flt> <flt>2.2993300e+01</flt> <flt>2.2365260e+01</flt>
<flt>1.2850324e+01</flt> <flt>-2.9558825e+02</flt> <flt>-2.7903211e+02</flt>
<flt>-3.7547055e+01</flt> <flt>-2.7503152e+01</flt> <flt>-1.4557481e+01</flt>
<flt>-1.4888961e+01</flt> <flt>-2.9594136e+01</flt> <flt>-6.1106931e+01</flt>
<flt>-1.1605716e+02</flt> <flt>-7.9822850e+01</flt> <flt>-1.4900884e+02</flt>
<flt>3.6622756e+01</flt> <flt>4.5194681e+00</flt> <flt>-2.1166496e+02</flt>
<flt>2.3361134e+02</flt> <flt>-9.9521128e+01</flt> <flt>6.9251038e+01</flt>
<flt>-5.4988999e+01</flt> <flt>4.4327204e+01</flt> <flt>7.5407053e-02</flt>
<flt>2.4504652e+01</flt> <flt>-7.2847681e+00</flt> <flt>7.9297999e+01</flt>
<flt>2.8834290e+01</flt> <flt>4.8757681e+01</flt> <flt>-6.4314118e+00</flt>
<flt>1.1182318e+02</flt> <flt>-4.4191246e+00</flt> <flt>1.3118185e+02</flt>
<flt>-3.4429462e+01</flt> <flt>1.2991263e+02</flt> <flt>1.4885703e+01</flt>
<flt>1.3381637e+02</flt> <flt>1.4580444e+01</flt> <flt>1.2546763e+02</flt>
<flt>1.4275703e+01</flt> <flt>1.1714850e+02</flt> <flt>1.6095759e+01</flt>
<flt>1.0313280e+02</flt> <flt>2.3845997e+01</flt> <flt>8.4981770e+01</flt>
<flt>1.1133419e+01</flt> <flt>7.4901327e+01</flt> <flt>-1.4758507e+01</flt>
<flt>1.0246600e+02</flt> <flt>-2.4979036e+01</flt> <flt>2.2711975e+02</flt>
<flt>-2.1829775e+01</flt> <flt>1.0759184e+02</flt> <flt>-1.0287879e+01</flt>
<flt>5.7822050e+01</flt> <flt>-1.4631864e+01</flt> <flt>1.0008231e+02</flt>
<flt>-5.6766003e+00</flt> <flt>3.0567307e+00</flt> <flt>-4.9112842e+01</flt>
<flt>-5.7633003e+01</flt> <flt>1.8419996e+02</flt> <flt>4.7712622e+02</flt>
<flt>4.6932057e+02</flt> <flt>3.4878794e+02</flt> <flt>-8.3720550e+01</flt>
<flt>-1.2137387e+02</flt> <flt>-5.2722131e+01</flt> <flt>-2.0529992e+01</flt>
<flt>3.6462802e+02</flt> <flt>4.1467453e+02</flt> <flt>4.4904860e+01</flt>
<flt>7.3031773e+01</flt> <flt>8.8941577e+01</flt> <flt>1.1609592e+02</flt>
<flt>1.5451431e+02</flt> <flt>2.0413720e+02</flt> <flt>2.6636045e+02</flt>
<flt>1.3574055e+02</flt> <flt>2.4024178e+02</flt> <flt>4.1803416e+00</flt>
<flt>-9.7567863e+00</flt> <flt>3.5461948e+02</flt> <flt>4.4808086e+02</flt>
<flt>9.7925331e+01</flt> <flt>2.7756197e+02</flt> <flt>2.2664145e+01</flt>
<flt>1.3710955e+02</flt> <flt>5.3878002e+00</flt> <flt>1.0950861e+02</flt>
<flt>-8.3036094e+01</flt> <flt>-3.0273799e+01</flt> <flt>-4.8010040e+01</flt>
<flt>6.5264345e+01</flt> <flt>-1.0925391e+02</flt> <flt>2.3300952e+01</flt>
<flt>-9.6945779e+01</flt> <flt>4.1742357e+01</flt> <flt>-9.6705112e+01</flt>
<flt>-6.5621564e+00</flt> <flt>-1.1216692e+02</flt> <flt>-5.1064173e+00</flt>
<flt>-1.0960501e+02</flt> <flt>-4.0271602e+00</flt> <flt>-1.0712759e+02</flt>
<flt>-7.0721764e+00</flt> <flt>-9.7007479e+01</flt> <flt>-1.8860477e+01</flt>
<flt>-8.0899742e+01</flt> <flt>-1.3825739e+01</flt> <flt>-7.2303323e+01</flt>
<flt>2.6179783e+01</flt> <flt>-4.7246609e+01</flt> <flt>4.1812731e+01</flt>
<flt>-8.6982776e+01</flt> <flt>2.4729800e+01</flt> <flt>-7.7898655e+01</flt>
<flt>1.4786577e+01</flt> <flt>-4.3540033e+01</flt> <flt>1.9921994e+01</flt>
<flt>-7.2882708e+01</flt> <flt>8.5142389e+00</flt> <flt>-2.8729204e+00</flt>
<flt>6.3599356e+01</flt> <flt>2.1839710e+01</flt> <flt>-5.5005951e+01</flt>
<flt>-2.2672974e+02</flt> <flt>-4.1110442e+02</flt> <flt>-6.7247039e+02</flt>
<flt>4.0041559e+01</flt> <flt>8.1071016e+01</flt> <flt>4.2404590e+01</flt>
<flt>1.8956008e+01</flt> <flt>-1.1758958e+03</flt> <flt>-1.2791171e+03</flt>
<flt>-5.7240192e+01</flt> <flt>-5.7142348e+01</flt> <flt>-5.0159382e+01</flt>
<flt>-6.3051696e+01</flt> <flt>-9.7224023e+01</flt> <flt>-1.5576759e+02</flt>
<flt>-2.4750832e+02</flt> <flt>-1.8601181e+02</flt> <flt>-3.8423079e+02</flt>
<flt>1.5923560e+01</flt> <flt>8.0549422e+00</flt> <flt>-3.9792492e+02</flt>
<flt>2.8004309e+02</flt> <flt>1.8938943e+01</flt> <flt>1.2026126e+02</flt>
<flt>2.0503523e+01</flt> <flt>9.2400529e+00</flt> <flt>1.5042876e+01</flt>
<flt>5.2498558e+00</flt> <flt>4.8345791e+00</flt> <flt>8.0701461e+00</flt>
<flt>7.1855061e+00</flt> <flt>1.0804554e+01</flt> <flt>-4.4810254e-01</flt>
<flt>2.2266625e+01</flt> <flt>-5.6593932e+00</flt> <flt>2.2097649e+01</flt>
<flt>2.9853821e+00</flt> <flt>2.2361381e+01</flt> <flt>2.8394306e+00</flt>
<flt>2.0941284e+01</flt> <flt>2.7211317e+00</flt> <flt>1.9539524e+01</flt>
<flt>2.9305864e+00</flt> <flt>1.7182315e+01</flt> <flt>4.1203839e+00</flt>
<flt>1.4137453e+01</flt> <flt>1.8703320e+00</flt> <flt>1.2448249e+01</flt>
<flt>2.3661861e+00</flt> <flt>2.4695671e+01</flt> <flt>1.2874468e+00</flt>
<flt>5.9662222e+01</flt> <flt>-3.7592016e+00</flt> <flt>1.8086726e+01</flt>
<flt>-1.6846277e+00</flt> <flt>9.7153379e+00</flt> <flt>-2.4782102e+00</flt>
<flt>1.6750278e+01</flt> <flt>-9.0859095e-01</flt> <flt>5.0910114e-01</flt>
<flt>-2.2112841e+00</flt> <flt>-3.8034937e+01</flt> <flt>-7.8867300e+01</flt>
<flt>-1.7419825e+01</flt> <flt>9.7753360e+01</flt> <flt>-6.2302368e+01</flt>
<flt>-1.9318029e+01</flt> <flt>-2.1600558e+01</flt> <flt>-9.0167461e+00</flt>
<flt>-3.4438558e+00</flt> <flt>-3.6797466e+02</flt> <flt>-6.9575040e+02</flt>
<flt>9.7224399e+00</flt> <flt>1.4181788e+01</flt> <flt>1.6643939e+01</flt>
<flt>2.0903376e+01</flt> <flt>2.6959075e+01</flt> <flt>3.4791859e+01</flt>
<flt>4.4605615e+01</flt> <flt>1.4172908e+01</flt> <flt>-7.5837889e+00</flt>
<flt>6.4649085e+00</flt> <flt>-1.6379282e+00</flt> <flt>5.8542580e+01</flt>
<flt>2.1857198e+02</flt> <flt>5.2571132e+00</flt> <flt>1.3526875e+02</flt>
<flt>1.7864425e+01</flt> <flt>1.0464856e+02</flt> <flt>-3.4907788e+01</flt>
<flt>-1.3763647e+01</flt> <flt>-2.5277038e+01</flt> <flt>6.6296192e+01</flt>
<flt>-5.2872105e+01</flt> <flt>3.1073070e+01</flt> <flt>-4.8721118e+01</flt>
<flt>3.2177766e+01</flt> <flt>-4.9881212e+01</flt> <flt>6.5589043e+00</flt>
<flt>-5.7957970e+01</flt> <flt>8.1549300e+00</flt> <flt>-5.6897806e+01</flt>
<flt>8.9138300e+00</flt> <flt>-5.6161651e+01</flt> <flt>6.0722825e+00</flt>
<flt>-5.0593173e+01</flt> <flt>-3.2338870e+00</flt> <flt>-4.1743262e+01</flt>
<flt>-5.9953459e+00</flt> <flt>-3.6750581e+01</flt> <flt>1.9284409e+01</flt>
<flt>-2.6293126e+01</flt> <flt>3.1252189e+01</flt> <flt>-4.3932747e+01</flt>
<flt>1.8483894e+01</flt> <flt>-3.8531552e+01</flt> <flt>1.2355237e+01</flt>
<flt>-2.2692244e+01</flt> <flt>1.6325824e+01</flt> <flt>-3.6280053e+01</flt>
<flt>7.2215500e+00</flt> <flt>-1.8737302e+00</flt> <flt>4.6264378e+01</flt>
<flt>1.8090677e+01</flt> <flt>-6.0070593e+00</flt> <flt>-7.9675829e+01</flt>
<flt>-2.2169646e+02</flt> <flt>-3.8108017e+02</flt> <flt>9.9480629e+00</flt>
<flt>3.6390193e+01</flt> <flt>2.4032964e+01</flt> <flt>1.2202257e+01</flt>
<flt>-5.1394185e+02</flt> <flt>-4.6159282e+02</flt> <flt>-6.8110293e+01</flt>
<flt>-5.1695492e+01</flt> <flt>-3.1507541e+01</flt> <flt>-2.5797194e+01</flt>
<flt>-3.5703405e+01</flt> <flt>-6.3747818e+01</flt> <flt>-1.1689641e+02</flt>
<flt>-1.5882684e+02</flt> <flt>-2.5661933e+02</flt> <flt>1.3205943e+01</flt>
<flt>4.6681721e+00</flt> <flt>-2.1385460e+02</flt> <flt>1.3198844e+02</flt>
<flt>2.5380866e+01</flt> <flt>1.2762012e+01</flt> <flt>1.8953388e+01</flt>
<flt>1.3322858e+01</flt> <flt>8.4856225e+00</flt> <flt>1.0398458e+01</flt>
<flt>1.2472896e+01</flt> <flt>1.5825649e+01</flt> <flt>6.4081328e+00</flt>
<flt>1.9671366e+01</flt> <flt>-1.9973158e+00</flt> <flt>1.8964975e+01</flt>
<flt>8.6365921e+00</flt> <flt>2.2980033e+01</flt> <flt>8.5362891e+00</flt>
<flt>2.2877845e+01</flt> <flt>8.1786688e+00</flt> <flt>2.2634500e+01</flt>
<flt>7.9162480e+00</flt> <flt>2.1010919e+01</flt> <flt>8.6108754e+00</flt>
<flt>1.7922191e+01</flt> <flt>4.3425963e+00</flt> <flt>1.6517582e+01</flt>
<flt>2.9690992e+00</flt> <flt>1.4385237e+01</flt> <flt>2.7884668e+00</flt>
<flt>3.6094963e+01</flt> <flt>-1.6616502e+00</flt> <flt>1.6007555e+01</flt>
<flt>-1.7198890e-01</flt> <flt>8.2950063e+00</flt> <flt>-4.8449797e-01</flt>
<flt>1.4779441e+01</flt> <flt>-2.0467792e-02</flt> <flt>3.3228845e-01</flt>
<flt>1.4094919e+00</flt> <flt>-2.7758435e+01</flt> <flt>-8.8053955e+01</flt>
<flt>-9.5749800e+01</flt> <flt>1.1742668e+02</flt> <flt>-4.0315020e+00</flt>
<flt>-1.8619169e+01</flt> <flt>-1.9849582e+01</flt> <flt>-7.1429786e+00</flt>
<flt>-2.3049526e+00</flt> <flt>-1.3405055e+02</flt> <flt>-1.5960561e+02</flt>
<flt>-7.4703258e+00</flt> <flt>-3.0457373e-02</flt> <flt>6.7574274e+00</flt>
<flt>1.6023994e+01</flt> <flt>2.7963681e+01</flt> <flt>4.3006914e+01</flt>
<flt>6.2343733e+01</flt> <flt>-5.0701283e+00</flt> <flt>-2.2436655e+00</flt>
<flt>5.2315080e+00</flt> <flt>-1.2699169e+00</flt> <flt>8.9175951e+01</flt>
<flt>1.3058366e+02</flt> <flt>3.1928667e+01</flt> <flt>9.7163128e+01</flt>
<flt>2.0936702e+01</flt> <flt>5.5315695e+00</flt> <flt>1.4268487e+00</flt>
<flt>6.6273762e+01</flt> <flt>1.2860939e+01</flt> <flt>3.9352468e+01</flt>
<flt>7.7598533e+00</flt> <flt>2.0605553e+01</flt> <flt>4.9810846e+00</flt>
<flt>2.1486833e+01</flt> <flt>5.6429163e+00</flt> <flt>2.3219668e+01</flt>
<flt>4.9579490e+00</flt> <flt>2.3599676e+01</flt> <flt>3.6785483e+00</flt>
<flt>2.1059708e+01</flt> <flt>3.8952297e+00</flt> <flt>1.4814099e+01</flt>
<flt>4.2081331e+00</flt> <flt>3.1462220e+00</flt> <flt>4.9499343e+00</flt>
<flt>1.2443115e+01</flt> <flt>-1.9669288e+00</flt> <flt>2.0256159e+01</flt>
<flt>6.9702207e+00</flt> <flt>1.0930240e+01</flt> <flt>7.4747388e+00</flt>
<flt>9.3384688e+00</flt> <flt>1.7130756e+00</flt> <flt>1.1878675e+01</flt>
<flt>6.4852437e+00</flt> <flt>5.6109387e+00</flt> <flt>-6.9046441e-01</flt>
<flt>2.7776312e+01</flt> <flt>6.9991647e+00</flt> <flt>1.4383945e+01</flt>
<flt>2.3845027e+01</flt> <flt>4.9544595e+00</flt> <flt>-4.1219019e+01</flt>
<flt>-2.6188915e+01</flt> <flt>-1.5992867e+01</flt> <flt>2.4105613e+00</flt>
<flt>4.2066611e+00</flt> <flt>-1.9013666e+01</flt> <flt>-2.9996114e+01</flt>
<flt>-7.9432575e+01</flt> <flt>-4.4556743e+01</flt> <flt>-9.5692616e+00</flt>
<flt>1.7465417e+01</flt> <flt>3.5738963e+01</flt> <flt>4.3440047e+01</flt>
<flt>3.5894406e+01</flt> <flt>-1.2424567e+02</flt> <flt>-1.0546435e+02</flt>
<flt>1.1123332e+01</flt> <flt>6.8545915e-01</flt> <flt>2.5960549e+00</flt>
<flt>1.7810635e+01</flt> <flt>2.3227142e+01</flt> <flt>3.0005897e+01</flt>
<flt>1.3859249e+01</flt> <flt>1.5651435e+01</flt> <flt>1.8631062e+01</flt>
<flt>3.1531711e+01</flt> <flt>1.5041897e+01</flt> <flt>2.6894813e+01</flt>
<flt>7.1416043e-01</flt> <flt>2.5474072e+01</flt> <flt>1.6107001e+01</flt>
<flt>3.2810035e+01</flt> <flt>1.6155724e+01</flt> <flt>3.3181620e+01</flt>
<flt>1.5604154e+01</flt> <flt>3.3235205e+01</flt> <flt>1.4852893e+01</flt>
<flt>3.1304563e+01</flt> <flt>1.5125200e+01</flt> <flt>2.7002971e+01</flt>
<flt>7.3764509e+00</flt> <flt>2.5226330e+01</flt> <flt>1.1005364e-01</flt>
<flt>1.0441858e+01</flt> <flt>3.2732756e-01</flt> <flt>2.4712113e+01</flt>
<flt>-2.1888118e-01</flt> <flt>2.2326432e+01</flt> <flt>1.3046129e+00</flt>
<flt>1.1208450e+01</flt> <flt>1.4031094e+00</flt> <flt>2.0634221e+01</flt>
<flt>8.6975116e-01</flt> <flt>3.2568781e-01</flt> <flt>-1.0760611e+00</flt>
<flt>-2.2127331e+00</flt> <flt>1.7317586e+01</flt> <flt>6.1668101e+01</flt>
<flt>1.2349837e+02</flt> <flt>1.1055125e+02</flt> <flt>-2.2471544e+01</flt>
<flt>-2.7350614e+01</flt> <flt>-8.7968389e+00</flt> <flt>-2.3265613e+00</flt>
<flt>1.0426783e+02</flt> <flt>9.2242738e+01</flt> <flt>-2.4947368e+01</flt>
<flt>-1.0344519e+01</flt> <flt>3.9204848e+00</flt> <flt>2.1304367e+01</flt>
<flt>4.2096740e+01</flt> <flt>6.6944057e+01</flt> <flt>9.7552320e+01</flt>
<flt>-1.7847820e+01</flt> <flt>2.8552355e+01</flt> <flt>1.9131028e+00</flt>
<flt>-1.5568231e+00</flt> <flt>1.3800709e+02</flt> <flt>3.1314853e+02</flt>
<flt>-2.4680152e+01</flt> <flt>2.1358094e+01</flt> <flt>-4.8499875e-01</flt>
<flt>2.1148510e+02</flt> <flt>-2.1218452e+01</flt> <flt>1.2512258e+02</flt>
<flt>-6.9490042e+00</flt> <flt>5.7242186e+01</flt> <flt>-1.2352332e+01</flt>
<flt>8.5300401e+01</flt> <flt>-1.2449629e+01</flt> <flt>8.5715148e+01</flt>
<flt>-7.9489649e+00</flt> <flt>8.3091221e+01</flt> <flt>-4.8773879e+00</flt>
<flt>7.1697755e+01</flt> <flt>7.9313554e-01</flt> <flt>5.0513710e+01</flt>
<flt>4.5483240e+00</flt> <flt>1.4819602e+01</flt> <flt>9.1721551e+00</flt>
<flt>1.6437825e+01</flt> <flt>-7.6339848e+00</flt> <flt>2.8225192e+01</flt>
<flt>-2.2662814e+00</flt> <flt>3.1763245e+01</flt> <flt>-8.2074365e-01</flt>
<flt>2.5040599e+01</flt> <flt>-6.1878268e+00</flt> <flt>3.2492764e+01</flt>
<flt>-1.5818458e+00</flt> <flt>1.4864386e+01</flt> <flt>-2.2615738e+00</flt>
<flt>3.9607410e+01</flt> <flt>2.8199215e+01</flt> <flt>2.9681507e+00</flt>
<flt>-6.6690246e+00</flt> <flt>-1.4280034e+01</flt> <flt>-6.1029771e+01</flt>
<flt>-2.5378852e+01</flt> <flt>-1.2301431e+01</flt> <flt>1.6345000e+01</flt>
<flt>1.4227948e+01</flt> <flt>-4.3213542e+01</flt> <flt>-5.1141912e+01</flt>
<flt>-1.6656097e+02</flt> <flt>-9.3462071e+01</flt> <flt>-1.0591554e+01</flt>
<flt>5.2238838e+01</flt> <flt>9.3876300e+01</flt> <flt>1.1181882e+02</flt>
<flt>9.8390402e+01</flt> <flt>-2.5727958e+02</flt> <flt>-1.8316566e+02</flt>
<flt>1.3820646e+01</flt> <flt>3.4777998e+00</flt> <flt>2.8233975e+01</flt>
<flt>1.3457665e+02</flt> <flt>3.2611272e+01</flt> <flt>4.8455511e+01</flt>
<flt>-3.0432638e+00</flt> <flt>1.5085171e+02</flt> <flt>2.0547831e+01</flt>
<flt>1.1711246e+02</flt> <flt>-1.7416945e+01</flt> <flt>1.1288626e+02</flt>
<flt>2.4481606e+01</flt> <flt>1.2577992e+02</flt> <flt>2.6414831e+01</flt>
<flt>1.1934844e+02</flt> <flt>2.6978935e+01</flt> <flt>1.1229351e+02</flt>
<flt>2.7992005e+01</flt> <flt>1.0051404e+02</flt> <flt>3.2475536e+01</flt>
<flt>8.4237565e+01</flt> <flt>1.4109648e+01</flt> <flt>7.5781845e+01</flt>
<flt>-7.1027347e+00</flt> <flt>3.6618463e+01</flt> <flt>-1.0680784e+01</flt>
<flt>7.9774929e+01</flt> <flt>-1.2185566e+01</flt> <flt>9.5520379e+01</flt>
<flt>-3.3797813e+00</flt> <flt>5.0013267e+01</flt> <flt>-5.5724868e+00</flt>
<flt>8.8621003e+01</flt> <flt>-1.6119163e+00</flt> <flt>2.1974106e+00</flt>
<flt>-1.9779416e+01</flt> <flt>-7.3132992e+00</flt> <flt>7.1876971e+01</flt>
<flt>1.9278356e+02</flt> <flt>3.2809082e+02</flt> <flt>4.5993905e+02</flt>
<flt>-8.3457278e+01</flt> <flt>-1.1151223e+02</flt> <flt>-4.3242031e+01</flt>
<flt>-1.4993919e+01</flt> <flt>4.0716817e+02</flt> <flt>3.7364658e+02</flt>
<flt>-4.7529341e+01</flt> <flt>3.3276193e+00</flt> <flt>4.3808670e+01</flt>
<flt>9.1827270e+01</flt> <flt>1.4719281e+02</flt> <flt>2.0939024e+02</flt>
<flt>2.7841008e+02</flt> <flt>5.0434886e+01</flt> <flt>3.4517847e+02</flt>
<flt>-1.9073511e-01</flt> <flt>-7.8799557e+00</flt> <flt>3.6300119e+02</flt>
<flt>1.9826887e+02</flt> <flt>-8.2318317e+01</flt> <flt>4.2069277e+01</flt>
<flt>3.4995433e+01</flt> <flt>6.3640149e+01</flt> <flt>2.7426457e+01</flt>
<flt>1.8500253e+01</flt> <flt>2.7616076e+01</flt> <flt>1.0842908e+02</flt>
<flt>5.6447762e+01</flt> <flt>1.1297106e+02</flt> <flt>4.2323175e+01</flt>
<flt>1.1779998e+02</flt> <flt>2.8341174e+01</flt> <flt>1.3316242e+02</flt>
<flt>3.4585346e+00</flt> <flt>1.6502806e+02</flt> <flt>-2.7462901e+01</flt>
<flt>1.7382143e+02</flt> <flt>-4.6210197e+01</flt> <flt>-2.6948905e-01</flt>
<flt>1.1723875e+01</flt> <flt>7.4986477e-01</flt> <flt>2.7641597e+01</flt>
<flt>1.0368487e+01</flt> <flt>2.8670776e+01</flt> <flt>9.4422408e+00</flt>
<flt>1.2574728e+01</flt> <flt>1.2306105e+01</flt> <flt>2.6649274e+01</flt>
<flt>5.6217632e+00</flt> <flt>-2.7409515e-01</flt> <flt>-5.6210781e-01</flt>
<flt>9.1919885e+00</flt> <flt>1.8324085e+01</flt> <flt>6.4808181e+01</flt>
<flt>1.4947826e+02</flt> <flt>1.5593655e+02</flt> <flt>-7.8677125e+00</flt>
<flt>-3.2672845e+01</flt> <flt>-5.3146618e+00</flt> <flt>1.4908851e+00</flt>
<flt>1.3940448e+02</flt> <flt>1.2577865e+02</flt> <flt>4.7336704e+01</flt>
<flt>5.9649170e+01</flt> <flt>4.4344751e+01</flt> <flt>6.5174073e+01</flt>
<flt>1.2328434e+02</flt> <flt>2.2101419e+02</flt> <flt>3.6788193e+02</flt>
<flt>5.9096140e+01</flt> <flt>9.1039780e+01</flt> <flt>1.7858420e+00</flt>
<flt>-9.1858553e-01</flt> <flt>3.3210921e+02</flt> <flt>2.0151251e+02</flt>
<flt>-7.5714432e-01</flt> <flt>6.5775104e+01</flt> <flt>-6.5577487e+00</flt>
<flt>7.2624987e+01</flt> <flt>-1.8920897e+01</flt> <flt>6.9820163e+01</flt>
<flt>1.5987393e+01</flt> <flt>1.1986611e+02</flt> <flt>6.5484666e-01</flt>
<flt>1.5904285e+02</flt> <flt>-1.6281397e+01</flt> <flt>1.9669651e+02</flt>
<flt>-3.8692991e+01</flt> <flt>2.2096652e+02</flt> <flt>-5.8207637e+01</flt>
<flt>2.2487076e+02</flt> <flt>-1.0500593e+02</flt> <flt>2.3502142e+02</flt>
<flt>-5.8594037e+00</flt> <flt>2.2848101e+01</flt> <flt>-9.3465854e+00</flt>
<flt>4.8353070e+01</flt> <flt>-1.2241652e+01</flt> <flt>5.7300482e+01</flt>
<flt>-5.7559141e+00</flt> <flt>3.0868129e+01</flt> <flt>-8.2907361e+00</flt>
<flt>5.3178521e+01</flt> <flt>-3.1530118e+00</flt> <flt>1.6514295e+00</flt>
<flt>-1.6025705e+01</flt> <flt>-9.4411461e+00</flt> <flt>3.9566767e+01</flt>
<flt>1.1037260e+02</flt> <flt>1.9849484e+02</flt> <flt>2.1052253e+02</flt>
<flt>-5.3726207e+01</flt> <flt>-6.6621828e+01</flt> <flt>-2.8586260e+01</flt>
<flt>-1.1122301e+01</flt> <flt>1.9127673e+02</flt> <flt>1.7922400e+02</flt>
<flt>-4.1900149e+01</flt> <flt>-7.1850207e+01</flt> <flt>-5.2171929e+01</flt>
<flt>-1.2894141e+01</flt> <flt>5.2624146e+01</flt> <flt>1.5969143e+02</flt>
<flt>3.4140028e+02</flt> <flt>5.1579473e+01</flt> <flt>1.3756141e+02</flt>
<flt>-1.4343907e+00</flt> <flt>-5.2409743e+00</flt> <flt>3.5614808e+02</flt>
<flt>3.2902620e+02</flt> <flt>-7.2083488e+01</flt> <flt>2.0781329e+02</flt>
<flt>-1.7385350e+01</flt> <flt>9.0784984e+01</flt> <flt>-2.2450426e+01</flt>
<flt>1.6539945e+02</flt> <flt>-3.1427776e+01</flt> <flt>1.5949926e+02</flt>
<flt>-1.9476452e+01</flt> <flt>1.5036980e+02</flt> <flt>-9.1551611e+00</flt>
<flt>1.2724851e+02</flt> <flt>2.5924199e+00</flt> <flt>9.0648462e+01</flt>
<flt>8.7190681e+00</flt> <flt>3.0080972e+01</flt> <flt>1.6949217e+01</flt>
<flt>1.8190896e+01</flt> <flt>-9.0924028e+00</flt> <flt>3.2620849e+01</flt>
<flt>-3.6692148e+00</flt> <flt>5.1326973e+01</flt> <flt>-2.3732724e+00</flt>
<flt>3.9731804e+01</flt> <flt>-1.0401700e+01</flt> <flt>5.2009624e+01</flt>
<flt>-3.0854769e+00</flt> <flt>2.3471353e+01</flt> <flt>-3.6054650e+00</flt>
<flt>4.5978901e+01</flt> <flt>4.7546256e+01</flt> <flt>-1.6173901e+00</flt>
<flt>-1.1983628e+01</flt> <flt>1.1960605e+01</flt> <flt>7.6576588e+00</flt>
<flt>-9.4480459e+00</flt> <flt>-1.1511114e+01</flt> <flt>2.7443224e+01</flt>
<flt>2.2825102e+01</flt> <flt>8.4933016e+00</flt> <flt>-4.7387030e+00</flt>
<flt>-1.4226846e+02</flt> <flt>-5.9832052e+01</flt> <flt>4.6472095e+01</flt>
<flt>1.2501159e+02</flt> <flt>1.7515155e+02</flt> <flt>1.9567029e+02</flt>
<flt>1.8039850e+02</flt> <flt>-1.5242834e+02</flt> <flt>-4.7709543e+01</flt>
<flt>1.5182816e+01</flt> <flt>5.6236394e+00</flt> <flt>9.5420699e+01</flt>
<flt>2.5776874e+02</flt> <flt>3.9801097e+00</flt> <flt>1.9731065e+02</flt>
<flt>-4.0274657e+01</flt> <flt>1.9240967e+02</flt> <flt>1.4183784e+01</flt>
<flt>1.9598640e+02</flt> <flt>1.7190196e+01</flt> <flt>1.7968645e+02</flt>
<flt>1.9234909e+01</flt> <flt>1.6308794e+02</flt> <flt>2.2819083e+01</flt>
<flt>1.4113507e+02</flt> <flt>3.1667701e+01</flt> <flt>1.1569819e+02</flt>
<flt>1.1071760e+01</flt> <flt>1.0110964e+02</flt> <flt>-1.1881872e+01</flt>
<flt>5.3670740e+01</flt> <flt>-1.8111299e+01</flt> <flt>1.1553668e+02</flt>
<flt>-2.6428845e+01</flt> <flt>1.6123062e+02</flt> <flt>-1.0457446e+01</flt>
<flt>8.5506652e+01</flt> <flt>-1.5489719e+01</flt> <flt>1.4981791e+02</flt>
<flt>-5.5628752e+00</flt> <flt>4.1359789e+00</flt> <flt>-3.2331464e+01</flt>
<flt>-1.2168311e+01</flt> <flt>1.1544575e+02</flt> <flt>2.6052348e+02</flt>
<flt>3.9313065e+02</flt> <flt>5.3177931e+02</flt> <flt>-1.3039793e+02</flt>
<flt>-1.8445964e+02</flt> <flt>-7.5830695e+01</flt> <flt>-2.7968591e+01</flt>
<flt>4.7586537e+02</flt> <flt>4.4762642e+02</flt> <flt>-2.6369619e+00</flt>
<flt>6.6817443e+01</flt> <flt>1.1367881e+02</flt> <flt>1.6860475e+02</flt>
<flt>2.3032080e+02</flt> <flt>2.9577865e+02</flt> <flt>3.6000039e+02</flt>
<flt>2.5287722e+02</flt> <flt>5.4849246e+02</flt> <flt>-1.6354086e+00</flt>
<flt>-1.3944594e+01</flt> <flt>4.3099432e+02</flt> <flt>2.8005243e+02</flt>
<flt>-2.9151339e+01</flt> <flt>1.1975241e+02</flt> <flt>-2.8098028e+01</flt>
<flt>2.6707644e+02</flt> <flt>-6.6279317e+01</flt> <flt>2.4614805e+02</flt>
<flt>-4.4033859e+01</flt> <flt>2.2472118e+02</flt> <flt>-2.2328811e+01</flt>
<flt>1.8496147e+02</flt> <flt>-2.9972834e+00</flt> <flt>1.3125326e+02</flt>
<flt>5.6079281e+00</flt> <flt>4.7231352e+01</flt> <flt>1.7677545e+01</flt>
<flt>1.7828926e+01</flt> <flt>-8.9623781e+00</flt> <flt>3.3581588e+01</flt>
<flt>-3.3036857e+00</flt> <flt>6.9335245e+01</flt> <flt>8.7555620e-01</flt>
<flt>5.2711045e+01</flt> <flt>-1.1784434e+01</flt> <flt>6.9774899e+01</flt>
<flt>4.1686844e-01</flt> <flt>3.0950156e+01</flt> <flt>-4.6955793e+00</flt>
<flt>4.7456350e+01</flt> <flt>6.5319262e+01</flt> <flt>-2.4130152e+00</flt>
<flt>-1.0723928e+01</flt> <flt>4.1690306e+01</flt> <flt>8.3019350e+01</flt>
<flt>3.9756652e+01</flt> <flt>-7.4136117e+00</flt> <flt>3.6642303e+01</flt>
<flt>2.9922978e+01</flt> <flt>6.7165298e+01</flt> <flt>4.7945081e+01</flt>
<flt>9.1565901e+01</flt> <flt>1.2881919e+02</flt> <flt>2.1120689e+02</flt>
<flt>2.6268016e+02</flt> <flt>2.8426102e+02</flt> <flt>2.7862222e+02</flt>
<flt>2.4691750e+02</flt> <flt>1.3069592e+02</flt> <flt>1.0790150e+02</flt>
<flt>1.4871871e+01</flt> <flt>7.1898707e+00</flt> <flt>1.5356779e+02</flt>
<flt>2.7139613e+02</flt> <flt>-6.7386890e+01</flt> <flt>2.6830512e+02</flt>
<flt>-3.9107556e+00</flt> <flt>2.4946506e+02</flt> <flt>-2.0548562e+00</flt>
<flt>2.2193678e+02</flt> <flt>5.6781886e-01</flt> <flt>1.9508680e+02</flt>
<flt>6.3385636e+00</flt> <flt>1.6299193e+02</flt> <flt>1.9493970e+01</flt>
<flt>1.3007530e+02</flt> <flt>2.3378289e+00</flt> <flt>1.0968013e+02</flt>
<flt>-1.5661381e+01</flt> <flt>6.5586754e+01</flt> <flt>-2.4163905e+01</flt>
<flt>1.4007980e+02</flt> <flt>-4.2632796e+01</flt> <flt>2.2350828e+02</flt>
<flt>-1.9529836e+01</flt> <flt>1.1967947e+02</flt> <flt>-2.7805023e+01</flt>
<flt>2.0803858e+02</flt> <flt>-1.0748888e+01</flt> <flt>6.1867338e+00</flt>
<flt>-4.2287952e+01</flt> <flt>-1.7456012e+01</flt> <flt>1.5327581e+02</flt>
<flt>2.9155146e+02</flt> <flt>3.7447830e+02</flt> <flt>4.3685106e+02</flt>
<flt>-1.6217982e+02</flt> <flt>-2.5003147e+02</flt> <flt>-1.0786745e+02</flt>
<flt>-4.1563027e+01</flt> <flt>4.0420361e+02</flt> <flt>3.9732340e+02</flt>
<flt>1.2635115e+02</flt> <flt>1.9228767e+02</flt> <flt>2.2340330e+02</flt>
<flt>2.6181746e+02</flt> <flt>3.0503768e+02</flt> <flt>3.4718164e+02</flt>
<flt>3.7753049e+02</flt> <flt>3.4014354e+02</flt> <flt>4.5406539e+02</flt>
<flt>-3.0502262e+00</flt> <flt>-2.0007166e+01</flt> <flt>4.0164034e+02</flt>
<flt>1.7803058e+02</flt> <flt>-6.5539567e+01</flt> <flt>1.0698104e+02</flt>
<flt>-7.8996083e+01</flt> <flt>9.8586256e+01</flt> <flt>-6.4992118e+01</flt>
<flt>8.9742419e+01</flt> <flt>-5.1370789e+01</flt> <flt>7.2649003e+01</flt>
<flt>-3.7149449e+01</flt> <flt>4.7915099e+01</flt> <flt>-2.6634079e+01</flt>
<flt>1.7546074e+01</flt> <flt>-1.7511604e+01</flt> <flt>2.8282553e+01</flt>
<flt>-2.5778958e+01</flt> <flt>5.2600782e+01</flt> <flt>-3.2619208e+01</flt>
<flt>1.0279647e+02</flt> <flt>-2.0784693e+01</flt> <flt>7.7318862e+01</flt>
<flt>-2.8633683e+01</flt> <flt>1.0223839e+02</flt> <flt>-2.0202457e+01</flt>
<flt>4.5403572e+01</flt> <flt>-7.3290296e+00</flt> <flt>7.5991529e+01</flt>
<flt>1.0024427e+02</flt> <flt>-2.3962478e+01</flt> <flt>-9.4899420e+01</flt>
<flt>-9.2620123e+01</flt> <flt>-7.5014562e+01</flt> <flt>5.2309309e+01</flt>
<flt>9.4104757e+00</flt> <flt>6.2323785e+01</flt> <flt>4.6826319e+01</flt>
<flt>-7.8357982e+01</flt> <flt>-8.4953301e+01</flt> <flt>3.9916566e+00</flt>
<flt>8.6494552e+00</flt> <flt>3.8003608e+01</flt> <flt>5.2098777e+01</flt>
<flt>5.1664717e+01</flt> <flt>3.8546247e+01</flt> <flt>1.4358360e+01</flt>
<flt>-2.0750982e+01</flt> <flt>-5.6825034e+01</flt> <flt>2.1585692e+01</flt>
<flt>1.2241079e+01</flt> <flt>-3.8175729e+01</flt> <flt>2.6958104e+02</flt>
<flt>4.8888825e+00</flt> <flt>2.4157389e+02</flt> <flt>4.1788375e+00</flt>
<flt>2.1512459e+02</flt> <flt>5.0117968e+00</flt> <flt>1.8969519e+02</flt>
<flt>8.9086619e+00</flt> <flt>1.5848181e+02</flt> <flt>2.0670270e+01</flt>
<flt>1.2610127e+02</flt> <flt>3.0351735e+00</flt> <flt>1.0612541e+02</flt>
<flt>-1.6632442e+01</flt> <flt>6.5572014e+01</flt> <flt>-2.5508362e+01</flt>
<flt>1.3920047e+02</flt> <flt>-4.0732360e+01</flt> <flt>2.2641560e+02</flt>
<flt>-1.8523440e+01</flt> <flt>1.2091384e+02</flt> <flt>-2.6081074e+01</flt>
<flt>2.1113002e+02</flt> <flt>-1.0252391e+01</flt> <flt>6.1584936e+00</flt>
<flt>-4.4080716e+01</flt> <flt>-1.5192750e+01</flt> <flt>1.5430392e+02</flt>
<flt>2.8857616e+02</flt> <flt>3.6601529e+02</flt> <flt>4.2287787e+02</flt>
<flt>-1.3505309e+02</flt> <flt>-2.4705547e+02</flt> <flt>-1.0739274e+02</flt>
<flt>-4.1287789e+01</flt> <flt>3.9226039e+02</flt> <flt>3.8710998e+02</flt>
<flt>1.8276561e+02</flt> <flt>2.3441880e+02</flt> <flt>2.5388109e+02</flt>
<flt>2.8099253e+02</flt> <flt>3.1354178e+02</flt> <flt>3.4629894e+02</flt>
<flt>3.6989031e+02</flt> <flt>3.5369627e+02</flt> <flt>4.4404525e+02</flt>
<flt>-3.9474813e+00</flt> <flt>-2.0072793e+01</flt> <flt>3.9064527e+02</flt>
<flt>4.6538939e+02</flt> <flt>3.4817120e+01</flt> <flt>4.1590424e+02</flt>
<flt>4.9259846e+01</flt> <flt>3.7256167e+02</flt> <flt>6.6334497e+01</flt>
<flt>3.0182095e+02</flt> <flt>7.4450507e+01</flt> <flt>2.1660967e+02</flt>
<flt>6.6328177e+01</flt> <flt>7.0967746e+01</flt> <flt>7.1316647e+01</flt>
<flt>1.1276928e+01</flt> <flt>1.7014544e+00</flt> <flt>2.3185813e+01</flt>
<flt>1.5752050e+01</flt> <flt>6.3165976e+01</flt> <flt>3.0052843e+01</flt>
<flt>4.8534112e+01</flt> <flt>4.1589112e+00</flt> <flt>6.4797313e+01</flt>
<flt>2.8350882e+01</flt> <flt>2.8390839e+01</flt> <flt>-3.7347305e+00</flt>
<flt>3.1812125e+01</flt> <flt>6.1094516e+01</flt> <flt>1.4255083e+01</flt>
<flt>2.9189999e+01</flt> <flt>1.1339191e+02</flt> <flt>1.2914760e+02</flt>
<flt>7.2035547e+01</flt> <flt>-2.7508212e+01</flt> <flt>2.3339006e+01</flt>
<flt>2.3758315e+01</flt> <flt>1.1162401e+02</flt> <flt>9.3939979e+01</flt>
<flt>3.9585096e+02</flt> <flt>7.0663635e+02</flt> <flt>7.7341003e+02</flt>
<flt>7.9235779e+02</flt> <flt>7.6380166e+02</flt> <flt>6.8893947e+02</flt>
<flt>5.6371345e+02</flt> <flt>2.2990623e+02</flt> <flt>1.2248766e+02</flt>
<flt>1.0685331e+01</flt> <flt>4.3947722e+00</flt> <flt>3.3149083e+02</flt>
<flt>4.1533961e+02</flt> <flt>5.5123997e+01</flt> <flt>3.6685686e+02</flt>
<flt>6.8263477e+01</flt> <flt>3.1575337e+02</flt> <flt>7.5142631e+01</flt>
<flt>2.6568001e+02</flt> <flt>7.6183247e+01</flt> <flt>2.1711664e+02</flt>
<flt>1.0007200e+01</flt> <flt>1.8845740e+02</flt> <flt>-1.7475205e+01</flt>
<flt>6.5769104e+01</flt> <flt>-2.8223750e+01</flt> <flt>1.3853461e+02</flt>
<flt>-4.9877907e+01</flt> <flt>1.9576976e+02</flt> <flt>-2.5959550e+01</flt>
<flt>1.0691468e+02</flt> <flt>-3.6536000e+01</flt> <flt>1.8185025e+02</flt>
<flt>-1.4498257e+01</flt> <flt>6.2061286e+00</flt> <flt>-4.7961618e+01</flt>
<flt>-3.1296524e+01</flt> <flt>1.3610210e+02</flt> <flt>3.0096935e+02</flt>
<flt>4.4192613e+02</flt> <flt>4.9547159e+02</flt> <flt>-1.8007626e+02</flt>
<flt>-2.2497623e+02</flt> <flt>-1.0179438e+02</flt> <flt>-4.1558566e+01</flt>
<flt>4.5506946e+02</flt> <flt>4.3856847e+02</flt> <flt>-8.4925531e+01</flt>
<flt>-5.9783204e+01</flt> <flt>1.6676850e+02</flt> <flt>3.7052002e+02</flt>
<flt>5.4329987e+02</flt> <flt>6.6625921e+02</flt> <flt>6.9883169e+02</flt>
<flt>2.1611500e+02</flt> <flt>4.2084540e+02</flt> <flt>-4.6897746e+00</flt>
<flt>-1.8766487e+01</flt> <flt>6.0350245e+02</flt> <flt>4.3095520e+02</flt>
<flt>-2.7206035e+01</flt> <flt>3.9203294e+02</flt> <flt>2.8542251e+00</flt>
<flt>3.2193357e+02</flt> <flt>2.7448276e+01</flt> <flt>2.2988962e+02</flt>
<flt>3.4043805e+01</flt> <flt>7.9896485e+01</flt> <flt>4.9504989e+01</flt>
<flt>1.1013944e+01</flt> <flt>1.6637139e+00</flt> <flt>2.2303215e+01</flt>
<flt>1.5301704e+01</flt> <flt>5.7839214e+01</flt> <flt>2.6801467e+01</flt>
<flt>4.4657917e+01</flt> <flt>3.4012237e+00</flt> <flt>5.9448083e+01</flt>
<flt>2.5122946e+01</flt> <flt>2.6165826e+01</flt> <flt>-3.4551003e+00</flt>
<flt>3.0563476e+01</flt> <flt>5.5697636e+01</flt> <flt>1.3251182e+01</flt>
<flt>2.9663960e+01</flt> <flt>1.1023733e+02</flt> <flt>1.3053113e+02</flt>
<flt>5.4530642e+01</flt> <flt>-2.7129353e+01</flt> <flt>2.1401233e+01</flt>
<flt>2.1934282e+01</flt> <flt>1.1281835e+02</flt> <flt>9.4981368e+01</flt>
<flt>2.9684906e+02</flt> <flt>4.6337137e+02</flt> <flt>4.9716511e+02</flt>
<flt>5.7447363e+02</flt> <flt>5.9912283e+02</flt> <flt>5.7401673e+02</flt>
<flt>4.9770204e+02</flt> <flt>1.9430557e+02</flt> <flt>1.2179405e+02</flt>
<flt>1.0436481e+01</flt> <flt>4.1005584e+00</flt> <flt>3.0744733e+02</flt>
<flt>5.1647453e+02</flt> <flt>-3.0306053e-01</flt> <flt>4.3300527e+02</flt>
<flt>2.4485783e+01</flt> <flt>3.5401129e+02</flt> <flt>4.5075416e+01</flt>
<flt>2.8410802e+02</flt> <flt>-1.2005744e+01</flt> <flt>2.3928501e+02</flt>
<flt>-1.5828330e+01</flt> <flt>6.0884648e+01</flt> <flt>-2.5346945e+01</flt>
<flt>1.2862589e+02</flt> <flt>-4.1277927e+01</flt> <flt>1.7558031e+02</flt>
<flt>-2.0701602e+01</flt> <flt>9.5287489e+01</flt> <flt>-2.9320982e+01</flt>
<flt>1.6310572e+02</flt> <flt>-1.1495450e+01</flt> <flt>5.3356397e+00</flt>
<flt>-4.3313821e+01</flt> <flt>-2.6328581e+01</flt> <flt>1.2160841e+02</flt>
<flt>2.8238074e+02</flt> <flt>4.3844882e+02</flt> <flt>4.8353787e+02</flt>
<flt>-1.5746245e+02</flt> <flt>-2.0162249e+02</flt> <flt>-8.9411752e+01</flt>
<flt>-3.5794669e+01</flt> <flt>4.4274977e+02</flt> <flt>4.2339318e+02</flt>
<flt>-6.4898029e+01</flt> <flt>-3.8290594e+01</flt> <flt>1.9180371e+02</flt>
<flt>4.4356449e+02</flt> <flt>6.5680696e+02</flt> <flt>8.0212281e+02</flt>
<flt>8.1753468e+02</flt> <flt>1.9463455e+02</flt> <flt>3.8610537e+02</flt>
<flt>-4.0198805e+00</flt> <flt>-1.6474242e+01</flt> <flt>6.5620700e+02</flt>
<flt>4.1335769e+02</flt> <flt>-6.7606767e+01</flt> <flt>3.4425213e+02</flt>
<flt>-2.4776603e+01</flt> <flt>2.4460355e+02</flt> <flt>-1.7607030e+00</flt>
<flt>8.9606146e+01</flt> <flt>2.5360031e+01</flt> <flt>1.0443560e+01</flt>
<flt>1.8026696e+00</flt> <flt>2.0955645e+01</flt> <flt>1.4989692e+01</flt>
<flt>5.2389272e+01</flt> <flt>2.5075689e+01</flt> <flt>4.0664695e+01</flt>
<flt>3.4511672e+00</flt> <flt>5.4007351e+01</flt> <flt>2.3387560e+01</flt>
<flt>2.3857916e+01</flt> <flt>-3.1339638e+00</flt> <flt>2.8662261e+01</flt>
<flt>5.0490639e+01</flt> <flt>1.3000846e+01</flt> <flt>2.9756438e+01</flt>
<flt>1.0435315e+02</flt> <flt>1.2725557e+02</flt> <flt>4.1134067e+01</flt>
<flt>-2.7284644e+01</flt> <flt>1.8921324e+01</flt> <flt>1.9853774e+01</flt>
<flt>1.1007366e+02</flt> <flt>9.2919586e+01</flt> <flt>2.2718733e+02</flt>
<flt>3.0186986e+02</flt> <flt>2.5899752e+02</flt> <flt>3.2833915e+02</flt>
<flt>4.1441117e+02</flt> <flt>4.4607189e+02</flt> <flt>4.2425717e+02</flt>
<flt>1.6815659e+02</flt> <flt>1.1931812e+02</flt> <flt>9.9350603e+00</flt>
<flt>3.6759011e+00</flt> <flt>2.7873196e+02</flt> <flt>5.4446254e+02</flt>
<flt>-2.4841281e+01</flt> <flt>4.3794492e+02</flt> <flt>1.4759816e+01</flt>
<flt>3.4798345e+02</flt> <flt>-3.3400559e+01</flt> <flt>2.8788717e+02</flt>
<flt>-1.4331667e+01</flt> <flt>5.6111034e+01</flt> <flt>-2.2701149e+01</flt>
<flt>1.1884144e+02</flt> <flt>-3.2843064e+01</flt> <flt>1.5632555e+02</flt>
<flt>-1.5564588e+01</flt> <flt>8.4167461e+01</flt> <flt>-2.2240218e+01</flt>
<flt>1.4526368e+02</flt> <flt>-8.5691026e+00</flt> <flt>4.4948582e+00</flt>
<flt>-3.8994140e+01</flt> <flt>-2.1321335e+01</flt> <flt>1.0763275e+02</flt>
<flt>2.6367809e+02</flt> <flt>4.3327456e+02</flt> <flt>4.6917213e+02</flt>
<flt>-1.3325149e+02</flt> <flt>-1.7878916e+02</flt> <flt>-7.7426828e+01</flt>
<flt>-3.0219010e+01</flt> <flt>4.2838042e+02</flt> <flt>4.0663079e+02</flt>
<flt>-3.1709609e+01</flt> <flt>2.0269086e+01</flt> <flt>2.3152716e+02</flt>
<flt>4.9829156e+02</flt> <flt>7.5590089e+02</flt> <flt>9.2721596e+02</flt>
<flt>9.2908176e+02</flt> <flt>1.7779669e+02</flt> <flt>3.5089394e+02</flt>
<flt>-3.4691543e+00</flt> <flt>-1.4269352e+01</flt> <flt>7.0485639e+02</flt>
<flt>4.0069831e+02</flt> <flt>-9.6822621e+01</flt> <flt>2.8364844e+02</flt>
<flt>-4.8892565e+01</flt> <flt>1.0922629e+02</flt> <flt>-3.3400559e+00</flt>
<flt>8.4158746e+00</flt> <flt>3.3379231e+00</flt> <flt>1.6937139e+01</flt>
<flt>1.6528537e+01</flt> <flt>4.2150973e+01</flt> <flt>2.4297329e+01</flt>
<flt>3.3086170e+01</flt> <flt>4.8212862e+00</flt> <flt>4.3813932e+01</flt>
<flt>2.2562377e+01</flt> <flt>1.9447557e+01</flt> <flt>-2.4734176e+00</flt>
<flt>2.2893815e+01</flt> <flt>4.0550090e+01</flt> <flt>1.3551690e+01</flt>
<flt>3.4731802e+01</flt> <flt>1.0608263e+02</flt> <flt>1.2823139e+02</flt>
<flt>2.4509217e+01</flt> <flt>-2.8041436e+01</flt> <flt>1.3529772e+01</flt>
<flt>1.5601336e+01</flt> <flt>1.1164034e+02</flt> <flt>9.5606208e+01</flt>
<flt>1.5184018e+02</flt> <flt>1.5434060e+02</flt> <flt>6.3727585e+01</flt>
<flt>6.8659959e+01</flt> <flt>1.7029979e+02</flt> <flt>2.9896947e+02</flt>
<flt>3.6018785e+02</flt> <flt>1.3331175e+02</flt> <flt>1.1272928e+02</flt>
<flt>8.3332023e+00</flt> <flt>2.6842830e+00</flt> <flt>2.6454863e+02</flt>
<flt>4.7661021e+02</flt> <flt>-3.2768823e+01</flt> <flt>3.7908548e+02</flt>
<flt>-5.7614508e+01</flt> <flt>3.1116955e+02</flt> <flt>-1.1910957e+01</flt>
<flt>4.8718368e+01</flt> <flt>-1.8632862e+01</flt> <flt>1.0373429e+02</flt>
<flt>-2.4110518e+01</flt> <flt>1.3185856e+02</flt> <flt>-1.0408939e+01</flt>
<flt>7.0362446e+01</flt> <flt>-1.5152949e+01</flt> <flt>1.2251320e+02</flt>
<flt>-5.6327139e+00</flt> <flt>3.5482492e+00</flt> <flt>-3.2368464e+01</flt>
<flt>-1.5799349e+01</flt> <flt>9.0459479e+01</flt> <flt>2.3233977e+02</flt>
<flt>3.9954970e+02</flt> <flt>4.2868753e+02</flt> <flt>-1.0990772e+02</flt>
<flt>-1.5104589e+02</flt> <flt>-6.3384658e+01</flt> <flt>-2.3937931e+01</flt>
<flt>3.9034975e+02</flt> <flt>3.6803499e+02</flt> <flt>-2.3276717e+01</flt>
<flt>8.5824938e+00</flt> <flt>1.5758764e+02</flt> <flt>3.5840727e+02</flt>
<flt>6.2728861e+02</flt> <flt>8.7708433e+02</flt> <flt>9.1901940e+02</flt>
<flt>1.5078862e+02</flt> <flt>3.0522357e+02</flt> <flt>-2.5214631e+00</flt>
<flt>-1.1661252e+01</flt> <flt>6.8661060e+02</flt> <flt>3.5549130e+02</flt>
<flt>-8.6050009e+01</flt> <flt>1.3973558e+02</flt> <flt>-2.0851423e+01</flt>
<flt>4.4435201e+00</flt> <flt>8.0229776e+00</flt> <flt>9.5739792e+00</flt>
<flt>2.3620899e+01</flt> <flt>2.7533092e+01</flt> <flt>2.9061103e+01</flt>
<flt>2.2407318e+01</flt> <flt>9.7616710e+00</flt> <flt>2.9531664e+01</flt>
<flt>2.6976009e+01</flt> <flt>1.3218843e+01</flt> <flt>-1.4249477e+00</flt>
<flt>1.2100446e+01</flt> <flt>2.6351419e+01</flt> <flt>1.7707348e+01</flt>
<flt>5.2891572e+01</flt> <flt>1.3287955e+02</flt> <flt>1.4971006e+02</flt>
<flt>6.1958962e+00</flt> <flt>-3.3700669e+01</flt> <flt>3.7788729e+00</flt>
<flt>8.8422443e+00</flt> <flt>1.3228361e+02</flt> <flt>1.1680365e+02</flt>
<flt>9.6455696e+01</flt> <flt>8.8350665e+01</flt> <flt>1.9570595e+01</flt>
<flt>2.1927654e+01</flt> <flt>9.7092987e+01</flt> <flt>2.4830053e+02</flt>
<flt>3.8059794e+02</flt> <flt>1.0201804e+02</flt> <flt>1.1089652e+02</flt>
<flt>5.4861049e+00</flt> <flt>8.3959388e-01</flt> <flt>3.0461545e+02</flt>
<flt>3.6445735e+02</flt> <flt>-7.8785597e+01</flt> <flt>3.0067282e+02</flt>
<flt>-9.3276635e+00</flt> <flt>3.9750745e+01</flt> <flt>-1.4479404e+01</flt>
<flt>8.5026558e+01</flt> <flt>-1.7572741e+01</flt> <flt>1.0543163e+02</flt>
<flt>-6.9776632e+00</flt> <flt>5.5950707e+01</flt> <flt>-1.0369561e+01</flt>
<flt>9.7916607e+01</flt> <flt>-3.7055336e+00</flt> <flt>2.7165157e+00</flt>
<flt>-2.5417480e+01</flt> <flt>-1.1679079e+01</flt> <flt>7.2311234e+01</flt>
<flt>1.9171711e+02</flt> <flt>3.3854484e+02</flt> <flt>3.6246353e+02</flt>
<flt>-8.9177999e+01</flt> <flt>-1.2146273e+02</flt> <flt>-4.9818418e+01</flt>
<flt>-1.8381702e+01</flt> <flt>3.2944045e+02</flt> <flt>3.0923696e+02</flt>
<flt>-3.0682962e+01</flt> <flt>-3.5533090e+01</flt> <flt>4.5236940e+01</flt>
<flt>1.7082212e+02</flt> <flt>3.5381226e+02</flt> <flt>6.2315728e+02</flt>
<flt>7.7229741e+02</flt> <flt>1.1759895e+02</flt> <flt>2.5096743e+02</flt>
<flt>-1.6972348e+00</flt> <flt>-9.1406439e+00</flt> <flt>5.9721802e+02</flt>
<flt>3.8826357e+02</flt> <flt>3.5174271e+01</flt> <flt>8.6339224e-01</flt>
<flt>3.8036444e+00</flt> <flt>2.1931390e+00</flt> <flt>9.9571841e+00</flt>
<flt>1.0208244e+01</flt> <flt>6.7175913e+00</flt> <flt>8.0323014e+00</flt>
<flt>1.5909658e+00</flt> <flt>1.0649068e+01</flt> <flt>6.2576826e+00</flt>
<flt>4.7190349e+00</flt> <flt>-5.8401240e-01</flt> <flt>2.5135190e+00</flt>
<flt>8.1292880e+00</flt> <flt>3.5488232e+00</flt> <flt>2.5004298e+01</flt>
<flt>7.4574384e+01</flt> <flt>7.5014412e+01</flt> <flt>6.7356191e+00</flt>
<flt>-7.4333459e+00</flt> <flt>2.9861522e+00</flt> <flt>3.6805871e+00</flt>
<flt>6.6285733e+01</flt> <flt>5.7984136e+01</flt> <flt>3.9510521e+01</flt>
<flt>5.0312670e+01</flt> <flt>2.5664780e+01</flt> <flt>2.1030601e+01</flt>
<flt>3.5168085e+01</flt> <flt>6.4992973e+01</flt> <flt>1.0706498e+02</flt>
<flt>2.5971719e+01</flt> <flt>3.4185260e+01</flt> <flt>1.4554434e+00</flt>
<flt>5.8919390e-01</flt> <flt>1.9149692e+02</flt> <flt>4.2417187e+02</flt>
<flt>-7.5326349e+00</flt> <flt>3.4546041e+01</flt> <flt>-1.1478257e+01</flt>
<flt>7.4472409e+01</flt> <flt>-1.2004979e+01</flt> <flt>8.9724667e+01</flt>
<flt>-3.6734765e+00</flt> <flt>4.7090811e+01</flt> <flt>-5.8433438e+00</flt>
<flt>8.3296280e+01</flt> <flt>-1.8197096e+00</flt> <flt>2.1091678e+00</flt>
<flt>-2.0568312e+01</flt> <flt>-7.8715699e+00</flt> <flt>6.1389379e+01</flt>
<flt>1.6916173e+02</flt> <flt>3.0912559e+02</flt> <flt>3.3004205e+02</flt>
<flt>-7.5294883e+01</flt> <flt>-1.0389980e+02</flt> <flt>-4.0846309e+01</flt>
<flt>-1.4356424e+01</flt> <flt>2.9927089e+02</flt> <flt>2.7935443e+02</flt>
<flt>-3.0341115e+01</flt> <flt>-5.8060481e+01</flt> <flt>-2.4582181e+01</flt>
<flt>5.2304423e+01</flt> <flt>1.8276917e+02</flt> <flt>3.9013001e+02</flt>
<flt>7.2661898e+02</flt> <flt>1.0050323e+02</flt> <flt>2.2153380e+02</flt>
<flt>-9.4640193e-01</flt> <flt>-7.4679185e+00</flt> <flt>5.6382815e+02</flt>
<flt>6.1267184e+01</flt> <flt>-3.4776745e+01</flt> <flt>6.1020551e+01</flt>
<flt>-2.4414133e+01</flt> <flt>1.5211172e+01</flt> <flt>-1.0766626e+01</flt>
<flt>1.1857375e+01</flt> <flt>-8.2535367e+00</flt> <flt>1.5154259e+01</flt>
<flt>-1.0707249e+01</flt> <flt>7.0855616e+00</flt> <flt>-1.2801778e+00</flt>
<flt>8.3571448e+01</flt> <flt>-3.8750759e+01</flt> <flt>-6.4959765e+01</flt>
<flt>-7.7835412e+01</flt> <flt>-6.5844840e+01</flt> <flt>-4.7283586e+01</flt>
<flt>-2.7044245e+01</flt> <flt>9.5969838e-01</flt> <flt>1.1343835e+01</flt>
<flt>8.0749367e+00</flt> <flt>-5.5529630e+01</flt> <flt>-5.5414880e+01</flt>
<flt>-1.9803995e+01</flt> <flt>-1.4763086e+01</flt> <flt>-6.7061854e+00</flt>
<flt>-2.6416298e+00</flt> <flt>-2.6994636e+00</flt> <flt>-7.1457589e+00</flt>
<flt>-1.7047454e+01</flt> <flt>-1.9449936e+01</flt> <flt>-2.9507338e+01</flt>
<flt>5.0415297e+01</flt> <flt>2.4346523e+00</flt> <flt>-3.7330288e+01</flt>
<flt>2.0257381e+02</flt> <flt>-3.8431763e+01</flt> <flt>1.1813591e+02</flt>
<flt>-1.5256039e+01</flt> <flt>5.3458915e+01</flt> <flt>-8.8824666e+00</flt>
<flt>2.9584391e+01</flt> <flt>-1.1971048e+01</flt> <flt>5.0031708e+01</flt>
<flt>-5.1067585e+00</flt> <flt>1.8587191e+00</flt> <flt>-9.4769457e+01</flt>
<flt>9.7029242e+00</flt> <flt>1.5960898e+02</flt> <flt>2.2952380e+02</flt>
<flt>2.0998882e+02</flt> <flt>1.6128436e+02</flt> <flt>-2.4750523e+01</flt>
<flt>-5.5392760e+01</flt> <flt>-2.8150626e+01</flt> <flt>-1.2281745e+01</flt>
<flt>1.7120134e+02</flt> <flt>1.9132258e+02</flt> <flt>3.1541095e+01</flt>
<flt>4.2609089e+01</flt> <flt>4.6658420e+01</flt> <flt>5.6408359e+01</flt>
<flt>7.1791937e+01</flt> <flt>9.2599690e+01</flt> <flt>1.1918263e+02</flt>
<flt>7.0474369e+01</flt> <flt>1.1581974e+02</flt> <flt>3.1054169e+00</flt>
<flt>-5.3523146e+00</flt> <flt>1.5825498e+02</flt> <flt>9.5826463e+01</flt>
<flt>-3.4455690e+01</flt> <flt>2.8618126e+01</flt> <flt>-1.4557988e+01</flt>
<flt>2.2329535e+01</flt> <flt>-1.2612561e+01</flt> <flt>2.8700881e+01</flt>
<flt>-1.4644325e+01</flt> <flt>1.3308838e+01</flt> <flt>-2.2951790e+00</flt>
<flt>1.3525751e+02</flt> <flt>4.5613854e+00</flt> <flt>-7.5144248e+01</flt>
<flt>-1.1964576e+02</flt> <flt>-1.0529889e+02</flt> <flt>-7.2573809e+01</flt>
<flt>-4.0279791e+01</flt> <flt>-1.3954327e+00</flt> <flt>1.9460143e+01</flt>
<flt>1.4477777e+01</flt> <flt>-8.5047633e+01</flt> <flt>-8.6288506e+01</flt>
<flt>-2.7038834e+01</flt> <flt>-1.8350311e+01</flt> <flt>-4.1438980e+00</flt>
<flt>3.0508240e+00</flt> <flt>3.0260429e+00</flt> <flt>-4.6375240e+00</flt>
<flt>-2.1718207e+01</flt> <flt>-2.5541777e+01</flt> <flt>-4.2485481e+01</flt>
<flt>4.9553898e+01</flt> <flt>4.1526175e+00</flt> <flt>-5.6841001e+01</flt>
<flt>2.5659202e+02</flt> <flt>-2.0733721e+01</flt> <flt>1.1652285e+02</flt>
<flt>-9.0740690e+00</flt> <flt>6.2134821e+01</flt> <flt>-1.3011672e+01</flt>
<flt>1.0846649e+02</flt> <flt>-4.9579721e+00</flt> <flt>3.1265096e+00</flt>
<flt>-6.3504223e+01</flt> <flt>4.0356107e+00</flt> <flt>3.2287489e+02</flt>
<flt>4.6936606e+02</flt> <flt>4.3324890e+02</flt> <flt>3.3658288e+02</flt>
<flt>-8.2492284e+01</flt> <flt>-1.3021210e+02</flt> <flt>-5.5414993e+01</flt>
<flt>-2.1032887e+01</flt> <flt>3.5247610e+02</flt> <flt>3.9956634e+02</flt>
<flt>5.7093538e+01</flt> <flt>8.7960927e+01</flt> <flt>1.0527922e+02</flt>
<flt>1.3215938e+02</flt> <flt>1.6832357e+02</flt> <flt>2.1303444e+02</flt>
<flt>2.6611281e+02</flt> <flt>1.4927640e+02</flt> <flt>2.4646102e+02</flt>
<flt>-1.9971842e+00</flt> <flt>-1.0277053e+01</flt> <flt>3.3861168e+02</flt>
<flt>1.9284033e+02</flt> <flt>-8.2797868e+01</flt> <flt>1.4146071e+02</flt>
<flt>-7.5503896e+01</flt> <flt>1.8816552e+02</flt> <flt>-7.7920680e+01</flt>
<flt>8.2746017e+01</flt> <flt>-1.4291599e+01</flt> <flt>4.1561234e+01</flt>
<flt>5.8254747e+01</flt> <flt>-1.4999412e+01</flt> <flt>-5.7768603e+01</flt>
<flt>-5.8504403e+01</flt> <flt>-5.0382845e+01</flt> <flt>5.7230085e+01</flt>
<flt>7.8828307e+01</flt> <flt>1.3460517e+02</flt> <flt>9.1936962e+01</flt>
<flt>-5.1384723e+01</flt> <flt>-5.4942277e+01</flt> <flt>1.1233106e+01</flt>
<flt>1.0399460e+01</flt> <flt>2.4683555e+01</flt> <flt>3.0210082e+01</flt>
<flt>2.7485790e+01</flt> <flt>1.7774570e+01</flt> <flt>2.4113100e+00</flt>
<flt>-1.3399381e+01</flt> <flt>-3.9703887e+01</flt> <flt>1.1367999e+01</flt>
<flt>2.5901444e+01</flt> <flt>-2.8408570e+01</flt> <flt>2.5370425e+02</flt>
<flt>-5.5584175e+01</flt> <flt>1.4324541e+02</flt> <flt>-7.0771927e+01</flt>
<flt>2.4115767e+02</flt> <flt>-3.3070370e+01</flt> <flt>1.0058341e+01</flt>
<flt>-2.7262288e+01</flt> <flt>8.6586107e+00</flt> <flt>1.3334527e+02</flt>
<flt>2.3716035e+02</flt> <flt>3.0484046e+02</flt> <flt>3.5715031e+02</flt>
<flt>-6.7987156e+01</flt> <flt>-2.0278594e+02</flt> <flt>-1.3393246e+02</flt>
<flt>-6.5047619e+01</flt> <flt>3.3004709e+02</flt> <flt>3.2432269e+02</flt>
<flt>1.8160524e+02</flt> <flt>2.2396475e+02</flt> <flt>2.4379699e+02</flt>
<flt>2.6734555e+02</flt> <flt>2.9289444e+02</flt> <flt>3.1640603e+02</flt>
<flt>3.3034874e+02</flt> <flt>3.1512762e+02</flt> <flt>3.8067238e+02</flt>
<flt>-6.4461741e-01</flt> <flt>-2.7057038e+01</flt> <flt>3.3698721e+02</flt>
<flt>1.6210112e+02</flt> <flt>-3.1398911e+01</flt> <flt>1.4422802e+02</flt>
<flt>-5.8471280e+01</flt> <flt>1.0294066e+02</flt> <flt>-1.4636716e+01</flt>
<flt>3.1985598e+01</flt> <flt>4.4507031e+01</flt> <flt>-4.4350775e+00</flt>
<flt>-3.0941046e+01</flt> <flt>-2.6945786e+01</flt> <flt>-1.6923615e+01</flt>
<flt>2.1769130e+01</flt> <flt>-4.6663273e+01</flt> <flt>3.6408994e+01</flt>
<flt>8.4049218e+01</flt> <flt>-1.9584753e+01</flt> <flt>-2.2732487e+01</flt>
<flt>1.0812294e+01</flt> <flt>1.4574526e+01</flt> <flt>2.8212336e+01</flt>
<flt>3.5316663e+01</flt> <flt>3.6134878e+01</flt> <flt>3.1305041e+01</flt>
<flt>2.1216590e+01</flt> <flt>5.3896832e+00</flt> <flt>-7.8219703e+00</flt>
<flt>9.3837809e+00</flt> <flt>2.0143881e+01</flt> <flt>-1.6101473e+00</flt>
<flt>2.5124227e+02</flt> <flt>-6.9673198e+01</flt> <flt>1.3716228e+02</flt>
<flt>-2.5425460e+01</flt> <flt>1.2637256e+01</flt> <flt>-2.1371484e+01</flt>
<flt>-5.8820723e+00</flt> <flt>6.9690796e+01</flt> <flt>1.2932696e+02</flt>
<flt>1.6329945e+02</flt> <flt>1.8796360e+02</flt> <flt>-4.0956097e+01</flt>
<flt>-9.8319413e+01</flt> <flt>-1.4190906e+02</flt> <flt>-7.5002191e+01</flt>
<flt>1.7460151e+02</flt> <flt>1.7237735e+02</flt> <flt>9.0646303e+01</flt>
<flt>1.1169231e+02</flt> <flt>1.1882508e+02</flt> <flt>1.2938426e+02</flt>
<flt>1.4242649e+02</flt> <flt>1.5571913e+02</flt> <flt>1.6528227e+02</flt>
<flt>1.6096930e+02</flt> <flt>1.9795106e+02</flt> <flt>-2.4714787e+00</flt>
<flt>-3.9650391e+01</flt> <flt>1.7401073e+02</flt> <flt>5.0546217e+02</flt>
<flt>2.1895759e+02</flt> <flt>8.5375116e+01</flt> <flt>-1.4337190e+01</flt>
<flt>4.1211298e+01</flt> <flt>5.9008663e+01</flt> <flt>-6.5453281e+00</flt>
<flt>-4.2547725e+01</flt> <flt>-3.8306602e+01</flt> <flt>-2.6079080e+01</flt>
<flt>4.1690266e+01</flt> <flt>5.4748216e+00</flt> <flt>1.2223631e+02</flt>
<flt>9.0968719e+01</flt> <flt>-2.9129591e+01</flt> <flt>-3.3166339e+01</flt>
<flt>1.8361754e+01</flt> <flt>2.1620098e+01</flt> <flt>3.8363830e+01</flt>
<flt>4.6491708e+01</flt> <flt>4.6373007e+01</flt> <flt>3.8949601e+01</flt>
<flt>2.4934874e+01</flt> <flt>6.1464452e+00</flt> <flt>-1.3985438e+01</flt>
<flt>1.1885520e+01</flt> <flt>2.5154419e+01</flt> <flt>-5.4803962e+00</flt>
<flt>5.2643037e+02</flt> <flt>-3.5813289e+01</flt> <flt>1.0105906e+01</flt>
<flt>-2.6897202e+01</flt> <flt>7.8720564e+00</flt> <flt>1.2452519e+02</flt>
<flt>2.2128053e+02</flt> <flt>2.8376825e+02</flt> <flt>3.3179438e+02</flt>
<flt>-5.1774580e+01</flt> <flt>-1.2625680e+02</flt> <flt>-1.2102812e+02</flt>
<flt>-6.4037458e+01</flt> <flt>3.0682847e+02</flt> <flt>3.0160402e+02</flt>
<flt>1.7416797e+02</flt> <flt>2.1225835e+02</flt> <flt>2.2952447e+02</flt>
<flt>2.5035905e+02</flt> <flt>2.7318955e+02</flt> <flt>2.9431428e+02</flt>
<flt>3.0685008e+02</flt> <flt>2.9473561e+02</flt> <flt>3.5384051e+02</flt>
<flt>-1.1845432e+00</flt> <flt>-2.6277672e+01</flt> <flt>3.1306642e+02</flt>
<flt>1.3919987e+02</flt> <flt>-1.1340362e+01</flt> <flt>1.9032716e+01</flt>
<flt>2.6117983e+01</flt> <flt>-2.2976810e+00</flt> <flt>-1.7524955e+01</flt>
<flt>-1.4848270e+01</flt> <flt>-8.6509626e+00</flt> <flt>9.5092778e+00</flt>
<flt>-4.4332851e+01</flt> <flt>-4.8220834e+01</flt> <flt>-1.4560013e+01</flt>
<flt>-1.0359035e+01</flt> <flt>-1.2245503e+01</flt> <flt>5.5301597e+00</flt>
<flt>8.2114051e+00</flt> <flt>1.6564994e+01</flt> <flt>2.1078190e+01</flt>
<flt>2.1884051e+01</flt> <flt>1.9328829e+01</flt> <flt>1.3584140e+01</flt>
<flt>3.7378602e+00</flt> <flt>-3.2938212e+00</flt> <flt>5.6423180e+00</flt>
<flt>-5.2442766e+00</flt> <flt>2.3782378e-01</flt> <flt>1.2845075e+01</flt>
<flt>-3.4146098e+00</flt> <flt>-3.8058624e+00</flt> <flt>3.0504542e+00</flt>
<flt>7.4828756e+00</flt> <flt>8.4659151e+00</flt> <flt>8.6035027e+00</flt>
<flt>-3.1798864e+00</flt> <flt>7.6877062e-01</flt> <flt>-4.9931292e+00</flt>
<flt>-4.1188048e+01</flt> <flt>8.3052208e+00</flt> <flt>8.4737041e+00</flt>
<flt>2.6950807e+00</flt> <flt>3.1873500e+00</flt> <flt>2.3511214e+00</flt>
<flt>2.1735260e+00</flt> <flt>2.5986098e+00</flt> <flt>3.4896969e+00</flt>
<flt>4.6635955e+00</flt> <flt>5.7957001e+00</flt> <flt>8.2594171e+00</flt>
<flt>-8.5701090e-01</flt> <flt>-4.5389939e+01</flt> <flt>6.8351428e+00</flt>
<flt>7.3557424e+02</flt> <flt>1.3179968e+01</flt> <flt>-1.2167636e+02</flt>
<flt>-1.9529516e+02</flt> <flt>-1.7359255e+02</flt> <flt>-1.2169721e+02</flt>
<flt>-5.0544040e+01</flt> <flt>5.9007581e+00</flt> <flt>3.0678158e+01</flt>
<flt>2.1621199e+01</flt> <flt>-1.3996657e+02</flt> <flt>-1.4479307e+02</flt>
<flt>-4.0690651e+01</flt> <flt>-3.0471696e+01</flt> <flt>-1.1655329e+01</flt>
<flt>-3.2572537e+00</flt> <flt>-5.5491082e+00</flt> <flt>-1.9067245e+01</flt>
<flt>-4.6281642e+01</flt> <flt>-4.4281674e+01</flt> <flt>-7.4026353e+01</flt>
<flt>6.0556605e+01</flt> <flt>6.4471220e+00</flt> <flt>-9.9960799e+01</flt>
<flt>7.6257562e+02</flt> <flt>2.6189676e+02</flt> <flt>-4.4729004e+01</flt>
<flt>-9.1329578e+01</flt> <flt>-3.4256785e+01</flt> <flt>3.9384326e+01</flt>
<flt>-1.2712804e+01</flt> <flt>2.7990583e+01</flt> <flt>2.4225504e+01</flt>
<flt>-3.1151639e+01</flt> <flt>-5.5364617e+01</flt> <flt>3.8410271e+01</flt>
<flt>4.2316731e+01</flt> <flt>5.7483127e+01</flt> <flt>6.2513446e+01</flt>
<flt>5.7413140e+01</flt> <flt>4.2289586e+01</flt> <flt>1.5991382e+01</flt>
<flt>3.4408803e+01</flt> <flt>5.4000226e+00</flt> <flt>-3.4019946e+01</flt>
<flt>5.4654381e+00</flt> <flt>-3.3563367e+01</flt> <flt>2.3235482e+03</flt>
<flt>7.7208824e+02</flt> <flt>2.8152905e+02</flt> <flt>2.9611768e+02</flt>
<flt>-5.8042357e+01</flt> <flt>-1.4255593e+02</flt> <flt>-5.8121208e+01</flt>
<flt>-2.0569127e+01</flt> <flt>3.8931632e+02</flt> <flt>4.0122573e+02</flt>
<flt>1.0140054e+02</flt> <flt>1.3554503e+02</flt> <flt>1.5283626e+02</flt>
<flt>1.7248199e+02</flt> <flt>1.9315460e+02</flt> <flt>2.1173516e+02</flt>
<flt>2.2233627e+02</flt> <flt>1.9173458e+02</flt> <flt>2.6212453e+02</flt>
<flt>-3.2158611e+01</flt> <flt>-1.0917935e+01</flt> <flt>2.2608896e+02</flt>
<flt>2.3813838e+03</flt> <flt>1.2400986e+03</flt> <flt>8.9615291e+02</flt>
<flt>-1.4713200e+02</flt> <flt>-2.5666015e+02</flt> <flt>-1.2048003e+02</flt>
<flt>-4.9812543e+01</flt> <flt>1.1676906e+03</flt> <flt>1.3280323e+03</flt>
<flt>7.1840362e+01</flt> <flt>1.3993248e+02</flt> <flt>1.8003829e+02</flt>
<flt>2.4572288e+02</flt> <flt>3.3701243e+02</flt> <flt>4.5372911e+02</flt>
<flt>5.9896378e+02</flt> <flt>2.4904724e+02</flt> <flt>5.3218653e+02</flt>
<flt>-3.1891234e+01</flt> <flt>-2.2611739e+01</flt> <flt>8.0325603e+02</flt>
<flt>2.9849528e+03</flt> <flt>1.5820948e+03</flt> <flt>-2.1968403e+02</flt>
<flt>-3.4058290e+02</flt> <flt>-1.4727498e+02</flt> <flt>-5.6857582e+01</flt>
<flt>1.5675394e+03</flt> <flt>1.4699128e+03</flt> <flt>-1.9700133e+01</flt>
<flt>6.8042640e+01</flt> <flt>1.3887912e+02</flt> <flt>2.7126653e+02</flt>
<flt>4.6996652e+02</flt> <flt>7.4551181e+02</flt> <flt>1.1271440e+03</flt>
<flt>2.3603432e+02</flt> <flt>7.7144338e+02</flt> <flt>-2.4232983e+01</flt>
<flt>-2.7328831e+01</flt> <flt>1.6942868e+03</flt> <flt>2.8947916e+03</flt>
<flt>-2.8607948e+02</flt> <flt>-4.0981921e+02</flt> <flt>-1.6366460e+02</flt>
<flt>-5.8404463e+01</flt> <flt>2.4819121e+03</flt> <flt>2.2536980e+03</flt>
<flt>-1.2627270e+02</flt> <flt>2.8642676e+01</flt> <flt>1.5708020e+02</flt>
<flt>3.3511333e+02</flt> <flt>5.6538125e+02</flt> <flt>8.5357726e+02</flt>
<flt>1.2177060e+03</flt> <flt>2.4250018e+02</flt> <flt>1.2430174e+03</flt>
<flt>-1.5581782e+01</flt> <flt>-3.0031544e+01</flt> <flt>1.7202514e+03</flt>
<flt>8.9388975e+02</flt> <flt>2.6203826e+02</flt> <flt>7.3157607e+01</flt>
<flt>2.4534898e+01</flt> <flt>-2.5425910e+02</flt> <flt>-2.4743891e+02</flt>
<flt>2.7051285e+02</flt> <flt>1.5376608e+02</flt> <flt>7.3984131e+01</flt>
<flt>-8.7669818e+00</flt> <flt>-9.1349389e+01</flt> <flt>-1.6641559e+02</flt>
<flt>-2.1974908e+02</flt> <flt>-8.4091076e+01</flt> <flt>-2.7769507e+02</flt>
<flt>-2.9211829e+01</flt> <flt>8.8856725e+00</flt> <flt>-2.5092727e+02</flt>
<flt>1.2369140e+03</flt> <flt>2.0856844e+02</flt> <flt>1.6326884e+01</flt>
<flt>-3.7527438e+02</flt> <flt>-3.6719402e+02</flt> <flt>-1.2020594e+02</flt>
<flt>-1.8920660e+02</flt> <flt>-2.3068192e+02</flt> <flt>-2.7454689e+02</flt>
<flt>-3.1848334e+02</flt> <flt>-3.5706131e+02</flt> <flt>-3.7980079e+02</flt>
<flt>-3.2958905e+02</flt> <flt>-4.3367413e+02</flt> <flt>-8.7266343e+00</flt>
<flt>1.2596619e+01</flt> <flt>-3.8662347e+02</flt> <flt>7.7800981e+02</flt>
<flt>1.1555924e+02</flt> <flt>-1.5355374e+02</flt> <flt>-1.5316082e+02</flt>
<flt>-5.5500844e+01</flt> <flt>-7.3924347e+01</flt> <flt>-7.5412327e+01</flt>
<flt>-8.2896072e+01</flt> <flt>-9.5415167e+01</flt> <flt>-1.1067325e+02</flt>
<flt>-1.2490960e+02</flt> <flt>-1.2477352e+02</flt> <flt>-1.6658872e+02</flt>
<flt>5.5675237e+00</flt> <flt>3.6105387e+01</flt> <flt>-1.4406186e+02</flt>
<flt>7.5519047e+02</flt> <flt>-5.6175678e+01</flt> <flt>-5.7171464e+01</flt>
<flt>-1.7247451e+01</flt> <flt>-2.1187056e+01</flt> <flt>-1.6380679e+01</flt>
<flt>-1.5788560e+01</flt> <flt>-1.9029800e+01</flt> <flt>-2.5176507e+01</flt>
<flt>-3.2950359e+01</flt> <flt>-3.9423274e+01</flt> <flt>-5.6361414e+01</flt>
<flt>5.3090012e+00</flt> <flt>1.6340699e+02</flt> <flt>-4.6896333e+01</flt>
<flt>5.6668472e+03</flt> <flt>4.8955242e+03</flt> <flt>-9.5575690e+01</flt>
<flt>4.2329189e+01</flt> <flt>1.5442456e+02</flt> <flt>3.1187339e+02</flt>
<flt>5.1694039e+02</flt> <flt>7.7448499e+02</flt> <flt>1.1002817e+03</flt>
<flt>2.2699138e+02</flt> <flt>1.0828731e+03</flt> <flt>-2.1458732e+01</flt>
<flt>-2.8285981e+01</flt> <flt>1.5512819e+03</flt> <flt>7.6074989e+03</flt>
<flt>-4.9826484e+01</flt> <flt>7.6134452e+01</flt> <flt>1.7380471e+02</flt>
<flt>3.1365963e+02</flt> <flt>4.9740659e+02</flt> <flt>7.2863441e+02</flt>
<flt>1.0201633e+03</flt> <flt>2.6683933e+02</flt> <flt>1.0329629e+03</flt>
<flt>-1.7861891e+01</flt> <flt>-2.8271776e+01</flt> <flt>1.4244615e+03</flt>
<flt>2.2320610e+03</flt> <flt>1.7760979e+03</flt> <flt>1.3975502e+03</flt>
<flt>1.0280080e+03</flt> <flt>6.7561032e+02</flt> <flt>3.5925884e+02</flt>
<flt>1.1776741e+02</flt> <flt>8.5335072e+02</flt> <flt>6.7603939e+01</flt>
<flt>-1.2774126e+01</flt> <flt>-1.2297997e+01</flt> <flt>-2.7842407e+01</flt>
<flt>4.7408163e+03</flt> <flt>3.5730914e+03</flt> <flt>2.4896269e+03</flt>
<flt>1.5124358e+03</flt> <flt>6.9208097e+02</flt> <flt>1.4049447e+02</flt>
<flt>8.2735999e+02</flt> <flt>2.4472353e+02</flt> <flt>-6.2092873e+00</flt>
<flt>-1.5130493e+01</flt> <flt>-1.4023876e+01</flt> <flt>5.8956107e+03</flt>
<flt>4.1068537e+03</flt> <flt>2.5130567e+03</flt> <flt>1.1840931e+03</flt>
<flt>2.8109384e+02</flt> <flt>8.0046587e+02</flt> <flt>3.8202267e+02</flt>
<flt>1.9166021e+00</flt> <flt>-1.4846891e+01</flt> <flt>3.8737667e+01</flt>
<flt>5.9475097e+03</flt> <flt>3.7734679e+03</flt> <flt>1.9457382e+03</flt>
<flt>6.6426537e+02</flt> <flt>7.5736260e+02</flt> <flt>5.1846092e+02</flt>
<flt>7.3531785e+00</flt> <flt>-1.5747490e+01</flt> <flt>2.4288956e+02</flt>
<flt>5.3356731e+03</flt> <flt>3.0196042e+03</flt> <flt>1.3259622e+03</flt>
<flt>6.9629730e+02</flt> <flt>6.5024009e+02</flt> <flt>9.9690043e+00</flt>
<flt>-1.7663914e+01</flt> <flt>6.1764506e+02</flt> <flt>4.5025189e+03</flt>
<flt>2.3477874e+03</flt> <flt>6.1333241e+02</flt> <flt>7.6850809e+02</flt>
<flt>9.4825885e+00</flt> <flt>-2.0192331e+01</flt> <flt>1.2064094e+03</flt>
<flt>3.9247405e+03</flt> <flt>4.9845209e+02</flt> <flt>8.5553961e+02</flt>
<flt>4.9717970e+00</flt> <flt>-2.2688874e+01</flt> <flt>2.1159159e+03</flt>
<flt>2.4815175e+03</flt> <flt>8.5247098e+02</flt> <flt>-5.6928324e+00</flt>
<flt>-2.3586014e+01</flt> <flt>3.3011028e+02</flt> <flt>2.6626581e+03</flt>
<flt>-7.0917298e+00</flt> <flt>-3.0588307e+01</flt> <flt>9.0551000e+02</flt>
<flt>4.7455199e+02</flt> <flt>1.3145461e+00</flt> <flt>-6.9368089e+00</flt>
<flt>8.8889263e+02</flt> <flt>-2.6353186e+01</flt> <flt>3.5509903e+03</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>12</ind>
<ind>13</ind>
<ind>7</ind>
<ind>8</ind>
<ind>37</ind>
<ind>38</ind>
<ind>17</ind>
<ind>18</ind>
<ind>15</ind>
<ind>16</ind>
<ind>21</ind>
<ind>22</ind>
<ind>59</ind>
<ind>60</ind>
<ind>41</ind>
<ind>42</ind>
<ind>24</ind>
<ind>25</ind>
<ind>9</ind>
<ind>10</ind>
<ind>44</ind>
<ind>45</ind>
<ind>47</ind>
<ind>48</ind>
<ind>50</ind>
<ind>51</ind>
<ind>53</ind>
<ind>54</ind>
<ind>56</ind>
<ind>57</ind>
<ind>62</ind>
<ind>63</ind>
<ind>2</ind>
<ind>3</ind>
<ind>4</ind>
<ind>5</ind>
<ind>26</ind>
<ind>27</ind>
<ind>29</ind>
<ind>30</ind>
<ind>31</ind>
<ind>32</ind>
<ind>34</ind>
<ind>35</ind>
<ind>1</ind>
<ind>6</ind>
<ind>11</ind>
<ind>14</ind>
<ind>19</ind>
<ind>20</ind>
<ind>23</ind>
<ind>28</ind>
<ind>33</ind>
<ind>36</ind>
<ind>39</ind>
<ind>40</ind>
<ind>43</ind>
<ind>46</ind>
<ind>49</ind>
<ind>52</ind>
<ind>55</ind>
<ind>58</ind>
<ind>61</ind>
<ind>64</ind>
<ind>65</ind>
<ind>66</ind>
<ind>67</ind>
<ind>68</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>4422</from> <to>000921032160</to>
   <obs>399.9990000000000236</obs> <adj>0.0030083997116321</adj> <stdev>28.8084528145367784</stdev>
   <qrr>0.611</qrr> <f>37.693</f> <std-residual>1.108</std-residual>
   <err-obs>65.520</err-obs> <err-adj>25.436</err-adj>
   </direction>
<direction> <from>4422</from> <to>000921032150</to>
   <obs>112.5919999999999845</obs> <adj>112.5893321881124365</adj> <stdev>28.3363114509196379</stdev>
   <qrr>0.624</qrr> <f>38.714</f> <std-residual>0.730</std-residual>
   <err-obs>-42.726</err-obs> <err-adj>-16.047</err-adj>
   </direction>
<distance> <from>4422</from> <to>000921030280</to>
   <obs>135.8199999999999932</obs> <adj>135.8042062617849695</adj> <stdev>14.5046092711208807</stdev>
   <qrr>0.224</qrr> <f>44.788</f> <std-residual>0.721</std-residual>
   <err-obs>-22.719</err-obs> <err-adj>-6.926</err-adj>
   </distance>
<direction> <from>4422</from> <to>000921030280</to>
   <obs>177.6989999999999839</obs> <adj>177.6982789787822696</adj> <stdev>36.1212620091736767</stdev>
   <qrr>0.389</qrr> <f>21.877</f> <std-residual>0.250</std-residual>
   <err-obs>-18.503</err-obs> <err-adj>-11.293</err-adj>
   </direction>
<distance> <from>4422</from> <to>4424</to>
   <obs>108.2500000000000000</obs> <adj>108.2328363166298573</adj> <stdev>14.9368389710676386</stdev>
   <qrr>0.203</qrr> <f>41.727</f> <std-residual>0.824</std-residual>
   <err-obs>-25.989</err-obs> <err-adj>-8.825</err-adj>
   </distance>
<direction> <from>4422</from> <to>4424</to>
   <obs>367.8170000000000073</obs> <adj>367.8163804333936469</adj> <stdev>36.3558623089021538</stdev>
   <qrr>0.381</qrr> <f>21.370</f> <std-residual>0.217</std-residual>
   <err-obs>-16.231</err-obs> <err-adj>-10.035</err-adj>
   </direction>
<direction> <from>4424</from> <to>000921032160</to>
   <obs>0.0000000000000000</obs> <adj>0.0009191863611795</adj> <stdev>29.9345805765390978</stdev>
   <qrr>0.580</qrr> <f>35.258</f> <std-residual>0.261</std-residual>
   <err-obs>15.825</err-obs> <err-adj>6.633</err-adj>
   </direction>
<distance> <from>4424</from> <to>4422</to>
   <obs>108.2500000000000000</obs> <adj>108.2328363166298573</adj> <stdev>14.9368389710676386</stdev>
   <qrr>0.203</qrr> <f>41.727</f> <std-residual>0.824</std-residual>
   <err-obs>-25.989</err-obs> <err-adj>-8.825</err-adj>
   </distance>
<direction> <from>4424</from> <to>4422</to>
   <obs>162.4859999999999900</obs> <adj>162.4851153090592675</adj> <stdev>38.2183140527890828</stdev>
   <qrr>0.316</qrr> <f>17.342</f> <std-residual>0.340</std-residual>
   <err-obs>-27.929</err-obs> <err-adj>-19.082</err-adj>
   </direction>
<distance> <from>4424</from> <to>4341</to>
   <obs>90.4200000000000017</obs> <adj>90.4253607086553046</adj> <stdev>15.2121897317206969</stdev>
   <qrr>0.189</qrr> <f>39.684</f> <std-residual>0.266</std-residual>
   <err-obs>8.426</err-obs> <err-adj>3.065</err-adj>
   </distance>
<direction> <from>4424</from> <to>4341</to>
   <obs>251.4230000000000018</obs> <adj>251.4205359818604393</adj> <stdev>39.9032937806768189</stdev>
   <qrr>0.255</qrr> <f>13.697</f> <std-residual>1.055</std-residual>
   <err-obs>-96.558</err-obs> <err-adj>-71.918</err-adj>
   </direction>
<distance> <from>4424</from> <to>4362</to>
   <obs>295.2799999999999727</obs> <adj>295.2830199106401210</adj> <stdev>16.0793891559511621</stdev>
   <qrr>0.299</qrr> <f>46.326</f> <std-residual>0.119</std-residual>
   <err-obs>4.242</err-obs> <err-adj>1.222</err-adj>
   </distance>
<direction> <from>4424</from> <to>4362</to>
   <obs>370.2549999999999955</obs> <adj>370.2574295227191215</adj> <stdev>33.1860206395777055</stdev>
   <qrr>0.484</qrr> <f>28.225</f> <std-residual>0.755</std-residual>
   <err-obs>50.110</err-obs> <err-adj>25.814</err-adj>
   </direction>
<distance> <from>4341</from> <to>4424</to>
   <obs>90.4300000000000068</obs> <adj>90.4253607086553046</adj> <stdev>15.2121897317207004</stdev>
   <qrr>0.189</qrr> <f>39.684</f> <std-residual>0.231</std-residual>
   <err-obs>-7.292</err-obs> <err-adj>-2.653</err-adj>
   </distance>
<direction> <from>4341</from> <to>4424</to>
   <obs>399.9979999999999905</obs> <adj>399.9988707838713253</adj> <stdev>42.2259953475066894</stdev>
   <qrr>0.166</qrr> <f>8.674</f> <std-residual>0.462</std-residual>
   <err-obs>52.472</err-obs> <err-adj>43.764</err-adj>
   </direction>
<distance> <from>4341</from> <to>4340</to>
   <obs>109.3799999999999955</obs> <adj>109.3743169039346697</adj> <stdev>14.7948640090962549</stdev>
   <qrr>0.205</qrr> <f>42.343</f> <std-residual>0.271</std-residual>
   <err-obs>-8.513</err-obs> <err-adj>-2.830</err-adj>
   </distance>
<direction> <from>4341</from> <to>4340</to>
   <obs>243.8119999999999834</obs> <adj>243.8111292161286485</adj> <stdev>42.2259953475067107</stdev>
   <qrr>0.166</qrr> <f>8.674</f> <std-residual>0.462</std-residual>
   <err-obs>-52.472</err-obs> <err-adj>-43.764</err-adj>
   </direction>
<distance> <from>4340</from> <to>4341</to>
   <obs>109.3900000000000006</obs> <adj>109.3743169039346697</adj> <stdev>14.7948640090962549</stdev>
   <qrr>0.205</qrr> <f>42.343</f> <std-residual>0.748</std-residual>
   <err-obs>-23.493</err-obs> <err-adj>-7.810</err-adj>
   </distance>
<direction> <from>4340</from> <to>4341</to>
   <obs>0.0000000000000000</obs> <adj>399.9993558523462980</adj> <stdev>43.3838530290166844</stdev>
   <qrr>0.119</qrr> <f>6.170</f> <std-residual>0.403</std-residual>
   <err-obs>-53.865</err-obs> <err-adj>-47.423</err-adj>
   </direction>
<distance> <from>4340</from> <to>4344</to>
   <obs>146.6100000000000136</obs> <adj>146.5951669488362086</adj> <stdev>11.6343694230091437</stdev>
   <qrr>0.265</qrr> <f>56.131</f> <std-residual>0.622</std-residual>
   <err-obs>-18.368</err-obs> <err-adj>-3.535</err-adj>
   </distance>
<direction> <from>4340</from> <to>4344</to>
   <obs>220.5709999999999695</obs> <adj>220.5737037485113774</adj> <stdev>39.6505505053506724</stdev>
   <qrr>0.264</qrr> <f>14.244</f> <std-residual>1.137</std-residual>
   <err-obs>102.186</err-obs> <err-adj>75.148</err-adj>
   </direction>
<distance> <from>4340</from> <to>4343</to>
   <obs>123.6200000000000045</obs> <adj>123.6020725234344155</adj> <stdev>11.8358808230296333</stdev>
   <qrr>0.250</qrr> <f>54.458</f> <std-residual>0.775</std-residual>
   <err-obs>-22.619</err-obs> <err-adj>-4.691</err-adj>
   </distance>
<direction> <from>4340</from> <to>4343</to>
   <obs>180.3789999999999907</obs> <adj>180.3769403991422848</adj> <stdev>41.3189324644573190</stdev>
   <qrr>0.201</qrr> <f>10.636</f> <std-residual>0.993</std-residual>
   <err-obs>-102.264</err-obs> <err-adj>-81.668</err-adj>
   </direction>
<distance> <from>4344</from> <to>4340</to>
   <obs>146.6100000000000136</obs> <adj>146.5951669488362086</adj> <stdev>11.6343694230091437</stdev>
   <qrr>0.265</qrr> <f>56.131</f> <std-residual>0.622</std-residual>
   <err-obs>-18.368</err-obs> <err-adj>-3.535</err-adj>
   </distance>
<direction> <from>4344</from> <to>4340</to>
   <obs>0.0000000000000000</obs> <adj>399.9952674847083358</adj> <stdev>41.1366813198549579</stdev>
   <qrr>0.208</qrr> <f>11.030</f> <std-residual>2.242</std-residual>
   <err-obs>-227.055</err-obs> <err-adj>-179.729</err-adj>
   </direction>
<distance> <from>4344</from> <to>164000000509</to>
   <obs>37.0399999999999991</obs> <adj>37.0336709558510435</adj> <stdev>11.7892724679012080</stdev>
   <qrr>0.204</qrr> <f>50.849</f> <std-residual>0.303</std-residual>
   <err-obs>-8.345</err-obs> <err-adj>-2.016</err-adj>
   </distance>
<direction> <from>4344</from> <to>164000000509</to>
   <obs>160.5719999999999743</obs> <adj>160.5767325152916385</adj> <stdev>41.1366813198549792</stdev>
   <qrr>0.208</qrr> <f>11.030</f> <std-residual>2.242</std-residual>
   <err-obs>227.055</err-obs> <err-adj>179.729</err-adj>
   </direction>
<distance> <from>4344</from> <to>4343</to>
   <obs>86.6899999999999977</obs> <adj>86.6930092320277623</adj> <stdev>11.1239313366729089</stdev>
   <qrr>0.237</qrr> <f>55.739</f> <std-residual>0.134</std-residual>
   <err-obs>3.742</err-obs> <err-adj>0.733</err-adj>
   </distance>
<direction> <from>4344</from> <to>4343</to>
   <obs>0.0000000000000000</obs> <adj>0.0026703239665932</adj> <stdev>43.5602351725811445</stdev>
   <qrr>0.112</qrr> <f>5.788</f> <std-residual>1.723</std-residual>
   <err-obs>237.545</err-obs> <err-adj>210.842</err-adj>
   </direction>
<distance> <from>4344</from> <to>164000000509</to>
   <obs>37.0399999999999991</obs> <adj>37.0336709558510435</adj> <stdev>11.7892724679012080</stdev>
   <qrr>0.204</qrr> <f>50.849</f> <std-residual>0.303</std-residual>
   <err-obs>-8.345</err-obs> <err-adj>-2.016</err-adj>
   </distance>
<direction> <from>4344</from> <to>164000000509</to>
   <obs>96.9119999999999919</obs> <adj>96.9078313099531954</adj> <stdev>40.5186200161254604</stdev>
   <qrr>0.232</qrr> <f>12.367</f> <std-residual>1.872</std-residual>
   <err-obs>-179.655</err-obs> <err-adj>-137.969</err-adj>
   </direction>
<distance> <from>4344</from> <to>4345</to>
   <obs>115.5100000000000051</obs> <adj>115.5074489467000518</adj> <stdev>16.0022013469076931</stdev>
   <qrr>0.191</qrr> <f>37.985</f> <std-residual>0.126</std-residual>
   <err-obs>-4.145</err-obs> <err-adj>-1.594</err-adj>
   </distance>
<direction> <from>4344</from> <to>4345</to>
   <obs>273.1309999999999718</obs> <adj>273.1324983660801990</adj> <stdev>41.2770090944020183</stdev>
   <qrr>0.203</qrr> <f>10.726</f> <std-residual>0.719</std-residual>
   <err-obs>73.803</err-obs> <err-adj>58.820</err-adj>
   </direction>
<direction> <from>4362</from> <to>000921032160</to>
   <obs>0.0000000000000000</obs> <adj>0.0005793602007994</adj> <stdev>33.3134148586476329</stdev>
   <qrr>0.480</qrr> <f>27.950</f> <std-residual>0.181</std-residual>
   <err-obs>12.048</err-obs> <err-adj>6.254</err-adj>
   </direction>
<distance> <from>4362</from> <to>4424</to>
   <obs>295.2900000000000205</obs> <adj>295.2830199106401210</adj> <stdev>16.0793891559511621</stdev>
   <qrr>0.299</qrr> <f>46.326</f> <std-residual>0.276</std-residual>
   <err-obs>-9.805</err-obs> <err-adj>-2.825</err-adj>
   </distance>
<direction> <from>4362</from> <to>4424</to>
   <obs>147.9240000000000066</obs> <adj>147.9163319864849768</adj> <stdev>35.6049769295810421</stdev>
   <qrr>0.407</qrr> <f>22.994</f> <std-residual>2.600</std-residual>
   <err-obs>-188.401</err-obs> <err-adj>-111.721</err-adj>
   </direction>
<distance> <from>4362</from> <to>4361</to>
   <obs>30.4200000000000017</obs> <adj>30.4237457568330676</adj> <stdev>14.7840184933141945</stdev>
   <qrr>0.163</qrr> <f>37.968</f> <std-residual>0.200</std-residual>
   <err-obs>6.089</err-obs> <err-adj>2.343</err-adj>
   </distance>
<direction> <from>4362</from> <to>4361</to>
   <obs>238.9230000000000018</obs> <adj>238.9256710502838246</adj> <stdev>41.0098608546844616</stdev>
   <qrr>0.213</qrr> <f>11.304</f> <std-residual>1.251</std-residual>
   <err-obs>125.223</err-obs> <err-adj>98.512</err-adj>
   </direction>
<distance> <from>4362</from> <to>4425</to>
   <obs>68.8100000000000023</obs> <adj>68.7887281019810075</adj> <stdev>14.7235901755344418</stdev>
   <qrr>0.184</qrr> <f>40.441</f> <std-residual>1.071</std-residual>
   <err-obs>-32.966</err-obs> <err-adj>-11.694</err-adj>
   </distance>
<direction> <from>4362</from> <to>4425</to>
   <obs>4.3849999999999989</obs> <adj>4.3894176030304193</adj> <stdev>37.4176735544891983</stdev>
   <qrr>0.345</qrr> <f>19.073</f> <std-residual>1.626</std-residual>
   <err-obs>128.014</err-obs> <err-adj>83.838</err-adj>
   </direction>
<distance> <from>4425</from> <to>4362</to>
   <obs>68.7999999999999972</obs> <adj>68.7887281019810075</adj> <stdev>14.7235901755344365</stdev>
   <qrr>0.184</qrr> <f>40.441</f> <std-residual>0.568</std-residual>
   <err-obs>-17.468</err-obs> <err-adj>-6.196</err-adj>
   </distance>
<direction> <from>4425</from> <to>4362</to>
   <obs>0.0000000000000000</obs> <adj>399.9957304973834766</adj> <stdev>38.7654430864753863</stdev>
   <qrr>0.297</qrr> <f>16.158</f> <std-residual>1.694</std-residual>
   <err-obs>-143.727</err-obs> <err-adj>-101.032</err-adj>
   </direction>
<direction> <from>4425</from> <to>000921032160</to>
   <obs>194.6559999999999775</obs> <adj>194.6590686470468370</adj> <stdev>37.1199686755754783</stdev>
   <qrr>0.355</qrr> <f>19.717</f> <std-residual>1.113</std-residual>
   <err-obs>86.327</err-obs> <err-adj>55.641</err-adj>
   </direction>
<distance> <from>4425</from> <to>4426</to>
   <obs>138.9399999999999977</obs> <adj>138.9392581655728804</adj> <stdev>14.8178284538965528</stdev>
   <qrr>0.222</qrr> <f>43.754</f> <std-residual>0.034</std-residual>
   <err-obs>-1.085</err-obs> <err-adj>-0.343</err-adj>
   </distance>
<direction> <from>4425</from> <to>4426</to>
   <obs>321.8839999999999577</obs> <adj>321.8852008555696216</adj> <stdev>37.6530171363262269</stdev>
   <qrr>0.336</qrr> <f>18.564</f> <std-residual>0.448</std-residual>
   <err-obs>35.653</err-obs> <err-adj>23.644</err-adj>
   </direction>
<distance> <from>4425</from> <to>4427</to>
   <obs>54.5600000000000023</obs> <adj>54.5600000000000023</adj> <stdev>24.3926946073059376</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<direction> <from>4425</from> <to>4427</to>
   <obs>282.4340000000000259</obs> <adj>282.4340000000000259</adj> <stdev>46.2364844680491984</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<direction> <from>4426</from> <to>000921032160</to>
   <obs>0.0000000000000000</obs> <adj>0.0000664833837543</adj> <stdev>31.9991748929506699</stdev>
   <qrr>0.521</qrr> <f>30.792</f> <std-residual>0.020</std-residual>
   <err-obs>1.276</err-obs> <err-adj>0.611</err-adj>
   </direction>
<direction> <from>4426</from> <to>000921032150</to>
   <obs>143.1889999999999930</obs> <adj>143.1892550244512279</adj> <stdev>29.0937392586184522</stdev>
   <qrr>0.603</qrr> <f>37.076</f> <std-residual>0.071</std-residual>
   <err-obs>4.222</err-obs> <err-adj>1.672</err-adj>
   </direction>
<distance> <from>4426</from> <to>4425</to>
   <obs>138.9399999999999977</obs> <adj>138.9392581655728804</adj> <stdev>14.8178284538965492</stdev>
   <qrr>0.222</qrr> <f>43.754</f> <std-residual>0.034</std-residual>
   <err-obs>-1.085</err-obs> <err-adj>-0.343</err-adj>
   </distance>
<direction> <from>4426</from> <to>4425</to>
   <obs>347.8789999999999623</obs> <adj>347.8805929973422053</adj> <stdev>37.3641207955881924</stdev>
   <qrr>0.347</qrr> <f>19.189</f> <std-residual>0.585</std-residual>
   <err-obs>45.913</err-obs> <err-adj>29.983</err-adj>
   </direction>
<distance> <from>4426</from> <to>4428</to>
   <obs>181.3899999999999864</obs> <adj>181.3845314636789396</adj> <stdev>15.3011576724428018</stdev>
   <qrr>0.240</qrr> <f>44.004</f> <std-residual>0.242</std-residual>
   <err-obs>-7.966</err-obs> <err-adj>-2.498</err-adj>
   </distance>
<direction> <from>4426</from> <to>4428</to>
   <obs>149.3360000000000127</obs> <adj>149.3340854948227729</adj> <stdev>35.6108526071544915</stdev>
   <qrr>0.406</qrr> <f>22.981</f> <std-residual>0.649</std-residual>
   <err-obs>-47.062</err-obs> <err-adj>-27.917</err-adj>
   </direction>
<direction> <from>4428</from> <to>000921032160</to>
   <obs>0.0000000000000000</obs> <adj>0.0036646293461369</adj> <stdev>29.0520854981521630</stdev>
   <qrr>0.605</qrr> <f>37.166</f> <std-residual>1.019</std-residual>
   <err-obs>60.553</err-obs> <err-adj>23.907</err-adj>
   </direction>
<direction> <from>4428</from> <to>000921032150</to>
   <obs>155.7969999999999686</obs> <adj>155.7918012360170223</adj> <stdev>33.4181179572046929</stdev>
   <qrr>0.477</qrr> <f>27.723</f> <std-residual>1.627</std-residual>
   <err-obs>-108.849</err-obs> <err-adj>-56.862</err-adj>
   </direction>
<distance> <from>4428</from> <to>4426</to>
   <obs>181.3799999999999955</obs> <adj>181.3845314636789396</adj> <stdev>15.3011576724428000</stdev>
   <qrr>0.240</qrr> <f>44.004</f> <std-residual>0.200</std-residual>
   <err-obs>6.601</err-obs> <err-adj>2.070</err-adj>
   </distance>
<direction> <from>4428</from> <to>4426</to>
   <obs>364.7810000000000059</obs> <adj>364.7865044960112186</adj> <stdev>35.5907287054437020</stdev>
   <qrr>0.407</qrr> <f>23.025</f> <std-residual>1.865</std-residual>
   <err-obs>135.087</err-obs> <err-adj>80.042</err-adj>
   </direction>
<distance> <from>4428</from> <to>000921032161</to>
   <obs>55.0200000000000031</obs> <adj>54.9855986112426223</adj> <stdev>11.8409868132037932</stdev>
   <qrr>0.213</qrr> <f>51.475</f> <std-residual>1.612</std-residual>
   <err-obs>-44.997</err-obs> <err-adj>-10.595</err-adj>
   </distance>
<direction> <from>4428</from> <to>000921032161</to>
   <obs>69.4399999999999835</obs> <adj>69.4360296386255840</adj> <stdev>36.8964050838044813</stdev>
   <qrr>0.363</qrr> <f>20.201</f> <std-residual>1.425</std-residual>
   <err-obs>-109.314</err-obs> <err-adj>-69.610</err-adj>
   </direction>
<distance> <from>4343</from> <to>4342</to>
   <obs>77.4399999999999977</obs> <adj>77.4690119807611381</adj> <stdev>13.5539054570024007</stdev>
   <qrr>0.204</qrr> <f>45.610</f> <std-residual>1.387</std-residual>
   <err-obs>41.200</err-obs> <err-adj>12.188</err-adj>
   </distance>
<direction> <from>4343</from> <to>4342</to>
   <obs>0.0000000000000000</obs> <adj>0.0024338432358535</adj> <stdev>44.2607417896632498</stdev>
   <qrr>0.084</qrr> <f>4.273</f> <std-residual>1.820</std-residual>
   </direction>
<distance> <from>4343</from> <to>4344</to>
   <obs>86.6899999999999977</obs> <adj>86.6930092320277623</adj> <stdev>11.1239313366729107</stdev>
   <qrr>0.237</qrr> <f>55.739</f> <std-residual>0.134</std-residual>
   <err-obs>3.742</err-obs> <err-adj>0.733</err-adj>
   </distance>
<direction> <from>4343</from> <to>4344</to>
   <obs>225.6679999999999779</obs> <adj>225.6655661567641289</adj> <stdev>44.2607417896633919</stdev>
   <qrr>0.084</qrr> <f>4.273</f> <std-residual>1.820</std-residual>
   </direction>
<distance> <from>4342</from> <to>4340</to>
   <obs>121.8799999999999955</obs> <adj>121.8659878384915061</adj> <stdev>14.7327622958336963</stdev>
   <qrr>0.213</qrr> <f>43.220</f> <std-residual>0.656</std-residual>
   <err-obs>-20.679</err-obs> <err-adj>-6.667</err-adj>
   </distance>
<direction> <from>4342</from> <to>4340</to>
   <obs>0.0000000000000000</obs> <adj>0.0023594197486317</adj> <stdev>43.3416441144770133</stdev>
   <qrr>0.121</qrr> <f>6.261</f> <std-residual>1.465</std-residual>
   <err-obs>194.513</err-obs> <err-adj>170.919</err-adj>
   </direction>
<distance> <from>4342</from> <to>4343</to>
   <obs>77.4599999999999937</obs> <adj>77.4690119807611381</adj> <stdev>13.5539054570024025</stdev>
   <qrr>0.204</qrr> <f>45.610</f> <std-residual>0.431</std-residual>
   <err-obs>12.798</err-obs> <err-adj>3.786</err-adj>
   </distance>
<direction> <from>4342</from> <to>4343</to>
   <obs>319.0869999999999891</obs> <adj>319.0846405802513459</adj> <stdev>43.3416441144769777</stdev>
   <qrr>0.121</qrr> <f>6.261</f> <std-residual>1.465</std-residual>
   <err-obs>-194.513</err-obs> <err-adj>-170.919</err-adj>
   </direction>
<distance> <from>4361</from> <to>4360</to>
   <obs>116.0900000000000034</obs> <adj>116.0846255392381323</adj> <stdev>15.9374311567761673</stdev>
   <qrr>0.193</qrr> <f>38.258</f> <std-residual>0.265</std-residual>
   <err-obs>-8.685</err-obs> <err-adj>-3.311</err-adj>
   </distance>
<direction> <from>4361</from> <to>4360</to>
   <obs>399.9990000000000236</obs> <adj>0.0016777387526190</adj> <stdev>40.9928125117235851</stdev>
   <qrr>0.214</qrr> <f>11.341</f> <std-residual>1.252</std-residual>
   <err-obs>125.153</err-obs> <err-adj>98.375</err-adj>
   </direction>
<distance> <from>4361</from> <to>4362</to>
   <obs>30.4200000000000017</obs> <adj>30.4237457568330676</adj> <stdev>14.7840184933141945</stdev>
   <qrr>0.163</qrr> <f>37.968</f> <std-residual>0.200</std-residual>
   <err-obs>6.089</err-obs> <err-adj>2.343</err-adj>
   </distance>
<direction> <from>4361</from> <to>4362</to>
   <obs>248.0610000000000070</obs> <adj>248.0587345666840520</adj> <stdev>41.7737421831348215</stdev>
   <qrr>0.184</qrr> <f>9.652</f> <std-residual>1.143</std-residual>
   <err-obs>-123.306</err-obs> <err-adj>-100.652</err-adj>
   </direction>
<distance> <from>4361</from> <to>4363</to>
   <obs>119.0600000000000023</obs> <adj>119.0608886245052673</adj> <stdev>16.5307717887760681</stdev>
   <qrr>0.185</qrr> <f>36.131</f> <std-residual>0.045</std-residual>
   <err-obs>1.501</err-obs> <err-adj>0.612</err-adj>
   </distance>
<direction> <from>4361</from> <to>4363</to>
   <obs>101.4099999999999966</obs> <adj>101.4095876945633705</adj> <stdev>43.5176738410477952</stdev>
   <qrr>0.114</qrr> <f>5.880</f> <std-residual>0.264</std-residual>
   <err-obs>-36.121</err-obs> <err-adj>-31.998</err-adj>
   </direction>
<distance> <from>4363</from> <to>4361</to>
   <obs>119.0600000000000023</obs> <adj>119.0608886245052673</adj> <stdev>16.5307717887760681</stdev>
   <qrr>0.185</qrr> <f>36.131</f> <std-residual>0.045</std-residual>
   <err-obs>1.501</err-obs> <err-adj>0.612</err-adj>
   </distance>
<direction> <from>4363</from> <to>4361</to>
   <obs>0.0000000000000000</obs> <adj>0.0004685644743094</adj> <stdev>43.7872556923327778</stdev>
   <qrr>0.103</qrr> <f>5.297</f> <std-residual>0.316</std-residual>
   <err-obs>45.431</err-obs> <err-adj>40.745</err-adj>
   </direction>
<distance> <from>4363</from> <to>4364</to>
   <obs>32.2100000000000009</obs> <adj>32.2143386340793754</adj> <stdev>15.7701894468993142</stdev>
   <qrr>0.150</qrr> <f>33.946</f> <std-residual>0.242</std-residual>
   <err-obs>7.697</err-obs> <err-adj>3.358</err-adj>
   </distance>
<direction> <from>4363</from> <to>4364</to>
   <obs>74.8239999999999981</obs> <adj>74.8235314355256946</adj> <stdev>43.7872556923327636</stdev>
   <qrr>0.103</qrr> <f>5.297</f> <std-residual>0.316</std-residual>
   <err-obs>-45.431</err-obs> <err-adj>-40.745</err-adj>
   </direction>
<distance> <from>4364</from> <to>4363</to>
   <obs>32.2199999999999989</obs> <adj>32.2143386340793754</adj> <stdev>15.7701894468993142</stdev>
   <qrr>0.150</qrr> <f>33.946</f> <std-residual>0.316</std-residual>
   <err-obs>-10.044</err-obs> <err-adj>-4.382</err-adj>
   </distance>
<direction> <from>4364</from> <to>4363</to>
   <obs>0.0000000000000000</obs> <adj>0.0004891849655898</adj> <stdev>44.2978230573274914</stdev>
   <qrr>0.082</qrr> <f>4.193</f> <std-residual>0.369</std-residual>
   </direction>
<distance> <from>4364</from> <to>4365</to>
   <obs>25.1400000000000006</obs> <adj>25.1393495060846597</adj> <stdev>15.6787115715395178</stdev>
   <qrr>0.148</qrr> <f>33.880</f> <std-residual>0.037</std-residual>
   <err-obs>-1.156</err-obs> <err-adj>-0.505</err-adj>
   </distance>
<direction> <from>4364</from> <to>4365</to>
   <obs>200.2299999999999898</obs> <adj>200.2295108150343879</adj> <stdev>44.2978230573285643</stdev>
   <qrr>0.082</qrr> <f>4.193</f> <std-residual>0.369</std-residual>
   </direction>
<distance> <from>4365</from> <to>4364</to>
   <obs>25.1400000000000006</obs> <adj>25.1393495060846597</adj> <stdev>15.6787115715395178</stdev>
   <qrr>0.148</qrr> <f>33.880</f> <std-residual>0.037</std-residual>
   <err-obs>-1.156</err-obs> <err-adj>-0.505</err-adj>
   </distance>
<direction> <from>4365</from> <to>4364</to>
   <obs>399.9990000000000236</obs> <adj>399.9995053471080269</adj> <stdev>44.5892799247257869</stdev>
   <qrr>0.070</qrr> <f>3.563</f> <std-residual>0.413</std-residual>
   </direction>
<distance> <from>4365</from> <to>4366</to>
   <obs>38.2400000000000020</obs> <adj>38.2445025927893170</adj> <stdev>15.8281111498002236</stdev>
   <qrr>0.152</qrr> <f>34.086</f> <std-residual>0.249</std-residual>
   <err-obs>7.962</err-obs> <err-adj>3.459</err-adj>
   </distance>
<direction> <from>4365</from> <to>4366</to>
   <obs>217.0349999999999682</obs> <adj>217.0344946528919934</adj> <stdev>44.5892799247253180</stdev>
   <qrr>0.070</qrr> <f>3.563</f> <std-residual>0.413</std-residual>
   </direction>
<distance> <from>4366</from> <to>4365</to>
   <obs>38.2500000000000000</obs> <adj>38.2445025927893170</adj> <stdev>15.8281111498002254</stdev>
   <qrr>0.152</qrr> <f>34.086</f> <std-residual>0.304</std-residual>
   <err-obs>-9.721</err-obs> <err-adj>-4.223</err-adj>
   </distance>
<direction> <from>4366</from> <to>4365</to>
   <obs>0.0000000000000000</obs> <adj>0.0005369162144859</adj> <stdev>44.8678654874221579</stdev>
   <qrr>0.058</qrr> <f>2.960</f> <std-residual>0.481</std-residual>
   </direction>
<distance> <from>4366</from> <to>4367</to>
   <obs>42.7700000000000031</obs> <adj>42.7697521108105576</adj> <stdev>15.8120158717512318</stdev>
   <qrr>0.155</qrr> <f>34.444</f> <std-residual>0.014</std-residual>
   <err-obs>-0.435</err-obs> <err-adj>-0.187</err-adj>
   </distance>
<direction> <from>4366</from> <to>4367</to>
   <obs>220.6419999999999675</obs> <adj>220.6414630837854816</adj> <stdev>44.8678654874219802</stdev>
   <qrr>0.058</qrr> <f>2.960</f> <std-residual>0.481</std-residual>
   </direction>
<distance> <from>4367</from> <to>4366</to>
   <obs>42.7700000000000031</obs> <adj>42.7697521108105576</adj> <stdev>15.8120158717512354</stdev>
   <qrr>0.155</qrr> <f>34.444</f> <std-residual>0.014</std-residual>
   <err-obs>-0.435</err-obs> <err-adj>-0.187</err-adj>
   </distance>
<direction> <from>4367</from> <to>4366</to>
   <obs>0.0000000000000000</obs> <adj>0.0005782748557738</adj> <stdev>44.9300514841853555</stdev>
   <qrr>0.056</qrr> <f>2.826</f> <std-residual>0.530</std-residual>
   </direction>
<distance> <from>4367</from> <to>4347</to>
   <obs>86.9899999999999949</obs> <adj>86.9798521888327087</adj> <stdev>16.3191950954294001</stdev>
   <qrr>0.171</qrr> <f>35.092</f> <std-residual>0.531</std-residual>
   <err-obs>-17.536</err-obs> <err-adj>-7.388</err-adj>
   </distance>
<direction> <from>4367</from> <to>4347</to>
   <obs>208.3639999999999759</obs> <adj>208.3634217251442067</adj> <stdev>44.9300514841852419</stdev>
   <qrr>0.056</qrr> <f>2.826</f> <std-residual>0.530</std-residual>
   </direction>
<distance> <from>4347</from> <to>4367</to>
   <obs>86.9699999999999989</obs> <adj>86.9798521888327087</adj> <stdev>16.3191950954294001</stdev>
   <qrr>0.171</qrr> <f>35.092</f> <std-residual>0.515</std-residual>
   <err-obs>17.025</err-obs> <err-adj>7.173</err-adj>
   </distance>
<direction> <from>4347</from> <to>4367</to>
   <obs>399.9990000000000236</obs> <adj>399.9996649207118367</adj> <stdev>44.3053791926595011</stdev>
   <qrr>0.082</qrr> <f>4.177</f> <std-residual>0.503</std-residual>
   </direction>
<distance> <from>4347</from> <to>164000000509</to>
   <obs>115.7500000000000000</obs> <adj>115.7494709148498515</adj> <stdev>16.7994548919326299</stdev>
   <qrr>0.179</qrr> <f>34.907</f> <std-residual>0.027</std-residual>
   <err-obs>-0.918</err-obs> <err-adj>-0.389</err-adj>
   </distance>
<direction> <from>4347</from> <to>164000000509</to>
   <obs>174.4670000000000130</obs> <adj>174.4663350792881715</adj> <stdev>44.3053791926594798</stdev>
   <qrr>0.082</qrr> <f>4.177</f> <std-residual>0.503</std-residual>
   </direction>
<distance> <from>4347</from> <to>4368</to>
   <obs>75.4599999999999937</obs> <adj>75.4599999999999937</adj> <stdev>17.5884288325087823</stdev>
   <qrr>0.145</qrr> <f>29.289</f> <std-residual>0.000</std-residual>
   <err-obs>0.000</err-obs> <err-adj>0.000</err-adj>
   </distance>
<direction> <from>4347</from> <to>4368</to>
   <obs>62.6979999999999933</obs> <adj>62.6979999999999933</adj> <stdev>46.2364844680491061</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<distance> <from>4368</from> <to>4347</to>
   <obs>75.4599999999999937</obs> <adj>75.4599999999999937</adj> <stdev>17.5884288325087788</stdev>
   <qrr>0.145</qrr> <f>29.289</f> <std-residual>0.000</std-residual>
   <err-obs>0.000</err-obs> <err-adj>0.000</err-adj>
   </distance>
<distance> <from>4360</from> <to>4345</to>
   <obs>101.9800000000000040</obs> <adj>101.9784036099170521</adj> <stdev>15.8665849261086898</stdev>
   <qrr>0.186</qrr> <f>37.751</f> <std-residual>0.080</std-residual>
   <err-obs>-2.606</err-obs> <err-adj>-1.010</err-adj>
   </distance>
<direction> <from>4360</from> <to>4345</to>
   <obs>0.0050000000000000</obs> <adj>0.0063003826581347</adj> <stdev>43.6012130579289519</stdev>
   <qrr>0.111</qrr> <f>5.700</f> <std-residual>0.845</std-residual>
   <err-obs>117.424</err-obs> <err-adj>104.420</err-adj>
   </direction>
<distance> <from>4360</from> <to>4361</to>
   <obs>116.0900000000000034</obs> <adj>116.0846255392381323</adj> <stdev>15.9374311567761708</stdev>
   <qrr>0.193</qrr> <f>38.258</f> <std-residual>0.265</std-residual>
   <err-obs>-8.685</err-obs> <err-adj>-3.311</err-adj>
   </distance>
<direction> <from>4360</from> <to>4361</to>
   <obs>180.8170000000000073</obs> <adj>180.8156996173418634</adj> <stdev>43.6012130579289590</stdev>
   <qrr>0.111</qrr> <f>5.700</f> <std-residual>0.845</std-residual>
   <err-obs>-117.424</err-obs> <err-adj>-104.420</err-adj>
   </direction>
<distance> <from>4345</from> <to>4344</to>
   <obs>115.5000000000000000</obs> <adj>115.5074489467000518</adj> <stdev>16.0022013469076967</stdev>
   <qrr>0.191</qrr> <f>37.974</f> <std-residual>0.368</std-residual>
   <err-obs>12.107</err-obs> <err-adj>4.658</err-adj>
   </distance>
<direction> <from>4345</from> <to>4344</to>
   <obs>0.0000000000000000</obs> <adj>399.9999809365452279</adj> <stdev>43.6925144251256015</stdev>
   <qrr>0.107</qrr> <f>5.502</f> <std-residual>0.013</std-residual>
   <err-obs>-1.781</err-obs> <err-adj>-1.591</err-adj>
   </direction>
<distance> <from>4345</from> <to>4360</to>
   <obs>101.9800000000000040</obs> <adj>101.9784036099170521</adj> <stdev>15.8665849261086898</stdev>
   <qrr>0.186</qrr> <f>37.751</f> <std-residual>0.080</std-residual>
   <err-obs>-2.606</err-obs> <err-adj>-1.010</err-adj>
   </distance>
<direction> <from>4345</from> <to>4360</to>
   <obs>179.7870000000000061</obs> <adj>179.7870190634548067</adj> <stdev>43.6925144251256015</stdev>
   <qrr>0.107</qrr> <f>5.502</f> <std-residual>0.013</std-residual>
   <err-obs>1.781</err-obs> <err-adj>1.591</err-adj>
   </direction>
<direction> <from>000921030280</from> <to>000921032160</to>
   <obs>399.9990000000000236</obs> <adj>0.0030932803607584</adj> <stdev>21.7842143435768101</stdev>
   <qrr>0.777</qrr> <f>52.885</f> <std-residual>1.004</std-residual>
   <err-obs>52.612</err-obs> <err-adj>11.679</err-adj>
   </direction>
<distance> <from>000921030280</from> <to>164000000513</to>
   <obs>114.8299999999999983</obs> <adj>114.7845650990914521</adj> <stdev>0.0000000000000000</stdev>
   <qrr>0.311</qrr> <f>100.000</f> <std-residual>1.762</std-residual>
   <err-obs>-45.435</err-obs> <err-adj>0.000</err-adj>
   </distance>
<direction> <from>000921030280</from> <to>164000000513</to>
   <obs>142.1539999999999964</obs> <adj>142.1567223548077550</adj> <stdev>21.7842143435768101</stdev>
   <qrr>0.777</qrr> <f>52.885</f> <std-residual>0.668</std-residual>
   <err-obs>34.991</err-obs> <err-adj>7.767</err-adj>
   </direction>
<direction> <from>000921030280</from> <to>000921032150</to>
   <obs>93.1209999999999951</obs> <adj>93.1156553025197695</adj> <stdev>21.7842143435768101</stdev>
   <qrr>0.777</qrr> <f>52.885</f> <std-residual>1.311</std-residual>
   <err-obs>-68.696</err-obs> <err-adj>-15.249</err-adj>
   </direction>
<distance> <from>000921030280</from> <to>000921030350</to>
   <obs>1635.3099999999999454</obs> <adj>1635.0624105823587797</adj> <stdev>0.0000000000000000</stdev>
   <qrr>1.736</qrr> <f>100.000</f> <std-residual>4.062</std-residual>
   <err-obs>-247.589</err-obs> <err-adj>0.000</err-adj>
   </distance>
<direction> <from>000921030280</from> <to>000921030350</to>
   <obs>97.4309999999999832</obs> <adj>97.4290942169376990</adj> <stdev>21.7842143435768101</stdev>
   <qrr>0.777</qrr> <f>52.885</f> <std-residual>0.467</std-residual>
   <err-obs>-24.495</err-obs> <err-adj>-5.437</err-adj>
   </direction>
<distance> <from>000921030280</from> <to>4422</to>
   <obs>135.8199999999999932</obs> <adj>135.8042062617849695</adj> <stdev>14.5046092711208789</stdev>
   <qrr>0.224</qrr> <f>44.788</f> <std-residual>0.721</std-residual>
   <err-obs>-22.719</err-obs> <err-adj>-6.926</err-adj>
   </distance>
<direction> <from>000921030280</from> <to>4422</to>
   <obs>381.1979999999999222</obs> <adj>381.1984348453739244</adj> <stdev>34.3423124611304686</stdev>
   <qrr>0.448</qrr> <f>25.725</f> <std-residual>0.140</std-residual>
   <err-obs>9.700</err-obs> <err-adj>5.351</err-adj>
   </direction>
<direction> <from>000921032161</from> <to>000921032160</to>
   <obs>0.0000000000000000</obs> <adj>0.0044072261496617</adj> <stdev>29.8143024713935532</stdev>
   <qrr>0.584</qrr> <f>35.518</f> <std-residual>1.247</std-residual>
   <err-obs>75.440</err-obs> <err-adj>31.368</err-adj>
   </direction>
<direction> <from>000921032161</from> <to>000921032150</to>
   <obs>170.7909999999999684</obs> <adj>170.7825830534541183</adj> <stdev>29.8143024713935532</stdev>
   <qrr>0.584</qrr> <f>35.518</f> <std-residual>2.382</std-residual>
   <err-obs>-144.075</err-obs> <err-adj>-59.906</err-adj>
   </direction>
<distance> <from>000921032161</from> <to>4428</to>
   <obs>55.0200000000000031</obs> <adj>54.9855986112426223</adj> <stdev>11.8409868132037932</stdev>
   <qrr>0.213</qrr> <f>51.475</f> <std-residual>1.612</std-residual>
   <err-obs>-44.997</err-obs> <err-adj>-10.595</err-adj>
   </distance>
<direction> <from>000921032161</from> <to>4428</to>
   <obs>275.4560000000000173</obs> <adj>275.4600097203962150</adj> <stdev>37.6531277778994919</stdev>
   <qrr>0.336</qrr> <f>18.564</f> <std-residual>1.494</std-residual>
   <err-obs>119.047</err-obs> <err-adj>78.950</err-adj>
   </direction>
<distance> <from>164000000509</from> <to>4344</to>
   <obs>37.0200000000000031</obs> <adj>37.0336709558510435</adj> <stdev>11.7892724679012080</stdev>
   <qrr>0.204</qrr> <f>50.849</f> <std-residual>0.654</std-residual>
   <err-obs>18.026</err-obs> <err-adj>4.355</err-adj>
   </distance>
<direction> <from>164000000509</from> <to>4344</to>
   <obs>0.0000000000000000</obs> <adj>399.9992360215643998</adj> <stdev>41.8910695476780859</stdev>
   <qrr>0.179</qrr> <f>9.398</f> <std-residual>0.390</std-residual>
   <err-obs>-42.649</err-obs> <err-adj>-35.009</err-adj>
   </direction>
<distance> <from>164000000509</from> <to>4347</to>
   <obs>115.7500000000000000</obs> <adj>115.7494709148498515</adj> <stdev>16.7994548919326263</stdev>
   <qrr>0.179</qrr> <f>34.907</f> <std-residual>0.027</std-residual>
   <err-obs>-0.918</err-obs> <err-adj>-0.389</err-adj>
   </distance>
<direction> <from>164000000509</from> <to>4347</to>
   <obs>333.7849999999999682</obs> <adj>333.7857639784355683</adj> <stdev>41.8910695476780717</stdev>
   <qrr>0.179</qrr> <f>9.398</f> <std-residual>0.390</std-residual>
   <err-obs>42.649</err-obs> <err-adj>35.009</err-adj>
   </direction>

</observations>

</gama-local-adjustment>
