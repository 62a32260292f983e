<?xml version="1.0"?>
<gama-local-adjustment xmlns="http://www.gnu.org/software/gama/gama-local-adjustment">

<description>
Jaroslav Zeman,
Creating a new point field of the Ponikela cave
https://dspace.cvut.cz/handle/10467/84355
</description>

<network-general-parameters
   gama-local-version="2.15.1"
   gama-local-algorithm="envelope"
   gama-local-compiler="GNU C/C++ 11.2"
   axes-xy="sw"
   angles="left-handed"
/>

<network-processing-summary>

<coordinates-summary>
   <coordinates-summary-adjusted>    <count-xyz>40</count-xyz> <count-xy>0</count-xy> <count-z>1</count-z> </coordinates-summary-adjusted>
   <coordinates-summary-constrained> <count-xyz>0</count-xyz> <count-xy>0</count-xy> <count-z>0</count-z> </coordinates-summary-constrained>
   <coordinates-summary-fixed>       <count-xyz>1</count-xyz> <count-xy>1</count-xy> <count-z>0</count-z> </coordinates-summary-fixed>
</coordinates-summary>

<observations-summary>
   <distances>71</distances>
   <directions>71</directions>
   <angles>0</angles>
   <xyz-coords>0</xyz-coords>
   <h-diffs>0</h-diffs>
   <z-angles>71</z-angles>
   <s-dists>0</s-dists>
   <vectors>0</vectors>
   <azimuths>0</azimuths>
</observations-summary>

<project-equations>
   <equations>213</equations>
   <unknowns>147</unknowns>
   <degrees-of-freedom>66</degrees-of-freedom>
   <defect>0</defect>
   <sum-of-squares>9.1624687e+01</sum-of-squares>
   <connected-network/>
</project-equations>

<standard-deviation>
   <apriori>1.0000000e+00</apriori>
   <aposteriori>1.1782414e+00</aposteriori>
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
   <point> <id>5001</id> <x>990186.627000</x> <y>661743.146000</y> <z>424.694000</z> </point>
   <point> <id>5002</id> <x>990175.964000</x> <y>661756.767000</y> </point>
</fixed>

<approximate>
   <point> <id>100</id> <x>990183.331355</x> <y>661732.661709</y> <z>426.161013</z> </point>
   <point> <id>120</id> <x>990175.043802</x> <y>661718.240298</y> <z>420.425475</z> </point>
   <point> <id>125</id> <x>990171.838371</x> <y>661725.464316</y> <z>420.659014</z> </point>
   <point> <id>132</id> <x>990167.960939</x> <y>661741.827625</y> <z>412.664790</z> </point>
   <point> <id>200</id> <x>990181.540304</x> <y>661722.997963</y> <z>422.829780</z> </point>
   <point> <id>203</id> <x>990184.460086</x> <y>661714.384653</y> <z>426.682266</z> </point>
   <point> <id>208</id> <x>990185.482677</x> <y>661714.349055</y> <z>427.021665</z> </point>
   <point> <id>300</id> <x>990179.707758</x> <y>661730.251996</y> <z>426.586298</z> </point>
   <point> <id>301</id> <x>990178.060409</x> <y>661723.424766</y> <z>425.665974</z> </point>
   <point> <id>302</id> <x>990175.700606</x> <y>661716.813031</y> <z>421.636849</z> </point>
   <point> <id>303</id> <x>990182.786697</x> <y>661721.988731</y> <z>423.614299</z> </point>
   <point> <id>304</id> <x>990185.623942</x> <y>661715.443022</y> <z>427.005980</z> </point>
   <point> <id>305</id> <x>990183.329769</x> <y>661724.991683</y> <z>419.512682</z> </point>
   <point> <id>306</id> <x>990184.365768</x> <y>661727.234668</y> <z>416.918755</z> </point>
   <point> <id>307</id> <x>990187.290651</x> <y>661709.659181</y> <z>427.176431</z> </point>
   <point> <id>308</id> <x>990189.694884</x> <y>661707.202732</y> <z>427.368842</z> </point>
   <point> <id>309</id> <x>990188.334850</x> <y>661712.993218</y> <z>426.231209</z> </point>
   <point> <id>310</id> <x>990189.449128</x> <y>661718.782068</y> <z>421.077237</z> </point>
   <point> <id>311</id> <x>990192.174930</x> <y>661716.687397</y> <z>422.014831</z> </point>
   <point> <id>312</id> <x>990189.337152</x> <y>661722.812042</y> <z>419.014863</z> </point>
   <point> <id>313</id> <x>990189.504631</x> <y>661726.733286</y> <z>414.086054</z> </point>
   <point> <id>314</id> <x>990187.706449</x> <y>661727.131680</y> <z>411.524516</z> </point>
   <point> <id>320</id> <x>990171.568086</x> <y>661723.411231</y> <z>421.906331</z> </point>
   <point> <id>321</id> <x>990172.060697</x> <y>661733.077414</y> <z>416.001457</z> </point>
   <point> <id>322</id> <x>990174.138497</x> <y>661732.387309</y> <z>414.129780</z> </point>
   <point> <id>323</id> <x>990176.424640</x> <y>661734.898737</y> <z>411.751224</z> </point>
   <point> <id>324</id> <x>990181.934027</x> <y>661737.760197</y> <z>412.553986</z> </point>
   <point> <id>325</id> <x>990176.229168</x> <y>661742.041800</y> <z>412.661266</z> </point>
   <point> <id>326</id> <x>990169.923811</x> <y>661741.688882</y> <z>412.931499</z> </point>
   <point> <id>327</id> <x>990168.889274</x> <y>661747.503103</y> <z>416.339353</z> </point>
   <point> <id>328</id> <x>990173.325370</x> <y>661754.630365</y> <z>420.796361</z> </point>
   <point> <id>329</id> <x>990165.537413</x> <y>661750.545373</y> <z>416.351697</z> </point>
   <point> <id>330</id> <x>990177.724596</x> <y>661758.772182</y> <z>424.520863</z> </point>
   <point> <id>514</id> <x>990186.047852</x> <y>661706.995880</y> <z>431.228105</z> </point>
   <point> <id>515</id> <x>990174.849170</x> <y>661713.347914</y> <z>417.526830</z> </point>
   <point> <id>516</id> <x>990173.972097</x> <y>661713.290801</y> <z>417.380803</z> </point>
   <point> <id>3024</id> <x>990182.581340</x> <y>661738.222486</y> <z>411.734424</z> </point>
   <point> <id>3061</id> <x>990185.361815</x> <y>661725.889261</y> <z>415.946758</z> </point>
   <point> <id>3062</id> <x>990186.844549</x> <y>661727.533015</y> <z>412.527890</z> </point>
   <point> <id>3063</id> <x>990187.417454</x> <y>661727.724110</y> <z>410.906253</z> </point>
   <point> <id>5002</id> <z>424.624896</z> </point>
</approximate>

<!-- capital X,Y,Z denote constrained coordinates -->
<adjusted>
   <point> <id>100</id> <x>990183.3313551496248692</x> <y>661732.6617087208433077</y> <z>426.1610131504575634</z> </point>
   <point> <id>120</id> <x>990175.0438017618143931</x> <y>661718.2402976813027635</y> <z>420.4254752696880360</z> </point>
   <point> <id>125</id> <x>990171.8383707081666216</x> <y>661725.4643161235144362</y> <z>420.6590139162926221</z> </point>
   <point> <id>132</id> <x>990167.9609387901145965</x> <y>661741.8276246292516589</y> <z>412.6647903665790977</z> </point>
   <point> <id>200</id> <x>990181.5403035556664690</x> <y>661722.9979630123125389</y> <z>422.8297803615826638</z> </point>
   <point> <id>203</id> <x>990184.4600860319333151</x> <y>661714.3846528229769319</y> <z>426.6822659795305981</z> </point>
   <point> <id>208</id> <x>990185.4826769026694819</x> <y>661714.3490548762492836</y> <z>427.0216649672991025</z> </point>
   <point> <id>300</id> <x>990179.7077584445942193</x> <y>661730.2519961401121691</y> <z>426.5862984369134665</z> </point>
   <point> <id>301</id> <x>990178.0604090042179450</x> <y>661723.4247656771913171</y> <z>425.6659736651273533</z> </point>
   <point> <id>302</id> <x>990175.7006062280852348</x> <y>661716.8130314858863130</y> <z>421.6368485525619008</z> </point>
   <point> <id>303</id> <x>990182.7866969564929605</x> <y>661721.9887308150064200</y> <z>423.6142988102852769</z> </point>
   <point> <id>304</id> <x>990185.6239425251260400</x> <y>661715.4430216610198840</y> <z>427.0059798095599035</z> </point>
   <point> <id>305</id> <x>990183.3297694002976641</x> <y>661724.9916827360866591</y> <z>419.5126818335849066</z> </point>
   <point> <id>306</id> <x>990184.3657679740572348</x> <y>661727.2346687595127150</y> <z>416.9187547901762514</z> </point>
   <point> <id>307</id> <x>990187.2906517384108156</x> <y>661709.6591814869316295</y> <z>427.1764305243850686</z> </point>
   <point> <id>308</id> <x>990189.6948849803302437</x> <y>661707.2027320478809997</y> <z>427.3688416710358524</z> </point>
   <point> <id>309</id> <x>990188.3348494307138026</x> <y>661712.9932182878255844</y> <z>426.2312088464966564</z> </point>
   <point> <id>310</id> <x>990189.4491243482334539</x> <y>661718.7820681141456589</y> <z>421.0772375266179779</z> </point>
   <point> <id>311</id> <x>990192.1749275645706803</x> <y>661716.6873985440470278</y> <z>422.0148311797515248</z> </point>
   <point> <id>312</id> <x>990189.3371462397044525</x> <y>661722.8120426853420213</y> <z>419.0148634944777086</z> </point>
   <point> <id>313</id> <x>990189.5046229574363679</x> <y>661726.7332860907772556</y> <z>414.0860542628153098</z> </point>
   <point> <id>314</id> <x>990187.7064393402542919</x> <y>661727.1316789329284802</y> <z>411.5245172941160376</z> </point>
   <point> <id>320</id> <x>990171.5680855996906757</x> <y>661723.4112309815827757</y> <z>421.9063308596827824</z> </point>
   <point> <id>321</id> <x>990172.0606965413317084</x> <y>661733.0774140929570422</y> <z>416.0014573099473409</z> </point>
   <point> <id>322</id> <x>990174.1384971481747925</x> <y>661732.3873094317968935</y> <z>414.1297796451738122</z> </point>
   <point> <id>323</id> <x>990176.4246396319940686</x> <y>661734.8987368848174810</y> <z>411.7512244763485114</z> </point>
   <point> <id>324</id> <x>990181.9340273902053013</x> <y>661737.7601973478449509</y> <z>412.5539861246014084</z> </point>
   <point> <id>325</id> <x>990176.2291680308990180</x> <y>661742.0418001957004890</y> <z>412.6612660412611149</z> </point>
   <point> <id>326</id> <x>990169.9238114696927369</x> <y>661741.6888816416030750</y> <z>412.9314994106540553</z> </point>
   <point> <id>327</id> <x>990168.8892739177681506</x> <y>661747.5031030428363010</y> <z>416.3393529905826540</z> </point>
   <point> <id>328</id> <x>990173.3253695744788274</x> <y>661754.6303650366608053</y> <z>420.7963612378661651</z> </point>
   <point> <id>329</id> <x>990165.5374128742842004</x> <y>661750.5453730345470831</y> <z>416.3516966994950508</z> </point>
   <point> <id>330</id> <x>990177.7245956611586735</x> <y>661758.7721819413127378</y> <z>424.5208626826461682</z> </point>
   <point> <id>514</id> <x>990186.0478533431887627</x> <y>661706.9958803119370714</y> <z>431.2281045211364585</z> </point>
   <point> <id>515</id> <x>990174.8491699872538447</x> <y>661713.3479144310113043</y> <z>417.5268304347643493</z> </point>
   <point> <id>516</id> <x>990173.9720972088398412</x> <y>661713.2908008261583745</y> <z>417.3808031040331343</z> </point>
   <point> <id>3024</id> <x>990182.5813401167979464</x> <y>661738.2224862482398748</y> <z>411.7344240629098522</z> </point>
   <point> <id>3061</id> <x>990185.3617953478824347</x> <y>661725.8892814874416217</y> <z>415.9467888827340971</z> </point>
   <point> <id>3062</id> <x>990186.8445767045486718</x> <y>661727.5330258492613211</y> <z>412.5279326335632959</z> </point>
   <point> <id>3063</id> <x>990187.4174897538032383</x> <y>661727.7240985558601096</y> <z>410.9062878877707590</z> </point>
   <point> <id>5002</id> <z>424.6248962328493235</z> </point>
</adjusted>

<orientation-shifts>
   <orientation> <id>300</id> <approx>68.642678</approx> <adj>68.642678</adj> </orientation>
   <orientation> <id>301</id> <approx>84.925571</approx> <adj>84.925571</adj> </orientation>
   <orientation> <id>302</id> <approx>78.175590</approx> <adj>78.175590</adj> </orientation>
   <orientation> <id>320</id> <approx>335.624831</approx> <adj>335.624831</adj> </orientation>
   <orientation> <id>321</id> <approx>296.758865</approx> <adj>296.758865</adj> </orientation>
   <orientation> <id>322</id> <approx>179.584502</approx> <adj>179.584502</adj> </orientation>
   <orientation> <id>323</id> <approx>252.985587</approx> <adj>252.985587</adj> </orientation>
   <orientation> <id>324</id> <approx>230.491672</approx> <adj>230.491672</adj> </orientation>
   <orientation> <id>325</id> <approx>359.010175</approx> <adj>359.010175</adj> </orientation>
   <orientation> <id>326</id> <approx>3.560211</approx> <adj>3.560211</adj> </orientation>
   <orientation> <id>327</id> <approx>311.210881</approx> <adj>311.210880</adj> </orientation>
   <orientation> <id>328</id> <approx>264.555203</approx> <adj>264.555203</adj> </orientation>
   <orientation> <id>330</id> <approx>248.077792</approx> <adj>248.077792</adj> </orientation>
   <orientation> <id>5001</id> <approx>132.965660</approx> <adj>132.965660</adj> </orientation>
   <orientation> <id>5001</id> <approx>142.278279</approx> <adj>142.278279</adj> </orientation>
   <orientation> <id>301</id> <approx>84.927051</approx> <adj>84.927051</adj> </orientation>
   <orientation> <id>303</id> <approx>181.221251</approx> <adj>181.221251</adj> </orientation>
   <orientation> <id>304</id> <approx>126.037369</approx> <adj>126.037372</adj> </orientation>
   <orientation> <id>307</id> <approx>117.859824</approx> <adj>117.859833</adj> </orientation>
   <orientation> <id>309</id> <approx>280.676208</approx> <adj>280.676230</adj> </orientation>
   <orientation> <id>310</id> <approx>287.893044</approx> <adj>287.893076</adj> </orientation>
   <orientation> <id>313</id> <approx>299.555398</approx> <adj>299.555433</adj> </orientation>
   <orientation> <id>306</id> <approx>271.932377</approx> <adj>271.932292</adj> </orientation>
   <orientation> <id>3061</id> <approx>140.378334</approx> <adj>140.377626</adj> </orientation>
   <orientation> <id>3062</id> <approx>253.092563</approx> <adj>253.090683</adj> </orientation>
   <orientation> <id>3063</id> <approx>220.374583</approx> <adj>220.371481</adj> </orientation>
</orientation-shifts>

<!-- upper part of symmetric matrix band by rows -->
<cov-mat>
<dim>147</dim> <band>146</band>
<flt>1.0089093e+01</flt> <flt>7.5784750e-01</flt> <flt>-5.0036106e-01</flt>
<flt>8.1759728e+00</flt> <flt>-3.6945868e+00</flt> <flt>2.2938966e-02</flt>
<flt>5.9265607e+00</flt> <flt>-4.6449461e+00</flt> <flt>2.4367782e-02</flt>
<flt>1.0967491e+00</flt> <flt>-5.4634452e+00</flt> <flt>6.7462123e-03</flt>
<flt>6.6665114e+00</flt> <flt>-1.6634544e+00</flt> <flt>2.2895812e-03</flt>
<flt>9.4345018e+00</flt> <flt>-7.2514739e-01</flt> <flt>2.2895812e-03</flt>
<flt>9.4459417e+00</flt> <flt>-3.9652557e-01</flt> <flt>2.2895812e-03</flt>
<flt>4.3250915e+00</flt> <flt>-2.2948425e+00</flt> <flt>-3.3106577e-03</flt>
<flt>6.5293533e+00</flt> <flt>-2.7817602e+00</flt> <flt>2.2895812e-03</flt>
<flt>8.6210837e+00</flt> <flt>-3.4897541e+00</flt> <flt>2.2938966e-02</flt>
<flt>6.9908403e+00</flt> <flt>-1.2629110e+00</flt> <flt>2.2895812e-03</flt>
<flt>9.0943823e+00</flt> <flt>-3.5112815e-01</flt> <flt>2.2895812e-03</flt>
<flt>6.0258057e+00</flt> <flt>-1.0883881e+00</flt> <flt>2.2895812e-03</flt>
<flt>5.3049954e+00</flt> <flt>-7.5545770e-01</flt> <flt>2.2895812e-03</flt>
<flt>1.0953089e+01</flt> <flt>1.8448864e-01</flt> <flt>2.2895812e-03</flt>
<flt>1.1742498e+01</flt> <flt>9.5711767e-01</flt> <flt>2.2895812e-03</flt>
<flt>9.8816560e+00</flt> <flt>5.2005443e-01</flt> <flt>2.2895812e-03</flt>
<flt>8.0213399e+00</flt> <flt>8.7814091e-01</flt> <flt>2.2895812e-03</flt>
<flt>8.6944875e+00</flt> <flt>1.7541101e+00</flt> <flt>2.2895812e-03</flt>
<flt>6.7262593e+00</flt> <flt>8.4215606e-01</flt> <flt>2.2895812e-03</flt>
<flt>5.4661208e+00</flt> <flt>8.9597744e-01</flt> <flt>2.2895812e-03</flt>
<flt>5.3380919e+00</flt> <flt>3.1811024e-01</flt> <flt>2.2895812e-03</flt>
<flt>6.5559934e+00</flt> <flt>-4.7278098e+00</flt> <flt>2.4367782e-02</flt>
<flt>3.6052432e+00</flt> <flt>-4.5386455e+00</flt> <flt>3.3354996e-04</flt>
<flt>3.7856099e+00</flt> <flt>-3.9029487e+00</flt> <flt>2.5218971e-02</flt>
<flt>3.0645409e+00</flt> <flt>-3.2065421e+00</flt> <flt>4.4332462e-03</flt>
<flt>2.2524024e+00</flt> <flt>-1.6021908e+00</flt> <flt>6.7671036e-03</flt>
<flt>1.0343490e+00</flt> <flt>-3.1883841e+00</flt> <flt>6.9831505e-03</flt>
<flt>1.1348952e+00</flt> <flt>-4.9237715e+00</flt> <flt>6.7462123e-03</flt>
<flt>-4.6838632e-01</flt> <flt>-5.1711319e+00</flt> <flt>2.8146199e-02</flt>
<flt>-2.4100108e+00</flt> <flt>-3.9237504e+00</flt> <flt>4.5412030e-02</flt>
<flt>-1.3042457e+00</flt> <flt>-6.0920510e+00</flt> <flt>2.8146199e-02</flt>
<flt>-3.5174599e+00</flt> <flt>-2.7081721e+00</flt> <flt>6.1860981e-02</flt>
<flt>1.1808972e+01</flt> <flt>-2.1489964e-01</flt> <flt>2.2895812e-03</flt>
<flt>9.7017239e+00</flt> <flt>-3.7552852e+00</flt> <flt>2.2938966e-02</flt>
<flt>9.7195355e+00</flt> <flt>-4.0288113e+00</flt> <flt>2.2938966e-02</flt>
<flt>2.1206504e+00</flt> <flt>-1.4177071e+00</flt> <flt>6.7671036e-03</flt>
<flt>5.7373582e+00</flt> <flt>-4.3536588e-01</flt> <flt>2.2895812e-03</flt>
<flt>5.2091180e+00</flt> <flt>4.1128337e-02</flt> <flt>2.2895812e-03</flt>
<flt>5.1477074e+00</flt> <flt>2.2523839e-01</flt> <flt>2.2895812e-03</flt>
<flt>-1.0218744e-01</flt> <flt>2.1050571e+02</flt> <flt>2.0240741e+02</flt>
<flt>1.9853787e+02</flt> <flt>1.9517422e+02</flt> <flt>1.9372052e+02</flt>
<flt>1.8905653e+02</flt> <flt>1.8611017e+02</flt> <flt>1.8143618e+02</flt>
<flt>1.7685887e+02</flt> <flt>1.7503273e+02</flt> <flt>1.7491037e+02</flt>
<flt>1.7411187e+02</flt> <flt>1.7139327e+02</flt> <flt>2.4711923e+02</flt>
<flt>1.8287004e+02</flt> <flt>2.0458539e+02</flt> <flt>2.0458539e+02</flt>
<flt>2.0458539e+02</flt> <flt>2.0458539e+02</flt> <flt>2.0458539e+02</flt>
<flt>2.0458539e+02</flt> <flt>2.0458539e+02</flt> <flt>2.0458539e+02</flt>
<flt>2.0458539e+02</flt> <flt>2.0458539e+02</flt> <flt>2.0458539e+02</flt>
<flt>1.2261777e+01</flt> <flt>-1.5917768e+00</flt> <flt>-2.5700452e+00</flt>
<flt>1.1613609e+00</flt> <flt>-7.2106624e-03</flt> <flt>-1.8629623e+00</flt>
<flt>1.4600980e+00</flt> <flt>-7.6597980e-03</flt> <flt>-3.4475345e-01</flt>
<flt>1.7173860e+00</flt> <flt>-2.1206126e-03</flt> <flt>-2.0955593e+00</flt>
<flt>5.2289228e-01</flt> <flt>-7.1970973e-04</flt> <flt>-2.9656528e+00</flt>
<flt>2.2794371e-01</flt> <flt>-7.1970973e-04</flt> <flt>-2.9692488e+00</flt>
<flt>1.2464433e-01</flt> <flt>-7.1970973e-04</flt> <flt>-1.3595545e+00</flt>
<flt>7.2136356e-01</flt> <flt>1.0406761e-03</flt> <flt>-2.0524448e+00</flt>
<flt>8.7442188e-01</flt> <flt>-7.1970973e-04</flt> <flt>-2.7099619e+00</flt>
<flt>1.0969735e+00</flt> <flt>-7.2106624e-03</flt> <flt>-2.1975092e+00</flt>
<flt>3.9698497e-01</flt> <flt>-7.1970973e-04</flt> <flt>-2.8587392e+00</flt>
<flt>1.1037405e-01</flt> <flt>-7.1970973e-04</flt> <flt>-1.8941591e+00</flt>
<flt>3.4212525e-01</flt> <flt>-7.1970973e-04</flt> <flt>-1.6675787e+00</flt>
<flt>2.3747149e-01</flt> <flt>-7.1970973e-04</flt> <flt>-3.4430072e+00</flt>
<flt>-5.7992383e-02</flt> <flt>-7.1970973e-04</flt> <flt>-3.6911512e+00</flt>
<flt>-3.0086153e-01</flt> <flt>-7.1970973e-04</flt> <flt>-3.1062117e+00</flt>
<flt>-1.6347454e-01</flt> <flt>-7.1970973e-04</flt> <flt>-2.5214377e+00</flt>
<flt>-2.7603588e-01</flt> <flt>-7.1970973e-04</flt> <flt>-2.7330358e+00</flt>
<flt>-5.5138909e-01</flt> <flt>-7.1970973e-04</flt> <flt>-2.1143405e+00</flt>
<flt>-2.6472436e-01</flt> <flt>-7.1970973e-04</flt> <flt>-1.7182270e+00</flt>
<flt>-2.8164264e-01</flt> <flt>-7.1970973e-04</flt> <flt>-1.6779823e+00</flt>
<flt>-9.9995158e-02</flt> <flt>-7.1970973e-04</flt> <flt>-2.0608189e+00</flt>
<flt>1.4861455e+00</flt> <flt>-7.6597980e-03</flt> <flt>-1.1332765e+00</flt>
<flt>1.4266833e+00</flt> <flt>-1.0484850e-04</flt> <flt>-1.1899732e+00</flt>
<flt>1.2268576e+00</flt> <flt>-7.9273618e-03</flt> <flt>-9.6331151e-01</flt>
<flt>1.0079483e+00</flt> <flt>-1.3935520e-03</flt> <flt>-7.0802290e-01</flt>
<flt>5.0363459e-01</flt> <flt>-2.1271796e-03</flt> <flt>-3.2513851e-01</flt>
<flt>1.0022405e+00</flt> <flt>-2.1950920e-03</flt> <flt>-3.5674434e-01</flt>
<flt>1.5477443e+00</flt> <flt>-2.1206126e-03</flt> <flt>1.4723312e-01</flt>
<flt>1.6254999e+00</flt> <flt>-8.8475103e-03</flt> <flt>7.5756571e-01</flt>
<flt>1.2333965e+00</flt> <flt>-1.4274872e-02</flt> <flt>4.0997816e-01</flt>
<flt>1.9149827e+00</flt> <flt>-8.8475103e-03</flt> <flt>1.1056826e+00</flt>
<flt>8.5129009e-01</flt> <flt>-1.9445456e-02</flt> <flt>-3.7120467e+00</flt>
<flt>6.7551815e-02</flt> <flt>-7.1970973e-04</flt> <flt>-3.0496517e+00</flt>
<flt>1.1804409e+00</flt> <flt>-7.2106624e-03</flt> <flt>-3.0552506e+00</flt>
<flt>1.2664214e+00</flt> <flt>-7.2106624e-03</flt> <flt>-6.6660782e-01</flt>
<flt>4.4564377e-01</flt> <flt>-2.1271796e-03</flt> <flt>-1.8034881e+00</flt>
<flt>1.3685344e-01</flt> <flt>-7.1970973e-04</flt> <flt>-1.6374405e+00</flt>
<flt>-1.2928331e-02</flt> <flt>-7.1970973e-04</flt> <flt>-1.6181366e+00</flt>
<flt>-7.0801708e-02</flt> <flt>-7.1970973e-04</flt> <flt>3.2121723e-02</flt>
<flt>-6.6170619e+01</flt> <flt>-6.3624990e+01</flt> <flt>-6.2408635e+01</flt>
<flt>-6.1351302e+01</flt> <flt>-6.0894343e+01</flt> <flt>-5.9428260e+01</flt>
<flt>-5.8502097e+01</flt> <flt>-5.7032869e+01</flt> <flt>-5.5594030e+01</flt>
<flt>-5.5020000e+01</flt> <flt>-5.4981539e+01</flt> <flt>-5.4730536e+01</flt>
<flt>-5.3875968e+01</flt> <flt>-7.7679759e+01</flt> <flt>-5.7483590e+01</flt>
<flt>-6.4309620e+01</flt> <flt>-6.4309620e+01</flt> <flt>-6.4309620e+01</flt>
<flt>-6.4309620e+01</flt> <flt>-6.4309620e+01</flt> <flt>-6.4309620e+01</flt>
<flt>-6.4309620e+01</flt> <flt>-6.4309620e+01</flt> <flt>-6.4309620e+01</flt>
<flt>-6.4309620e+01</flt> <flt>-6.4309620e+01</flt> <flt>6.3973630e+00</flt>
<flt>3.3306691e-16</flt> <flt>-1.1102230e-16</flt> <flt>1.1926224e-18</flt>
<flt>3.0531133e-16</flt> <flt>-2.2204460e-16</flt> <flt>1.1926224e-18</flt>
<flt>5.4493016e-17</flt> <flt>-2.7555970e-16</flt> <flt>4.8460336e-19</flt>
<flt>2.7755576e-16</flt> <flt>-8.3266727e-17</flt> <flt>1.4907780e-19</flt>
<flt>3.8857806e-16</flt> <flt>-2.7755576e-17</flt> <flt>1.4907780e-19</flt>
<flt>4.4408921e-16</flt> <flt>-2.0816682e-17</flt> <flt>5.4210109e-20</flt>
<flt>2.2204460e-16</flt> <flt>-1.1102230e-16</flt> <flt>-1.0842022e-19</flt>
<flt>3.3306691e-16</flt> <flt>-1.2490009e-16</flt> <flt>6.7762636e-20</flt>
<flt>5.5511151e-16</flt> <flt>-1.6653345e-16</flt> <flt>7.5894152e-19</flt>
<flt>3.3306691e-16</flt> <flt>-6.2450045e-17</flt> <flt>8.1315163e-20</flt>
<flt>4.4408921e-16</flt> <flt>-1.7347235e-17</flt> <flt>8.1315163e-20</flt>
<flt>2.7755576e-16</flt> <flt>-5.5511151e-17</flt> <flt>1.3552527e-20</flt>
<flt>3.0531133e-16</flt> <flt>-3.4694470e-17</flt> <flt>1.2197274e-19</flt>
<flt>4.9960036e-16</flt> <flt>1.1275703e-17</flt> <flt>2.0328791e-19</flt>
<flt>6.1062266e-16</flt> <flt>4.8572257e-17</flt> <flt>1.0842022e-19</flt>
<flt>4.4408921e-16</flt> <flt>2.4286129e-17</flt> <flt>2.7105054e-20</flt>
<flt>4.9960036e-16</flt> <flt>4.1633363e-17</flt> <flt>1.0842022e-19</flt>
<flt>2.7755576e-16</flt> <flt>8.3266727e-17</flt> <flt>1.3552527e-20</flt>
<flt>3.3306691e-16</flt> <flt>5.5511151e-17</flt> <flt>1.0842022e-19</flt>
<flt>2.7755576e-16</flt> <flt>4.1633363e-17</flt> <flt>1.2197274e-19</flt>
<flt>1.9428903e-16</flt> <flt>1.5612511e-17</flt> <flt>4.0657581e-20</flt>
<flt>2.7755576e-16</flt> <flt>-1.9428903e-16</flt> <flt>9.7578196e-19</flt>
<flt>1.6653345e-16</flt> <flt>-1.3877788e-16</flt> <flt>-2.7494689e-18</flt>
<flt>1.8929892e-16</flt> <flt>-1.9626092e-16</flt> <flt>1.2645698e-18</flt>
<flt>1.5310814e-16</flt> <flt>-1.6153556e-16</flt> <flt>3.4574962e-19</flt>
<flt>1.1237991e-16</flt> <flt>-8.1178444e-17</flt> <flt>4.6698949e-19</flt>
<flt>5.1309309e-17</flt> <flt>-1.6100765e-16</flt> <flt>4.8808791e-19</flt>
<flt>5.6413693e-17</flt> <flt>-2.4838683e-16</flt> <flt>4.8460336e-19</flt>
<flt>-2.4272406e-17</flt> <flt>-2.6104614e-16</flt> <flt>1.4576663e-18</flt>
<flt>-1.2210683e-16</flt> <flt>-1.9835839e-16</flt> <flt>2.2827910e-18</flt>
<flt>-6.6357277e-17</flt> <flt>-3.0741370e-16</flt> <flt>1.4576663e-18</flt>
<flt>-1.6653345e-16</flt> <flt>-1.1102230e-16</flt> <flt>3.0765847e-18</flt>
<flt>6.1062266e-16</flt> <flt>-1.0408341e-17</flt> <flt>8.1315163e-20</flt>
<flt>4.9960036e-16</flt> <flt>-2.2204460e-16</flt> <flt>1.0842022e-18</flt>
<flt>3.8857806e-16</flt> <flt>-1.9428903e-16</flt> <flt>1.0842022e-18</flt>
<flt>1.0576888e-16</flt> <flt>-7.1921461e-17</flt> <flt>4.6698949e-19</flt>
<flt>2.7755576e-16</flt> <flt>-2.0816682e-17</flt> <flt>1.6263033e-19</flt>
<flt>2.7755576e-16</flt> <flt>1.7347235e-18</flt> <flt>1.0842022e-19</flt>
<flt>2.7755576e-16</flt> <flt>1.0408341e-17</flt> <flt>1.4907780e-19</flt>
<flt>-5.2244365e-18</flt> <flt>1.2434498e-14</flt> <flt>8.8817842e-15</flt>
<flt>1.0658141e-14</flt> <flt>1.0658141e-14</flt> <flt>6.2172489e-15</flt>
<flt>9.4580163e-15</flt> <flt>9.3182519e-15</flt> <flt>9.1040671e-15</flt>
<flt>8.8968906e-15</flt> <flt>8.8129945e-15</flt> <flt>8.8066020e-15</flt>
<flt>8.7752239e-15</flt> <flt>8.6631587e-15</flt> <flt>1.5987212e-14</flt>
<flt>8.8817842e-15</flt> <flt>8.8817842e-15</flt> <flt>8.8817842e-15</flt>
<flt>8.8817842e-15</flt> <flt>7.1054274e-15</flt> <flt>8.8817842e-15</flt>
<flt>8.8817842e-15</flt> <flt>1.2434498e-14</flt> <flt>8.8817842e-15</flt>
<flt>7.1054274e-15</flt> <flt>1.0658141e-14</flt> <flt>7.1054274e-15</flt>
<flt>5.3453807e+01</flt> <flt>-2.3786178e+01</flt> <flt>9.1346850e+00</flt>
<flt>3.1822193e+01</flt> <flt>-2.1161969e+01</flt> <flt>1.0333875e+00</flt>
<flt>5.1886021e+00</flt> <flt>-1.8138010e+01</flt> <flt>-5.7129205e-01</flt>
<flt>3.5139006e+01</flt> <flt>9.9161801e-03</flt> <flt>-1.4639299e-01</flt>
<flt>5.6474864e+01</flt> <flt>7.2424507e+00</flt> <flt>-1.4639299e-01</flt>
<flt>5.6563044e+01</flt> <flt>9.7754901e+00</flt> <flt>-1.4639299e-01</flt>
<flt>1.6651928e+01</flt> <flt>-6.6772963e+00</flt> <flt>-3.8723611e-01</flt>
<flt>3.4081781e+01</flt> <flt>-8.6100611e+00</flt> <flt>-1.4639299e-01</flt>
<flt>5.2428322e+01</flt> <flt>-1.2753500e+01</flt> <flt>1.0767395e+00</flt>
<flt>3.7638955e+01</flt> <flt>3.0973324e+00</flt> <flt>-1.4639299e-01</flt>
<flt>5.3853200e+01</flt> <flt>1.0125417e+01</flt> <flt>-1.4639299e-01</flt>
<flt>3.0200403e+01</flt> <flt>4.4425663e+00</flt> <flt>-1.4639299e-01</flt>
<flt>2.4644348e+01</flt> <flt>7.0088168e+00</flt> <flt>-1.4639299e-01</flt>
<flt>6.8180235e+01</flt> <flt>1.4253987e+01</flt> <flt>-1.4639299e-01</flt>
<flt>7.4265058e+01</flt> <flt>2.0209464e+01</flt> <flt>-1.4639299e-01</flt>
<flt>5.9921559e+01</flt> <flt>1.6840551e+01</flt> <flt>-1.4639299e-01</flt>
<flt>4.5582116e+01</flt> <flt>1.9600706e+01</flt> <flt>-1.4639299e-01</flt>
<flt>5.0770784e+01</flt> <flt>2.6352736e+01</flt> <flt>-1.4639299e-01</flt>
<flt>3.5599546e+01</flt> <flt>1.9323332e+01</flt> <flt>-1.4639299e-01</flt>
<flt>2.5886313e+01</flt> <flt>1.9738191e+01</flt> <flt>-1.4639299e-01</flt>
<flt>2.4899458e+01</flt> <flt>1.5283952e+01</flt> <flt>-1.4639299e-01</flt>
<flt>3.6323819e+01</flt> <flt>-2.1754600e+01</flt> <flt>1.0333875e+00</flt>
<flt>1.5890452e+01</flt> <flt>-1.9735351e+01</flt> <flt>2.8229120e-01</flt>
<flt>1.7356574e+01</flt> <flt>-1.5816088e+01</flt> <flt>1.1899131e-01</flt>
<flt>1.3825217e+01</flt> <flt>-1.1412417e+01</flt> <flt>-5.1941912e-01</flt>
<flt>1.0125746e+01</flt> <flt>-3.1596628e+00</flt> <flt>-4.8714486e-01</flt>
<flt>4.7376112e+00</flt> <flt>-9.7189022e+00</flt> <flt>-5.2634881e-01</flt>
<flt>5.3267527e+00</flt> <flt>-1.6183519e+01</flt> <flt>-5.7129205e-01</flt>
<flt>-4.0194276e-01</flt> <flt>-1.6491551e+01</flt> <flt>-2.2172739e-01</flt>
<flt>-6.6953318e+00</flt> <flt>-1.1733440e+01</flt> <flt>5.5423467e-02</flt>
<flt>-3.2922982e+00</flt> <flt>-1.9676038e+01</flt> <flt>-2.2172739e-01</flt>
<flt>-9.8266879e+00</flt> <flt>-7.5430988e+00</flt> <flt>3.5946885e-01</flt>
<flt>7.4777445e+01</flt> <flt>1.1175475e+01</flt> <flt>-1.4639299e-01</flt>
<flt>6.1033833e+01</flt> <flt>-1.4868015e+01</flt> <flt>1.0767395e+00</flt>
<flt>6.1175672e+01</flt> <flt>-1.7046198e+01</flt> <flt>1.0767395e+00</flt>
<flt>9.5147627e+00</flt> <flt>-2.3041432e+00</flt> <flt>-4.8714486e-01</flt>
<flt>2.7977030e+01</flt> <flt>9.4761063e+00</flt> <flt>-1.4639299e-01</flt>
<flt>2.3905318e+01</flt> <flt>1.3148956e+01</flt> <flt>-1.4639299e-01</flt>
<flt>2.3431961e+01</flt> <flt>1.4568089e+01</flt> <flt>-1.4639299e-01</flt>
<flt>-1.0818232e-01</flt> <flt>1.0136836e+03</flt> <flt>1.6350898e+03</flt>
<flt>1.5810255e+03</flt> <flt>1.3958624e+03</flt> <flt>1.3094846e+03</flt>
<flt>1.0959048e+03</flt> <flt>9.8554620e+02</flt> <flt>8.4138729e+02</flt>
<flt>7.0543538e+02</flt> <flt>6.3390144e+02</flt> <flt>6.0483042e+02</flt>
<flt>5.7172669e+02</flt> <flt>5.0555194e+02</flt> <flt>5.8611973e+02</flt>
<flt>4.0679162e+02</flt> <flt>1.5769581e+03</flt> <flt>1.5769581e+03</flt>
<flt>1.5769581e+03</flt> <flt>1.5769581e+03</flt> <flt>1.5769581e+03</flt>
<flt>1.5769581e+03</flt> <flt>1.5769581e+03</flt> <flt>1.5769581e+03</flt>
<flt>1.5769581e+03</flt> <flt>1.5769581e+03</flt> <flt>1.5769581e+03</flt>
<flt>3.6130003e+01</flt> <flt>-1.5738675e+01</flt> <flt>-8.2260061e+00</flt>
<flt>1.6672312e+01</flt> <flt>1.6833102e+00</flt> <flt>3.8134329e-01</flt>
<flt>1.1262489e+01</flt> <flt>2.1737283e+00</flt> <flt>-1.0983381e+01</flt>
<flt>7.1293883e+00</flt> <flt>1.3924972e-01</flt> <flt>-1.8167189e+01</flt>
<flt>4.6941856e+00</flt> <flt>1.3924972e-01</flt> <flt>-1.8196879e+01</flt>
<flt>3.8413083e+00</flt> <flt>1.3924972e-01</flt> <flt>-5.7715151e+00</flt>
<flt>5.1837462e+00</flt> <flt>-3.0416521e-01</flt> <flt>-1.0627412e+01</flt>
<flt>1.0031745e+01</flt> <flt>1.3924972e-01</flt> <flt>-1.5597817e+01</flt>
<flt>1.4898152e+01</flt> <flt>1.7716094e+00</flt> <flt>-1.1825116e+01</flt>
<flt>6.0898517e+00</flt> <flt>1.3924972e-01</flt> <flt>-1.7284471e+01</flt>
<flt>3.7234877e+00</flt> <flt>1.3924972e-01</flt> <flt>-9.3205472e+00</flt>
<flt>5.6369099e+00</flt> <flt>1.3924972e-01</flt> <flt>-7.4498171e+00</flt>
<flt>4.7728504e+00</flt> <flt>1.3924972e-01</flt> <flt>-2.2108401e+01</flt>
<flt>2.3333932e+00</flt> <flt>1.3924972e-01</flt> <flt>-2.4157168e+01</flt>
<flt>3.2817713e-01</flt> <flt>1.3924972e-01</flt> <flt>-1.9327695e+01</flt>
<flt>1.4624941e+00</flt> <flt>1.3924972e-01</flt> <flt>-1.4499588e+01</flt>
<flt>5.3314674e-01</flt> <flt>1.3924972e-01</flt> <flt>-1.6246618e+01</flt>
<flt>-1.7402696e+00</flt> <flt>1.3924972e-01</flt> <flt>-1.1138445e+01</flt>
<flt>6.2653877e-01</flt> <flt>1.3924972e-01</flt> <flt>-7.8679882e+00</flt>
<flt>4.8685531e-01</flt> <flt>1.3924972e-01</flt> <flt>-7.5357130e+00</flt>
<flt>1.9866030e+00</flt> <flt>1.3924972e-01</flt> <flt>-9.7343653e+00</flt>
<flt>1.6870885e+01</flt> <flt>1.6833102e+00</flt> <flt>-2.8507906e+00</flt>
<flt>1.5292200e+01</flt> <flt>2.3520802e+00</flt> <flt>-2.5577161e+00</flt>
<flt>1.3568215e+01</flt> <flt>1.6344699e+00</flt> <flt>-1.7200855e+00</flt>
<flt>1.1438637e+01</flt> <flt>2.3309836e+00</flt> <flt>-9.8048403e-01</flt>
<flt>8.3253014e+00</flt> <flt>2.2123712e+00</flt> <flt>6.8594656e-01</flt>
<flt>9.5326868e+00</flt> <flt>2.1803206e+00</flt> <flt>3.4812665e-01</flt>
<flt>1.0792555e+01</flt> <flt>2.1737283e+00</flt> <flt>2.1805505e+00</flt>
<flt>9.8202388e+00</flt> <flt>1.4081940e+00</flt> <flt>4.3551960e+00</flt>
<flt>7.0044788e+00</flt> <flt>6.9700372e-01</flt> <flt>3.2054965e+00</flt>
<flt>1.0949487e+01</flt> <flt>1.4081940e+00</flt> <flt>5.3868702e+00</flt>
<flt>4.3319088e+00</flt> <flt>-5.4109335e-04</flt> <flt>-2.4329689e+01</flt>
<flt>3.3699317e+00</flt> <flt>1.3924972e-01</flt> <flt>-1.8543138e+01</flt>
<flt>1.5621866e+01</flt> <flt>1.7716094e+00</flt> <flt>-1.8591684e+01</flt>
<flt>1.6367370e+01</flt> <flt>1.7716094e+00</flt> <flt>-8.0121382e-01</flt>
<flt>8.0742811e+00</flt> <flt>2.2123712e+00</flt> <flt>-8.5719349e+00</flt>
<flt>3.9421112e+00</flt> <flt>1.3924972e-01</flt> <flt>-7.2009850e+00</flt>
<flt>2.7054584e+00</flt> <flt>1.3924972e-01</flt> <flt>-7.0416052e+00</flt>
<flt>2.2276347e+00</flt> <flt>1.3924972e-01</flt> <flt>2.5077117e-01</flt>
<flt>-3.8820030e+02</flt> <flt>-5.5190537e+02</flt> <flt>-5.4112147e+02</flt>
<flt>-4.6771138e+02</flt> <flt>-4.5491425e+02</flt> <flt>-4.0385787e+02</flt>
<flt>-3.5155987e+02</flt> <flt>-2.4687368e+02</flt> <flt>-1.5208732e+02</flt>
<flt>-1.5241397e+02</flt> <flt>-2.1447830e+02</flt> <flt>-2.6618536e+02</flt>
<flt>-2.6462725e+02</flt> <flt>-2.7420488e+02</flt> <flt>-1.7447533e+02</flt>
<flt>-5.3096362e+02</flt> <flt>-5.3096362e+02</flt> <flt>-5.3096362e+02</flt>
<flt>-5.3096362e+02</flt> <flt>-5.3096362e+02</flt> <flt>-5.3096362e+02</flt>
<flt>-5.3096362e+02</flt> <flt>-5.3096362e+02</flt> <flt>-5.3096362e+02</flt>
<flt>-5.3096362e+02</flt> <flt>-5.3096362e+02</flt> <flt>2.1765515e+01</flt>
<flt>6.6015855e-01</flt> <flt>1.4623656e+00</flt> <flt>5.9750560e+00</flt>
<flt>1.2935903e+00</flt> <flt>1.1092982e+00</flt> <flt>2.5881351e+00</flt>
<flt>1.8937748e-01</flt> <flt>9.5410284e-02</flt> <flt>3.6143548e+00</flt>
<flt>4.2777091e-01</flt> <flt>1.7622206e-01</flt> <flt>3.6143548e+00</flt>
<flt>4.2875617e-01</flt> <flt>2.0452465e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.1543498e-01</flt> <flt>-3.8649105e-01</flt> <flt>2.6005044e+00</flt>
<flt>1.7756473e-01</flt> <flt>-9.0390568e-04</flt> <flt>3.6143548e+00</flt>
<flt>1.1533898e+00</flt> <flt>1.8068826e+00</flt> <flt>6.2845098e+00</flt>
<flt>2.1731034e-01</flt> <flt>1.2990713e-01</flt> <flt>3.6143548e+00</flt>
<flt>3.9847809e-01</flt> <flt>2.0843451e-01</flt> <flt>3.6143548e+00</flt>
<flt>1.3419665e-01</flt> <flt>1.4493792e-01</flt> <flt>3.6143548e+00</flt>
<flt>7.2116793e-02</flt> <flt>1.7361159e-01</flt> <flt>3.6143548e+00</flt>
<flt>5.5855935e-01</flt> <flt>2.5456455e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.2654732e-01</flt> <flt>3.2110730e-01</flt> <flt>3.6143548e+00</flt>
<flt>4.6628211e-01</flt> <flt>2.8346519e-01</flt> <flt>3.6143548e+00</flt>
<flt>3.0606221e-01</flt> <flt>3.1430542e-01</flt> <flt>3.6143548e+00</flt>
<flt>3.6403711e-01</flt> <flt>3.8974834e-01</flt> <flt>3.6143548e+00</flt>
<flt>1.9452328e-01</flt> <flt>3.1120622e-01</flt> <flt>3.6143548e+00</flt>
<flt>8.5993728e-02</flt> <flt>3.1584159e-01</flt> <flt>3.6143548e+00</flt>
<flt>7.4967232e-02</flt> <flt>2.6607272e-01</flt> <flt>3.6143548e+00</flt>
<flt>8.0156770e-01</flt> <flt>1.4437494e+00</flt> <flt>5.9750560e+00</flt>
<flt>1.3086667e-01</flt> <flt>1.8486367e+00</flt> <flt>5.1188630e+00</flt>
<flt>1.8668200e+00</flt> <flt>1.4234138e+00</flt> <flt>3.4744463e+00</flt>
<flt>1.9893699e+00</flt> <flt>1.8976554e+00</flt> <flt>3.0794826e+00</flt>
<flt>1.6197842e+00</flt> <flt>2.1959829e+00</flt> <flt>2.9124827e+00</flt>
<flt>1.3001010e+00</flt> <flt>1.7214484e+00</flt> <flt>2.7301537e+00</flt>
<flt>1.3030204e+00</flt> <flt>1.2427109e+00</flt> <flt>2.5881351e+00</flt>
<flt>1.0461357e+00</flt> <flt>6.5628220e-01</flt> <flt>2.0594869e+00</flt>
<flt>5.0559696e-01</flt> <flt>3.8056625e-01</flt> <flt>1.3697429e+00</flt>
<flt>8.9777712e-01</flt> <flt>4.9282616e-01</flt> <flt>2.0594869e+00</flt>
<flt>1.8562027e-02</flt> <flt>5.1842217e-02</flt> <flt>7.6382312e-01</flt>
<flt>6.3227241e-01</flt> <flt>2.2016720e-01</flt> <flt>3.6143548e+00</flt>
<flt>1.3394813e+00</flt> <flt>1.7611568e+00</flt> <flt>6.2845098e+00</flt>
<flt>1.3425485e+00</flt> <flt>1.7140543e+00</flt> <flt>6.2845098e+00</flt>
<flt>1.5850671e+00</flt> <flt>2.2445950e+00</flt> <flt>2.9124827e+00</flt>
<flt>1.0935408e-01</flt> <flt>2.0117952e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.3859341e-02</flt> <flt>2.4221763e-01</flt> <flt>3.6143548e+00</flt>
<flt>5.8570350e-02</flt> <flt>2.5807413e-01</flt> <flt>3.6143548e+00</flt>
<flt>7.2487073e-01</flt> <flt>7.7116806e+00</flt> <flt>2.2927944e+01</flt>
<flt>3.4189186e+01</flt> <flt>4.3848088e+01</flt> <flt>4.4329491e+01</flt>
<flt>4.2530719e+01</flt> <flt>4.3736144e+01</flt> <flt>4.7809142e+01</flt>
<flt>4.9601078e+01</flt> <flt>4.3269832e+01</flt> <flt>3.1045244e+01</flt>
<flt>1.6855203e+01</flt> <flt>4.3429826e+00</flt> <flt>1.0875483e+00</flt>
<flt>1.6982193e+00</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>2.7820420e+01</flt> <flt>-9.8497461e+00</flt> <flt>-1.4923784e+00</flt>
<flt>7.9819984e+00</flt> <flt>-1.3986540e+01</flt> <flt>4.2092600e-01</flt>
<flt>2.3896020e+01</flt> <flt>-1.9377069e-01</flt> <flt>-2.3163280e-01</flt>
<flt>3.7318019e+01</flt> <flt>4.3560848e+00</flt> <flt>-2.3163280e-01</flt>
<flt>3.7373491e+01</flt> <flt>5.9495737e+00</flt> <flt>-2.3163280e-01</flt>
<flt>1.2193312e+01</flt> <flt>-4.7023856e+00</flt> <flt>-3.8773700e-01</flt>
<flt>2.3230939e+01</flt> <flt>-5.6164411e+00</flt> <flt>-2.3163280e-01</flt>
<flt>3.3520192e+01</flt> <flt>-7.4446147e+00</flt> <flt>6.6015855e-01</flt>
<flt>2.5468692e+01</flt> <flt>1.7484665e+00</flt> <flt>-2.3163280e-01</flt>
<flt>3.5668778e+01</flt> <flt>6.1697060e+00</flt> <flt>-2.3163280e-01</flt>
<flt>2.0789235e+01</flt> <flt>2.5947286e+00</flt> <flt>-2.3163280e-01</flt>
<flt>1.7294022e+01</flt> <flt>4.2091100e+00</flt> <flt>-2.3163280e-01</flt>
<flt>4.4681654e+01</flt> <flt>8.7669145e+00</flt> <flt>-2.3163280e-01</flt>
<flt>4.8509505e+01</flt> <flt>1.2513397e+01</flt> <flt>-2.3163280e-01</flt>
<flt>3.9486272e+01</flt> <flt>1.0394075e+01</flt> <flt>-2.3163280e-01</flt>
<flt>3.0465590e+01</flt> <flt>1.2130438e+01</flt> <flt>-2.3163280e-01</flt>
<flt>3.3729686e+01</flt> <flt>1.6378017e+01</flt> <flt>-2.3163280e-01</flt>
<flt>2.4185737e+01</flt> <flt>1.1955947e+01</flt> <flt>-2.3163280e-01</flt>
<flt>1.8075319e+01</flt> <flt>1.2216927e+01</flt> <flt>-2.3163280e-01</flt>
<flt>1.7454507e+01</flt> <flt>9.4148463e+00</flt> <flt>-2.3163280e-01</flt>
<flt>2.8795113e+01</flt> <flt>-1.3269270e+01</flt> <flt>4.7307450e-01</flt>
<flt>1.9559447e+01</flt> <flt>-1.2092288e+01</flt> <flt>-1.7002118e-01</flt>
<flt>1.9165342e+01</flt> <flt>-9.5337496e+00</flt> <flt>7.9814560e-01</flt>
<flt>1.6539930e+01</flt> <flt>-6.7729647e+00</flt> <flt>5.7515237e-01</flt>
<flt>1.3176597e+01</flt> <flt>-7.4557181e-01</flt> <flt>5.0038252e-01</flt>
<flt>8.2263997e+00</flt> <flt>-6.1196352e+00</flt> <flt>4.5002108e-01</flt>
<flt>8.1135566e+00</flt> <flt>-1.2125315e+01</flt> <flt>4.2092600e-01</flt>
<flt>2.5145724e+00</flt> <flt>-1.2614182e+01</flt> <flt>6.3444225e-01</flt>
<flt>-3.8914216e+00</flt> <flt>-8.5237647e+00</flt> <flt>5.4130752e-01</flt>
<flt>-3.0444164e-01</flt> <flt>-1.5720068e+01</flt> <flt>6.3444225e-01</flt>
<flt>-7.0923495e+00</flt> <flt>-5.3083836e+00</flt> <flt>3.7950572e-01</flt>
<flt>4.8831839e+01</flt> <flt>6.8302787e+00</flt> <flt>-2.3163280e-01</flt>
<flt>3.7642595e+01</flt> <flt>-8.4575569e+00</flt> <flt>6.6015855e-01</flt>
<flt>3.7710543e+01</flt> <flt>-9.5009987e+00</flt> <flt>6.6015855e-01</flt>
<flt>1.2684148e+01</flt> <flt>-5.6027636e-02</flt> <flt>5.0038252e-01</flt>
<flt>1.9390551e+01</flt> <flt>5.7612368e+00</flt> <flt>-2.3163280e-01</flt>
<flt>1.6829112e+01</flt> <flt>8.0717597e+00</flt> <flt>-2.3163280e-01</flt>
<flt>1.6531331e+01</flt> <flt>8.9645102e+00</flt> <flt>-2.3163280e-01</flt>
<flt>3.9327501e-02</flt> <flt>6.9124146e+02</flt> <flt>9.6326742e+02</flt>
<flt>7.5737801e+02</flt> <flt>5.6329464e+02</flt> <flt>6.2823700e+02</flt>
<flt>6.9971950e+02</flt> <flt>7.0989760e+02</flt> <flt>6.7815360e+02</flt>
<flt>6.2632986e+02</flt> <flt>6.0365238e+02</flt> <flt>5.8990165e+02</flt>
<flt>5.2709001e+02</flt> <flt>4.0172588e+02</flt> <flt>4.2409177e+02</flt>
<flt>2.9564514e+02</flt> <flt>9.9203558e+02</flt> <flt>9.9203558e+02</flt>
<flt>9.9203558e+02</flt> <flt>9.9203558e+02</flt> <flt>9.9203558e+02</flt>
<flt>9.9203558e+02</flt> <flt>9.9203558e+02</flt> <flt>9.9203558e+02</flt>
<flt>9.9203558e+02</flt> <flt>9.9203558e+02</flt> <flt>9.9203558e+02</flt>
<flt>4.8851545e+01</flt> <flt>-1.3361030e+01</flt> <flt>5.9105183e-01</flt>
<flt>1.5566675e+01</flt> <flt>2.9466775e+00</flt> <flt>-1.5326724e+01</flt>
<flt>6.2211633e+00</flt> <flt>1.5051172e-01</flt> <flt>-2.5474633e+01</flt>
<flt>2.7811749e+00</flt> <flt>1.5051172e-01</flt> <flt>-2.5516574e+01</flt>
<flt>1.5763931e+00</flt> <flt>1.5051172e-01</flt> <flt>-7.4481080e+00</flt>
<flt>5.6124302e+00</flt> <flt>-2.1209235e-01</flt> <flt>-1.4823880e+01</flt>
<flt>1.0321057e+01</flt> <flt>1.5051172e-01</flt> <flt>-2.3158778e+01</flt>
<flt>1.5753414e+01</flt> <flt>1.4623656e+00</flt> <flt>-1.6515767e+01</flt>
<flt>4.7527049e+00</flt> <flt>1.5051172e-01</flt> <flt>-2.4227699e+01</flt>
<flt>1.4099586e+00</flt> <flt>1.5051172e-01</flt> <flt>-1.2977791e+01</flt>
<flt>4.1128754e+00</flt> <flt>1.5051172e-01</flt> <flt>-1.0335182e+01</flt>
<flt>2.8922975e+00</flt> <flt>1.5051172e-01</flt> <flt>-3.1042023e+01</flt>
<flt>-5.5370087e-01</flt> <flt>1.5051172e-01</flt> <flt>-3.3936129e+01</flt>
<flt>-3.3862864e+00</flt> <flt>1.5051172e-01</flt> <flt>-2.7113975e+01</flt>
<flt>-1.7839404e+00</flt> <flt>1.5051172e-01</flt> <flt>-2.0293749e+01</flt>
<flt>-3.0967445e+00</flt> <flt>1.5051172e-01</flt> <flt>-2.2761619e+01</flt>
<flt>-6.3081920e+00</flt> <flt>1.5051172e-01</flt> <flt>-1.5545770e+01</flt>
<flt>-2.9648181e+00</flt> <flt>1.5051172e-01</flt> <flt>-1.0925894e+01</flt>
<flt>-3.1621362e+00</flt> <flt>1.5051172e-01</flt> <flt>-1.0456519e+01</flt>
<flt>-1.0435797e+00</flt> <flt>1.5051172e-01</flt> <flt>-1.5667552e+01</flt>
<flt>2.4617449e+01</flt> <flt>1.5685457e+00</flt> <flt>-3.7889161e+00</flt>
<flt>2.2130464e+01</flt> <flt>2.6815405e+00</flt> <flt>-3.8379794e+00</flt>
<flt>1.9459790e+01</flt> <flt>1.9952578e+00</flt> <flt>-2.5107884e+00</flt>
<flt>1.6072418e+01</flt> <flt>3.1190701e+00</flt> <flt>-1.3529022e+00</flt>
<flt>1.1245717e+01</flt> <flt>2.9567081e+00</flt> <flt>1.1114565e+00</flt>
<flt>1.3122862e+01</flt> <flt>2.9343519e+00</flt> <flt>5.4492022e-01</flt>
<flt>1.4914025e+01</flt> <flt>2.9466775e+00</flt> <flt>3.0543815e+00</flt>
<flt>1.3512833e+01</flt> <flt>1.8851680e+00</flt> <flt>5.9479673e+00</flt>
<flt>9.5725077e+00</flt> <flt>8.9892829e-01</flt> <flt>4.4499369e+00</flt>
<flt>1.5050404e+01</flt> <flt>1.8851680e+00</flt> <flt>7.2682992e+00</flt>
<flt>5.8602386e+00</flt> <flt>-9.0292689e-02</flt> <flt>-3.4179834e+01</flt>
<flt>9.1052247e-01</flt> <flt>1.5051172e-01</flt> <flt>-2.8006631e+01</flt>
<flt>1.6944611e+01</flt> <flt>1.4623656e+00</flt> <flt>-2.8086535e+01</flt>
<flt>1.8171675e+01</flt> <flt>1.4623656e+00</flt> <flt>-1.0769614e+00</flt>
<flt>1.0859335e+01</flt> <flt>2.9567081e+00</flt> <flt>-1.1920295e+01</flt>
<flt>1.7187881e+00</flt> <flt>1.5051172e-01</flt> <flt>-9.9836793e+00</flt>
<flt>-2.8118348e-02</flt> <flt>1.5051172e-01</flt> <flt>-9.7585380e+00</flt>
<flt>-7.0309616e-01</flt> <flt>1.5051172e-01</flt> <flt>2.5400825e-01</flt>
<flt>-5.0465089e+02</flt> <flt>-8.1374648e+02</flt> <flt>-8.9065943e+02</flt>
<flt>-8.1781510e+02</flt> <flt>-7.7462462e+02</flt> <flt>-6.5004633e+02</flt>
<flt>-5.5269640e+02</flt> <flt>-3.7999913e+02</flt> <flt>-2.2474823e+02</flt>
<flt>-2.1167410e+02</flt> <flt>-2.9203132e+02</flt> <flt>-3.6216324e+02</flt>
<flt>-3.5796957e+02</flt> <flt>-3.4938335e+02</flt> <flt>-2.1471096e+02</flt>
<flt>-7.5004379e+02</flt> <flt>-7.5004379e+02</flt> <flt>-7.5004379e+02</flt>
<flt>-7.5004379e+02</flt> <flt>-7.5004379e+02</flt> <flt>-7.5004379e+02</flt>
<flt>-7.5004379e+02</flt> <flt>-7.5004379e+02</flt> <flt>-7.5004379e+02</flt>
<flt>-7.5004379e+02</flt> <flt>-7.5004379e+02</flt> <flt>1.7238096e+01</flt>
<flt>1.4721318e+00</flt> <flt>1.2924614e+00</flt> <flt>3.1557917e+00</flt>
<flt>1.8078470e-01</flt> <flt>9.7001229e-02</flt> <flt>3.4359170e+00</flt>
<flt>4.1140206e-01</flt> <flt>1.7517704e-01</flt> <flt>3.4359170e+00</flt>
<flt>4.1235518e-01</flt> <flt>2.0255643e-01</flt> <flt>3.4359170e+00</flt>
<flt>-1.1311247e-01</flt> <flt>-3.6514975e-01</flt> <flt>2.4717927e+00</flt>
<flt>1.6935725e-01</flt> <flt>3.8286760e-03</flt> <flt>3.4359170e+00</flt>
<flt>1.1111719e+00</flt> <flt>1.7191053e+00</flt> <flt>5.9750560e+00</flt>
<flt>2.0780642e-01</flt> <flt>1.3037283e-01</flt> <flt>3.4359170e+00</flt>
<flt>3.8306473e-01</flt> <flt>2.0633876e-01</flt> <flt>3.4359170e+00</flt>
<flt>1.2740378e-01</flt> <flt>1.4491334e-01</flt> <flt>3.4359170e+00</flt>
<flt>6.7348888e-02</flt> <flt>1.7265171e-01</flt> <flt>3.4359170e+00</flt>
<flt>5.3792435e-01</flt> <flt>2.5096410e-01</flt> <flt>3.4359170e+00</flt>
<flt>6.0369465e-01</flt> <flt>3.1533632e-01</flt> <flt>3.4359170e+00</flt>
<flt>4.4865707e-01</flt> <flt>2.7892204e-01</flt> <flt>3.4359170e+00</flt>
<flt>2.9366333e-01</flt> <flt>3.0875630e-01</flt> <flt>3.4359170e+00</flt>
<flt>3.4974717e-01</flt> <flt>3.8173838e-01</flt> <flt>3.4359170e+00</flt>
<flt>1.8576264e-01</flt> <flt>3.0575820e-01</flt> <flt>3.4359170e+00</flt>
<flt>8.0773176e-02</flt> <flt>3.1024237e-01</flt> <flt>3.4359170e+00</flt>
<flt>7.0106349e-02</flt> <flt>2.6209689e-01</flt> <flt>3.4359170e+00</flt>
<flt>6.2272980e-01</flt> <flt>1.5488438e+00</flt> <flt>7.3818443e+00</flt>
<flt>-8.9956407e-02</flt> <flt>2.0779990e+00</flt> <flt>6.3004644e+00</flt>
<flt>2.0446584e+00</flt> <flt>1.5352983e+00</flt> <flt>4.2719052e+00</flt>
<flt>2.2378736e+00</flt> <flt>2.1247300e+00</flt> <flt>3.7620634e+00</flt>
<flt>1.8257716e+00</flt> <flt>2.4524692e+00</flt> <flt>3.5578825e+00</flt>
<flt>1.4745077e+00</flt> <flt>1.9481304e+00</flt> <flt>3.3321559e+00</flt>
<flt>1.4823164e+00</flt> <flt>1.4365493e+00</flt> <flt>3.1557917e+00</flt>
<flt>1.2094427e+00</flt> <flt>7.4980699e-01</flt> <flt>2.5187979e+00</flt>
<flt>5.7971658e-01</flt> <flt>4.2057667e-01</flt> <flt>1.6809243e+00</flt>
<flt>1.0439070e+00</flt> <flt>5.6742581e-01</flt> <flt>2.5187979e+00</flt>
<flt>-5.3247780e-03</flt> <flt>3.4019640e-02</flt> <flt>9.4715549e-01</flt>
<flt>6.0923300e-01</flt> <flt>2.1768874e-01</flt> <flt>3.4359170e+00</flt>
<flt>1.3000168e+00</flt> <flt>1.6727030e+00</flt> <flt>5.9750560e+00</flt>
<flt>1.3031294e+00</flt> <flt>1.6249036e+00</flt> <flt>5.9750560e+00</flt>
<flt>1.7879663e+00</flt> <flt>2.5054056e+00</flt> <flt>3.5578825e+00</flt>
<flt>1.0337154e-01</flt> <flt>1.9932042e-01</flt> <flt>3.4359170e+00</flt>
<flt>5.9360783e-02</flt> <flt>2.3901992e-01</flt> <flt>3.4359170e+00</flt>
<flt>5.4244311e-02</flt> <flt>2.5435920e-01</flt> <flt>3.4359170e+00</flt>
<flt>8.9732443e-01</flt> <flt>7.2949425e+00</flt> <flt>2.2598186e+01</flt>
<flt>3.4695044e+01</flt> <flt>4.6405053e+01</flt> <flt>4.7784505e+01</flt>
<flt>4.7086411e+01</flt> <flt>4.8449063e+01</flt> <flt>5.2061932e+01</flt>
<flt>5.3177433e+01</flt> <flt>4.6732127e+01</flt> <flt>3.4639700e+01</flt>
<flt>1.9974941e+01</flt> <flt>6.1233411e+00</flt> <flt>1.3904077e+00</flt>
<flt>1.5688789e+00</flt> <flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt>
<flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt>
<flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt>
<flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt>
<flt>4.1541921e+01</flt> <flt>-8.6071986e+00</flt> <flt>3.3641298e+00</flt>
<flt>4.3967474e+00</flt> <flt>2.8629618e-01</flt> <flt>5.1476045e-01</flt>
<flt>6.2624006e+00</flt> <flt>9.1872450e-01</flt> <flt>5.1476045e-01</flt>
<flt>6.2701112e+00</flt> <flt>1.1402189e+00</flt> <flt>5.1476045e-01</flt>
<flt>2.6553140e+00</flt> <flt>-8.1601271e-01</flt> <flt>2.8632608e-01</flt>
<flt>4.3043015e+00</flt> <flt>-4.6745311e-01</flt> <flt>5.1476045e-01</flt>
<flt>5.0515705e+00</flt> <flt>3.1828359e-01</flt> <flt>1.2935903e+00</flt>
<flt>4.6153483e+00</flt> <flt>5.5626647e-01</flt> <flt>5.1476045e-01</flt>
<flt>6.0331567e+00</flt> <flt>1.1708172e+00</flt> <flt>5.1476045e-01</flt>
<flt>3.9649054e+00</flt> <flt>6.7389660e-01</flt> <flt>5.1476045e-01</flt>
<flt>3.4790720e+00</flt> <flt>8.9829504e-01</flt> <flt>5.1476045e-01</flt>
<flt>7.2859434e+00</flt> <flt>1.5318283e+00</flt> <flt>5.1476045e-01</flt>
<flt>7.8180133e+00</flt> <flt>2.0525880e+00</flt> <flt>5.1476045e-01</flt>
<flt>6.5637870e+00</flt> <flt>1.7580030e+00</flt> <flt>5.1476045e-01</flt>
<flt>5.3099154e+00</flt> <flt>1.9993568e+00</flt> <flt>5.1476045e-01</flt>
<flt>5.7636236e+00</flt> <flt>2.5897688e+00</flt> <flt>5.1476045e-01</flt>
<flt>4.4370181e+00</flt> <flt>1.9751027e+00</flt> <flt>5.1476045e-01</flt>
<flt>3.5876721e+00</flt> <flt>2.0113788e+00</flt> <flt>5.1476045e-01</flt>
<flt>3.5013794e+00</flt> <flt>1.6218906e+00</flt> <flt>5.1476045e-01</flt>
<flt>7.1515718e+00</flt> <flt>7.0037606e-01</flt> <flt>1.4721318e+00</flt>
<flt>1.1672444e+01</flt> <flt>4.5467705e-01</flt> <flt>1.9066387e+00</flt>
<flt>1.3670591e+01</flt> <flt>-8.0358466e-01</flt> <flt>2.8416184e-02</flt>
<flt>1.4415003e+01</flt> <flt>-4.5553014e-01</flt> <flt>-4.4104613e-01</flt>
<flt>1.5509340e+01</flt> <flt>5.3811268e-01</flt> <flt>-1.6021173e-01</flt>
<flt>1.5157833e+01</flt> <flt>-1.5720961e+00</flt> <flt>-5.2341233e-02</flt>
<flt>1.6773648e+01</flt> <flt>-5.3288398e+00</flt> <flt>-1.5905331e-02</flt>
<flt>1.0925123e+01</flt> <flt>-5.2852194e+00</flt> <flt>7.4947839e-01</flt>
<flt>3.0645275e+00</flt> <flt>-1.7571274e+00</flt> <flt>4.1362450e-01</flt>
<flt>7.8969312e+00</flt> <flt>-8.6215690e+00</flt> <flt>7.4947839e-01</flt>
<flt>-8.4764058e-01</flt> <flt>-1.8037696e-01</flt> <flt>-5.0834978e-01</flt>
<flt>7.8628175e+00</flt> <flt>1.2626366e+00</flt> <flt>5.1476045e-01</flt>
<flt>4.7188851e+00</flt> <flt>4.0002986e-01</flt> <flt>1.2935903e+00</flt>
<flt>4.7134016e+00</flt> <flt>4.8423749e-01</flt> <flt>1.2935903e+00</flt>
<flt>1.5433759e+01</flt> <flt>6.4394443e-01</flt> <flt>-1.6021173e-01</flt>
<flt>3.7704889e+00</flt> <flt>1.1140401e+00</flt> <flt>5.1476045e-01</flt>
<flt>3.4144497e+00</flt> <flt>1.4352020e+00</flt> <flt>5.1476045e-01</flt>
<flt>3.3730584e+00</flt> <flt>1.5592940e+00</flt> <flt>5.1476045e-01</flt>
<flt>-5.0680819e-01</flt> <flt>1.2431327e+02</flt> <flt>8.8881546e+01</flt>
<flt>-6.1121771e+01</flt> <flt>-2.5749834e+02</flt> <flt>-2.5808335e+02</flt>
<flt>-9.0402204e+01</flt> <flt>-1.0285550e+01</flt> <flt>1.0408352e+02</flt>
<flt>2.7834188e+02</flt> <flt>5.0171714e+02</flt> <flt>6.3367368e+02</flt>
<flt>5.2547981e+02</flt> <flt>2.0018686e+02</flt> <flt>7.2629489e+01</flt>
<flt>6.0562571e+01</flt> <flt>1.3789260e+02</flt> <flt>1.3789260e+02</flt>
<flt>1.3789260e+02</flt> <flt>1.3789260e+02</flt> <flt>1.3789260e+02</flt>
<flt>1.3789260e+02</flt> <flt>1.3789260e+02</flt> <flt>1.3789260e+02</flt>
<flt>1.3789260e+02</flt> <flt>1.3789260e+02</flt> <flt>1.3789260e+02</flt>
<flt>2.8913365e+01</flt> <flt>3.8066544e+00</flt> <flt>-1.4115424e+01</flt>
<flt>4.4617342e+00</flt> <flt>3.6395538e-01</flt> <flt>-2.1726012e+01</flt>
<flt>1.8818597e+00</flt> <flt>3.6395538e-01</flt> <flt>-2.1757466e+01</flt>
<flt>9.7831428e-01</flt> <flt>3.6395538e-01</flt> <flt>-8.0024201e+00</flt>
<flt>4.8519405e+00</flt> <flt>1.2689306e-01</flt> <flt>-1.3738308e+01</flt>
<flt>7.5365152e+00</flt> <flt>3.6395538e-01</flt> <flt>-1.9343146e+01</flt>
<flt>1.0707906e+01</flt> <flt>1.1092982e+00</flt> <flt>-1.5007166e+01</flt>
<flt>3.3604403e+00</flt> <flt>3.6395538e-01</flt> <flt>-2.0790854e+01</flt>
<flt>8.5349411e-01</flt> <flt>3.6395538e-01</flt> <flt>-1.2353804e+01</flt>
<flt>2.8805899e+00</flt> <flt>3.6395538e-01</flt> <flt>-1.0371937e+01</flt>
<flt>1.9651979e+00</flt> <flt>3.6395538e-01</flt> <flt>-2.5901365e+01</flt>
<flt>-6.1918386e-01</flt> <flt>3.6395538e-01</flt> <flt>-2.8071846e+01</flt>
<flt>-2.7435268e+00</flt> <flt>3.6395538e-01</flt> <flt>-2.2955462e+01</flt>
<flt>-1.5418217e+00</flt> <flt>3.6395538e-01</flt> <flt>-1.7840524e+01</flt>
<flt>-2.5263803e+00</flt> <flt>3.6395538e-01</flt> <flt>-1.9691343e+01</flt>
<flt>-4.9348569e+00</flt> <flt>3.6395538e-01</flt> <flt>-1.4279701e+01</flt>
<flt>-2.4274399e+00</flt> <flt>3.6395538e-01</flt> <flt>-1.0814951e+01</flt>
<flt>-2.5754218e+00</flt> <flt>3.6395538e-01</flt> <flt>-1.0462936e+01</flt>
<flt>-9.8657634e-01</flt> <flt>3.6395538e-01</flt> <flt>-1.5282132e+01</flt>
<flt>1.5737237e+01</flt> <flt>1.2924614e+00</flt> <flt>-9.7579131e+00</flt>
<flt>1.6497701e+01</flt> <flt>8.8520818e-01</flt> <flt>-1.3542854e+01</flt>
<flt>1.6430239e+01</flt> <flt>3.9816190e+00</flt> <flt>-1.1737531e+01</flt>
<flt>1.5142818e+01</flt> <flt>3.8303277e+00</flt> <flt>-9.5141968e+00</flt>
<flt>1.0860197e+01</flt> <flt>3.8816304e+00</flt> <flt>-5.9754011e+00</flt>
<flt>1.7748087e+01</flt> <flt>3.9669325e+00</flt> <flt>-7.0587144e+00</flt>
<flt>2.5820616e+01</flt> <flt>4.0455676e+00</flt> <flt>8.3386917e-01</flt>
<flt>2.4258140e+01</flt> <flt>2.4399782e+00</flt> <flt>8.5816901e+00</flt>
<flt>1.5928180e+01</flt> <flt>1.0084208e+00</flt> <flt>4.7543008e+00</flt>
<flt>2.8577527e+01</flt> <flt>2.4399782e+00</flt> <flt>1.1563302e+01</flt>
<flt>9.0267956e+00</flt> <flt>-4.7984276e-01</flt> <flt>-2.8254617e+01</flt>
<flt>4.7893393e-01</flt> <flt>3.6395538e-01</flt> <flt>-2.2268975e+01</flt>
<flt>1.1426830e+01</flt> <flt>1.1092982e+00</flt> <flt>-2.2317200e+01</flt>
<flt>1.2167401e+01</flt> <flt>1.1092982e+00</flt> <flt>-9.0871803e+00</flt>
<flt>1.0262274e+01</flt> <flt>3.8816304e+00</flt> <flt>-1.1560718e+01</flt>
<flt>1.0851057e+00</flt> <flt>3.6395538e-01</flt> <flt>-1.0108322e+01</flt>
<flt>-2.2501481e-01</flt> <flt>3.6395538e-01</flt> <flt>-9.9394738e+00</flt>
<flt>-7.3122526e-01</flt> <flt>3.6395538e-01</flt> <flt>7.7670845e-02</flt>
<flt>-4.5289054e+02</flt> <flt>-5.6893537e+02</flt> <flt>-5.3754041e+02</flt>
<flt>-4.0173655e+02</flt> <flt>-3.6187645e+02</flt> <flt>-3.9869415e+02</flt>
<flt>-4.5376581e+02</flt> <flt>-5.8804598e+02</flt> <flt>-7.4993637e+02</flt>
<flt>-8.3943343e+02</flt> <flt>-8.2038226e+02</flt> <flt>-7.8868883e+02</flt>
<flt>-6.3328597e+02</flt> <flt>-4.3780220e+02</flt> <flt>-2.2569277e+02</flt>
<flt>-5.6250738e+02</flt> <flt>-5.6250738e+02</flt> <flt>-5.6250738e+02</flt>
<flt>-5.6250738e+02</flt> <flt>-5.6250738e+02</flt> <flt>-5.6250738e+02</flt>
<flt>-5.6250738e+02</flt> <flt>-5.6250738e+02</flt> <flt>-5.6250738e+02</flt>
<flt>-5.6250738e+02</flt> <flt>-5.6250738e+02</flt> <flt>1.0078054e+01</flt>
<flt>-4.4018559e-01</flt> <flt>5.5420943e-01</flt> <flt>1.3850446e+00</flt>
<flt>-1.0190393e+00</flt> <flt>3.5798676e-01</flt> <flt>1.3850446e+00</flt>
<flt>-1.0214316e+00</flt> <flt>2.8926399e-01</flt> <flt>1.3850446e+00</flt>
<flt>-8.3664398e-02</flt> <flt>1.3452290e-01</flt> <flt>9.5138356e-01</flt>
<flt>-4.1150250e-01</flt> <flt>7.8807420e-01</flt> <flt>1.3850446e+00</flt>
<flt>-7.5838864e-01</flt> <flt>2.0876295e+00</flt> <flt>2.5881351e+00</flt>
<flt>-5.0801059e-01</flt> <flt>4.7044612e-01</flt> <flt>1.3850446e+00</flt>
<flt>-9.4791207e-01</flt> <flt>2.7977030e-01</flt> <flt>1.3850446e+00</flt>
<flt>-3.0619854e-01</flt> <flt>4.3394918e-01</flt> <flt>1.3850446e+00</flt>
<flt>-1.5545969e-01</flt> <flt>3.6432538e-01</flt> <flt>1.3850446e+00</flt>
<flt>-1.3366125e+00</flt> <flt>1.6775988e-01</flt> <flt>1.3850446e+00</flt>
<flt>-1.5016971e+00</flt> <flt>6.1844823e-03</flt> <flt>1.3850446e+00</flt>
<flt>-1.1125500e+00</flt> <flt>9.7584968e-02</flt> <flt>1.3850446e+00</flt>
<flt>-7.2351297e-01</flt> <flt>2.2700432e-02</flt> <flt>1.3850446e+00</flt>
<flt>-8.6428440e-01</flt> <flt>-1.6048589e-01</flt> <flt>1.3850446e+00</flt>
<flt>-4.5268031e-01</flt> <flt>3.0225733e-02</flt> <flt>1.3850446e+00</flt>
<flt>-1.8915489e-01</flt> <flt>1.8970382e-02</flt> <flt>1.3850446e+00</flt>
<flt>-1.6238097e-01</flt> <flt>1.3981638e-01</flt> <flt>1.3850446e+00</flt>
<flt>8.5213911e-02</flt> <flt>2.9908734e+00</flt> <flt>3.1557917e+00</flt>
<flt>1.6776620e+00</flt> <flt>2.3315383e+00</flt> <flt>4.6574853e+00</flt>
<flt>-1.5146720e+00</flt> <flt>3.0476054e+00</flt> <flt>7.6618581e+00</flt>
<flt>-1.6057166e+00</flt> <flt>2.1853797e+00</flt> <flt>8.3183204e+00</flt>
<flt>-7.8249283e-01</flt> <flt>1.5069667e+00</flt> <flt>8.6319684e+00</flt>
<flt>-5.3384583e-02</flt> <flt>2.6241163e+00</flt> <flt>8.9649655e+00</flt>
<flt>-3.7483975e-02</flt> <flt>3.7402827e+00</flt> <flt>9.2224520e+00</flt>
<flt>1.0150256e+00</flt> <flt>2.3670937e+00</flt> <flt>7.4476675e+00</flt>
<flt>8.3644117e-01</flt> <flt>8.9510648e-01</flt> <flt>5.0742163e+00</flt>
<flt>1.3334399e+00</flt> <flt>2.7179108e+00</flt> <flt>7.4476675e+00</flt>
<flt>-2.6358019e-01</flt> <flt>-3.1276078e-01</flt> <flt>3.0736564e+00</flt>
<flt>-1.5155984e+00</flt> <flt>2.5128162e-01</flt> <flt>1.3850446e+00</flt>
<flt>-1.2126218e+00</flt> <flt>2.1992420e+00</flt> <flt>2.5881351e+00</flt>
<flt>-1.2201086e+00</flt> <flt>2.3142152e+00</flt> <flt>2.5881351e+00</flt>
<flt>-7.0281267e-01</flt> <flt>1.3953959e+00</flt> <flt>8.6319684e+00</flt>
<flt>-2.4587720e-01</flt> <flt>2.9738644e-01</flt> <flt>1.3850446e+00</flt>
<flt>-1.3540940e-01</flt> <flt>1.9773999e-01</flt> <flt>1.3850446e+00</flt>
<flt>-1.2256697e-01</flt> <flt>1.5923813e-01</flt> <flt>1.3850446e+00</flt>
<flt>2.8942162e+00</flt> <flt>-1.6907306e+01</flt> <flt>-5.6012020e+01</flt>
<flt>-8.3452821e+01</flt> <flt>-1.0409746e+02</flt> <flt>-1.0330136e+02</flt>
<flt>-9.5825630e+01</flt> <flt>-9.8414216e+01</flt> <flt>-1.0972784e+02</flt>
<flt>-1.1553009e+02</flt> <flt>-9.9013236e+01</flt> <flt>-6.6630778e+01</flt>
<flt>-3.0349027e+01</flt> <flt>-1.8939398e-01</flt> <flt>3.2140916e+00</flt>
<flt>-2.3948141e+00</flt> <flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt>
<flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt>
<flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt>
<flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt>
<flt>4.6498589e+01</flt> <flt>-1.3415364e+01</flt> <flt>7.6552974e+00</flt>
<flt>4.6772153e+01</flt> <flt>3.9325562e+00</flt> <flt>-1.8489899e+00</flt>
<flt>4.6836106e+01</flt> <flt>5.7696516e+00</flt> <flt>-1.8489899e+00</flt>
<flt>1.3772100e+01</flt> <flt>-5.3880147e+00</flt> <flt>-2.8343302e-01</flt>
<flt>2.6351384e+01</flt> <flt>-6.5117105e+00</flt> <flt>-6.0644034e-02</flt>
<flt>3.7413110e+01</flt> <flt>-9.9368752e+00</flt> <flt>1.8937748e-01</flt>
<flt>3.3111347e+01</flt> <flt>9.2629517e-01</flt> <flt>-1.8489899e+00</flt>
<flt>4.4870783e+01</flt> <flt>6.0234369e+00</flt> <flt>-1.8489899e+00</flt>
<flt>2.7716512e+01</flt> <flt>1.9019306e+00</flt> <flt>-1.8489899e+00</flt>
<flt>2.3686964e+01</flt> <flt>3.7631124e+00</flt> <flt>-1.8489899e+00</flt>
<flt>5.5261513e+01</flt> <flt>9.0176967e+00</flt> <flt>-1.8489899e+00</flt>
<flt>5.9674551e+01</flt> <flt>1.3336927e+01</flt> <flt>-1.8489899e+00</flt>
<flt>4.9271881e+01</flt> <flt>1.0893611e+01</flt> <flt>-1.8489899e+00</flt>
<flt>3.8872151e+01</flt> <flt>1.2895423e+01</flt> <flt>-1.8489899e+00</flt>
<flt>4.2635250e+01</flt> <flt>1.7792355e+01</flt> <flt>-1.8489899e+00</flt>
<flt>3.1632259e+01</flt> <flt>1.2694256e+01</flt> <flt>-1.8489899e+00</flt>
<flt>2.4587703e+01</flt> <flt>1.2995134e+01</flt> <flt>-1.8489899e+00</flt>
<flt>2.3871983e+01</flt> <flt>9.7646818e+00</flt> <flt>-1.8489899e+00</flt>
<flt>2.6901963e+01</flt> <flt>-1.5722451e+01</flt> <flt>1.8078470e-01</flt>
<flt>1.3085194e+01</flt> <flt>-1.4405018e+01</flt> <flt>-2.5895469e-01</flt>
<flt>1.3782285e+01</flt> <flt>-1.1577344e+01</flt> <flt>-7.5291382e-02</flt>
<flt>1.1143024e+01</flt> <flt>-8.5112573e+00</flt> <flt>-4.2856935e-01</flt>
<flt>8.3102843e+00</flt> <flt>-2.4655285e+00</flt> <flt>-4.0822792e-01</flt>
<flt>4.1594313e+00</flt> <flt>-7.4714714e+00</flt> <flt>-4.2255310e-01</flt>
<flt>4.5063491e+00</flt> <flt>-1.2564829e+01</flt> <flt>-4.4018559e-01</flt>
<flt>-6.7897913e-02</flt> <flt>-1.2868344e+01</flt> <flt>-1.7342101e-01</flt>
<flt>-5.1657442e+00</flt> <flt>-9.1666426e+00</flt> <flt>2.1530062e-02</flt>
<flt>-2.3802287e+00</flt> <flt>-1.5415985e+01</flt> <flt>-1.7342101e-01</flt>
<flt>-7.7349939e+00</flt> <flt>-5.9192944e+00</flt> <flt>2.1455069e-01</flt>
<flt>6.0046162e+01</flt> <flt>6.7849954e+00</flt> <flt>-1.8489899e+00</flt>
<flt>4.2934180e+01</flt> <flt>-1.1293493e+01</flt> <flt>1.8937748e-01</flt>
<flt>4.3025181e+01</flt> <flt>-1.2690958e+01</flt> <flt>1.8937748e-01</flt>
<flt>7.8514246e+00</flt> <flt>-1.8230175e+00</flt> <flt>-4.0822792e-01</flt>
<flt>2.6104003e+01</flt> <flt>5.5525225e+00</flt> <flt>-1.8489899e+00</flt>
<flt>2.3150980e+01</flt> <flt>8.2162692e+00</flt> <flt>-1.8489899e+00</flt>
<flt>2.2807677e+01</flt> <flt>9.2455001e+00</flt> <flt>-1.8489899e+00</flt>
<flt>-1.4939499e-01</flt> <flt>7.8537439e+02</flt> <flt>1.0907465e+03</flt>
<flt>1.0143445e+03</flt> <flt>9.3208163e+02</flt> <flt>8.9188199e+02</flt>
<flt>7.7991465e+02</flt> <flt>7.1841509e+02</flt> <flt>6.3189736e+02</flt>
<flt>5.4716123e+02</flt> <flt>5.0290543e+02</flt> <flt>4.8387406e+02</flt>
<flt>4.5560679e+02</flt> <flt>3.9980585e+02</flt> <flt>4.7531173e+02</flt>
<flt>3.3428672e+02</flt> <flt>1.1591556e+03</flt> <flt>1.1436942e+03</flt>
<flt>1.1436942e+03</flt> <flt>1.1436942e+03</flt> <flt>1.1436942e+03</flt>
<flt>1.1436942e+03</flt> <flt>1.1436942e+03</flt> <flt>1.1436942e+03</flt>
<flt>1.1436942e+03</flt> <flt>1.1436942e+03</flt> <flt>1.1436942e+03</flt>
<flt>2.0374508e+01</flt> <flt>-6.8050579e+00</flt> <flt>3.1551981e+00</flt>
<flt>1.1835602e+01</flt> <flt>8.9077290e-01</flt> <flt>3.1736642e+00</flt>
<flt>1.2366060e+01</flt> <flt>8.9077290e-01</flt> <flt>-1.9664391e+00</flt>
<flt>3.6802939e+00</flt> <flt>-2.5488252e-01</flt> <flt>-3.5717660e-01</flt>
<flt>7.8898736e+00</flt> <flt>3.4740208e-01</flt> <flt>1.5063193e-01</flt>
<flt>7.1941434e+00</flt> <flt>9.5410284e-02</flt> <flt>-7.8933548e-01</flt>
<flt>1.0967549e+01</flt> <flt>8.9077290e-01</flt> <flt>2.6061807e+00</flt>
<flt>1.2439340e+01</flt> <flt>8.9077290e-01</flt> <flt>-2.3470844e+00</flt>
<flt>1.1249262e+01</flt> <flt>8.9077290e-01</flt> <flt>-3.5106091e+00</flt>
<flt>1.1786675e+01</flt> <flt>8.9077290e-01</flt> <flt>5.6064856e+00</flt>
<flt>1.3303927e+01</flt> <flt>8.9077290e-01</flt> <flt>6.8807425e+00</flt>
<flt>1.4551097e+01</flt> <flt>8.9077290e-01</flt> <flt>3.8769899e+00</flt>
<flt>1.3845594e+01</flt> <flt>8.9077290e-01</flt> <flt>8.7408654e-01</flt>
<flt>1.4423613e+01</flt> <flt>8.9077290e-01</flt> <flt>1.9606745e+00</flt>
<flt>1.5837594e+01</flt> <flt>8.9077290e-01</flt> <flt>-1.2164194e+00</flt>
<flt>1.4365527e+01</flt> <flt>8.9077290e-01</flt> <flt>-3.2505222e+00</flt>
<flt>1.4452405e+01</flt> <flt>8.9077290e-01</flt> <flt>-3.4571851e+00</flt>
<flt>1.3519618e+01</flt> <flt>8.9077290e-01</flt> <flt>-1.1284905e-01</flt>
<flt>6.2105101e+00</flt> <flt>9.7001229e-02</flt> <flt>-2.9404332e-01</flt>
<flt>5.6246388e+00</flt> <flt>5.1246681e-01</flt> <flt>-1.7201607e-03</flt>
<flt>5.4022416e+00</flt> <flt>2.2556493e-01</flt> <flt>-8.4607842e-02</flt>
<flt>4.8655482e+00</flt> <flt>5.5028913e-01</flt> <flt>-5.7783948e-02</flt>
<flt>4.2867372e+00</flt> <flt>5.3081151e-01</flt> <flt>3.1492647e-01</flt>
<flt>4.2217935e+00</flt> <flt>5.4099821e-01</flt> <flt>2.7892736e-01</flt>
<flt>4.3574835e+00</flt> <flt>5.5420943e-01</flt> <flt>8.5944644e-01</flt>
<flt>3.9418526e+00</flt> <flt>2.7796386e-01</flt> <flt>1.7501503e+00</flt>
<flt>2.8754673e+00</flt> <flt>8.1898673e-02</flt> <flt>1.2270290e+00</flt>
<flt>4.3468416e+00</flt> <flt>2.7796386e-01</flt> <flt>2.2647768e+00</flt>
<flt>1.8369861e+00</flt> <flt>-1.0510110e-01</flt> <flt>6.9880443e+00</flt>
<flt>1.2659238e+01</flt> <flt>8.9077290e-01</flt> <flt>4.9226164e-01</flt>
<flt>7.1101993e+00</flt> <flt>9.5410284e-02</flt> <flt>4.9789253e-01</flt>
<flt>7.0237278e+00</flt> <flt>9.5410284e-02</flt> <flt>-3.2632069e-02</flt>
<flt>4.2515187e+00</flt> <flt>5.3081151e-01</flt> <flt>-2.8126935e+00</flt>
<flt>1.2303364e+01</flt> <flt>8.9077290e-01</flt> <flt>-3.6653735e+00</flt>
<flt>1.3072516e+01</flt> <flt>8.9077290e-01</flt> <flt>-3.7645018e+00</flt>
<flt>1.3369705e+01</flt> <flt>8.9077290e-01</flt> <flt>6.6011089e-03</flt>
<flt>-9.0680706e+01</flt> <flt>5.8438928e+01</flt> <flt>6.2765045e+01</flt>
<flt>2.5092147e+01</flt> <flt>-3.2816531e+00</flt> <flt>-4.9801815e+01</flt>
<flt>-5.5087579e+01</flt> <flt>-3.4636746e+01</flt> <flt>-1.4595953e+01</flt>
<flt>-3.3811699e+01</flt> <flt>-7.6919646e+01</flt> <flt>-1.0845488e+02</flt>
<flt>-1.1065323e+02</flt> <flt>-1.2202846e+02</flt> <flt>-7.9985763e+01</flt>
<flt>2.7094811e+02</flt> <flt>3.3023965e+02</flt> <flt>3.3023965e+02</flt>
<flt>3.3023965e+02</flt> <flt>3.3023965e+02</flt> <flt>3.3023965e+02</flt>
<flt>3.3023965e+02</flt> <flt>3.3023965e+02</flt> <flt>3.3023965e+02</flt>
<flt>3.3023965e+02</flt> <flt>3.3023965e+02</flt> <flt>1.1779786e+01</flt>
<flt>-1.8795803e+00</flt> <flt>8.8040319e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8797068e+00</flt> <flt>8.7677143e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8755536e-01</flt> <flt>-2.7882872e-01</flt> <flt>2.8095651e+00</flt>
<flt>-5.9128230e-02</flt> <flt>3.5976104e-01</flt> <flt>3.9319048e+00</flt>
<flt>-1.4256493e-01</flt> <flt>1.4101133e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.8525742e+00</flt> <flt>8.8634629e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8758215e+00</flt> <flt>8.7626972e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8419091e+00</flt> <flt>8.8441755e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8339431e+00</flt> <flt>8.8073817e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8963630e+00</flt> <flt>8.7035034e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.9050872e+00</flt> <flt>8.6181163e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8845221e+00</flt> <flt>8.6664184e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8639628e+00</flt> <flt>8.6268444e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8714021e+00</flt> <flt>8.5300366e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8496502e+00</flt> <flt>8.6308213e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8357237e+00</flt> <flt>8.6248732e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8343088e+00</flt> <flt>8.6887362e-01</flt> <flt>5.4076191e+00</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.9058218e+00</flt> <flt>8.7476419e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.8387213e+00</flt> <flt>8.7720067e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8328835e+00</flt> <flt>8.7193469e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8322048e+00</flt> <flt>8.6990000e-01</flt> <flt>5.4076191e+00</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>1.0445404e+02</flt> <flt>2.8117118e+01</flt> <flt>2.7779559e+00</flt>
<flt>9.0840548e+01</flt> <flt>2.0998002e+01</flt> <flt>-1.0281162e+00</flt>
<flt>1.9057143e+01</flt> <flt>-7.8065648e+00</flt> <flt>-3.8036302e-01</flt>
<flt>4.1090148e+01</flt> <flt>-1.0545338e+01</flt> <flt>-9.1234500e-02</flt>
<flt>6.0397639e+01</flt> <flt>-1.6361992e+01</flt> <flt>4.2777091e-01</flt>
<flt>5.1543207e+01</flt> <flt>9.0474094e+00</flt> <flt>-1.8795803e+00</flt>
<flt>8.5274273e+01</flt> <flt>2.1716784e+01</flt> <flt>-1.0281162e+00</flt>
<flt>3.7347091e+01</flt> <flt>1.1616762e+01</flt> <flt>-1.8822821e+00</flt>
<flt>2.6740615e+01</flt> <flt>1.6506104e+01</flt> <flt>-1.8743265e+00</flt>
<flt>1.1470134e+02</flt> <flt>3.0196672e+01</flt> <flt>-1.0279904e+00</flt>
<flt>1.2719793e+02</flt> <flt>4.2427626e+01</flt> <flt>-1.0279904e+00</flt>
<flt>9.7745340e+01</flt> <flt>3.5509912e+01</flt> <flt>-1.0286271e+00</flt>
<flt>6.8312580e+01</flt> <flt>4.1176791e+01</flt> <flt>-1.0293528e+00</flt>
<flt>7.8962212e+01</flt> <flt>5.5035192e+01</flt> <flt>-1.0293528e+00</flt>
<flt>4.7823564e+01</flt> <flt>4.0607488e+01</flt> <flt>-1.0293528e+00</flt>
<flt>2.7889585e+01</flt> <flt>4.1459328e+01</flt> <flt>-1.0289875e+00</flt>
<flt>2.5886770e+01</flt> <flt>3.2312783e+01</flt> <flt>-9.9640911e-01</flt>
<flt>4.2378764e+01</flt> <flt>-2.6140872e+01</flt> <flt>4.1140206e-01</flt>
<flt>1.9280660e+01</flt> <flt>-2.3745233e+01</flt> <flt>-4.5608217e-01</flt>
<flt>2.0555461e+01</flt> <flt>-1.9119440e+01</flt> <flt>-2.6796296e-01</flt>
<flt>1.6460919e+01</flt> <flt>-1.4002537e+01</flt> <flt>-1.0058640e+00</flt>
<flt>1.2154651e+01</flt> <flt>-4.3681343e+00</flt> <flt>-9.5405313e-01</flt>
<flt>5.7947725e+00</flt> <flt>-1.1913619e+01</flt> <flt>-9.8175635e-01</flt>
<flt>6.4242524e+00</flt> <flt>-1.9436207e+01</flt> <flt>-1.0190393e+00</flt>
<flt>-3.6670831e-01</flt> <flt>-1.9641074e+01</flt> <flt>-4.9286803e-01</flt>
<flt>-7.8375106e+00</flt> <flt>-1.3882204e+01</flt> <flt>-7.5126734e-02</flt>
<flt>-3.7987351e+00</flt> <flt>-2.3422355e+01</flt> <flt>-4.9286803e-01</flt>
<flt>-1.1516729e+01</flt> <flt>-8.8460285e+00</flt> <flt>3.5234171e-01</flt>
<flt>1.2825024e+02</flt> <flt>2.3874233e+01</flt> <flt>-1.0279904e+00</flt>
<flt>6.9921351e+01</flt> <flt>-1.8702125e+01</flt> <flt>4.2777091e-01</flt>
<flt>7.0078326e+01</flt> <flt>-2.1112719e+01</flt> <flt>4.2777091e-01</flt>
<flt>1.1443138e+01</flt> <flt>-3.3718506e+00</flt> <flt>-9.5405313e-01</flt>
<flt>3.2833257e+01</flt> <flt>2.1290648e+01</flt> <flt>-1.8491044e+00</flt>
<flt>2.4795366e+01</flt> <flt>2.7839951e+01</flt> <flt>-1.3325569e+00</flt>
<flt>2.3505422e+01</flt> <flt>3.0348833e+01</flt> <flt>-3.0434386e-01</flt>
<flt>-1.9220771e-01</flt> <flt>1.2203941e+03</flt> <flt>1.9130038e+03</flt>
<flt>1.7497197e+03</flt> <flt>1.5692336e+03</flt> <flt>1.4861254e+03</flt>
<flt>1.2667557e+03</flt> <flt>1.1467888e+03</flt> <flt>9.7982613e+02</flt>
<flt>8.2002255e+02</flt> <flt>7.4265403e+02</flt> <flt>7.1817956e+02</flt>
<flt>6.8190695e+02</flt> <flt>5.9662655e+02</flt> <flt>6.7798047e+02</flt>
<flt>4.6776992e+02</flt> <flt>2.5677177e+03</flt> <flt>3.0095620e+03</flt>
<flt>3.2392217e+03</flt> <flt>3.2386494e+03</flt> <flt>3.2375344e+03</flt>
<flt>3.2366736e+03</flt> <flt>3.2364766e+03</flt> <flt>2.9771381e+03</flt>
<flt>2.9614436e+03</flt> <flt>2.9585013e+03</flt> <flt>2.9188620e+03</flt>
<flt>3.1659182e+01</flt> <flt>2.3802518e+00</flt> <flt>1.5849472e+01</flt>
<flt>2.1777263e+01</flt> <flt>-1.0808516e+00</flt> <flt>-1.7488916e-01</flt>
<flt>2.8604419e+00</flt> <flt>-2.8774033e-01</flt> <flt>4.6390425e+00</flt>
<flt>6.5225345e+00</flt> <flt>3.3703237e-01</flt> <flt>7.9420409e+00</flt>
<flt>5.0161255e+00</flt> <flt>1.7622206e-01</flt> <flt>5.4587873e+00</flt>
<flt>1.3720485e+01</flt> <flt>8.8040319e-01</flt> <flt>1.4172345e+01</flt>
<flt>2.1993833e+01</flt> <flt>-1.0808516e+00</flt> <flt>9.1736574e-01</flt>
<flt>1.4537030e+01</flt> <flt>8.8666265e-01</flt> <flt>-2.4737197e+00</flt>
<flt>1.6124546e+01</flt> <flt>8.6027906e-01</flt> <flt>2.3038817e+01</flt>
<flt>2.4545687e+01</flt> <flt>-1.0807201e+00</flt> <flt>2.6803404e+01</flt>
<flt>2.8230250e+01</flt> <flt>-1.0807201e+00</flt> <flt>1.7930722e+01</flt>
<flt>2.6142313e+01</flt> <flt>-1.0798703e+00</flt> <flt>9.0666858e+00</flt>
<flt>2.7844774e+01</flt> <flt>-1.0764610e+00</flt> <flt>1.2273652e+01</flt>
<flt>3.2018010e+01</flt> <flt>-1.0764610e+00</flt> <flt>2.8967464e+00</flt>
<flt>2.7673338e+01</flt> <flt>-1.0764610e+00</flt> <flt>-3.1059994e+00</flt>
<flt>2.7926871e+01</flt> <flt>-1.0736857e+00</flt> <flt>-3.7014770e+00</flt>
<flt>2.5170565e+01</flt> <flt>-1.0528828e+00</flt> <flt>5.1335532e+00</flt>
<flt>2.6788225e+00</flt> <flt>1.7517704e-01</flt> <flt>1.8061263e+00</flt>
<flt>2.4584470e+00</flt> <flt>4.4564357e-01</flt> <flt>2.2942844e+00</flt>
<flt>2.8455848e+00</flt> <flt>1.6025217e-01</flt> <flt>1.7180786e+00</flt>
<flt>3.0040872e+00</flt> <flt>3.5459496e-01</flt> <flt>1.2453983e+00</flt>
<flt>3.6417825e+00</flt> <flt>3.4578499e-01</flt> <flt>8.6928248e-01</flt>
<flt>2.7159724e+00</flt> <flt>3.5143674e-01</flt> <flt>9.2906767e-01</flt>
<flt>2.0281902e+00</flt> <flt>3.5798676e-01</flt> <flt>7.5815422e-01</flt>
<flt>1.6459992e+00</flt> <flt>1.6967613e-01</flt> <flt>8.4446179e-01</flt>
<flt>1.2769632e+00</flt> <flt>4.9133476e-02</flt> <flt>7.4617672e-01</flt>
<flt>1.6328028e+00</flt> <flt>1.6967613e-01</flt> <flt>9.8282543e-01</flt>
<flt>8.4486731e-01</flt> <flt>-5.8392018e-02</flt> <flt>2.7120410e+01</flt>
<flt>2.2641059e+01</flt> <flt>-1.0807201e+00</flt> <flt>9.6405060e+00</flt>
<flt>4.5987847e+00</flt> <flt>1.7622206e-01</flt> <flt>9.6685009e+00</flt>
<flt>4.1688779e+00</flt> <flt>1.7622206e-01</flt> <flt>1.1849048e+00</flt>
<flt>3.7264876e+00</flt> <flt>3.4578499e-01</flt> <flt>-6.1455447e-01</flt>
<flt>1.8545439e+01</flt> <flt>1.3106794e+00</flt> <flt>-3.6512287e+00</flt>
<flt>2.1734422e+01</flt> <flt>6.9108757e-01</flt> <flt>-4.0677034e+00</flt>
<flt>2.2885788e+01</flt> <flt>7.2826391e-01</flt> <flt>-7.9117570e-03</flt>
<flt>5.6784416e+01</flt> <flt>3.3717177e+02</flt> <flt>3.1204616e+02</flt>
<flt>2.4107707e+02</flt> <flt>1.9815790e+02</flt> <flt>1.1522996e+02</flt>
<flt>9.0124643e+01</flt> <flt>8.3305863e+01</flt> <flt>7.7899924e+01</flt>
<flt>4.7459466e+01</flt> <flt>2.5063902e+00</flt> <flt>-3.1742539e+01</flt>
<flt>-4.3933983e+01</flt> <flt>-5.3326810e+01</flt> <flt>-3.4736972e+01</flt>
<flt>7.4842941e+02</flt> <flt>9.6274071e+02</flt> <flt>9.7598243e+02</flt>
<flt>9.7563999e+02</flt> <flt>9.7505705e+02</flt> <flt>9.7467249e+02</flt>
<flt>9.7463681e+02</flt> <flt>1.0404242e+03</flt> <flt>1.1894018e+03</flt>
<flt>1.2764798e+03</flt> <flt>1.2877926e+03</flt> <flt>9.3424214e+00</flt>
<flt>-1.0282269e+00</flt> <flt>-1.0840316e+00</flt> <flt>8.0184380e+00</flt>
<flt>-1.8755536e-01</flt> <flt>-2.7882872e-01</flt> <flt>2.8095651e+00</flt>
<flt>-5.9128230e-02</flt> <flt>3.5976104e-01</flt> <flt>3.9319048e+00</flt>
<flt>-1.4256493e-01</flt> <flt>1.4101133e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.8525742e+00</flt> <flt>8.8634629e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.0248250e+00</flt> <flt>-1.0844709e+00</flt> <flt>8.0184380e+00</flt>
<flt>-1.8419071e+00</flt> <flt>8.8476227e-01</flt> <flt>5.4071892e+00</flt>
<flt>-1.8336196e+00</flt> <flt>8.7501416e-01</flt> <flt>5.4189125e+00</flt>
<flt>-1.0413804e+00</flt> <flt>-1.0881208e+00</flt> <flt>8.0182113e+00</flt>
<flt>-1.0472062e+00</flt> <flt>-1.0938228e+00</flt> <flt>8.0182113e+00</flt>
<flt>-1.0370266e+00</flt> <flt>-1.0897925e+00</flt> <flt>8.0181840e+00</flt>
<flt>-1.0359618e+00</flt> <flt>-1.0887842e+00</flt> <flt>8.0163202e+00</flt>
<flt>-1.0358376e+00</flt> <flt>-1.0886226e+00</flt> <flt>8.0163202e+00</flt>
<flt>-1.0362008e+00</flt> <flt>-1.0887909e+00</flt> <flt>8.0163202e+00</flt>
<flt>-1.0380490e+00</flt> <flt>-1.0874558e+00</flt> <flt>8.0140906e+00</flt>
<flt>-1.0616470e+00</flt> <flt>-1.0827558e+00</flt> <flt>7.9798864e+00</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.0476968e+00</flt> <flt>-1.0851733e+00</flt> <flt>8.0182113e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.6726567e+00</flt> <flt>5.8677947e-01</flt> <flt>5.3890514e+00</flt>
<flt>-1.4879530e+00</flt> <flt>3.3863256e-01</flt> <flt>5.9316310e+00</flt>
<flt>-1.6409928e+00</flt> <flt>2.1467278e-01</flt> <flt>6.6233536e+00</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-1.9797052e+00</flt> <flt>-1.5098366e+00</flt> <flt>-6.2364358e-01</flt>
<flt>3.7754897e-02</flt> <flt>1.7094220e-01</flt> <flt>-9.5080873e+00</flt>
<flt>-5.1632596e+01</flt> <flt>-8.0075364e+01</flt> <flt>-5.9698907e+01</flt>
<flt>9.1550366e+01</flt> <flt>2.4228078e+01</flt> <flt>-1.0737546e+00</flt>
<flt>1.9078986e+01</flt> <flt>-7.8165605e+00</flt> <flt>-3.8076362e-01</flt>
<flt>4.1151062e+01</flt> <flt>-1.0562009e+01</flt> <flt>-9.1360928e-02</flt>
<flt>6.0492632e+01</flt> <flt>-1.6388547e+01</flt> <flt>4.2875617e-01</flt>
<flt>5.1619384e+01</flt> <flt>9.0809732e+00</flt> <flt>-1.8797068e+00</flt>
<flt>8.5439448e+01</flt> <flt>2.1788901e+01</flt> <flt>-1.0282269e+00</flt>
<flt>3.7386893e+01</flt> <flt>1.1656930e+01</flt> <flt>-1.8824430e+00</flt>
<flt>2.6753204e+01</flt> <flt>1.6558737e+01</flt> <flt>-1.8744350e+00</flt>
<flt>1.1495366e+02</flt> <flt>3.0293895e+01</flt> <flt>-1.0280983e+00</flt>
<flt>1.2748724e+02</flt> <flt>4.2561049e+01</flt> <flt>-1.0280983e+00</flt>
<flt>9.7947550e+01</flt> <flt>3.5622868e+01</flt> <flt>-1.0287437e+00</flt>
<flt>6.8427927e+01</flt> <flt>4.1306482e+01</flt> <flt>-1.0294703e+00</flt>
<flt>7.9108981e+01</flt> <flt>5.5205772e+01</flt> <flt>-1.0294703e+00</flt>
<flt>4.7878459e+01</flt> <flt>4.0735498e+01</flt> <flt>-1.0294703e+00</flt>
<flt>2.7885698e+01</flt> <flt>4.1589849e+01</flt> <flt>-1.0290888e+00</flt>
<flt>2.5877343e+01</flt> <flt>3.2416245e+01</flt> <flt>-9.9588260e-01</flt>
<flt>4.2442728e+01</flt> <flt>-2.6183930e+01</flt> <flt>4.1235518e-01</flt>
<flt>1.9306265e+01</flt> <flt>-2.3783835e+01</flt> <flt>-4.5689688e-01</flt>
<flt>2.0583454e+01</flt> <flt>-1.9150611e+01</flt> <flt>-2.6875925e-01</flt>
<flt>1.6482898e+01</flt> <flt>-1.4025232e+01</flt> <flt>-1.0082499e+00</flt>
<flt>1.2170539e+01</flt> <flt>-4.3759976e+00</flt> <flt>-9.5630898e-01</flt>
<flt>5.8015312e+00</flt> <flt>-1.1931978e+01</flt> <flt>-9.8406749e-01</flt>
<flt>6.4321789e+00</flt> <flt>-1.9464605e+01</flt> <flt>-1.0214316e+00</flt>
<flt>-3.6794327e-01</flt> <flt>-1.9669065e+01</flt> <flt>-4.9418828e-01</flt>
<flt>-7.8485528e+00</flt> <flt>-1.3901693e+01</flt> <flt>-7.5526208e-02</flt>
<flt>-3.8045977e+00</flt> <flt>-2.3455444e+01</flt> <flt>-4.9418828e-01</flt>
<flt>-1.1532359e+01</flt> <flt>-8.8581244e+00</flt> <flt>3.5291119e-01</flt>
<flt>1.2854266e+02</flt> <flt>2.3952743e+01</flt> <flt>-1.0280983e+00</flt>
<flt>7.0032887e+01</flt> <flt>-1.8732744e+01</flt> <flt>4.2875617e-01</flt>
<flt>7.0190134e+01</flt> <flt>-2.1147525e+01</flt> <flt>4.2875617e-01</flt>
<flt>1.1457983e+01</flt> <flt>-3.3782518e+00</flt> <flt>-9.5630898e-01</flt>
<flt>3.2857490e+01</flt> <flt>2.1358061e+01</flt> <flt>-1.8485349e+00</flt>
<flt>2.4794830e+01</flt> <flt>2.7920147e+01</flt> <flt>-1.3271787e+00</flt>
<flt>2.3497625e+01</flt> <flt>3.0433745e+01</flt> <flt>-2.8717277e-01</flt>
<flt>-1.9238465e-01</flt> <flt>1.2221920e+03</flt> <flt>1.9164022e+03</flt>
<flt>1.7527590e+03</flt> <flt>1.5718669e+03</flt> <flt>1.4885813e+03</flt>
<flt>1.2687677e+03</flt> <flt>1.1485592e+03</flt> <flt>9.8126409e+02</flt>
<flt>8.2115026e+02</flt> <flt>7.4364489e+02</flt> <flt>7.1914793e+02</flt>
<flt>6.8284223e+02</flt> <flt>5.9743999e+02</flt> <flt>6.7881808e+02</flt>
<flt>4.6832159e+02</flt> <flt>2.5735391e+03</flt> <flt>3.0172734e+03</flt>
<flt>3.2488176e+03</flt> <flt>3.2482348e+03</flt> <flt>3.2470996e+03</flt>
<flt>3.2462234e+03</flt> <flt>3.2460229e+03</flt> <flt>2.9844459e+03</flt>
<flt>2.9687709e+03</flt> <flt>2.9659465e+03</flt> <flt>2.9256515e+03</flt>
<flt>4.8379671e+01</flt> <flt>-1.4365994e+00</flt> <flt>4.5256260e-01</flt>
<flt>2.5733064e+00</flt> <flt>-2.9924807e-01</flt> <flt>6.3888606e+00</flt>
<flt>6.0436535e+00</flt> <flt>3.3340060e-01</flt> <flt>1.0670814e+01</flt>
<flt>4.2533217e+00</flt> <flt>2.0452465e-01</flt> <flt>7.6470578e+00</flt>
<flt>1.4684641e+01</flt> <flt>8.7677143e-01</flt> <flt>1.8917185e+01</flt>
<flt>2.4065475e+01</flt> <flt>-1.0840316e+00</flt> <flt>2.0607462e+00</flt>
<flt>1.5690896e+01</flt> <flt>8.8204041e-01</flt> <flt>-2.1120714e+00</flt>
<flt>1.7636496e+01</flt> <flt>8.5716281e-01</flt> <flt>3.0286980e+01</flt>
<flt>2.7338522e+01</flt> <flt>-1.0838180e+00</flt> <flt>3.5114029e+01</flt>
<flt>3.2062963e+01</flt> <flt>-1.0838180e+00</flt> <flt>2.3739428e+01</flt>
<flt>2.9387109e+01</flt> <flt>-1.0832182e+00</flt> <flt>1.2380162e+01</flt>
<flt>3.1570276e+01</flt> <flt>-1.0798344e+00</flt> <flt>1.6489745e+01</flt>
<flt>3.6918089e+01</flt> <flt>-1.0798344e+00</flt> <flt>4.4736628e+00</flt>
<flt>3.1350587e+01</flt> <flt>-1.0798344e+00</flt> <flt>-3.2176548e+00</flt>
<flt>3.1676234e+01</flt> <flt>-1.0765946e+00</flt> <flt>-3.9722790e+00</flt>
<flt>2.8142644e+01</flt> <flt>-1.0377583e+00</flt> <flt>6.9709926e+00</flt>
<flt>1.4419250e+00</flt> <flt>2.0255643e-01</flt> <flt>2.5416655e+00</flt>
<flt>1.3495565e+00</flt> <flt>4.2224017e-01</flt> <flt>3.0984105e+00</flt>
<flt>1.9501708e+00</flt> <flt>1.3737779e-01</flt> <flt>2.3494307e+00</flt>
<flt>2.3521506e+00</flt> <flt>2.8605729e-01</flt> <flt>1.7018098e+00</flt>
<flt>3.4159010e+00</flt> <flt>2.8098344e-01</flt> <flt>1.0634337e+00</flt>
<flt>2.1885910e+00</flt> <flt>2.8504691e-01</flt> <flt>1.1567653e+00</flt>
<flt>1.2124054e+00</flt> <flt>2.8926399e-01</flt> <flt>7.2267880e-01</flt>
<flt>8.4192595e-01</flt> <flt>1.3175069e-01</flt> <flt>5.2726389e-01</flt>
<flt>7.1712159e-01</flt> <flt>3.7658171e-02</flt> <flt>5.7776856e-01</flt>
<flt>6.8226918e-01</flt> <flt>1.3175069e-01</flt> <flt>5.3384960e-01</flt>
<flt>4.9739908e-01</flt> <flt>-4.2033169e-02</flt> <flt>3.5520502e+01</flt>
<flt>2.4896359e+01</flt> <flt>-1.0838180e+00</flt> <flt>1.2844482e+01</flt>
<flt>3.7192158e+00</flt> <flt>2.0452465e-01</flt> <flt>1.2880309e+01</flt>
<flt>3.1690282e+00</flt> <flt>2.0452465e-01</flt> <flt>1.6113208e+00</flt>
<flt>3.5426068e+00</flt> <flt>2.8098344e-01</flt> <flt>8.1558764e-02</flt>
<flt>2.0481933e+01</flt> <flt>1.3270398e+00</flt> <flt>-3.6666309e+00</flt>
<flt>2.4038122e+01</flt> <flt>8.4558047e-01</flt> <flt>-4.2916855e+00</flt>
<flt>2.5324993e+01</flt> <flt>1.2215219e+00</flt> <flt>-1.2994576e-02</flt>
<flt>1.0843090e+02</flt> <flt>4.3479195e+02</flt> <flt>3.9935151e+02</flt>
<flt>3.1672114e+02</flt> <flt>2.6870776e+02</flt> <flt>1.7302878e+02</flt>
<flt>1.4098210e+02</flt> <flt>1.2461272e+02</flt> <flt>1.1029461e+02</flt>
<flt>7.5922940e+01</flt> <flt>3.0323649e+01</flt> <flt>-4.8756938e+00</flt>
<flt>-2.0567003e+01</flt> <flt>-2.9265537e+01</flt> <flt>-1.8889557e+01</flt>
<flt>9.1565695e+02</flt> <flt>1.1842606e+03</flt> <flt>1.2516328e+03</flt>
<flt>1.2509903e+03</flt> <flt>1.2498275e+03</flt> <flt>1.2489989e+03</flt>
<flt>1.2488645e+03</flt> <flt>1.2503506e+03</flt> <flt>1.3998864e+03</flt>
<flt>1.4903504e+03</flt> <flt>1.4828263e+03</flt> <flt>8.1436270e+00</flt>
<flt>-1.8755536e-01</flt> <flt>-2.7882872e-01</flt> <flt>2.8095651e+00</flt>
<flt>-5.9128230e-02</flt> <flt>3.5976104e-01</flt> <flt>3.9319048e+00</flt>
<flt>-1.4256493e-01</flt> <flt>1.4101133e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.8525742e+00</flt> <flt>8.8634629e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.0248250e+00</flt> <flt>-1.0844709e+00</flt> <flt>8.0184380e+00</flt>
<flt>-1.8419071e+00</flt> <flt>8.8476227e-01</flt> <flt>5.4071892e+00</flt>
<flt>-1.8336196e+00</flt> <flt>8.7501416e-01</flt> <flt>5.4189125e+00</flt>
<flt>-1.0413804e+00</flt> <flt>-1.0881208e+00</flt> <flt>8.0182113e+00</flt>
<flt>-1.0472062e+00</flt> <flt>-1.0938228e+00</flt> <flt>8.0182113e+00</flt>
<flt>-1.0370266e+00</flt> <flt>-1.0897925e+00</flt> <flt>8.0181840e+00</flt>
<flt>-1.0359618e+00</flt> <flt>-1.0887842e+00</flt> <flt>8.0163202e+00</flt>
<flt>-1.0358376e+00</flt> <flt>-1.0886226e+00</flt> <flt>8.0163202e+00</flt>
<flt>-1.0362008e+00</flt> <flt>-1.0887909e+00</flt> <flt>8.0163202e+00</flt>
<flt>-1.0380490e+00</flt> <flt>-1.0874558e+00</flt> <flt>8.0140906e+00</flt>
<flt>-1.0616470e+00</flt> <flt>-1.0827558e+00</flt> <flt>7.9798864e+00</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.0476968e+00</flt> <flt>-1.0851733e+00</flt> <flt>8.0182113e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.6726567e+00</flt> <flt>5.8677947e-01</flt> <flt>5.3890514e+00</flt>
<flt>-1.4879530e+00</flt> <flt>3.3863256e-01</flt> <flt>5.9316310e+00</flt>
<flt>-1.6409928e+00</flt> <flt>2.1467278e-01</flt> <flt>6.6233536e+00</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-1.9797052e+00</flt> <flt>-1.5098366e+00</flt> <flt>-6.2364358e-01</flt>
<flt>3.7754897e-02</flt> <flt>1.7094220e-01</flt> <flt>-9.5080873e+00</flt>
<flt>-5.1632596e+01</flt> <flt>-8.0075364e+01</flt> <flt>-5.9698907e+01</flt>
<flt>9.2779971e+00</flt> <flt>-3.2694903e+00</flt> <flt>-2.0703513e-01</flt>
<flt>1.3510218e+01</flt> <flt>-4.1016683e+00</flt> <flt>-1.8755536e-01</flt>
<flt>1.7502935e+01</flt> <flt>-5.3798956e+00</flt> <flt>-1.1543498e-01</flt>
<flt>1.4391355e+01</flt> <flt>-1.2016643e+00</flt> <flt>-1.8755536e-01</flt>
<flt>1.8407738e+01</flt> <flt>5.3924184e-01</flt> <flt>-1.8755536e-01</flt>
<flt>1.2548773e+01</flt> <flt>-8.6844031e-01</flt> <flt>-1.8755536e-01</flt>
<flt>1.1172499e+01</flt> <flt>-2.3276193e-01</flt> <flt>-1.8755536e-01</flt>
<flt>2.1956646e+01</flt> <flt>1.5619180e+00</flt> <flt>-1.8755536e-01</flt>
<flt>2.3463900e+01</flt> <flt>3.0371317e+00</flt> <flt>-1.8755536e-01</flt>
<flt>1.9910914e+01</flt> <flt>2.2026281e+00</flt> <flt>-1.8755536e-01</flt>
<flt>1.6358932e+01</flt> <flt>2.8863380e+00</flt> <flt>-1.8755536e-01</flt>
<flt>1.7644202e+01</flt> <flt>4.5588636e+00</flt> <flt>-1.8755536e-01</flt>
<flt>1.3886179e+01</flt> <flt>2.8176306e+00</flt> <flt>-1.8755536e-01</flt>
<flt>1.1480143e+01</flt> <flt>2.9203941e+00</flt> <flt>-1.8755536e-01</flt>
<flt>1.1235692e+01</flt> <flt>1.8170474e+00</flt> <flt>-1.8755536e-01</flt>
<flt>1.3428233e+01</flt> <flt>-7.6106832e+00</flt> <flt>-1.1311247e-01</flt>
<flt>7.5997263e+00</flt> <flt>-7.1258243e+00</flt> <flt>-2.4221600e-01</flt>
<flt>7.7418878e+00</flt> <flt>-5.8103373e+00</flt> <flt>-5.9067318e-03</flt>
<flt>6.3875174e+00</flt> <flt>-4.4372873e+00</flt> <flt>-8.0634901e-02</flt>
<flt>4.8575510e+00</flt> <flt>-1.4367941e+00</flt> <flt>-8.0684602e-02</flt>
<flt>2.6066434e+00</flt> <flt>-4.1730919e+00</flt> <flt>-8.2542741e-02</flt>
<flt>2.7189550e+00</flt> <flt>-7.1020564e+00</flt> <flt>-8.3664398e-02</flt>
<flt>5.2032926e-02</flt> <flt>-7.3959387e+00</flt> <flt>1.3817800e-02</flt>
<flt>-3.0208098e+00</flt> <flt>-5.3534178e+00</flt> <flt>6.2762428e-02</flt>
<flt>-1.3058072e+00</flt> <flt>-8.8919570e+00</flt> <flt>1.3817800e-02</flt>
<flt>-4.6381725e+00</flt> <flt>-3.5379775e+00</flt> <flt>9.8207021e-02</flt>
<flt>2.3590822e+01</flt> <flt>7.9934878e-01</flt> <flt>-1.8755536e-01</flt>
<flt>1.9569011e+01</flt> <flt>-5.8875643e+00</flt> <flt>-1.1543498e-01</flt>
<flt>1.9603064e+01</flt> <flt>-6.4105187e+00</flt> <flt>-1.1543498e-01</flt>
<flt>4.6174500e+00</flt> <flt>-1.1005966e+00</flt> <flt>-8.0684602e-02</flt>
<flt>1.1998028e+01</flt> <flt>3.7840312e-01</flt> <flt>-1.8755536e-01</flt>
<flt>1.0989436e+01</flt> <flt>1.2881940e+00</flt> <flt>-1.8755536e-01</flt>
<flt>1.0872182e+01</flt> <flt>1.6397232e+00</flt> <flt>-1.8755536e-01</flt>
<flt>-1.1808243e-01</flt> <flt>4.1332969e+02</flt> <flt>3.8529620e+02</flt>
<flt>3.7958441e+02</flt> <flt>3.8292392e+02</flt> <flt>3.8198497e+02</flt>
<flt>3.6547102e+02</flt> <flt>3.5318750e+02</flt> <flt>3.3064386e+02</flt>
<flt>3.0567534e+02</flt> <flt>2.9201556e+02</flt> <flt>2.8413911e+02</flt>
<flt>2.6788026e+02</flt> <flt>2.3808390e+02</flt> <flt>3.0486556e+02</flt>
<flt>2.2038478e+02</flt> <flt>3.9062367e+02</flt> <flt>3.9062367e+02</flt>
<flt>3.9062367e+02</flt> <flt>3.9062367e+02</flt> <flt>3.9062367e+02</flt>
<flt>3.9062367e+02</flt> <flt>3.9062367e+02</flt> <flt>3.9062367e+02</flt>
<flt>3.9062367e+02</flt> <flt>3.9062367e+02</flt> <flt>3.9062367e+02</flt>
<flt>4.5332410e+00</flt> <flt>-2.5595764e-01</flt> <flt>-5.2681719e+00</flt>
<flt>4.6574211e+00</flt> <flt>-2.7882872e-01</flt> <flt>-7.0307640e+00</flt>
<flt>5.0210862e+00</flt> <flt>-3.8649105e-01</flt> <flt>-5.6713992e+00</flt>
<flt>3.3303164e+00</flt> <flt>-2.7882872e-01</flt> <flt>-7.5093832e+00</flt>
<flt>2.5336401e+00</flt> <flt>-2.7882872e-01</flt> <flt>-4.8281939e+00</flt>
<flt>3.1778259e+00</flt> <flt>-2.7882872e-01</flt> <flt>-4.1983810e+00</flt>
<flt>2.8869257e+00</flt> <flt>-2.7882872e-01</flt> <flt>-9.1334403e+00</flt>
<flt>2.0656413e+00</flt> <flt>-2.7882872e-01</flt> <flt>-9.8231921e+00</flt>
<flt>1.3905516e+00</flt> <flt>-2.7882872e-01</flt> <flt>-8.1972688e+00</flt>
<flt>1.7724385e+00</flt> <flt>-2.7882872e-01</flt> <flt>-6.5718052e+00</flt>
<flt>1.4595580e+00</flt> <flt>-2.7882872e-01</flt> <flt>-7.1599724e+00</flt>
<flt>6.9417411e-01</flt> <flt>-2.7882872e-01</flt> <flt>-5.4402198e+00</flt>
<flt>1.4910000e+00</flt> <flt>-2.7882872e-01</flt> <flt>-4.3391654e+00</flt>
<flt>1.4439732e+00</flt> <flt>-2.7882872e-01</flt> <flt>-4.2272993e+00</flt>
<flt>1.9488886e+00</flt> <flt>-2.7882872e-01</flt> <flt>-5.2264481e+00</flt>
<flt>5.6814221e+00</flt> <flt>-3.6514975e-01</flt> <flt>-2.7216859e+00</flt>
<flt>5.1789693e+00</flt> <flt>-6.4264239e-02</flt> <flt>-2.8357061e+00</flt>
<flt>4.5829947e+00</flt> <flt>-1.1837706e-01</flt> <flt>-2.3633341e+00</flt>
<flt>3.7514528e+00</flt> <flt>1.0012590e-01</flt> <flt>-1.7669535e+00</flt>
<flt>2.3142397e+00</flt> <flt>9.9283564e-02</flt> <flt>-7.6043268e-01</flt>
<flt>3.3319835e+00</flt> <flt>1.1729064e-01</flt> <flt>-8.4260561e-01</flt>
<flt>4.4757162e+00</flt> <flt>1.3452290e-01</flt> <flt>3.7710749e-01</flt>
<flt>4.4233283e+00</flt> <flt>6.9359000e-03</flt> <flt>1.8826115e+00</flt>
<flt>3.2232319e+00</flt> <flt>-6.4020083e-02</flt> <flt>1.0305543e+00</flt>
<flt>5.1432719e+00</flt> <flt>6.9359000e-03</flt> <flt>2.7041929e+00</flt>
<flt>2.1134253e+00</flt> <flt>-1.3565060e-01</flt> <flt>-9.8812743e+00</flt>
<flt>2.4146095e+00</flt> <flt>-2.7882872e-01</flt> <flt>-7.8889130e+00</flt>
<flt>5.2319475e+00</flt> <flt>-3.8649105e-01</flt> <flt>-7.9030574e+00</flt>
<flt>5.4491578e+00</flt> <flt>-3.8649105e-01</flt> <flt>-1.6632745e+00</flt>
<flt>2.1690647e+00</flt> <flt>9.9283564e-02</flt> <flt>-4.5761609e+00</flt>
<flt>2.6072434e+00</flt> <flt>-2.7882872e-01</flt> <flt>-4.1146075e+00</flt>
<flt>2.1909034e+00</flt> <flt>-2.7882872e-01</flt> <flt>-4.0609496e+00</flt>
<flt>2.0300360e+00</flt> <flt>-2.7882872e-01</flt> <flt>-3.9503569e-03</flt>
<flt>-2.0675775e+02</flt> <flt>-1.7019030e+02</flt> <flt>-1.5766124e+02</flt>
<flt>-1.6250109e+02</flt> <flt>-1.6880071e+02</flt> <flt>-1.7174699e+02</flt>
<flt>-1.6469494e+02</flt> <flt>-1.4277678e+02</flt> <flt>-1.2107680e+02</flt>
<flt>-1.2202106e+02</flt> <flt>-1.3673907e+02</flt> <flt>-1.4474520e+02</flt>
<flt>-1.3579231e+02</flt> <flt>-1.6415651e+02</flt> <flt>-1.1453511e+02</flt>
<flt>-1.7875785e+02</flt> <flt>-1.7875785e+02</flt> <flt>-1.7875785e+02</flt>
<flt>-1.7875785e+02</flt> <flt>-1.7875785e+02</flt> <flt>-1.7875785e+02</flt>
<flt>-1.7875785e+02</flt> <flt>-1.7875785e+02</flt> <flt>-1.7875785e+02</flt>
<flt>-1.7875785e+02</flt> <flt>-1.7875785e+02</flt> <flt>2.8916895e+00</flt>
<flt>-2.7862999e-01</flt> <flt>-2.1572149e-01</flt> <flt>2.8095651e+00</flt>
<flt>-4.0171974e-01</flt> <flt>-3.1083034e-01</flt> <flt>2.6005044e+00</flt>
<flt>-2.9479043e-01</flt> <flt>-2.6890883e-01</flt> <flt>2.8095651e+00</flt>
<flt>-3.6845265e-01</flt> <flt>-3.0083781e-01</flt> <flt>2.8095651e+00</flt>
<flt>-2.6099667e-01</flt> <flt>-2.7502030e-01</flt> <flt>2.8095651e+00</flt>
<flt>-2.3575521e-01</flt> <flt>-2.8667892e-01</flt> <flt>2.8095651e+00</flt>
<flt>-4.3354117e-01</flt> <flt>-3.1959413e-01</flt> <flt>2.8095651e+00</flt>
<flt>-4.6118486e-01</flt> <flt>-3.4665020e-01</flt> <flt>2.8095651e+00</flt>
<flt>-3.9602154e-01</flt> <flt>-3.3134504e-01</flt> <flt>2.8095651e+00</flt>
<flt>-3.3087665e-01</flt> <flt>-3.4388457e-01</flt> <flt>2.8095651e+00</flt>
<flt>-3.5444906e-01</flt> <flt>-3.7455942e-01</flt> <flt>2.8095651e+00</flt>
<flt>-2.8552528e-01</flt> <flt>-3.4262445e-01</flt> <flt>2.8095651e+00</flt>
<flt>-2.4139752e-01</flt> <flt>-3.4450918e-01</flt> <flt>2.8095651e+00</flt>
<flt>-2.3691419e-01</flt> <flt>-3.2427332e-01</flt> <flt>2.8095651e+00</flt>
<flt>-3.8691113e-01</flt> <flt>-2.1220107e-01</flt> <flt>2.4717927e+00</flt>
<flt>-4.1279713e-01</flt> <flt>5.8452538e-02</flt> <flt>2.0365074e+00</flt>
<flt>2.5910853e-01</flt> <flt>-1.3685728e-01</flt> <flt>1.3865083e+00</flt>
<flt>4.0384070e-01</flt> <flt>1.0254613e-01</flt> <flt>1.1548863e+00</flt>
<flt>3.4180843e-01</flt> <flt>1.7427436e-01</flt> <flt>1.0907920e+00</flt>
<flt>2.7923780e-01</flt> <flt>1.6490942e-01</flt> <flt>1.0132063e+00</flt>
<flt>2.8726603e-01</flt> <flt>1.4019114e-01</flt> <flt>9.5138356e-01</flt>
<flt>2.5322369e-01</flt> <flt>8.8772079e-03</flt> <flt>7.8494939e-01</flt>
<flt>7.8579663e-02</flt> <flt>-2.9768087e-02</flt> <flt>5.4049734e-01</flt>
<flt>2.1549997e-01</flt> <flt>-3.2685396e-02</flt> <flt>7.8494939e-01</flt>
<flt>-1.0023048e-01</flt> <flt>-8.3060497e-02</flt> <flt>3.3084487e-01</flt>
<flt>-4.6351266e-01</flt> <flt>-3.0560828e-01</flt> <flt>2.8095651e+00</flt>
<flt>-4.3688310e-01</flt> <flt>-3.0219013e-01</flt> <flt>2.6005044e+00</flt>
<flt>-4.3746268e-01</flt> <flt>-2.9328976e-01</flt> <flt>2.6005044e+00</flt>
<flt>3.3691404e-01</flt> <flt>1.8112766e-01</flt> <flt>1.0907920e+00</flt>
<flt>-2.5089577e-01</flt> <flt>-2.9788795e-01</flt> <flt>2.8095651e+00</flt>
<flt>-2.3239775e-01</flt> <flt>-3.1457392e-01</flt> <flt>2.8095651e+00</flt>
<flt>-2.3024727e-01</flt> <flt>-3.2102111e-01</flt> <flt>2.8095651e+00</flt>
<flt>3.0841077e-01</flt> <flt>-4.0056858e+00</flt> <flt>-7.3888679e+00</flt>
<flt>-6.4602984e+00</flt> <flt>2.5608554e-01</flt> <flt>4.1150989e+00</flt>
<flt>9.4156369e+00</flt> <flt>9.8030023e+00</flt> <flt>6.7400911e+00</flt>
<flt>3.2769118e+00</flt> <flt>4.3129731e+00</flt> <flt>7.8939953e+00</flt>
<flt>9.2607036e+00</flt> <flt>6.3704875e+00</flt> <flt>7.3567231e-01</flt>
<flt>-1.1377272e+00</flt> <flt>-7.1642085e+00</flt> <flt>-7.1642085e+00</flt>
<flt>-7.1642085e+00</flt> <flt>-7.1642085e+00</flt> <flt>-7.1642085e+00</flt>
<flt>-7.1642085e+00</flt> <flt>-7.1642085e+00</flt> <flt>-7.1642085e+00</flt>
<flt>-7.1642085e+00</flt> <flt>-7.1642085e+00</flt> <flt>-7.1642085e+00</flt>
<flt>2.5621055e+01</flt> <flt>-6.3118381e+00</flt> <flt>-5.9128230e-02</flt>
<flt>3.6274191e+01</flt> <flt>-9.6185009e+00</flt> <flt>1.7756473e-01</flt>
<flt>2.8078343e+01</flt> <flt>1.7756038e+00</flt> <flt>-5.9128230e-02</flt>
<flt>3.9279108e+01</flt> <flt>6.6305890e+00</flt> <flt>-5.9128230e-02</flt>
<flt>2.2939807e+01</flt> <flt>2.7048884e+00</flt> <flt>-5.9128230e-02</flt>
<flt>1.9101697e+01</flt> <flt>4.4776487e+00</flt> <flt>-5.9128230e-02</flt>
<flt>4.9176193e+01</flt> <flt>9.4825966e+00</flt> <flt>-5.9128230e-02</flt>
<flt>5.3379575e+01</flt> <flt>1.3596627e+01</flt> <flt>-5.9128230e-02</flt>
<flt>4.3471118e+01</flt> <flt>1.1269389e+01</flt> <flt>-5.9128230e-02</flt>
<flt>3.3565461e+01</flt> <flt>1.3176098e+01</flt> <flt>-5.9128230e-02</flt>
<flt>3.7149782e+01</flt> <flt>1.7840386e+01</flt> <flt>-5.9128230e-02</flt>
<flt>2.6669524e+01</flt> <flt>1.2984489e+01</flt> <flt>-5.9128230e-02</flt>
<flt>1.9959643e+01</flt> <flt>1.3271073e+01</flt> <flt>-5.9128230e-02</flt>
<flt>1.9277926e+01</flt> <flt>1.0194094e+01</flt> <flt>-5.9128230e-02</flt>
<flt>2.6135064e+01</flt> <flt>-1.5206203e+01</flt> <flt>1.6935725e-01</flt>
<flt>1.2778199e+01</flt> <flt>-1.3942197e+01</flt> <flt>-2.4918673e-01</flt>
<flt>1.3446664e+01</flt> <flt>-1.1203622e+01</flt> <flt>-6.5744211e-02</flt>
<flt>1.0879514e+01</flt> <flt>-8.2391560e+00</flt> <flt>-3.9996352e-01</flt>
<flt>8.1197901e+00</flt> <flt>-2.3712514e+00</flt> <flt>-3.8118145e-01</flt>
<flt>4.0783977e+00</flt> <flt>-7.2513562e+00</flt> <flt>-3.9484373e-01</flt>
<flt>4.4113141e+00</flt> <flt>-1.2224342e+01</flt> <flt>-4.1150250e-01</flt>
<flt>-5.3091402e-02</flt> <flt>-1.2532745e+01</flt> <flt>-1.5759192e-01</flt>
<flt>-5.0333541e+00</flt> <flt>-8.9329794e+00</flt> <flt>2.6319554e-02</flt>
<flt>-2.3099396e+00</flt> <flt>-1.5019257e+01</flt> <flt>-1.5759192e-01</flt>
<flt>-7.5476032e+00</flt> <flt>-5.7742702e+00</flt> <flt>2.0772294e-01</flt>
<flt>5.3733531e+01</flt> <flt>7.3559672e+00</flt> <flt>-5.9128230e-02</flt>
<flt>4.1596925e+01</flt> <flt>-1.0926384e+01</flt> <flt>1.7756473e-01</flt>
<flt>4.1684656e+01</flt> <flt>-1.2273647e+01</flt> <flt>1.7756473e-01</flt>
<flt>7.6734497e+00</flt> <flt>-1.7462704e+00</flt> <flt>-3.8118145e-01</flt>
<flt>2.1403906e+01</flt> <flt>6.1820469e+00</flt> <flt>-5.9128230e-02</flt>
<flt>1.8591177e+01</flt> <flt>8.7192436e+00</flt> <flt>-5.9128230e-02</flt>
<flt>1.8264183e+01</flt> <flt>9.6995775e+00</flt> <flt>-5.9128230e-02</flt>
<flt>-1.4727356e-01</flt> <flt>7.6381850e+02</flt> <flt>1.0500024e+03</flt>
<flt>9.7790554e+02</flt> <flt>9.0050978e+02</flt> <flt>8.6243633e+02</flt>
<flt>7.5579094e+02</flt> <flt>6.9718852e+02</flt> <flt>6.1465696e+02</flt>
<flt>5.3364053e+02</flt> <flt>4.9102552e+02</flt> <flt>4.7226386e+02</flt>
<flt>4.4439328e+02</flt> <flt>3.9005308e+02</flt> <flt>4.6526918e+02</flt>
<flt>3.2767242e+02</flt> <flt>1.0893592e+03</flt> <flt>1.0893592e+03</flt>
<flt>1.0893592e+03</flt> <flt>1.0893592e+03</flt> <flt>1.0893592e+03</flt>
<flt>1.0893592e+03</flt> <flt>1.0893592e+03</flt> <flt>1.0893592e+03</flt>
<flt>1.0893592e+03</flt> <flt>1.0893592e+03</flt> <flt>1.0893592e+03</flt>
<flt>9.5195141e+00</flt> <flt>3.5976104e-01</flt> <flt>-9.1354306e+00</flt>
<flt>9.7899781e+00</flt> <flt>-9.0390568e-04</flt> <flt>-6.9843357e+00</flt>
<flt>7.3061854e+00</flt> <flt>3.5976104e-01</flt> <flt>-1.0049702e+01</flt>
<flt>5.9774985e+00</flt> <flt>3.5976104e-01</flt> <flt>-5.5780482e+00</flt>
<flt>7.0518637e+00</flt> <flt>3.5976104e-01</flt> <flt>-4.5276542e+00</flt>
<flt>6.5667039e+00</flt> <flt>3.5976104e-01</flt> <flt>-1.2758285e+01</flt>
<flt>5.1969760e+00</flt> <flt>3.5976104e-01</flt> <flt>-1.3908644e+01</flt>
<flt>4.0710697e+00</flt> <flt>3.5976104e-01</flt> <flt>-1.1196950e+01</flt>
<flt>4.7079759e+00</flt> <flt>3.5976104e-01</flt> <flt>-8.4860215e+00</flt>
<flt>4.1861578e+00</flt> <flt>3.5976104e-01</flt> <flt>-9.4669595e+00</flt>
<flt>2.9096600e+00</flt> <flt>3.5976104e-01</flt> <flt>-6.5987775e+00</flt>
<flt>4.2385964e+00</flt> <flt>3.5976104e-01</flt> <flt>-4.7624526e+00</flt>
<flt>4.1601657e+00</flt> <flt>3.5976104e-01</flt> <flt>-4.5758838e+00</flt>
<flt>5.0022572e+00</flt> <flt>3.5976104e-01</flt> <flt>-6.3656873e+00</flt>
<flt>1.0419694e+01</flt> <flt>3.8286760e-03</flt> <flt>-2.7970960e+00</flt>
<flt>9.3982125e+00</flt> <flt>5.9210900e-01</flt> <flt>-2.7381754e+00</flt>
<flt>8.4493510e+00</flt> <flt>3.0340688e-01</flt> <flt>-2.2331100e+00</flt>
<flt>7.0840999e+00</flt> <flt>7.8352401e-01</flt> <flt>-1.6109603e+00</flt>
<flt>5.0554159e+00</flt> <flt>7.5133233e-01</flt> <flt>-3.4577362e-01</flt>
<flt>6.0164816e+00</flt> <flt>7.6692394e-01</flt> <flt>-4.9593168e-01</flt>
<flt>7.1336134e+00</flt> <flt>7.8807420e-01</flt> <flt>9.8016991e-01</flt>
<flt>6.6781278e+00</flt> <flt>4.0702480e-01</flt> <flt>2.8295803e+00</flt>
<flt>4.7806181e+00</flt> <flt>1.2094933e-01</flt> <flt>1.8001249e+00</flt>
<flt>7.5815240e+00</flt> <flt>4.0702480e-01</flt> <flt>3.7926493e+00</flt>
<flt>3.0194265e+00</flt> <flt>-1.6077055e-01</flt> <flt>-1.4005513e+01</flt>
<flt>5.7789808e+00</flt> <flt>3.5976104e-01</flt> <flt>-1.0410923e+01</flt>
<flt>1.0103388e+01</flt> <flt>-9.0390568e-04</flt> <flt>-1.0431946e+01</flt>
<flt>1.0426234e+01</flt> <flt>-9.0390568e-04</flt> <flt>-1.4837333e+00</flt>
<flt>4.8772683e+00</flt> <flt>7.5133233e-01</flt> <flt>-5.1577108e+00</flt>
<flt>6.1002532e+00</flt> <flt>3.5976104e-01</flt> <flt>-4.3879377e+00</flt>
<flt>5.4058865e+00</flt> <flt>3.5976104e-01</flt> <flt>-4.2984478e+00</flt>
<flt>5.1375938e+00</flt> <flt>3.5976104e-01</flt> <flt>2.3898029e-02</flt>
<flt>-2.6643459e+02</flt> <flt>-2.7376423e+02</flt> <flt>-2.3433655e+02</flt>
<flt>-2.3232593e+02</flt> <flt>-2.4336407e+02</flt> <flt>-2.4649222e+02</flt>
<flt>-2.2815638e+02</flt> <flt>-1.7520471e+02</flt> <flt>-1.2483564e+02</flt>
<flt>-1.3067340e+02</flt> <flt>-1.7158226e+02</flt> <flt>-1.9988323e+02</flt>
<flt>-1.9017148e+02</flt> <flt>-2.0390939e+02</flt> <flt>-1.3391479e+02</flt>
<flt>-2.9813012e+02</flt> <flt>-2.9813012e+02</flt> <flt>-2.9813012e+02</flt>
<flt>-2.9813012e+02</flt> <flt>-2.9813012e+02</flt> <flt>-2.9813012e+02</flt>
<flt>-2.9813012e+02</flt> <flt>-2.9813012e+02</flt> <flt>-2.9813012e+02</flt>
<flt>-2.9813012e+02</flt> <flt>-2.9813012e+02</flt> <flt>3.9319048e+00</flt>
<flt>-1.4256493e-01</flt> <flt>1.4101133e-01</flt> <flt>3.6143548e+00</flt>
<flt>-6.4228357e-02</flt> <flt>3.4297547e-01</flt> <flt>3.9319048e+00</flt>
<flt>-8.7475667e-02</flt> <flt>3.3289890e-01</flt> <flt>3.9319048e+00</flt>
<flt>-5.3563271e-02</flt> <flt>3.4104673e-01</flt> <flt>3.9319048e+00</flt>
<flt>-4.5597230e-02</flt> <flt>3.3736735e-01</flt> <flt>3.9319048e+00</flt>
<flt>-1.0801717e-01</flt> <flt>3.2697952e-01</flt> <flt>3.9319048e+00</flt>
<flt>-1.1674134e-01</flt> <flt>3.1844081e-01</flt> <flt>3.9319048e+00</flt>
<flt>-9.6176228e-02</flt> <flt>3.2327101e-01</flt> <flt>3.9319048e+00</flt>
<flt>-7.5616931e-02</flt> <flt>3.1931362e-01</flt> <flt>3.9319048e+00</flt>
<flt>-8.3056227e-02</flt> <flt>3.0963284e-01</flt> <flt>3.9319048e+00</flt>
<flt>-6.1304338e-02</flt> <flt>3.1971131e-01</flt> <flt>3.9319048e+00</flt>
<flt>-4.7377908e-02</flt> <flt>3.1911650e-01</flt> <flt>3.9319048e+00</flt>
<flt>-4.5962996e-02</flt> <flt>3.2550280e-01</flt> <flt>3.9319048e+00</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.1747598e-01</flt> <flt>3.3139336e-01</flt> <flt>3.9319048e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-5.0375491e-02</flt> <flt>3.3382985e-01</flt> <flt>3.9319048e+00</flt>
<flt>-4.4537640e-02</flt> <flt>3.2856387e-01</flt> <flt>3.9319048e+00</flt>
<flt>-4.3858961e-02</flt> <flt>3.2652918e-01</flt> <flt>3.9319048e+00</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>5.6392539e+01</flt> <flt>-1.3773550e+01</flt> <flt>1.1533898e+00</flt>
<flt>4.0106236e+01</flt> <flt>3.4766198e+00</flt> <flt>-1.4256493e-01</flt>
<flt>5.7573393e+01</flt> <flt>1.1047780e+01</flt> <flt>-1.4256493e-01</flt>
<flt>3.2092890e+01</flt> <flt>4.9258030e+00</flt> <flt>-1.4256493e-01</flt>
<flt>2.6107506e+01</flt> <flt>7.6903535e+00</flt> <flt>-1.4256493e-01</flt>
<flt>7.3007511e+01</flt> <flt>1.5495375e+01</flt> <flt>-1.4256493e-01</flt>
<flt>7.9562522e+01</flt> <flt>2.1911045e+01</flt> <flt>-1.4256493e-01</flt>
<flt>6.4110668e+01</flt> <flt>1.8281808e+01</flt> <flt>-1.4256493e-01</flt>
<flt>4.8663183e+01</flt> <flt>2.1255247e+01</flt> <flt>-1.4256493e-01</flt>
<flt>5.4252791e+01</flt> <flt>2.8529022e+01</flt> <flt>-1.4256493e-01</flt>
<flt>3.7909238e+01</flt> <flt>2.0956440e+01</flt> <flt>-1.4256493e-01</flt>
<flt>2.7445440e+01</flt> <flt>2.1403356e+01</flt> <flt>-1.4256493e-01</flt>
<flt>2.6382329e+01</flt> <flt>1.6604927e+01</flt> <flt>-1.4256493e-01</flt>
<flt>3.8483823e+01</flt> <flt>-2.3812231e+01</flt> <flt>1.1111719e+00</flt>
<flt>1.6053283e+01</flt> <flt>-2.1572640e+01</flt> <flt>2.8458019e-01</flt>
<flt>1.7748252e+01</flt> <flt>-1.7338884e+01</flt> <flt>1.9731713e-02</flt>
<flt>1.4002890e+01</flt> <flt>-1.2553101e+01</flt> <flt>-7.1616027e-01</flt>
<flt>1.0143448e+01</flt> <flt>-3.7303129e+00</flt> <flt>-6.6900439e-01</flt>
<flt>4.5072411e+00</flt> <flt>-1.0612564e+01</flt> <flt>-7.0908002e-01</flt>
<flt>5.1947310e+00</flt> <flt>-1.7317776e+01</flt> <flt>-7.5838864e-01</flt>
<flt>-7.4417380e-01</flt> <flt>-1.7567371e+01</flt> <flt>-3.5551808e-01</flt>
<flt>-7.2395641e+00</flt> <flt>-1.2525074e+01</flt> <flt>-9.0824580e-03</flt>
<flt>-3.7434843e+00</flt> <flt>-2.0871901e+01</flt> <flt>-3.5551808e-01</flt>
<flt>-1.0459321e+01</flt> <flt>-8.0489805e+00</flt> <flt>3.7474816e-01</flt>
<flt>8.0114502e+01</flt> <flt>1.2178979e+01</flt> <flt>-1.4256493e-01</flt>
<flt>6.6016865e+01</flt> <flt>-1.6138405e+01</flt> <flt>1.1533898e+00</flt>
<flt>6.6175497e+01</flt> <flt>-1.8574465e+01</flt> <flt>1.1533898e+00</flt>
<flt>9.4976873e+00</flt> <flt>-2.8260968e+00</flt> <flt>-6.6900439e-01</flt>
<flt>2.9697711e+01</flt> <flt>1.0348296e+01</flt> <flt>-1.4256493e-01</flt>
<flt>2.5311369e+01</flt> <flt>1.4304956e+01</flt> <flt>-1.4256493e-01</flt>
<flt>2.4801435e+01</flt> <flt>1.5833748e+01</flt> <flt>-1.4256493e-01</flt>
<flt>-1.2315144e-01</flt> <flt>1.0779211e+03</flt> <flt>1.7792191e+03</flt>
<flt>1.7682047e+03</flt> <flt>1.5391206e+03</flt> <flt>1.4342367e+03</flt>
<flt>1.1826615e+03</flt> <flt>1.0542058e+03</flt> <flt>8.8927940e+02</flt>
<flt>7.3599438e+02</flt> <flt>6.5688971e+02</flt> <flt>6.2763015e+02</flt>
<flt>5.9807591e+02</flt> <flt>5.3482051e+02</flt> <flt>6.1899322e+02</flt>
<flt>4.2797356e+02</flt> <flt>1.6988133e+03</flt> <flt>1.6988133e+03</flt>
<flt>1.6988133e+03</flt> <flt>1.6988133e+03</flt> <flt>1.6988133e+03</flt>
<flt>1.6988133e+03</flt> <flt>1.6988133e+03</flt> <flt>1.6988133e+03</flt>
<flt>1.6988133e+03</flt> <flt>1.6988133e+03</flt> <flt>1.6988133e+03</flt>
<flt>1.4428741e+01</flt> <flt>1.8068826e+00</flt> <flt>-1.0689714e+01</flt>
<flt>6.2643936e+00</flt> <flt>1.4101133e-01</flt> <flt>-1.5572500e+01</flt>
<flt>4.1479442e+00</flt> <flt>1.4101133e-01</flt> <flt>-8.4496558e+00</flt>
<flt>5.8592875e+00</flt> <flt>1.4101133e-01</flt> <flt>-6.7764959e+00</flt>
<flt>5.0864824e+00</flt> <flt>1.4101133e-01</flt> <flt>-1.9886968e+01</flt>
<flt>2.9046594e+00</flt> <flt>1.4101133e-01</flt> <flt>-2.1719362e+01</flt>
<flt>1.1112167e+00</flt> <flt>1.4101133e-01</flt> <flt>-1.7399936e+01</flt>
<flt>2.1257370e+00</flt> <flt>1.4101133e-01</flt> <flt>-1.3081731e+01</flt>
<flt>1.2945392e+00</flt> <flt>1.4101133e-01</flt> <flt>-1.4644256e+01</flt>
<flt>-7.3877871e-01</flt> <flt>1.4101133e-01</flt> <flt>-1.0075563e+01</flt>
<flt>1.3780680e+00</flt> <flt>1.4101133e-01</flt> <flt>-7.1505034e+00</flt>
<flt>1.2531367e+00</flt> <flt>1.4101133e-01</flt> <flt>-6.8533201e+00</flt>
<flt>2.5944941e+00</flt> <flt>1.4101133e-01</flt> <flt>-8.7403670e+00</flt>
<flt>1.5923997e+01</flt> <flt>1.7191053e+00</flt> <flt>-2.7758585e+00</flt>
<flt>1.4446710e+01</flt> <flt>2.3531335e+00</flt> <flt>-2.3774723e+00</flt>
<flt>1.2867449e+01</flt> <flt>1.5887922e+00</flt> <flt>-1.6383234e+00</flt>
<flt>1.0913712e+01</flt> <flt>2.2404466e+00</flt> <flt>-9.7233787e-01</flt>
<flt>8.0626975e+00</flt> <flt>2.1286824e+00</flt> <flt>5.7993402e-01</flt>
<flt>9.1214384e+00</flt> <flt>2.0962307e+00</flt> <flt>2.8737247e-01</flt>
<flt>1.0270589e+01</flt> <flt>2.0876295e+00</flt> <flt>2.0230614e+00</flt>
<flt>9.3251640e+00</flt> <flt>1.3466257e+00</flt> <flt>4.1047493e+00</flt>
<flt>6.6401818e+00</flt> <flt>6.6731915e-01</flt> <flt>2.9978680e+00</flt>
<flt>1.0399170e+01</flt> <flt>1.3466257e+00</flt> <flt>5.0957430e+00</flt>
<flt>4.0991104e+00</flt> <flt>6.4901936e-03</flt> <flt>-2.1873663e+01</flt>
<flt>3.8317278e+00</flt> <flt>1.4101133e-01</flt> <flt>-1.6250028e+01</flt>
<flt>1.5037253e+01</flt> <flt>1.8068826e+00</flt> <flt>-1.6290846e+01</flt>
<flt>1.5664086e+01</flt> <flt>1.8068826e+00</flt> <flt>-8.0907164e-01</flt>
<flt>7.8340866e+00</flt> <flt>2.1286824e+00</flt> <flt>-7.7801054e+00</flt>
<flt>4.3434786e+00</flt> <flt>1.4101133e-01</flt> <flt>-6.5539432e+00</flt>
<flt>3.2374303e+00</flt> <flt>1.4101133e-01</flt> <flt>-6.4113957e+00</flt>
<flt>2.8100702e+00</flt> <flt>1.4101133e-01</flt> <flt>2.4388263e-01</flt>
<flt>-3.5863926e+02</flt> <flt>-4.8557943e+02</flt> <flt>-4.5498463e+02</flt>
<flt>-4.0178632e+02</flt> <flt>-3.9750539e+02</flt> <flt>-3.6393388e+02</flt>
<flt>-3.1996383e+02</flt> <flt>-2.2483452e+02</flt> <flt>-1.3802457e+02</flt>
<flt>-1.4183515e+02</flt> <flt>-2.0398624e+02</flt> <flt>-2.5405989e+02</flt>
<flt>-2.5115834e+02</flt> <flt>-2.5907704e+02</flt> <flt>-1.6472775e+02</flt>
<flt>-4.7488788e+02</flt> <flt>-4.7488788e+02</flt> <flt>-4.7488788e+02</flt>
<flt>-4.7488788e+02</flt> <flt>-4.7488788e+02</flt> <flt>-4.7488788e+02</flt>
<flt>-4.7488788e+02</flt> <flt>-4.7488788e+02</flt> <flt>-4.7488788e+02</flt>
<flt>-4.7488788e+02</flt> <flt>-4.7488788e+02</flt> <flt>6.2845098e+00</flt>
<flt>2.1731034e-01</flt> <flt>1.2990713e-01</flt> <flt>3.6143548e+00</flt>
<flt>3.9847809e-01</flt> <flt>2.0843451e-01</flt> <flt>3.6143548e+00</flt>
<flt>1.3419665e-01</flt> <flt>1.4493792e-01</flt> <flt>3.6143548e+00</flt>
<flt>7.2116793e-02</flt> <flt>1.7361159e-01</flt> <flt>3.6143548e+00</flt>
<flt>5.5855935e-01</flt> <flt>2.5456455e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.2654732e-01</flt> <flt>3.2110730e-01</flt> <flt>3.6143548e+00</flt>
<flt>4.6628211e-01</flt> <flt>2.8346519e-01</flt> <flt>3.6143548e+00</flt>
<flt>3.0606221e-01</flt> <flt>3.1430542e-01</flt> <flt>3.6143548e+00</flt>
<flt>3.6403711e-01</flt> <flt>3.8974834e-01</flt> <flt>3.6143548e+00</flt>
<flt>1.9452328e-01</flt> <flt>3.1120622e-01</flt> <flt>3.6143548e+00</flt>
<flt>8.5993728e-02</flt> <flt>3.1584159e-01</flt> <flt>3.6143548e+00</flt>
<flt>7.4967232e-02</flt> <flt>2.6607272e-01</flt> <flt>3.6143548e+00</flt>
<flt>8.0156770e-01</flt> <flt>1.4437494e+00</flt> <flt>5.9750560e+00</flt>
<flt>1.3086667e-01</flt> <flt>1.8486367e+00</flt> <flt>5.1188630e+00</flt>
<flt>1.8668200e+00</flt> <flt>1.4234138e+00</flt> <flt>3.4744463e+00</flt>
<flt>1.9893699e+00</flt> <flt>1.8976554e+00</flt> <flt>3.0794826e+00</flt>
<flt>1.6197842e+00</flt> <flt>2.1959829e+00</flt> <flt>2.9124827e+00</flt>
<flt>1.3001010e+00</flt> <flt>1.7214484e+00</flt> <flt>2.7301537e+00</flt>
<flt>1.3030204e+00</flt> <flt>1.2427109e+00</flt> <flt>2.5881351e+00</flt>
<flt>1.0461357e+00</flt> <flt>6.5628220e-01</flt> <flt>2.0594869e+00</flt>
<flt>5.0559696e-01</flt> <flt>3.8056625e-01</flt> <flt>1.3697429e+00</flt>
<flt>8.9777712e-01</flt> <flt>4.9282616e-01</flt> <flt>2.0594869e+00</flt>
<flt>1.8562027e-02</flt> <flt>5.1842217e-02</flt> <flt>7.6382312e-01</flt>
<flt>6.3227241e-01</flt> <flt>2.2016720e-01</flt> <flt>3.6143548e+00</flt>
<flt>1.3394813e+00</flt> <flt>1.7611568e+00</flt> <flt>6.2845098e+00</flt>
<flt>1.3425485e+00</flt> <flt>1.7140543e+00</flt> <flt>6.2845098e+00</flt>
<flt>1.5850671e+00</flt> <flt>2.2445950e+00</flt> <flt>2.9124827e+00</flt>
<flt>1.0935408e-01</flt> <flt>2.0117952e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.3859341e-02</flt> <flt>2.4221763e-01</flt> <flt>3.6143548e+00</flt>
<flt>5.8570350e-02</flt> <flt>2.5807413e-01</flt> <flt>3.6143548e+00</flt>
<flt>7.2487073e-01</flt> <flt>7.7116806e+00</flt> <flt>2.2927944e+01</flt>
<flt>3.4189186e+01</flt> <flt>4.3848088e+01</flt> <flt>4.4329491e+01</flt>
<flt>4.2530719e+01</flt> <flt>4.3736144e+01</flt> <flt>4.7809142e+01</flt>
<flt>4.9601078e+01</flt> <flt>4.3269832e+01</flt> <flt>3.1045244e+01</flt>
<flt>1.6855203e+01</flt> <flt>4.3429826e+00</flt> <flt>1.0875483e+00</flt>
<flt>1.6982193e+00</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>3.5271030e+01</flt> <flt>1.8778562e+00</flt> <flt>-1.8525742e+00</flt>
<flt>4.9278374e+01</flt> <flt>7.9493561e+00</flt> <flt>-1.8525742e+00</flt>
<flt>2.8844931e+01</flt> <flt>3.0399919e+00</flt> <flt>-1.8525742e+00</flt>
<flt>2.4045104e+01</flt> <flt>5.2569531e+00</flt> <flt>-1.8525742e+00</flt>
<flt>6.1655374e+01</flt> <flt>1.1515992e+01</flt> <flt>-1.8525742e+00</flt>
<flt>6.6911998e+01</flt> <flt>1.6660876e+01</flt> <flt>-1.8525742e+00</flt>
<flt>5.4520776e+01</flt> <flt>1.3750502e+01</flt> <flt>-1.8525742e+00</flt>
<flt>4.2133057e+01</flt> <flt>1.6134975e+01</flt> <flt>-1.8525742e+00</flt>
<flt>4.6615502e+01</flt> <flt>2.1967995e+01</flt> <flt>-1.8525742e+00</flt>
<flt>3.3509204e+01</flt> <flt>1.5895355e+01</flt> <flt>-1.8525742e+00</flt>
<flt>2.5118027e+01</flt> <flt>1.6253748e+01</flt> <flt>-1.8525742e+00</flt>
<flt>2.4265491e+01</flt> <flt>1.2405769e+01</flt> <flt>-1.8525742e+00</flt>
<flt>2.8715399e+01</flt> <flt>-1.6943190e+01</flt> <flt>2.0780642e-01</flt>
<flt>1.3811124e+01</flt> <flt>-1.5499423e+01</flt> <flt>-2.8205236e-01</flt>
<flt>1.4575906e+01</flt> <flt>-1.2461061e+01</flt> <flt>-9.7866949e-02</flt>
<flt>1.1766128e+01</flt> <flt>-9.1546773e+00</flt> <flt>-4.9621167e-01</flt>
<flt>8.7607334e+00</flt> <flt>-2.6884591e+00</flt> <flt>-4.7218294e-01</flt>
<flt>4.3510463e+00</flt> <flt>-7.9919633e+00</flt> <flt>-4.8807564e-01</flt>
<flt>4.7310722e+00</flt> <flt>-1.3369957e+01</flt> <flt>-5.0801059e-01</flt>
<flt>-1.0290990e-01</flt> <flt>-1.3661913e+01</flt> <flt>-2.1085101e-01</flt>
<flt>-5.4787984e+00</flt> <flt>-9.7191707e+00</flt> <flt>1.0204666e-02</flt>
<flt>-2.5464369e+00</flt> <flt>-1.6354101e+01</flt> <flt>-2.1085101e-01</flt>
<flt>-8.1781046e+00</flt> <flt>-6.2622234e+00</flt> <flt>2.3069584e-01</flt>
<flt>6.7354645e+01</flt> <flt>8.8564925e+00</flt> <flt>-1.8525742e+00</flt>
<flt>4.6096300e+01</flt> <flt>-1.2161572e+01</flt> <flt>2.1731034e-01</flt>
<flt>4.6195031e+01</flt> <flt>-1.3677746e+01</flt> <flt>2.1731034e-01</flt>
<flt>8.2722701e+00</flt> <flt>-2.0044962e+00</flt> <flt>-4.7218294e-01</flt>
<flt>2.6924178e+01</flt> <flt>7.3884227e+00</flt> <flt>-1.8525742e+00</flt>
<flt>2.3406663e+01</flt> <flt>1.0561365e+01</flt> <flt>-1.8525742e+00</flt>
<flt>2.2997734e+01</flt> <flt>1.1787342e+01</flt> <flt>-1.8525742e+00</flt>
<flt>-1.5441141e-01</flt> <flt>8.3634618e+02</flt> <flt>1.1870914e+03</flt>
<flt>1.1005093e+03</flt> <flt>1.0067375e+03</flt> <flt>9.6151022e+02</flt>
<flt>8.3695842e+02</flt> <flt>7.6860817e+02</flt> <flt>6.7266460e+02</flt>
<flt>5.7913273e+02</flt> <flt>5.3099707e+02</flt> <flt>5.1132792e+02</flt>
<flt>4.8212266e+02</flt> <flt>4.2286757e+02</flt> <flt>4.9905868e+02</flt>
<flt>3.4992711e+02</flt> <flt>1.3241986e+03</flt> <flt>1.3623202e+03</flt>
<flt>1.3623202e+03</flt> <flt>1.3623202e+03</flt> <flt>1.3623202e+03</flt>
<flt>1.3623202e+03</flt> <flt>1.3623202e+03</flt> <flt>1.3623202e+03</flt>
<flt>1.3623202e+03</flt> <flt>1.3623202e+03</flt> <flt>1.3623202e+03</flt>
<flt>1.2142719e+01</flt> <flt>8.8634629e-01</flt> <flt>8.0495197e+00</flt>
<flt>1.4817834e+01</flt> <flt>8.8634629e-01</flt> <flt>-9.5349608e-01</flt>
<flt>1.2654758e+01</flt> <flt>8.8634629e-01</flt> <flt>-3.0683093e+00</flt>
<flt>1.3631556e+01</flt> <flt>8.8634629e-01</flt> <flt>1.3502850e+01</flt>
<flt>1.6389301e+01</flt> <flt>8.8634629e-01</flt> <flt>1.5818929e+01</flt>
<flt>1.8656147e+01</flt> <flt>8.8634629e-01</flt> <flt>1.0359332e+01</flt>
<flt>1.7373830e+01</flt> <flt>8.8634629e-01</flt> <flt>4.9012789e+00</flt>
<flt>1.8424434e+01</flt> <flt>8.8634629e-01</flt> <flt>6.8762527e+00</flt>
<flt>2.0994474e+01</flt> <flt>8.8634629e-01</flt> <flt>1.1015918e+00</flt>
<flt>1.8318857e+01</flt> <flt>8.8634629e-01</flt> <flt>-2.5955774e+00</flt>
<flt>1.8476765e+01</flt> <flt>8.8634629e-01</flt> <flt>-2.9712062e+00</flt>
<flt>1.6781338e+01</flt> <flt>8.8634629e-01</flt> <flt>2.1267292e+00</flt>
<flt>4.7029073e+00</flt> <flt>1.3037283e-01</flt> <flt>6.0247475e-01</flt>
<flt>4.2730584e+00</flt> <flt>4.8394138e-01</flt> <flt>9.7839568e-01</flt>
<flt>4.3108588e+00</flt> <flt>1.9768430e-01</flt> <flt>6.8492092e-01</flt>
<flt>4.0709299e+00</flt> <flt>4.6675142e-01</flt> <flt>4.9851702e-01</flt>
<flt>4.0114197e+00</flt> <flt>4.5182760e-01</flt> <flt>5.5156934e-01</flt>
<flt>3.5789903e+00</flt> <flt>4.6007842e-01</flt> <flt>5.5645852e-01</flt>
<flt>3.3631574e+00</flt> <flt>4.7044612e-01</flt> <flt>8.1620693e-01</flt>
<flt>2.9618013e+00</flt> <flt>2.3173812e-01</flt> <flt>1.3635310e+00</flt>
<flt>2.1930997e+00</flt> <flt>6.7911903e-02</flt> <flt>1.0217633e+00</flt>
<flt>3.1882757e+00</flt> <flt>2.3173812e-01</flt> <flt>1.7175388e+00</flt>
<flt>1.4134715e+00</flt> <flt>-8.5161978e-02</flt> <flt>1.6013960e+01</flt>
<flt>1.5217520e+01</flt> <flt>8.8634629e-01</flt> <flt>4.3974539e+00</flt>
<flt>6.0381295e+00</flt> <flt>1.2990713e-01</flt> <flt>4.4126315e+00</flt>
<flt>5.8050526e+00</flt> <flt>1.2990713e-01</flt> <flt>4.8710868e-01</flt>
<flt>4.0273940e+00</flt> <flt>4.5182760e-01</flt> <flt>-1.7997834e+00</flt>
<flt>1.4570686e+01</flt> <flt>8.8634629e-01</flt> <flt>-3.3496078e+00</flt>
<flt>1.5968691e+01</flt> <flt>8.8634629e-01</flt> <flt>-3.5297827e+00</flt>
<flt>1.6508858e+01</flt> <flt>8.8634629e-01</flt> <flt>4.0587302e-04</flt>
<flt>-2.7730961e+01</flt> <flt>1.7742409e+02</flt> <flt>1.6917789e+02</flt>
<flt>1.1729155e+02</flt> <flt>8.2708635e+01</flt> <flt>2.0646761e+01</flt>
<flt>6.9004510e+00</flt> <flt>1.5710462e+01</flt> <flt>2.4888583e+01</flt>
<flt>8.8124424e-01</flt> <flt>-4.3014349e+01</flt> <flt>-7.5708004e+01</flt>
<flt>-8.2172196e+01</flt> <flt>-9.2701177e+01</flt> <flt>-6.0670010e+01</flt>
<flt>4.7477479e+02</flt> <flt>6.0024099e+02</flt> <flt>6.0024099e+02</flt>
<flt>6.0024099e+02</flt> <flt>6.0024099e+02</flt> <flt>6.0024099e+02</flt>
<flt>6.0024099e+02</flt> <flt>6.0024099e+02</flt> <flt>6.0024099e+02</flt>
<flt>6.0024099e+02</flt> <flt>6.0024099e+02</flt> <flt>5.4076191e+00</flt>
<flt>-1.8758215e+00</flt> <flt>8.7626972e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8419091e+00</flt> <flt>8.8441755e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8339431e+00</flt> <flt>8.8073817e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8963630e+00</flt> <flt>8.7035034e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.9050872e+00</flt> <flt>8.6181163e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8845221e+00</flt> <flt>8.6664184e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8639628e+00</flt> <flt>8.6268444e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8714021e+00</flt> <flt>8.5300366e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8496502e+00</flt> <flt>8.6308213e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8357237e+00</flt> <flt>8.6248732e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8343088e+00</flt> <flt>8.6887362e-01</flt> <flt>5.4076191e+00</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.9058218e+00</flt> <flt>8.7476419e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.8387213e+00</flt> <flt>8.7720067e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8328835e+00</flt> <flt>8.7193469e-01</flt> <flt>5.4076191e+00</flt>
<flt>-1.8322048e+00</flt> <flt>8.6990000e-01</flt> <flt>5.4076191e+00</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>8.0363423e+01</flt> <flt>1.9572660e+01</flt> <flt>-1.0248250e+00</flt>
<flt>3.6163706e+01</flt> <flt>1.0422526e+01</flt> <flt>-1.8774982e+00</flt>
<flt>2.6366313e+01</flt> <flt>1.4941254e+01</flt> <flt>-1.8711012e+00</flt>
<flt>1.0719958e+02</flt> <flt>2.7306122e+01</flt> <flt>-1.0247842e+00</flt>
<flt>1.1859654e+02</flt> <flt>3.8460817e+01</flt> <flt>-1.0247842e+00</flt>
<flt>9.1733401e+01</flt> <flt>3.2151589e+01</flt> <flt>-1.0251621e+00</flt>
<flt>6.4883173e+01</flt> <flt>3.7320944e+01</flt> <flt>-1.0258614e+00</flt>
<flt>7.4598608e+01</flt> <flt>4.9963671e+01</flt> <flt>-1.0258614e+00</flt>
<flt>4.6191475e+01</flt> <flt>3.6801580e+01</flt> <flt>-1.0258614e+00</flt>
<flt>2.8005147e+01</flt> <flt>3.7578785e+01</flt> <flt>-1.0259769e+00</flt>
<flt>2.6167047e+01</flt> <flt>2.9236718e+01</flt> <flt>-1.0120628e+00</flt>
<flt>4.0477037e+01</flt> <flt>-2.4860698e+01</flt> <flt>3.8306473e-01</flt>
<flt>1.8519386e+01</flt> <flt>-2.2597545e+01</flt> <flt>-4.3185994e-01</flt>
<flt>1.9723201e+01</flt> <flt>-1.8192698e+01</flt> <flt>-2.4428826e-01</flt>
<flt>1.5807478e+01</flt> <flt>-1.3327791e+01</flt> <flt>-9.3492834e-01</flt>
<flt>1.1682270e+01</flt> <flt>-4.1343498e+00</flt> <flt>-8.8698434e-01</flt>
<flt>5.5938284e+00</flt> <flt>-1.1367786e+01</flt> <flt>-9.1304372e-01</flt>
<flt>6.1885882e+00</flt> <flt>-1.8591880e+01</flt> <flt>-9.4791207e-01</flt>
<flt>-3.2999170e-01</flt> <flt>-1.8808868e+01</flt> <flt>-4.5361567e-01</flt>
<flt>-7.5092147e+00</flt> <flt>-1.3302775e+01</flt> <flt>-6.3249937e-02</flt>
<flt>-3.6244348e+00</flt> <flt>-2.2438564e+01</flt> <flt>-4.5361567e-01</flt>
<flt>-1.1052045e+01</flt> <flt>-8.4864032e+00</flt> <flt>3.3541051e-01</flt>
<flt>1.1955625e+02</flt> <flt>2.1540024e+01</flt> <flt>-1.0247842e+00</flt>
<flt>6.6605277e+01</flt> <flt>-1.7791782e+01</flt> <flt>3.9847809e-01</flt>
<flt>6.6754144e+01</flt> <flt>-2.0077887e+01</flt> <flt>3.9847809e-01</flt>
<flt>1.1001803e+01</flt> <flt>-3.1815362e+00</flt> <flt>-8.8698434e-01</flt>
<flt>3.2112788e+01</flt> <flt>1.9286401e+01</flt> <flt>-1.8660373e+00</flt>
<flt>2.4811307e+01</flt> <flt>2.5455651e+01</flt> <flt>-1.4924551e+00</flt>
<flt>2.3737241e+01</flt> <flt>2.7824286e+01</flt> <flt>-8.1485976e-01</flt>
<flt>-1.8694706e-01</flt> <flt>1.1669406e+03</flt> <flt>1.8119682e+03</flt>
<flt>1.6593598e+03</flt> <flt>1.4909430e+03</flt> <flt>1.4131071e+03</flt>
<flt>1.2069346e+03</flt> <flt>1.0941519e+03</flt> <flt>9.3707405e+02</flt>
<flt>7.8649446e+02</flt> <flt>7.1319469e+02</flt> <flt>6.8938905e+02</flt>
<flt>6.5410010e+02</flt> <flt>5.7244202e+02</flt> <flt>6.5307736e+02</flt>
<flt>4.5136804e+02</flt> <flt>2.3946392e+03</flt> <flt>2.7802917e+03</flt>
<flt>2.9539271e+03</flt> <flt>2.9536653e+03</flt> <flt>2.9531504e+03</flt>
<flt>2.9527492e+03</flt> <flt>2.9526544e+03</flt> <flt>2.7598669e+03</flt>
<flt>2.7435947e+03</flt> <flt>2.7371479e+03</flt> <flt>2.7170045e+03</flt>
<flt>2.4351662e+01</flt> <flt>-1.0844709e+00</flt> <flt>2.2186984e+00</flt>
<flt>1.5850296e+01</flt> <flt>8.8140187e-01</flt> <flt>-2.0621115e+00</flt>
<flt>1.7845364e+01</flt> <flt>8.5673232e-01</flt> <flt>3.1288276e+01</flt>
<flt>2.7724338e+01</flt> <flt>-1.0842459e+00</flt> <flt>3.6262099e+01</flt>
<flt>3.2592432e+01</flt> <flt>-1.0842459e+00</flt> <flt>2.4541871e+01</flt>
<flt>2.9835361e+01</flt> <flt>-1.0836807e+00</flt> <flt>1.2837902e+01</flt>
<flt>3.2084934e+01</flt> <flt>-1.0803004e+00</flt> <flt>1.7072177e+01</flt>
<flt>3.7595010e+01</flt> <flt>-1.0803004e+00</flt> <flt>4.6915057e+00</flt>
<flt>3.1858580e+01</flt> <flt>-1.0803004e+00</flt> <flt>-3.2330795e+00</flt>
<flt>3.2194189e+01</flt> <flt>-1.0769964e+00</flt> <flt>-4.0096888e+00</flt>
<flt>2.8553221e+01</flt> <flt>-1.0356689e+00</flt> <flt>7.2248254e+00</flt>
<flt>1.2710540e+00</flt> <flt>2.0633876e-01</flt> <flt>2.6432765e+00</flt>
<flt>1.1963689e+00</flt> <flt>4.1900711e-01</flt> <flt>3.2094964e+00</flt>
<flt>1.8264740e+00</flt> <flt>1.3421781e-01</flt> <flt>2.4366488e+00</flt>
<flt>2.2620889e+00</flt> <flt>2.7658916e-01</flt> <flt>1.7648607e+00</flt>
<flt>3.3846966e+00</flt> <flt>2.7203144e-01</flt> <flt>1.0902547e+00</flt>
<flt>2.1157360e+00</flt> <flt>2.7587550e-01</flt> <flt>1.1882206e+00</flt>
<flt>1.0997090e+00</flt> <flt>2.7977030e-01</flt> <flt>7.1777806e-01</flt>
<flt>7.3084736e-01</flt> <flt>1.2651148e-01</flt> <flt>4.8344462e-01</flt>
<flt>6.3978235e-01</flt> <flt>3.6072917e-02</flt> <flt>5.5450384e-01</flt>
<flt>5.5095783e-01</flt> <flt>1.2651148e-01</flt> <flt>4.7182589e-01</flt>
<flt>4.4939813e-01</flt> <flt>-3.9773278e-02</flt> <flt>3.6680932e+01</flt>
<flt>2.5207918e+01</flt> <flt>-1.0842459e+00</flt> <flt>1.3287094e+01</flt>
<flt>3.5977079e+00</flt> <flt>2.0843451e-01</flt> <flt>1.3324004e+01</flt>
<flt>3.0309041e+00</flt> <flt>2.0843451e-01</flt> <flt>1.6702280e+00</flt>
<flt>3.5172046e+00</flt> <flt>2.7203144e-01</flt> <flt>1.7772324e-01</flt>
<flt>2.0749450e+01</flt> <flt>1.3293000e+00</flt> <flt>-3.6687587e+00</flt>
<flt>2.4356366e+01</flt> <flt>8.6692287e-01</flt> <flt>-4.3226275e+00</flt>
<flt>2.5661957e+01</flt> <flt>1.2896630e+00</flt> <flt>-1.3696741e-02</flt>
<flt>1.1556560e+02</flt> <flt>4.4827767e+02</flt> <flt>4.1141229e+02</flt>
<flt>3.2717098e+02</flt> <flt>2.7845386e+02</flt> <flt>1.8101339e+02</flt>
<flt>1.4800779e+02</flt> <flt>1.3031905e+02</flt> <flt>1.1476977e+02</flt>
<flt>7.9855023e+01</flt> <flt>3.4166460e+01</flt> <flt>-1.1641769e+00</flt>
<flt>-1.7338974e+01</flt> <flt>-2.5941596e+01</flt> <flt>-1.6700318e+01</flt>
<flt>9.3875858e+02</flt> <flt>1.2148624e+03</flt> <flt>1.2897124e+03</flt>
<flt>1.2890285e+03</flt> <flt>1.2877856e+03</flt> <flt>1.2868957e+03</flt>
<flt>1.2867477e+03</flt> <flt>1.2793509e+03</flt> <flt>1.4289637e+03</flt>
<flt>1.5198955e+03</flt> <flt>1.5097692e+03</flt> <flt>8.0184380e+00</flt>
<flt>-1.8419071e+00</flt> <flt>8.8476227e-01</flt> <flt>5.4071892e+00</flt>
<flt>-1.8336196e+00</flt> <flt>8.7501416e-01</flt> <flt>5.4189125e+00</flt>
<flt>-1.0413804e+00</flt> <flt>-1.0881208e+00</flt> <flt>8.0182113e+00</flt>
<flt>-1.0472062e+00</flt> <flt>-1.0938228e+00</flt> <flt>8.0182113e+00</flt>
<flt>-1.0370266e+00</flt> <flt>-1.0897925e+00</flt> <flt>8.0181840e+00</flt>
<flt>-1.0359618e+00</flt> <flt>-1.0887842e+00</flt> <flt>8.0163202e+00</flt>
<flt>-1.0358376e+00</flt> <flt>-1.0886226e+00</flt> <flt>8.0163202e+00</flt>
<flt>-1.0362008e+00</flt> <flt>-1.0887909e+00</flt> <flt>8.0163202e+00</flt>
<flt>-1.0380490e+00</flt> <flt>-1.0874558e+00</flt> <flt>8.0140906e+00</flt>
<flt>-1.0616470e+00</flt> <flt>-1.0827558e+00</flt> <flt>7.9798864e+00</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.0476968e+00</flt> <flt>-1.0851733e+00</flt> <flt>8.0182113e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.6726567e+00</flt> <flt>5.8677947e-01</flt> <flt>5.3890514e+00</flt>
<flt>-1.4879530e+00</flt> <flt>3.3863256e-01</flt> <flt>5.9316310e+00</flt>
<flt>-1.6409928e+00</flt> <flt>2.1467278e-01</flt> <flt>6.6233536e+00</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-1.9797052e+00</flt> <flt>-1.5098366e+00</flt> <flt>-6.2364358e-01</flt>
<flt>3.7754897e-02</flt> <flt>1.7094220e-01</flt> <flt>-9.5080873e+00</flt>
<flt>-5.1632596e+01</flt> <flt>-8.0075364e+01</flt> <flt>-5.9698907e+01</flt>
<flt>2.7160157e+01</flt> <flt>3.8221064e+00</flt> <flt>-7.7500465e+00</flt>
<flt>2.2993756e+01</flt> <flt>8.5872800e-01</flt> <flt>-1.9139255e+00</flt>
<flt>4.2630961e+01</flt> <flt>4.0820827e+00</flt> <flt>-1.8419275e+00</flt>
<flt>4.5377751e+01</flt> <flt>6.7704842e+00</flt> <flt>-1.8419275e+00</flt>
<flt>3.8902310e+01</flt> <flt>5.2492795e+00</flt> <flt>-1.8417895e+00</flt>
<flt>3.2427702e+01</flt> <flt>6.4951643e+00</flt> <flt>-1.8415677e+00</flt>
<flt>3.4770547e+01</flt> <flt>9.5439160e+00</flt> <flt>-1.8415677e+00</flt>
<flt>2.7920261e+01</flt> <flt>6.3699214e+00</flt> <flt>-1.8415677e+00</flt>
<flt>2.3534200e+01</flt> <flt>6.5570324e+00</flt> <flt>-1.8415315e+00</flt>
<flt>2.3086155e+01</flt> <flt>4.5462474e+00</flt> <flt>-1.8450950e+00</flt>
<flt>2.3319554e+01</flt> <flt>-1.3310903e+01</flt> <flt>1.2740378e-01</flt>
<flt>1.1651131e+01</flt> <flt>-1.2243043e+01</flt> <flt>-2.1332567e-01</flt>
<flt>1.2214501e+01</flt> <flt>-9.8315783e+00</flt> <flt>-3.0693764e-02</flt>
<flt>9.9120924e+00</flt> <flt>-7.2401929e+00</flt> <flt>-2.9494318e-01</flt>
<flt>7.4204302e+00</flt> <flt>-2.0251330e+00</flt> <flt>-2.8188596e-01</flt>
<flt>3.7808995e+00</flt> <flt>-6.4432492e+00</flt> <flt>-2.9311453e-01</flt>
<flt>4.0624128e+00</flt> <flt>-1.0974314e+01</flt> <flt>-3.0619854e-01</flt>
<flt>1.2676177e-03</flt> <flt>-1.1300663e+01</flt> <flt>-9.9478727e-02</flt>
<flt>-4.5473114e+00</flt> <flt>-8.0751335e+00</flt> <flt>4.3903174e-02</flt>
<flt>-2.0518876e+00</flt> <flt>-1.3562753e+01</flt> <flt>-9.9478727e-02</flt>
<flt>-6.8596371e+00</flt> <flt>-5.2418443e+00</flt> <flt>1.8265626e-01</flt>
<flt>4.5609051e+01</flt> <flt>2.6923911e+00</flt> <flt>-1.8419275e+00</flt>
<flt>3.6687470e+01</flt> <flt>-9.5786197e+00</flt> <flt>1.3419665e-01</flt>
<flt>3.6763200e+01</flt> <flt>-1.0741576e+01</flt> <flt>1.3419665e-01</flt>
<flt>7.0200520e+00</flt> <flt>-1.4645096e+00</flt> <flt>-2.8188596e-01</flt>
<flt>2.4388785e+01</flt> <flt>1.9601022e+00</flt> <flt>-1.8594635e+00</flt>
<flt>2.2663778e+01</flt> <flt>3.5961949e+00</flt> <flt>-1.8883674e+00</flt>
<flt>2.2446233e+01</flt> <flt>4.2146255e+00</flt> <flt>-1.8321301e+00</flt>
<flt>-1.3948515e-01</flt> <flt>6.8468054e+02</flt> <flt>9.0041891e+02</flt>
<flt>8.4412748e+02</flt> <flt>7.8460030e+02</flt> <flt>7.5433270e+02</flt>
<flt>6.6722574e+02</flt> <flt>6.1925960e+02</flt> <flt>5.5136242e+02</flt>
<flt>4.8400212e+02</flt> <flt>4.4741091e+02</flt> <flt>4.2963945e+02</flt>
<flt>4.0322518e+02</flt> <flt>3.5424784e+02</flt> <flt>4.2840007e+02</flt>
<flt>3.0338942e+02</flt> <flt>8.3311630e+02</flt> <flt>7.1180247e+02</flt>
<flt>7.1181804e+02</flt> <flt>7.1186513e+02</flt> <flt>7.1196393e+02</flt>
<flt>7.1204568e+02</flt> <flt>7.1206876e+02</flt> <flt>6.6502911e+02</flt>
<flt>6.7956596e+02</flt> <flt>6.8723823e+02</flt> <flt>6.9342992e+02</flt>
<flt>3.7224795e+01</flt> <flt>-3.1764946e+01</flt> <flt>-2.7920364e+00</flt>
<flt>1.4727482e+01</flt> <flt>4.4454993e-01</flt> <flt>1.6955474e+01</flt>
<flt>1.7724933e+01</flt> <flt>8.8422513e-01</flt> <flt>1.9732692e+01</flt>
<flt>2.0443115e+01</flt> <flt>8.8422513e-01</flt> <flt>1.3169642e+01</flt>
<flt>1.8892592e+01</flt> <flt>8.8847209e-01</flt> <flt>6.5785556e+00</flt>
<flt>2.0148862e+01</flt> <flt>8.9598476e-01</flt> <flt>8.9645121e+00</flt>
<flt>2.3253715e+01</flt> <flt>8.9598476e-01</flt> <flt>1.9881714e+00</flt>
<flt>2.0021315e+01</flt> <flt>8.9598476e-01</flt> <flt>-2.4853716e+00</flt>
<flt>2.0205317e+01</flt> <flt>8.9785117e-01</flt> <flt>-3.0091704e+00</flt>
<flt>1.8169593e+01</flt> <flt>7.9616209e-01</flt> <flt>3.1025474e+00</flt>
<flt>4.0460219e+00</flt> <flt>1.4491334e-01</flt> <flt>9.9310121e-01</flt>
<flt>3.6841544e+00</flt> <flt>4.7151242e-01</flt> <flt>1.4054470e+00</flt>
<flt>3.8353269e+00</flt> <flt>1.8553628e-01</flt> <flt>1.0202162e+00</flt>
<flt>3.7247026e+00</flt> <flt>4.3035278e-01</flt> <flt>7.4090576e-01</flt>
<flt>3.8914596e+00</flt> <flt>4.1741311e-01</flt> <flt>6.5467822e-01</flt>
<flt>3.2989112e+00</flt> <flt>4.2482045e-01</flt> <flt>6.7738304e-01</flt>
<flt>2.9299145e+00</flt> <flt>4.3394918e-01</flt> <flt>7.9736683e-01</flt>
<flt>2.5347781e+00</flt> <flt>2.1159686e-01</flt> <flt>1.1950752e+00</flt>
<flt>1.8957818e+00</flt> <flt>6.1817655e-02</flt> <flt>9.3232596e-01</flt>
<flt>2.6834711e+00</flt> <flt>2.1159686e-01</flt> <flt>1.4790990e+00</flt>
<flt>1.2289398e+00</flt> <flt>-7.6474202e-02</flt> <flt>1.9966554e+01</flt>
<flt>1.6319847e+01</flt> <flt>8.8422513e-01</flt> <flt>6.0990052e+00</flt>
<flt>5.5710124e+00</flt> <flt>1.4493792e-01</flt> <flt>6.1183424e+00</flt>
<flt>5.2740575e+00</flt> <flt>1.4493792e-01</flt> <flt>7.1356758e-01</flt>
<flt>3.9297395e+00</flt> <flt>4.1741311e-01</flt> <flt>-4.2638223e+00</flt>
<flt>1.5637709e+01</flt> <flt>1.9931532e+00</flt> <flt>-2.9328021e+00</flt>
<flt>1.7095297e+01</flt> <flt>6.6894291e-01</flt> <flt>-3.0059771e+00</flt>
<flt>1.7291898e+01</flt> <flt>1.4430992e+00</flt> <flt>-2.2934849e-03</flt>
<flt>-3.0280532e-01</flt> <flt>2.2926772e+02</flt> <flt>2.1554357e+02</flt>
<flt>1.5746422e+02</flt> <flt>1.2017590e+02</flt> <flt>5.1342271e+01</flt>
<flt>3.3909572e+01</flt> <flt>3.7647502e+01</flt> <flt>4.2092592e+01</flt>
<flt>1.5997484e+01</flt> <flt>-2.8241299e+01</flt> <flt>-6.1439694e+01</flt>
<flt>-6.9762577e+01</flt> <flt>-7.9922836e+01</flt> <flt>-5.2253844e+01</flt>
<flt>5.6358515e+02</flt> <flt>7.1788466e+02</flt> <flt>7.1834532e+02</flt>
<flt>7.1975094e+02</flt> <flt>7.2270322e+02</flt> <flt>7.2514832e+02</flt>
<flt>7.2584055e+02</flt> <flt>-5.6370562e+02</flt> <flt>-1.2367446e+02</flt>
<flt>1.0876855e+02</flt> <flt>2.9493836e+02</flt> <flt>5.7165018e+01</flt>
<flt>-1.9515348e+00</flt> <flt>4.6469774e-01</flt> <flt>6.1082497e+00</flt>
<flt>-1.9124590e+00</flt> <flt>8.8187879e-01</flt> <flt>5.4079104e+00</flt>
<flt>-1.9308034e+00</flt> <flt>8.6392436e-01</flt> <flt>5.4079104e+00</flt>
<flt>-1.8656537e+00</flt> <flt>8.9122072e-01</flt> <flt>5.4022630e+00</flt>
<flt>-1.7606295e+00</flt> <flt>8.8750165e-01</flt> <flt>5.3923265e+00</flt>
<flt>-1.7999706e+00</flt> <flt>8.3630694e-01</flt> <flt>5.3923265e+00</flt>
<flt>-1.6849405e+00</flt> <flt>8.8960473e-01</flt> <flt>5.3923265e+00</flt>
<flt>-1.6019438e+00</flt> <flt>8.9542843e-01</flt> <flt>5.3899060e+00</flt>
<flt>-1.5008451e+00</flt> <flt>9.1245282e-01</flt> <flt>5.5259043e+00</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.9323481e+00</flt> <flt>8.9115982e-01</flt> <flt>5.4079104e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>2.0147855e+00</flt> <flt>7.4071291e-01</flt> <flt>4.0429582e+00</flt>
<flt>-2.2058771e+00</flt> <flt>1.0233293e+00</flt> <flt>5.7766705e+00</flt>
<flt>-2.3770817e+00</flt> <flt>1.6230781e+00</flt> <flt>4.6927225e+00</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.8775994e+00</flt> <flt>-4.7541759e+00</flt> <flt>-8.6943390e+00</flt>
<flt>-1.1956686e+01</flt> <flt>-1.2879609e+01</flt> <flt>1.7003147e+03</flt>
<flt>1.1152530e+03</flt> <flt>8.0627731e+02</flt> <flt>5.5826259e+02</flt>
<flt>2.6941890e+01</flt> <flt>3.4652401e+00</flt> <flt>-1.0495316e+01</flt>
<flt>2.8405743e+01</flt> <flt>-1.4724511e+00</flt> <flt>-1.8335058e+00</flt>
<flt>2.9268309e+01</flt> <flt>-6.2822049e-01</flt> <flt>-1.8335058e+00</flt>
<flt>2.7250460e+01</flt> <flt>-1.0995101e+00</flt> <flt>-1.8362841e+00</flt>
<flt>2.5265993e+01</flt> <flt>-7.0902549e-01</flt> <flt>-1.8428810e+00</flt>
<flt>2.5982898e+01</flt> <flt>2.2388466e-01</flt> <flt>-1.8428810e+00</flt>
<flt>2.3886728e+01</flt> <flt>-7.4734947e-01</flt> <flt>-1.8428810e+00</flt>
<flt>2.2551299e+01</flt> <flt>-6.8608729e-01</flt> <flt>-1.8454715e+00</flt>
<flt>2.2468784e+01</flt> <flt>-1.3111453e+00</flt> <flt>-1.7688356e+00</flt>
<flt>1.9289252e+01</flt> <flt>-1.0597850e+01</flt> <flt>6.7348888e-02</flt>
<flt>1.0037775e+01</flt> <flt>-9.8107644e+00</flt> <flt>-1.6199185e-01</flt>
<flt>1.0450703e+01</flt> <flt>-7.8675468e+00</flt> <flt>1.9479697e-02</flt>
<flt>8.5272632e+00</flt> <flt>-5.8102129e+00</flt> <flt>-1.4461032e-01</flt>
<flt>6.4193217e+00</flt> <flt>-1.5296768e+00</flt> <flt>-1.3974803e-01</flt>
<flt>3.3550415e+00</flt> <flt>-5.2864729e+00</flt> <flt>-1.4749284e-01</flt>
<flt>3.5629730e+00</flt> <flt>-9.1849442e+00</flt> <flt>-1.5545969e-01</flt>
<flt>7.9080608e-02</flt> <flt>-9.5369810e+00</flt> <flt>-1.6291768e-02</flt>
<flt>-3.8515587e+00</flt> <flt>-6.8471578e+00</flt> <flt>6.9073498e-02</flt>
<flt>-1.6824954e+00</flt> <flt>-1.1477821e+01</flt> <flt>-1.6291768e-02</flt>
<flt>-5.8748382e+00</flt> <flt>-4.4796957e+00</flt> <flt>1.4677420e-01</flt>
<flt>2.9340944e+01</flt> <flt>-1.9088518e+00</flt> <flt>-1.8335058e+00</flt>
<flt>2.9659761e+01</flt> <flt>-7.6493434e+00</flt> <flt>7.2116793e-02</flt>
<flt>2.9718311e+01</flt> <flt>-8.5484720e+00</flt> <flt>7.2116793e-02</flt>
<flt>6.0847365e+00</flt> <flt>-1.0611792e+00</flt> <flt>-1.3974803e-01</flt>
<flt>2.5567652e+01</flt> <flt>2.9149622e+00</flt> <flt>-1.0413986e+01</flt>
<flt>2.5348307e+01</flt> <flt>-7.9849571e-02</flt> <flt>-7.1355889e+00</flt>
<flt>2.3424012e+01</flt> <flt>-1.3919840e+00</flt> <flt>-1.2869352e+00</flt>
<flt>-1.2833632e-01</flt> <flt>5.7139739e+02</flt> <flt>6.8629550e+02</flt>
<flt>6.5262897e+02</flt> <flt>6.1868003e+02</flt> <flt>5.9958623e+02</flt>
<flt>5.4044784e+02</flt> <flt>5.0770713e+02</flt> <flt>4.6075855e+02</flt>
<flt>4.1294651e+02</flt> <flt>3.8497815e+02</flt> <flt>3.6862413e+02</flt>
<flt>3.4429453e+02</flt> <flt>3.0299390e+02</flt> <flt>3.7562326e+02</flt>
<flt>2.6862916e+02</flt> <flt>4.6631373e+02</flt> <flt>2.2591325e+02</flt>
<flt>2.2514624e+02</flt> <flt>2.2354486e+02</flt> <flt>2.2037302e+02</flt>
<flt>2.1788414e+02</flt> <flt>2.1728237e+02</flt> <flt>-3.9602571e+02</flt>
<flt>-5.3729631e+02</flt> <flt>-6.0014152e+02</flt> <flt>-7.3259496e+02</flt>
<flt>3.8727740e+01</flt> <flt>-2.7825945e+01</flt> <flt>2.3476682e+01</flt>
<flt>2.0326117e+01</flt> <flt>8.7506282e-01</flt> <flt>2.7095699e+01</flt>
<flt>2.3868204e+01</flt> <flt>8.7506282e-01</flt> <flt>1.8605861e+01</flt>
<flt>2.1900672e+01</flt> <flt>8.6273993e-01</flt> <flt>1.0191212e+01</flt>
<flt>2.3562231e+01</flt> <flt>8.2942503e-01</flt> <flt>1.3234349e+01</flt>
<flt>2.7522275e+01</flt> <flt>8.2942503e-01</flt> <flt>4.3364672e+00</flt>
<flt>2.3399553e+01</flt> <flt>8.2942503e-01</flt> <flt>-1.3431387e+00</flt>
<flt>2.3667184e+01</flt> <flt>8.1135426e-01</flt> <flt>-1.8087691e+00</flt>
<flt>2.1037179e+01</flt> <flt>9.7267883e-01</flt> <flt>4.9640777e+00</flt>
<flt>2.7929073e+00</flt> <flt>1.7265171e-01</flt> <flt>1.7382842e+00</flt>
<flt>2.5607251e+00</flt> <flt>4.4780217e-01</flt> <flt>2.2201161e+00</flt>
<flt>2.9281730e+00</flt> <flt>1.6236198e-01</flt> <flt>1.6598461e+00</flt>
<flt>3.0642183e+00</flt> <flt>3.6091650e-01</flt> <flt>1.2033013e+00</flt>
<flt>3.6626166e+00</flt> <flt>3.5176194e-01</flt> <flt>8.5137501e-01</flt>
<flt>2.7646153e+00</flt> <flt>3.5756018e-01</flt> <flt>9.0806606e-01</flt>
<flt>2.1034338e+00</flt> <flt>3.6432538e-01</flt> <flt>7.6142628e-01</flt>
<flt>1.7201625e+00</flt> <flt>1.7317417e-01</flt> <flt>8.7371842e-01</flt>
<flt>1.3286000e+00</flt> <flt>5.0191896e-02</flt> <flt>7.6170978e-01</flt>
<flt>1.7204749e+00</flt> <flt>1.7317417e-01</flt> <flt>1.0242365e+00</flt>
<flt>8.7691591e-01</flt> <flt>-5.9900870e-02</flt> <flt>2.7400447e+01</flt>
<flt>1.8495138e+01</flt> <flt>8.7506282e-01</flt> <flt>9.3449885e+00</flt>
<flt>4.6799114e+00</flt> <flt>1.7361159e-01</flt> <flt>9.3722610e+00</flt>
<flt>4.2610986e+00</flt> <flt>1.7361159e-01</flt> <flt>1.1455744e+00</flt>
<flt>3.7434478e+00</flt> <flt>3.5176194e-01</flt> <flt>6.0418082e+00</flt>
<flt>3.6740809e+01</flt> <flt>-3.0152844e+01</flt> <flt>1.3863853e+00</flt>
<flt>2.9946345e+01</flt> <flt>-1.8972734e+01</flt> <flt>-3.4930667e+00</flt>
<flt>2.7436393e+01</flt> <flt>-5.0364506e+00</flt> <flt>-7.4429452e-03</flt>
<flt>5.2020823e+01</flt> <flt>3.2816781e+02</flt> <flt>3.0399359e+02</flt>
<flt>2.3410007e+02</flt> <flt>1.9165076e+02</flt> <flt>1.0989890e+02</flt>
<flt>8.5433825e+01</flt> <flt>7.9495941e+01</flt> <flt>7.4912013e+01</flt>
<flt>4.4834148e+01</flt> <flt>-5.9323958e-02</flt> <flt>-3.4220593e+01</flt>
<flt>-4.6089228e+01</flt> <flt>-5.5546092e+01</flt> <flt>-3.6198652e+01</flt>
<flt>7.3300524e+02</flt> <flt>9.4230891e+02</flt> <flt>9.4127326e+02</flt>
<flt>9.3791354e+02</flt> <flt>9.3080526e+02</flt> <flt>9.2488084e+02</flt>
<flt>9.2317578e+02</flt> <flt>1.1606559e+03</flt> <flt>1.1639657e+01</flt>
<flt>-5.9850116e+02</flt> <flt>-1.0649973e+03</flt> <flt>6.0193940e+01</flt>
<flt>-1.8774475e+00</flt> <flt>8.3394831e-01</flt> <flt>5.4203739e+00</flt>
<flt>-1.8773737e+00</flt> <flt>8.3402048e-01</flt> <flt>5.4203739e+00</flt>
<flt>-1.9068103e+00</flt> <flt>7.9840583e-01</flt> <flt>5.4324100e+00</flt>
<flt>-1.9816582e+00</flt> <flt>7.6574161e-01</flt> <flt>5.4765569e+00</flt>
<flt>-1.9547125e+00</flt> <flt>8.0080612e-01</flt> <flt>5.4765569e+00</flt>
<flt>-2.0334995e+00</flt> <flt>7.6430116e-01</flt> <flt>5.4765569e+00</flt>
<flt>-2.0956253e+00</flt> <flt>7.3709227e-01</flt> <flt>5.5073263e+00</flt>
<flt>-2.1045039e+00</flt> <flt>7.0913944e-01</flt> <flt>5.5070750e+00</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.8773675e+00</flt> <flt>8.3391101e-01</flt> <flt>5.4203739e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.1057703e+01</flt> <flt>-2.5224546e+01</flt> <flt>6.0874211e+01</flt>
<flt>-7.3695612e+00</flt> <flt>-1.5247142e+01</flt> <flt>4.3576927e+01</flt>
<flt>1.3343190e+00</flt> <flt>-1.0743549e+01</flt> <flt>1.6687405e+01</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-1.9400419e+00</flt> <flt>1.9108367e-02</flt> <flt>4.3880195e+00</flt>
<flt>8.1894275e+00</flt> <flt>9.4020514e+00</flt> <flt>-3.1517158e+02</flt>
<flt>7.7553588e+02</flt> <flt>1.3673130e+03</flt> <flt>1.7323981e+03</flt>
<flt>1.4992409e+02</flt> <flt>4.2303474e+01</flt> <flt>-1.0052091e+00</flt>
<flt>1.6791539e+02</flt> <flt>5.9912336e+01</flt> <flt>-1.0052091e+00</flt>
<flt>1.2553428e+02</flt> <flt>4.9957659e+01</flt> <flt>-1.0087141e+00</flt>
<flt>8.3230506e+01</flt> <flt>5.8107861e+01</flt> <flt>-1.0112302e+00</flt>
<flt>9.8535091e+01</flt> <flt>7.8023769e+01</flt> <flt>-1.0112302e+00</flt>
<flt>5.3785741e+01</flt> <flt>5.7289715e+01</flt> <flt>-1.0112302e+00</flt>
<flt>2.5148134e+01</flt> <flt>5.8514708e+01</flt> <flt>-1.0075874e+00</flt>
<flt>2.2374009e+01</flt> <flt>4.5350210e+01</flt> <flt>-8.1066544e-01</flt>
<flt>5.0869714e+01</flt> <flt>-3.1856671e+01</flt> <flt>5.3792435e-01</flt>
<flt>2.2679643e+01</flt> <flt>-2.8869501e+01</flt> <flt>-5.6423110e-01</flt>
<flt>2.4271390e+01</flt> <flt>-2.3257218e+01</flt> <flt>-3.7366728e-01</flt>
<flt>1.9378446e+01</flt> <flt>-1.7015186e+01</flt> <flt>-1.3225818e+00</flt>
<flt>1.4263763e+01</flt> <flt>-5.4119502e+00</flt> <flt>-1.2535061e+00</flt>
<flt>6.6919604e+00</flt> <flt>-1.4350689e+01</flt> <flt>-1.2885489e+00</flt>
<flt>7.4764608e+00</flt> <flt>-2.3206011e+01</flt> <flt>-1.3366125e+00</flt>
<flt>-5.3064296e-01</flt> <flt>-2.3356759e+01</flt> <flt>-6.6812444e-01</flt>
<flt>-9.3033067e+00</flt> <flt>-1.6469275e+01</flt> <flt>-1.2815500e-01</flt>
<flt>-4.5769623e+00</flt> <flt>-2.7814844e+01</flt> <flt>-6.6812444e-01</flt>
<flt>-1.3591481e+01</flt> <flt>-1.0451706e+01</flt> <flt>4.2793722e-01</flt>
<flt>1.6943040e+02</flt> <flt>3.3201080e+01</flt> <flt>-1.0052091e+00</flt>
<flt>8.4727170e+01</flt> <flt>-2.2766681e+01</flt> <flt>5.5855935e-01</flt>
<flt>8.4920339e+01</flt> <flt>-2.5733101e+01</flt> <flt>5.5855935e-01</flt>
<flt>1.3413640e+01</flt> <flt>-4.2215781e+00</flt> <flt>-1.2535061e+00</flt>
<flt>3.5508986e+01</flt> <flt>3.0019076e+01</flt> <flt>-2.0061552e+00</flt>
<flt>2.3902766e+01</flt> <flt>3.7036216e+01</flt> <flt>-8.6495464e-02</flt>
<flt>2.1220444e+01</flt> <flt>3.9746520e+01</flt> <flt>3.5503838e+00</flt>
<flt>-2.1569581e-01</flt> <flt>1.4590565e+03</flt> <flt>2.3641142e+03</flt>
<flt>2.1531645e+03</flt> <flt>1.9187907e+03</flt> <flt>1.8121417e+03</flt>
<flt>1.5338485e+03</flt> <flt>1.3818050e+03</flt> <flt>1.1707083e+03</flt>
<flt>9.6972091e+02</flt> <flt>8.7418595e+02</flt> <flt>8.4672527e+02</flt>
<flt>8.0606072e+02</flt> <flt>7.0460718e+02</flt> <flt>7.8916948e+02</flt>
<flt>5.4100204e+02</flt> <flt>3.3404891e+03</flt> <flt>4.0332224e+03</flt>
<flt>4.5123853e+03</flt> <flt>4.6626723e+03</flt> <flt>4.6563270e+03</flt>
<flt>4.6514236e+03</flt> <flt>4.6502975e+03</flt> <flt>3.8418832e+03</flt>
<flt>3.7408301e+03</flt> <flt>3.7174673e+03</flt> <flt>3.4894985e+03</flt>
<flt>3.6538626e+01</flt> <flt>-1.2101712e+00</flt> <flt>4.9177323e+01</flt>
<flt>4.3266356e+01</flt> <flt>-1.2101712e+00</flt> <flt>3.2983442e+01</flt>
<flt>3.9453529e+01</flt> <flt>-1.2090142e+00</flt> <flt>1.6822517e+01</flt>
<flt>4.2557723e+01</flt> <flt>-1.2025564e+00</flt> <flt>2.2668669e+01</flt>
<flt>5.0165340e+01</flt> <flt>-1.2025564e+00</flt> <flt>5.5750024e+00</flt>
<flt>4.2245202e+01</flt> <flt>-1.2025564e+00</flt> <flt>-5.3646482e+00</flt>
<flt>4.2706610e+01</flt> <flt>-1.1962239e+00</flt> <flt>-6.4179797e+00</flt>
<flt>3.7675687e+01</flt> <flt>-1.1122587e+00</flt> <flt>1.0219646e+01</flt>
<flt>-7.4495045e-01</flt> <flt>2.5096410e-01</flt> <flt>3.8421230e+00</flt>
<flt>-6.1099844e-01</flt> <flt>3.8086218e-01</flt> <flt>4.5201320e+00</flt>
<flt>3.6704942e-01</flt> <flt>9.6935115e-02</flt> <flt>3.4656820e+00</flt>
<flt>1.1995052e+00</flt> <flt>1.6488043e-01</flt> <flt>2.5087604e+00</flt>
<flt>3.0165351e+00</flt> <flt>1.6641216e-01</flt> <flt>1.4066995e+00</flt>
<flt>1.2561634e+00</flt> <flt>1.6766752e-01</flt> <flt>1.5593422e+00</flt>
<flt>-2.2992894e-01</flt> <flt>1.6775988e-01</flt> <flt>6.5995709e-01</flt>
<flt>-5.7970198e-01</flt> <flt>6.4697255e-02</flt> <flt>-3.3552457e-02</flt>
<flt>-2.7269684e-01</flt> <flt>1.7369455e-02</flt> <flt>2.8001739e-01</flt>
<flt>-9.9830556e-01</flt> <flt>6.4697255e-02</flt> <flt>-2.5995446e-01</flt>
<flt>-1.1693619e-01</flt> <flt>-1.3110185e-02</flt> <flt>4.9756151e+01</flt>
<flt>3.3060919e+01</flt> <flt>-1.2101712e+00</flt> <flt>1.8509216e+01</flt>
<flt>2.1641091e+00</flt> <flt>2.5456455e-01</flt> <flt>1.8558891e+01</flt>
<flt>1.4012610e+00</flt> <flt>2.5456455e-01</flt> <flt>2.3652384e+00</flt>
<flt>3.2174994e+00</flt> <flt>1.6641216e-01</flt> <flt>1.0856158e+00</flt>
<flt>2.5085044e+01</flt> <flt>2.0119812e+00</flt> <flt>-4.7109548e+00</flt>
<flt>3.0307960e+01</flt> <flt>1.5730108e+00</flt> <flt>-6.2181311e+00</flt>
<flt>3.2066935e+01</flt> <flt>3.7224861e+00</flt> <flt>-2.1981166e-02</flt>
<flt>1.9974358e+02</flt> <flt>6.0738763e+02</flt> <flt>5.5371022e+02</flt>
<flt>4.5046234e+02</flt> <flt>3.9344224e+02</flt> <flt>2.7521900e+02</flt>
<flt>2.3089975e+02</flt> <flt>1.9764461e+02</flt> <flt>1.6756949e+02</flt>
<flt>1.2624730e+02</flt> <flt>7.9505477e+01</flt> <flt>4.2625774e+01</flt>
<flt>2.0746589e+01</flt> <flt>1.3275586e+01</flt> <flt>9.1291935e+00</flt>
<flt>1.2113207e+03</flt> <flt>1.5759150e+03</flt> <flt>1.7386955e+03</flt>
<flt>1.7814441e+03</flt> <flt>1.7787267e+03</flt> <flt>1.7767830e+03</flt>
<flt>1.7764613e+03</flt> <flt>1.7195672e+03</flt> <flt>2.0513123e+03</flt>
<flt>2.2527364e+03</flt> <flt>2.2315419e+03</flt> <flt>8.7781365e+00</flt>
<flt>-1.0104383e+00</flt> <flt>-1.2152892e+00</flt> <flt>8.7781365e+00</flt>
<flt>-1.0026010e+00</flt> <flt>-1.2118093e+00</flt> <flt>8.7782065e+00</flt>
<flt>-1.0059476e+00</flt> <flt>-1.2100112e+00</flt> <flt>8.7761227e+00</flt>
<flt>-1.0041211e+00</flt> <flt>-1.2076343e+00</flt> <flt>8.7761227e+00</flt>
<flt>-1.0094617e+00</flt> <flt>-1.2101088e+00</flt> <flt>8.7761227e+00</flt>
<flt>-1.0149138e+00</flt> <flt>-1.2085635e+00</flt> <flt>8.7734765e+00</flt>
<flt>-1.0447624e+00</flt> <flt>-1.2041533e+00</flt> <flt>8.7306256e+00</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.0108786e+00</flt> <flt>-1.2075256e+00</flt> <flt>8.7781365e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.6481353e+00</flt> <flt>6.2657485e-01</flt> <flt>5.4534276e+00</flt>
<flt>-1.4951131e+00</flt> <flt>4.1421464e-01</flt> <flt>6.1356879e+00</flt>
<flt>-1.7488185e+00</flt> <flt>2.7865652e-01</flt> <flt>7.1584424e+00</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-1.9285712e+00</flt> <flt>-1.3551989e+00</flt> <flt>-2.6522976e-01</flt>
<flt>5.5512587e-01</flt> <flt>7.2600478e-01</flt> <flt>-1.2649543e+00</flt>
<flt>-3.6576079e+01</flt> <flt>-6.2256940e+01</flt> <flt>-3.3832113e+01</flt>
<flt>1.9360892e+02</flt> <flt>6.5515996e+01</flt> <flt>-6.5803930e-01</flt>
<flt>1.3940839e+02</flt> <flt>5.8130491e+01</flt> <flt>-1.0160752e+00</flt>
<flt>8.9984667e+01</flt> <flt>6.7655318e+01</flt> <flt>-1.0196623e+00</flt>
<flt>1.0786369e+02</flt> <flt>9.0921343e+01</flt> <flt>-1.0196623e+00</flt>
<flt>5.5586907e+01</flt> <flt>6.6699548e+01</flt> <flt>-1.0196623e+00</flt>
<flt>2.2138161e+01</flt> <flt>6.8130825e+01</flt> <flt>-1.0132299e+00</flt>
<flt>1.8964203e+01</flt> <flt>5.2739011e+01</flt> <flt>-6.8691296e-01</flt>
<flt>5.5283578e+01</flt> <flt>-3.4827924e+01</flt> <flt>6.0369465e-01</flt>
<flt>2.4446542e+01</flt> <flt>-3.1533259e+01</flt> <flt>-6.2045034e-01</flt>
<flt>2.6203048e+01</flt> <flt>-2.5408165e+01</flt> <flt>-4.2861573e-01</flt>
<flt>2.0895069e+01</flt> <flt>-1.8581257e+01</flt> <flt>-1.4872218e+00</flt>
<flt>1.5360147e+01</flt> <flt>-5.9545588e+00</flt> <flt>-1.4091713e+00</flt>
<flt>7.1583471e+00</flt> <flt>-1.5617555e+01</flt> <flt>-1.4480293e+00</flt>
<flt>8.0234321e+00</flt> <flt>-2.5165675e+01</flt> <flt>-1.5016971e+00</flt>
<flt>-6.1586139e-01</flt> <flt>-2.5288289e+01</flt> <flt>-7.5922827e-01</flt>
<flt>-1.0065274e+01</flt> <flt>-1.7814117e+01</flt> <flt>-1.5572078e-01</flt>
<flt>-4.9815094e+00</flt> <flt>-3.0098199e+01</flt> <flt>-7.5922827e-01</flt>
<flt>-1.4670003e+01</flt> <flt>-1.1286388e+01</flt> <flt>4.6723416e-01</flt>
<flt>1.9072558e+02</flt> <flt>3.8533211e+01</flt> <flt>-1.0104383e+00</flt>
<flt>9.2423704e+01</flt> <flt>-2.4879566e+01</flt> <flt>6.2654732e-01</flt>
<flt>9.2635688e+01</flt> <flt>-2.8134923e+01</flt> <flt>6.2654732e-01</flt>
<flt>1.4437969e+01</flt> <flt>-4.6632934e+00</flt> <flt>-1.4091713e+00</flt>
<flt>3.6575581e+01</flt> <flt>3.4709899e+01</flt> <flt>-2.0584684e+00</flt>
<flt>2.2795590e+01</flt> <flt>4.1578247e+01</flt> <flt>9.2964732e-01</flt>
<flt>1.9058914e+01</flt> <flt>4.4231274e+01</flt> <flt>6.7094417e+00</flt>
<flt>-2.2790567e-01</flt> <flt>1.5831207e+03</flt> <flt>2.5986157e+03</flt>
<flt>2.3628878e+03</flt> <flt>2.1005016e+03</flt> <flt>1.9816154e+03</flt>
<flt>1.6726918e+03</flt> <flt>1.5039739e+03</flt> <flt>1.2699349e+03</flt>
<flt>1.0475389e+03</flt> <flt>9.4256041e+02</flt> <flt>9.1354740e+02</flt>
<flt>8.7059979e+02</flt> <flt>7.6073893e+02</flt> <flt>8.4696904e+02</flt>
<flt>5.7907042e+02</flt> <flt>3.7422001e+03</flt> <flt>4.5653536e+03</flt>
<flt>5.1738270e+03</flt> <flt>5.4524128e+03</flt> <flt>5.4419399e+03</flt>
<flt>5.4338542e+03</flt> <flt>5.4320032e+03</flt> <flt>4.2601887e+03</flt>
<flt>4.1110435e+03</flt> <flt>4.0824297e+03</flt> <flt>3.7097634e+03</flt>
<flt>5.7750899e+01</flt> <flt>-1.5753418e+00</flt> <flt>4.6562621e+01</flt>
<flt>4.7452631e+01</flt> <flt>-1.2162188e+00</flt> <flt>2.3433105e+01</flt>
<flt>5.1902229e+01</flt> <flt>-1.2108093e+00</flt> <flt>3.1798964e+01</flt>
<flt>6.2788749e+01</flt> <flt>-1.2108093e+00</flt> <flt>7.3378802e+00</flt>
<flt>5.1455010e+01</flt> <flt>-1.2108093e+00</flt> <flt>-8.3106376e+00</flt>
<flt>5.2118316e+01</flt> <flt>-1.2017464e+00</flt> <flt>-9.7553035e+00</flt>
<flt>4.4907424e+01</flt> <flt>-9.9113680e-01</flt> <flt>1.4539685e+01</flt>
<flt>-3.6530437e+00</flt> <flt>3.1533632e-01</flt> <flt>5.5714632e+00</flt>
<flt>-3.2181320e+00</flt> <flt>3.2583800e-01</flt> <flt>6.4107283e+00</flt>
<flt>-1.7381754e+00</flt> <flt>4.3154706e-02</flt> <flt>4.9500659e+00</flt>
<flt>-3.3327544e-01</flt> <flt>3.7402097e-03</flt> <flt>3.5818381e+00</flt>
<flt>2.4854608e+00</flt> <flt>1.4055993e-02</flt> <flt>1.8631722e+00</flt>
<flt>1.6226943e-02</flt> <flt>1.1577143e-02</flt> <flt>2.0946865e+00</flt>
<flt>-2.1479361e+00</flt> <flt>6.1844823e-03</flt> <flt>5.7655016e-01</flt>
<flt>-2.4701738e+00</flt> <flt>-2.4469977e-02</flt> <flt>-7.7932249e-01</flt>
<flt>-1.5889512e+00</flt> <flt>-9.6103517e-03</flt> <flt>-1.1593024e-01</flt>
<flt>-3.2331232e+00</flt> <flt>-2.4469977e-02</flt> <flt>-1.3155501e+00</flt>
<flt>-9.3387536e-01</flt> <flt>2.5351416e-02</flt> <flt>7.0598665e+01</flt>
<flt>3.8279704e+01</flt> <flt>-1.2152892e+00</flt> <flt>2.6042144e+01</flt>
<flt>9.6137932e-02</flt> <flt>3.2110730e-01</flt> <flt>2.6110234e+01</flt>
<flt>-9.4950463e-01</flt> <flt>3.2110730e-01</flt> <flt>3.3677933e+00</flt>
<flt>2.7851737e+00</flt> <flt>1.4055993e-02</flt> <flt>2.1295384e+00</flt>
<flt>2.9676154e+01</flt> <flt>1.9607800e+00</flt> <flt>-5.7945956e+00</flt>
<flt>3.4753441e+01</flt> <flt>2.5675533e+00</flt> <flt>-8.3337130e+00</flt>
<flt>3.6456356e+01</flt> <flt>6.8143918e+00</flt> <flt>-3.3931478e-02</flt>
<flt>3.2117061e+02</flt> <flt>8.3690428e+02</flt> <flt>7.5897548e+02</flt>
<flt>6.2831055e+02</flt> <flt>5.5931337e+02</flt> <flt>4.1111091e+02</flt>
<flt>3.5047167e+02</flt> <flt>2.9476195e+02</flt> <flt>2.4373326e+02</flt>
<flt>1.9316832e+02</flt> <flt>1.4490716e+02</flt> <flt>1.0579293e+02</flt>
<flt>7.5685142e+01</flt> <flt>6.9846502e+01</flt> <flt>4.6388351e+01</flt>
<flt>1.6044926e+03</flt> <flt>2.0967346e+03</flt> <flt>2.3860768e+03</flt>
<flt>2.5543971e+03</flt> <flt>2.5476398e+03</flt> <flt>2.5425814e+03</flt>
<flt>2.5415502e+03</flt> <flt>2.1289808e+03</flt> <flt>2.4136560e+03</flt>
<flt>2.6099407e+03</flt> <flt>2.4471247e+03</flt> <flt>9.3020844e+00</flt>
<flt>-1.0026010e+00</flt> <flt>-1.2118093e+00</flt> <flt>8.7782065e+00</flt>
<flt>-1.0059476e+00</flt> <flt>-1.2100112e+00</flt> <flt>8.7761227e+00</flt>
<flt>-1.0041211e+00</flt> <flt>-1.2076343e+00</flt> <flt>8.7761227e+00</flt>
<flt>-1.0094617e+00</flt> <flt>-1.2101088e+00</flt> <flt>8.7761227e+00</flt>
<flt>-1.0149138e+00</flt> <flt>-1.2085635e+00</flt> <flt>8.7734765e+00</flt>
<flt>-1.0447624e+00</flt> <flt>-1.2041533e+00</flt> <flt>8.7306256e+00</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.0108786e+00</flt> <flt>-1.2075256e+00</flt> <flt>8.7781365e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.6481353e+00</flt> <flt>6.2657485e-01</flt> <flt>5.4534276e+00</flt>
<flt>-1.4951131e+00</flt> <flt>4.1421464e-01</flt> <flt>6.1356879e+00</flt>
<flt>-1.7488185e+00</flt> <flt>2.7865652e-01</flt> <flt>7.1584424e+00</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-1.9285712e+00</flt> <flt>-1.3551989e+00</flt> <flt>-2.6522976e-01</flt>
<flt>5.5512587e-01</flt> <flt>7.2600478e-01</flt> <flt>-1.2649543e+00</flt>
<flt>-3.6576079e+01</flt> <flt>-6.2256940e+01</flt> <flt>-3.3832113e+01</flt>
<flt>1.0836522e+02</flt> <flt>4.0417100e+01</flt> <flt>-1.5340275e+00</flt>
<flt>7.7489781e+01</flt> <flt>4.6351954e+01</flt> <flt>-1.5307604e+00</flt>
<flt>8.8664424e+01</flt> <flt>6.0893554e+01</flt> <flt>-1.5307604e+00</flt>
<flt>5.5990686e+01</flt> <flt>4.5754584e+01</flt> <flt>-1.5307604e+00</flt>
<flt>3.5060053e+01</flt> <flt>4.6645669e+01</flt> <flt>-1.5335959e+00</flt>
<flt>3.2809446e+01</flt> <flt>3.7076579e+01</flt> <flt>-1.7143249e+00</flt>
<flt>4.4878959e+01</flt> <flt>-2.7823912e+01</flt> <flt>4.4865707e-01</flt>
<flt>2.0281505e+01</flt> <flt>-2.5254095e+01</flt> <flt>-4.8792707e-01</flt>
<flt>2.1649632e+01</flt> <flt>-2.0337826e+01</flt> <flt>-2.9908804e-01</flt>
<flt>1.7319997e+01</flt> <flt>-1.4889624e+01</flt> <flt>-1.0991229e+00</flt>
<flt>1.2775688e+01</flt> <flt>-4.6754902e+00</flt> <flt>-1.0422283e+00</flt>
<flt>6.0589532e+00</flt> <flt>-1.2631224e+01</flt> <flt>-1.0720927e+00</flt>
<flt>6.7340795e+00</flt> <flt>-2.0546241e+01</flt> <flt>-1.1125500e+00</flt>
<flt>-4.1497955e-01</flt> <flt>-2.0735173e+01</flt> <flt>-5.4447301e-01</flt>
<flt>-8.2691203e+00</flt> <flt>-1.4643978e+01</flt> <flt>-9.0741128e-02</flt>
<flt>-4.0278873e+00</flt> <flt>-2.4715742e+01</flt> <flt>-5.4447301e-01</flt>
<flt>-1.2127649e+01</flt> <flt>-9.3188269e+00</flt> <flt>3.7460112e-01</flt>
<flt>1.4057669e+02</flt> <flt>2.5964077e+01</flt> <flt>-1.0026010e+00</flt>
<flt>7.4280986e+01</flt> <flt>-1.9898950e+01</flt> <flt>4.6628211e-01</flt>
<flt>7.4448618e+01</flt> <flt>-2.2473210e+01</flt> <flt>4.6628211e-01</flt>
<flt>1.2023361e+01</flt> <flt>-3.6220564e+00</flt> <flt>-1.0422283e+00</flt>
<flt>3.5433346e+01</flt> <flt>2.4164988e+01</flt> <flt>-1.3937359e+00</flt>
<flt>2.7529593e+01</flt> <flt>3.4478133e+01</flt> <flt>-2.9545917e+00</flt>
<flt>2.7443095e+01</flt> <flt>3.8352272e+01</flt> <flt>-5.1108075e+00</flt>
<flt>-1.9912388e-01</flt> <flt>1.2906692e+03</flt> <flt>2.0458352e+03</flt>
<flt>1.8685157e+03</flt> <flt>1.6721622e+03</flt> <flt>1.5821222e+03</flt>
<flt>1.3454023e+03</flt> <flt>1.2159903e+03</flt> <flt>1.0360322e+03</flt>
<flt>8.6410186e+02</flt> <flt>7.8138415e+02</flt> <flt>7.5603038e+02</flt>
<flt>7.1846454e+02</flt> <flt>6.2842189e+02</flt> <flt>7.1072054e+02</flt>
<flt>4.8933342e+02</flt> <flt>2.7952634e+03</flt> <flt>3.3109830e+03</flt>
<flt>3.6162432e+03</flt> <flt>3.5956476e+03</flt> <flt>3.3918248e+03</flt>
<flt>3.3962370e+03</flt> <flt>3.3972804e+03</flt> <flt>3.5360339e+03</flt>
<flt>3.7167074e+03</flt> <flt>3.7885837e+03</flt> <flt>4.0104127e+03</flt>
<flt>4.9047745e+01</flt> <flt>-2.9173594e+00</flt> <flt>2.0599104e+01</flt>
<flt>5.2849007e+01</flt> <flt>-2.9054889e+00</flt> <flt>2.7768194e+01</flt>
<flt>6.2178168e+01</flt> <flt>-2.9054889e+00</flt> <flt>6.8063649e+00</flt>
<flt>5.2465765e+01</flt> <flt>-2.9054889e+00</flt> <flt>-6.6102667e+00</flt>
<flt>5.3028182e+01</flt> <flt>-2.8955985e+00</flt> <flt>-7.9116974e+00</flt>
<flt>4.6860145e+01</flt> <flt>-2.8068704e+00</flt> <flt>1.2095911e+01</flt>
<flt>-2.0079843e+00</flt> <flt>2.7892204e-01</flt> <flt>4.5932046e+00</flt>
<flt>-1.7433204e+00</flt> <flt>3.5696425e-01</flt> <flt>5.3412498e+00</flt>
<flt>-5.4728515e-01</flt> <flt>7.3577378e-02</flt> <flt>4.1103749e+00</flt>
<flt>5.3379277e-01</flt> <flt>9.4894521e-02</flt> <flt>2.9748161e+00</flt>
<flt>2.7858806e+00</flt> <flt>1.0024131e-01</flt> <flt>1.6049533e+00</flt>
<flt>7.1763812e-01</flt> <flt>9.9874843e-02</flt> <flt>1.7918512e+00</flt>
<flt>-1.0629517e+00</flt> <flt>9.7584968e-02</flt> <flt>6.2373206e-01</flt>
<flt>-1.4007657e+00</flt> <flt>2.5970426e-02</flt> <flt>-3.5745293e-01</flt>
<flt>-8.4436824e-01</flt> <flt>5.6516711e-03</flt> <flt>1.0805067e-01</flt>
<flt>-1.9689245e+00</flt> <flt>2.5970426e-02</flt> <flt>-7.1841741e-01</flt>
<flt>-4.7174662e-01</flt> <flt>3.5943352e-03</flt> <flt>5.8818704e+01</flt>
<flt>3.5318624e+01</flt> <flt>-1.2118093e+00</flt> <flt>2.1780893e+01</flt>
<flt>1.2659544e+00</flt> <flt>2.8346519e-01</flt> <flt>2.1838567e+01</flt>
<flt>3.8028393e-01</flt> <flt>2.8346519e-01</flt> <flt>2.8006649e+00</flt>
<flt>3.0297331e+00</flt> <flt>1.0024131e-01</flt> <flt>1.7770776e+00</flt>
<flt>2.8626846e+01</flt> <flt>2.8792011e+00</flt> <flt>-5.5305185e+00</flt>
<flt>3.6187939e+01</flt> <flt>1.5873975e+00</flt> <flt>-7.4527489e+00</flt>
<flt>3.8659107e+01</flt> <flt>4.3052111e+00</flt> <flt>-2.7171388e-02</flt>
<flt>2.5248138e+02</flt> <flt>7.0707057e+02</flt> <flt>6.4286038e+02</flt>
<flt>5.2770481e+02</flt> <flt>4.6548286e+02</flt> <flt>3.3423914e+02</flt>
<flt>2.8283185e+02</flt> <flt>2.3982430e+02</flt> <flt>2.0064870e+02</flt>
<flt>1.5531222e+02</flt> <flt>1.0791053e+02</flt> <flt>7.0060331e+01</flt>
<flt>4.4607327e+01</flt> <flt>3.7845287e+01</flt> <flt>2.5311473e+01</flt>
<flt>1.3820819e+03</flt> <flt>1.8021157e+03</flt> <flt>2.0200658e+03</flt>
<flt>2.1180921e+03</flt> <flt>2.1808149e+03</flt> <flt>2.1788551e+03</flt>
<flt>2.1786210e+03</flt> <flt>2.1057040e+03</flt> <flt>2.7090978e+03</flt>
<flt>3.0645651e+03</flt> <flt>3.0932241e+03</flt> <flt>9.6737883e+00</flt>
<flt>-1.5197492e+00</flt> <flt>-2.9160308e+00</flt> <flt>9.6697730e+00</flt>
<flt>-1.5245845e+00</flt> <flt>-2.9223229e+00</flt> <flt>9.6697730e+00</flt>
<flt>-1.5104465e+00</flt> <flt>-2.9157723e+00</flt> <flt>9.6697730e+00</flt>
<flt>-1.5015926e+00</flt> <flt>-2.9132391e+00</flt> <flt>9.6665340e+00</flt>
<flt>-1.5132268e+00</flt> <flt>-2.9061367e+00</flt> <flt>9.6481313e+00</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.0166951e+00</flt> <flt>-1.2052900e+00</flt> <flt>8.7782065e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.8082344e+00</flt> <flt>2.2560854e-01</flt> <flt>5.2257875e+00</flt>
<flt>-1.5922511e+00</flt> <flt>-8.1712171e-01</flt> <flt>6.4794961e+00</flt>
<flt>-2.0093064e+00</flt> <flt>-1.2317210e+00</flt> <flt>8.0172100e+00</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.0842498e+00</flt> <flt>-1.9077208e+00</flt> <flt>-1.6309872e+00</flt>
<flt>-1.4695536e+00</flt> <flt>-1.4743407e+00</flt> <flt>-6.9833996e+01</flt>
<flt>-1.9128788e+02</flt> <flt>-2.6122676e+02</flt> <flt>-2.7693686e+02</flt>
<flt>7.1188861e+01</flt> <flt>2.3040181e+01</flt> <flt>-2.5969556e+00</flt>
<flt>7.3570505e+01</flt> <flt>2.6139422e+01</flt> <flt>-2.5969556e+00</flt>
<flt>6.6606775e+01</flt> <flt>2.2912865e+01</flt> <flt>-2.5969556e+00</flt>
<flt>6.2075391e+01</flt> <flt>2.3092924e+01</flt> <flt>-2.6171198e+00</flt>
<flt>6.0834468e+01</flt> <flt>2.1199018e+01</flt> <flt>-3.7530353e+00</flt>
<flt>3.4477282e+01</flt> <flt>-2.0821881e+01</flt> <flt>2.9366333e-01</flt>
<flt>1.6117644e+01</flt> <flt>-1.8976706e+01</flt> <flt>-3.5544127e-01</flt>
<flt>1.7097503e+01</flt> <flt>-1.5268920e+01</flt> <flt>-1.6959696e-01</flt>
<flt>1.3745936e+01</flt> <flt>-1.1199035e+01</flt> <flt>-7.1113362e-01</flt>
<flt>1.0191959e+01</flt> <flt>-3.3967834e+00</flt> <flt>-6.7538909e-01</flt>
<flt>4.9598701e+00</flt> <flt>-9.6457376e+00</flt> <flt>-6.9626232e-01</flt>
<flt>5.4450915e+00</flt> <flt>-1.5928113e+01</flt> <flt>-7.2351297e-01</flt>
<flt>-2.1415450e-01</flt> <flt>-1.6183344e+01</flt> <flt>-3.2977846e-01</flt>
<flt>-6.4734746e+00</flt> <flt>-1.1474735e+01</flt> <flt>-2.5779849e-02</flt>
<flt>-3.0745349e+00</flt> <flt>-1.9334806e+01</flt> <flt>-3.2977846e-01</flt>
<flt>-9.5860130e+00</flt> <flt>-7.3518220e+00</flt> <flt>2.8199428e-01</flt>
<flt>9.0553417e+01</flt> <flt>1.3405364e+01</flt> <flt>-1.0059476e+00</flt>
<flt>5.6143398e+01</flt> <flt>-1.4919743e+01</flt> <flt>3.0606221e-01</flt>
<flt>5.6266690e+01</flt> <flt>-1.6813097e+01</flt> <flt>3.0606221e-01</flt>
<flt>9.6094351e+00</flt> <flt>-2.5811138e+00</flt> <flt>-6.7538909e-01</flt>
<flt>3.7438826e+01</flt> <flt>1.3669458e+01</flt> <flt>-1.3056500e-01</flt>
<flt>3.7712208e+01</flt> <flt>3.3123184e+01</flt> <flt>-1.0299537e+01</flt>
<flt>4.4163119e+01</flt> <flt>4.0316068e+01</flt> <flt>-2.7403739e+01</flt>
<flt>-1.7035023e-01</flt> <flt>9.9830037e+02</flt> <flt>1.4932109e+03</flt>
<flt>1.3742834e+03</flt> <flt>1.2439439e+03</flt> <flt>1.1827421e+03</flt>
<flt>1.0182053e+03</flt> <flt>9.2808810e+02</flt> <flt>8.0219557e+02</flt>
<flt>6.8071671e+02</flt> <flt>6.2025347e+02</flt> <flt>5.9855790e+02</flt>
<flt>5.6637232e+02</flt> <flt>4.9614227e+02</flt> <flt>5.7451055e+02</flt>
<flt>3.9962179e+02</flt> <flt>1.8485944e+03</flt> <flt>2.0569672e+03</flt>
<flt>2.0628237e+03</flt> <flt>1.7504257e+03</flt> <flt>1.0596001e+03</flt>
<flt>7.2383750e+02</flt> <flt>7.3033789e+02</flt> <flt>3.2866824e+03</flt>
<flt>4.0983075e+03</flt> <flt>4.3649095e+03</flt> <flt>5.7086844e+03</flt>
<flt>6.3937859e+01</flt> <flt>-8.5805171e+00</flt> <flt>3.1915743e+01</flt>
<flt>7.5487656e+01</flt> <flt>-8.5805171e+00</flt> <flt>5.9643312e+00</flt>
<flt>6.3463393e+01</flt> <flt>-8.5805171e+00</flt> <flt>-1.0639191e+01</flt>
<flt>6.4158162e+01</flt> <flt>-8.5634026e+00</flt> <flt>-1.2167227e+01</flt>
<flt>5.6505543e+01</flt> <flt>-8.3331950e+00</flt> <flt>1.4098098e+01</flt>
<flt>-3.3557836e+00</flt> <flt>3.0875630e-01</flt> <flt>5.3946931e+00</flt>
<flt>-2.9516355e+00</flt> <flt>3.3146247e-01</flt> <flt>6.2174749e+00</flt>
<flt>-1.5229831e+00</flt> <flt>4.8652043e-02</flt> <flt>4.7983349e+00</flt>
<flt>-1.7659734e-01</flt> <flt>2.0211675e-02</flt> <flt>3.4721500e+00</flt>
<flt>2.5397462e+00</flt> <flt>2.9629569e-02</flt> <flt>1.8165124e+00</flt>
<flt>1.4297103e-01</flt> <flt>2.7532423e-02</flt> <flt>2.0399645e+00</flt>
<flt>-1.9518808e+00</flt> <flt>2.2700432e-02</flt> <flt>5.8507587e-01</flt>
<flt>-2.2769332e+00</flt> <flt>-1.5355462e-02</flt> <flt>-7.0309121e-01</flt>
<flt>-1.4544060e+00</flt> <flt>-6.8525239e-03</flt> <flt>-7.5457175e-02</flt>
<flt>-3.0046842e+00</flt> <flt>-1.5355462e-02</flt> <flt>-1.2076490e+00</flt>
<flt>-8.5036929e-01</flt> <flt>2.1419939e-02</flt> <flt>6.8459284e+01</flt>
<flt>3.7727351e+01</flt> <flt>-1.2100112e+00</flt> <flt>2.5272141e+01</flt>
<flt>3.0752225e-01</flt> <flt>3.1430542e-01</flt> <flt>2.5338349e+01</flt>
<flt>-7.0921356e-01</flt> <flt>3.1430542e-01</flt> <flt>3.2653139e+00</flt>
<flt>2.8293652e+00</flt> <flt>2.9629569e-02</flt> <flt>1.7738877e+00</flt>
<flt>3.1955850e+01</flt> <flt>3.2123541e+00</flt> <flt>-7.3046827e+00</flt>
<flt>4.0435681e+01</flt> <flt>1.1624024e+00</flt> <flt>-9.6420728e+00</flt>
<flt>4.3244549e+01</flt> <flt>3.9781374e+00</flt> <flt>-3.2709939e-02</flt>
<flt>3.0875855e+02</flt> <flt>8.1344350e+02</flt> <flt>7.3799363e+02</flt>
<flt>6.1013122e+02</flt> <flt>5.4235832e+02</flt> <flt>3.9722028e+02</flt>
<flt>3.3824924e+02</flt> <flt>2.8483479e+02</flt> <flt>2.3594793e+02</flt>
<flt>1.8632777e+02</flt> <flt>1.3822192e+02</flt> <flt>9.9336093e+01</flt>
<flt>7.0069421e+01</flt> <flt>6.4063924e+01</flt> <flt>4.2579787e+01</flt>
<flt>1.5643033e+03</flt> <flt>2.0434973e+03</flt> <flt>2.3193320e+03</flt>
<flt>2.4743430e+03</flt> <flt>2.6325343e+03</flt> <flt>2.6974919e+03</flt>
<flt>2.6966207e+03</flt> <flt>2.3561425e+03</flt> <flt>3.1151666e+03</flt>
<flt>3.5802179e+03</flt> <flt>3.5058219e+03</flt> <flt>1.7888334e+01</flt>
<flt>-2.6064735e+00</flt> <flt>-8.5929029e+00</flt> <flt>1.7888334e+01</flt>
<flt>-2.5786437e+00</flt> <flt>-8.5800083e+00</flt> <flt>1.7888334e+01</flt>
<flt>-2.5593085e+00</flt> <flt>-8.5730908e+00</flt> <flt>1.7880232e+01</flt>
<flt>-2.5702483e+00</flt> <flt>-8.5610460e+00</flt> <flt>1.7860821e+01</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.0203724e+00</flt> <flt>-1.1982903e+00</flt> <flt>8.7761227e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-2.0422007e+00</flt> <flt>-5.8943522e-01</flt> <flt>5.0833220e+00</flt>
<flt>-1.8708273e+00</flt> <flt>-3.6249922e+00</flt> <flt>8.9477583e+00</flt>
<flt>-3.4781906e+00</flt> <flt>-4.8860808e+00</flt> <flt>1.4358795e+01</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.1001515e+00</flt> <flt>-2.1852923e+00</flt> <flt>-2.5134130e+00</flt>
<flt>-2.8927414e+00</flt> <flt>-3.0802951e+00</flt> <flt>-1.9443706e+02</flt>
<flt>-5.0165244e+02</flt> <flt>-6.7311601e+02</flt> <flt>-7.4645464e+02</flt>
<flt>9.5462651e+01</flt> <flt>2.7871483e+01</flt> <flt>2.8000501e+00</flt>
<flt>6.2525128e+01</flt> <flt>3.1608838e+01</flt> <flt>-2.6064735e+00</flt>
<flt>5.1728260e+01</flt> <flt>3.2060329e+01</flt> <flt>-2.6197541e+00</flt>
<flt>5.0102427e+01</flt> <flt>2.7233847e+01</flt> <flt>-3.3894714e+00</flt>
<flt>3.8241086e+01</flt> <flt>-2.3355537e+01</flt> <flt>3.4974717e-01</flt>
<flt>1.7624320e+01</flt> <flt>-2.1248153e+01</flt> <flt>-4.0338070e-01</flt>
<flt>1.8744672e+01</flt> <flt>-1.7103083e+01</flt> <flt>-2.1645277e-01</flt>
<flt>1.5039195e+01</flt> <flt>-1.2534459e+01</flt> <flt>-8.5152590e-01</flt>
<flt>1.1126870e+01</flt> <flt>-3.8594781e+00</flt> <flt>-8.0812832e-01</flt>
<flt>5.3575687e+00</flt> <flt>-1.0726024e+01</flt> <flt>-8.3225496e-01</flt>
<flt>5.9115065e+00</flt> <flt>-1.7599164e+01</flt> <flt>-8.6428440e-01</flt>
<flt>-2.8682221e-01</flt> <flt>-1.7830404e+01</flt> <flt>-4.0746479e-01</flt>
<flt>-7.1232215e+00</flt> <flt>-1.2621512e+01</flt> <flt>-4.9285816e-02</flt>
<flt>-3.4195015e+00</flt> <flt>-2.1281875e+01</flt> <flt>-4.0746479e-01</flt>
<flt>-1.0505693e+01</flt> <flt>-8.0635745e+00</flt> <flt>3.1550368e-01</flt>
<flt>1.0864922e+02</flt> <flt>1.7949026e+01</flt> <flt>-1.0041211e+00</flt>
<flt>6.2706408e+01</flt> <flt>-1.6721449e+01</flt> <flt>3.6403711e-01</flt>
<flt>6.2845745e+01</flt> <flt>-1.8861185e+01</flt> <flt>3.6403711e-01</flt>
<flt>1.0482904e+01</flt> <flt>-2.9577745e+00</flt> <flt>-8.0812832e-01</flt>
<flt>3.6581411e+01</flt> <flt>1.7504047e+01</flt> <flt>-6.0933793e-01</flt>
<flt>3.3794554e+01</flt> <flt>3.3488847e+01</flt> <flt>-7.6106534e+00</flt>
<flt>3.7809743e+01</flt> <flt>3.9427507e+01</flt> <flt>-1.9185707e+01</flt>
<flt>-1.8076185e-01</flt> <flt>1.1040928e+03</flt> <flt>1.6931757e+03</flt>
<flt>1.5531193e+03</flt> <flt>1.3988929e+03</flt> <flt>1.3272561e+03</flt>
<flt>1.1366001e+03</flt> <flt>1.0322643e+03</flt> <flt>8.8680837e+02</flt>
<flt>7.4707386e+02</flt> <flt>6.7855793e+02</flt> <flt>6.5553866e+02</flt>
<flt>6.2140625e+02</flt> <flt>5.4400710e+02</flt> <flt>6.2379756e+02</flt>
<flt>4.3208357e+02</flt> <flt>2.1911426e+03</flt> <flt>2.5107276e+03</flt>
<flt>2.6247529e+03</flt> <flt>2.4176222e+03</flt> <flt>1.9023949e+03</flt>
<flt>1.7448509e+03</flt> <flt>1.7492686e+03</flt> <flt>3.3613056e+03</flt>
<flt>3.9399023e+03</flt> <flt>4.1366745e+03</flt> <flt>5.0531995e+03</flt>
<flt>1.0274159e+02</flt> <flt>-1.2747602e+01</flt> <flt>6.5287128e-01</flt>
<flt>7.4779492e+01</flt> <flt>-8.5929029e+00</flt> <flt>-2.4103945e+01</flt>
<flt>7.5827475e+01</flt> <flt>-8.5668308e+00</flt> <flt>-2.6132867e+01</flt>
<flt>6.4358685e+01</flt> <flt>-7.8600881e+00</flt> <flt>1.8995948e+01</flt>
<flt>-6.6528381e+00</flt> <flt>3.8173838e-01</flt> <flt>7.3553348e+00</flt>
<flt>-5.9074765e+00</flt> <flt>2.6907873e-01</flt> <flt>8.3609409e+00</flt>
<flt>-3.9097845e+00</flt> <flt>-1.2321565e-02</flt> <flt>6.4812571e+00</flt>
<flt>-1.9143894e+00</flt> <flt>-1.6248126e-01</flt> <flt>4.6887534e+00</flt>
<flt>1.9376401e+00</flt> <flt>-1.4310443e-01</flt> <flt>2.3340389e+00</flt>
<flt>-1.2628085e+00</flt> <flt>-1.4943525e-01</flt> <flt>2.6469118e+00</flt>
<flt>-4.1264240e+00</flt> <flt>-1.6048589e-01</flt> <flt>4.9051315e-01</flt>
<flt>-4.4202581e+00</flt> <flt>-1.1644893e-01</flt> <flt>-1.5486090e+00</flt>
<flt>-2.9467110e+00</flt> <flt>-3.7440915e-02</flt> <flt>-5.2436331e-01</flt>
<flt>-5.5384116e+00</flt> <flt>-1.1644893e-01</flt> <flt>-2.4044319e+00</flt>
<flt>-1.7765751e+00</flt> <flt>6.5025830e-02</flt> <flt>9.2007413e+01</flt>
<flt>4.3640033e+01</flt> <flt>-1.2076343e+00</flt> <flt>3.3812608e+01</flt>
<flt>-2.0370427e+00</flt> <flt>3.8974834e-01</flt> <flt>3.3899694e+01</flt>
<flt>-3.3743972e+00</flt> <flt>3.8974834e-01</flt> <flt>4.4019618e+00</flt>
<flt>2.3392154e+00</flt> <flt>-1.4310443e-01</flt> <flt>6.5813048e-01</flt>
<flt>3.6945813e+01</flt> <flt>2.5893253e+00</flt> <flt>-1.2402739e+01</flt>
<flt>4.0911520e+01</flt> <flt>4.6614559e+00</flt> <flt>-1.7909741e+01</flt>
<flt>4.2088262e+01</flt> <flt>1.4672289e+01</flt> <flt>-4.6258620e-02</flt>
<flt>4.4642661e+02</flt> <flt>1.0736583e+03</flt> <flt>9.7071338e+02</flt>
<flt>8.1176686e+02</flt> <flt>7.3041492e+02</flt> <flt>5.5128792e+02</flt>
<flt>4.7381407e+02</flt> <flt>3.9494170e+02</flt> <flt>3.2229871e+02</flt>
<flt>2.6219956e+02</flt> <flt>2.1237117e+02</flt> <flt>1.7095193e+02</flt>
<flt>1.3235608e+02</flt> <flt>1.2820128e+02</flt> <flt>8.4822406e+01</flt>
<flt>2.0100624e+03</flt> <flt>2.6339772e+03</flt> <flt>3.0505722e+03</flt>
<flt>3.3425680e+03</flt> <flt>3.7292658e+03</flt> <flt>4.0261400e+03</flt>
<flt>4.0225586e+03</flt> <flt>2.4532499e+03</flt> <flt>2.9090334e+03</flt>
<flt>3.2832149e+03</flt> <flt>2.6528373e+03</flt> <flt>2.1094347e+01</flt>
<flt>-2.5786437e+00</flt> <flt>-8.5800083e+00</flt> <flt>1.7888334e+01</flt>
<flt>-2.5593085e+00</flt> <flt>-8.5730908e+00</flt> <flt>1.7880232e+01</flt>
<flt>-2.5702483e+00</flt> <flt>-8.5610460e+00</flt> <flt>1.7860821e+01</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.0203724e+00</flt> <flt>-1.1982903e+00</flt> <flt>8.7761227e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-2.0422007e+00</flt> <flt>-5.8943522e-01</flt> <flt>5.0833220e+00</flt>
<flt>-1.8708273e+00</flt> <flt>-3.6249922e+00</flt> <flt>8.9477583e+00</flt>
<flt>-3.4781906e+00</flt> <flt>-4.8860808e+00</flt> <flt>1.4358795e+01</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.1001515e+00</flt> <flt>-2.1852923e+00</flt> <flt>-2.5134130e+00</flt>
<flt>-2.8927414e+00</flt> <flt>-3.0802951e+00</flt> <flt>-1.9443706e+02</flt>
<flt>-5.0165244e+02</flt> <flt>-6.7311601e+02</flt> <flt>-7.4645464e+02</flt>
<flt>7.6081706e+01</flt> <flt>5.5329547e+00</flt> <flt>-2.2234275e+00</flt>
<flt>8.1982419e+01</flt> <flt>5.8403751e+00</flt> <flt>-2.6120514e+00</flt>
<flt>8.1482033e+01</flt> <flt>9.5885041e+00</flt> <flt>-4.4525023e+00</flt>
<flt>2.7236034e+01</flt> <flt>-1.5947336e+01</flt> <flt>1.8576264e-01</flt>
<flt>1.3218924e+01</flt> <flt>-1.4606630e+01</flt> <flt>-2.6320975e-01</flt>
<flt>1.3928486e+01</flt> <flt>-1.1740143e+01</flt> <flt>-7.9450254e-02</flt>
<flt>1.1257812e+01</flt> <flt>-8.6297882e+00</flt> <flt>-4.4103042e-01</flt>
<flt>8.3932660e+00</flt> <flt>-2.5065967e+00</flt> <flt>-4.2000972e-01</flt>
<flt>4.1947306e+00</flt> <flt>-7.5673565e+00</flt> <flt>-4.3462366e-01</flt>
<flt>4.5477476e+00</flt> <flt>-1.2713150e+01</flt> <flt>-4.5268031e-01</flt>
<flt>-7.4347822e-02</flt> <flt>-1.3014535e+01</flt> <flt>-1.8031637e-01</flt>
<flt>-5.2234150e+00</flt> <flt>-9.2684294e+00</flt> <flt>1.9443697e-02</flt>
<flt>-2.4108476e+00</flt> <flt>-1.5588805e+01</flt> <flt>-1.8031637e-01</flt>
<flt>-7.8166238e+00</flt> <flt>-5.9824688e+00</flt> <flt>2.1752495e-01</flt>
<flt>5.5738578e+01</flt> <flt>4.6637335e+00</flt> <flt>-1.0094617e+00</flt>
<flt>4.3516706e+01</flt> <flt>-1.1453410e+01</flt> <flt>1.9452328e-01</flt>
<flt>4.3609131e+01</flt> <flt>-1.2872744e+01</flt> <flt>1.9452328e-01</flt>
<flt>7.9289528e+00</flt> <flt>-1.8564495e+00</flt> <flt>-4.2000972e-01</flt>
<flt>3.9088423e+01</flt> <flt>6.2920250e+00</flt> <flt>7.9055474e-01</flt>
<flt>4.5249452e+01</flt> <flt>3.2419677e+01</flt> <flt>-1.5472729e+01</flt>
<flt>5.6386491e+01</flt> <flt>4.2025586e+01</flt> <flt>-4.3214557e+01</flt>
<flt>-1.5031912e-01</flt> <flt>7.9476441e+02</flt> <flt>1.1084952e+03</flt>
<flt>1.0302178e+03</flt> <flt>9.4583474e+02</flt> <flt>9.0470891e+02</flt>
<flt>7.9042326e+02</flt> <flt>7.2766166e+02</flt> <flt>6.3940750e+02</flt>
<flt>5.5305102e+02</flt> <flt>5.0808047e+02</flt> <flt>4.8893161e+02</flt>
<flt>4.6049155e+02</flt> <flt>4.0405428e+02</flt> <flt>4.7968639e+02</flt>
<flt>3.3716799e+02</flt> <flt>1.1895598e+03</flt> <flt>1.1839695e+03</flt>
<flt>9.8171828e+02</flt> <flt>4.6679459e+02</flt> <flt>-5.6186758e+02</flt>
<flt>-1.2405084e+03</flt> <flt>-1.2300010e+03</flt> <flt>3.1431135e+03</flt>
<flt>4.4030660e+03</flt> <flt>4.8040148e+03</flt> <flt>6.9697834e+03</flt>
<flt>8.7980478e+01</flt> <flt>-2.1364102e+01</flt> <flt>-1.0086058e+01</flt>
<flt>6.3678786e+01</flt> <flt>-8.5632618e+00</flt> <flt>-1.1593518e+01</flt>
<flt>5.6182935e+01</flt> <flt>-8.3526302e+00</flt> <flt>1.3896894e+01</flt>
<flt>-3.2203404e+00</flt> <flt>3.0575820e-01</flt> <flt>5.3141499e+00</flt>
<flt>-2.8302094e+00</flt> <flt>3.3402520e-01</flt> <flt>6.1294212e+00</flt>
<flt>-1.4249332e+00</flt> <flt>5.1156842e-02</flt> <flt>4.7292004e+00</flt>
<flt>-1.0520877e-01</flt> <flt>2.7716709e-02</flt> <flt>3.4221719e+00</flt>
<flt>2.5644808e+00</flt> <flt>3.6725488e-02</flt> <flt>1.7952524e+00</flt>
<flt>2.0072051e-01</flt> <flt>3.4802262e-02</flt> <flt>2.0150311e+00</flt>
<flt>-1.8625505e+00</flt> <flt>3.0225733e-02</flt> <flt>5.8896051e-01</flt>
<flt>-2.1888853e+00</flt> <flt>-1.1202538e-02</flt> <flt>-6.6835730e-01</flt>
<flt>-1.3931020e+00</flt> <flt>-5.5959516e-03</flt> <flt>-5.7016093e-02</flt>
<flt>-2.9005985e+00</flt> <flt>-1.1202538e-02</flt> <flt>-1.1584851e+00</flt>
<flt>-8.1232072e-01</flt> <flt>1.9628608e-02</flt> <flt>6.7491926e+01</flt>
<flt>3.7484458e+01</flt> <flt>-1.2101088e+00</flt> <flt>2.4921298e+01</flt>
<flt>4.0383708e-01</flt> <flt>3.1120622e-01</flt> <flt>2.4986649e+01</flt>
<flt>-5.9972771e-01</flt> <flt>3.1120622e-01</flt> <flt>3.2186204e+00</flt>
<flt>2.8495006e+00</flt> <flt>3.6725488e-02</flt> <flt>1.8197231e+00</flt>
<flt>3.1750862e+01</flt> <flt>3.2379481e+00</flt> <flt>-7.0952543e+00</flt>
<flt>4.0416133e+01</flt> <flt>1.0186612e+00</flt> <flt>-9.3024366e+00</flt>
<flt>4.3292049e+01</flt> <flt>3.5388212e+00</flt> <flt>-3.2153358e-02</flt>
<flt>3.0310315e+02</flt> <flt>8.0275386e+02</flt> <flt>7.2843349e+02</flt>
<flt>6.0184802e+02</flt> <flt>5.3463294e+02</flt> <flt>3.9089118e+02</flt>
<flt>3.3268023e+02</flt> <flt>2.8031159e+02</flt> <flt>2.3240064e+02</flt>
<flt>1.8321095e+02</flt> <flt>1.3517587e+02</flt> <flt>9.6394111e+01</flt>
<flt>6.7510682e+01</flt> <flt>6.1429159e+01</flt> <flt>4.0844458e+01</flt>
<flt>1.5459915e+03</flt> <flt>2.0192404e+03</flt> <flt>2.2892926e+03</flt>
<flt>2.4386763e+03</flt> <flt>2.5874805e+03</flt> <flt>2.6429110e+03</flt>
<flt>2.6421511e+03</flt> <flt>2.3521533e+03</flt> <flt>3.1236346e+03</flt>
<flt>3.5924188e+03</flt> <flt>3.5408626e+03</flt> <flt>2.6984276e+01</flt>
<flt>-2.5593085e+00</flt> <flt>-8.5730908e+00</flt> <flt>1.7880232e+01</flt>
<flt>-2.5702483e+00</flt> <flt>-8.5610460e+00</flt> <flt>1.7860821e+01</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.0203724e+00</flt> <flt>-1.1982903e+00</flt> <flt>8.7761227e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-2.0422007e+00</flt> <flt>-5.8943522e-01</flt> <flt>5.0833220e+00</flt>
<flt>-1.8708273e+00</flt> <flt>-3.6249922e+00</flt> <flt>8.9477583e+00</flt>
<flt>-3.4781906e+00</flt> <flt>-4.8860808e+00</flt> <flt>1.4358795e+01</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-2.1001515e+00</flt> <flt>-2.1852923e+00</flt> <flt>-2.5134130e+00</flt>
<flt>-2.8927414e+00</flt> <flt>-3.0802951e+00</flt> <flt>-1.9443706e+02</flt>
<flt>-5.0165244e+02</flt> <flt>-6.7311601e+02</flt> <flt>-7.4645464e+02</flt>
<flt>1.0382128e+02</flt> <flt>-1.0922678e+01</flt> <flt>-2.6345356e+00</flt>
<flt>1.0410745e+02</flt> <flt>-1.0969235e+00</flt> <flt>-5.2494241e+00</flt>
<flt>2.0190160e+01</flt> <flt>-1.1204309e+01</flt> <flt>8.0773176e-02</flt>
<flt>1.0398414e+01</flt> <flt>-1.0354460e+01</flt> <flt>-1.7346669e-01</flt>
<flt>1.0844971e+01</flt> <flt>-8.3065739e+00</flt> <flt>8.2642412e-03</flt>
<flt>8.8368191e+00</flt> <flt>-6.1298615e+00</flt> <flt>-1.7821477e-01</flt>
<flt>6.6431031e+00</flt> <flt>-1.6404279e+00</flt> <flt>-1.7152064e-01</flt>
<flt>3.4502351e+00</flt> <flt>-5.5450513e+00</flt> <flt>-1.8004418e-01</flt>
<flt>3.6746146e+00</flt> <flt>-9.5849286e+00</flt> <flt>-1.8915489e-01</flt>
<flt>6.1686789e-02</flt> <flt>-9.9312232e+00</flt> <flt>-3.4886850e-02</flt>
<flt>-4.0070829e+00</flt> <flt>-7.1216517e+00</flt> <flt>6.3447084e-02</flt>
<flt>-1.7650670e+00</flt> <flt>-1.1943873e+01</flt> <flt>-3.4886850e-02</flt>
<flt>-6.0949738e+00</flt> <flt>-4.6500615e+00</flt> <flt>1.5479505e-01</flt>
<flt>2.1884699e+01</flt> <flt>-3.8418040e+00</flt> <flt>-1.0149138e+00</flt>
<flt>3.1230690e+01</flt> <flt>-8.0806015e+00</flt> <flt>8.5993728e-02</flt>
<flt>3.1293080e+01</flt> <flt>-9.0387046e+00</flt> <flt>8.5993728e-02</flt>
<flt>6.2938110e+00</flt> <flt>-1.1513371e+00</flt> <flt>-1.7152064e-01</flt>
<flt>4.1291815e+01</flt> <flt>-6.8630827e-01</flt> <flt>1.9186224e+00</flt>
<flt>5.3514434e+01</flt> <flt>3.3241343e+01</flt> <flt>-2.1100740e+01</flt>
<flt>6.9695452e+01</flt> <flt>4.5650469e+01</flt> <flt>-6.0368822e+01</flt>
<flt>-1.3082846e-01</flt> <flt>5.9671998e+02</flt> <flt>7.3415928e+02</flt>
<flt>6.9543533e+02</flt> <flt>6.5576878e+02</flt> <flt>6.3417727e+02</flt>
<flt>5.6878696e+02</flt> <flt>5.3264286e+02</flt> <flt>4.8101156e+02</flt>
<flt>4.2882983e+02</flt> <flt>3.9893397e+02</flt> <flt>3.8226310e+02</flt>
<flt>3.5746751e+02</flt> <flt>3.1445088e+02</flt> <flt>3.8742065e+02</flt>
<flt>2.7639924e+02</flt> <flt>5.4830644e+02</flt> <flt>3.3452583e+02</flt>
<flt>-6.9511744e+01</flt> <flt>-7.8007215e+02</flt> <flt>-2.1346531e+03</flt>
<flt>-3.1447364e+03</flt> <flt>-3.3408902e+03</flt> <flt>3.1150385e+03</flt>
<flt>4.9009817e+03</flt> <flt>5.4684118e+03</flt> <flt>8.5438878e+03</flt>
<flt>6.8877285e+01</flt> <flt>-1.2509190e+01</flt> <flt>-1.2465237e+01</flt>
<flt>6.1140303e+01</flt> <flt>-1.2273211e+01</flt> <flt>1.4197828e+01</flt>
<flt>-3.4229184e+00</flt> <flt>3.1024237e-01</flt> <flt>5.4346158e+00</flt>
<flt>-3.0118224e+00</flt> <flt>3.3019221e-01</flt> <flt>6.2611203e+00</flt>
<flt>-1.5715833e+00</flt> <flt>4.7410496e-02</flt> <flt>4.8326026e+00</flt>
<flt>-2.1198235e-01</flt> <flt>1.6491672e-02</flt> <flt>3.4969226e+00</flt>
<flt>2.5274861e+00</flt> <flt>2.6112350e-02</flt> <flt>1.8270503e+00</flt>
<flt>1.1434648e-01</flt> <flt>2.3928998e-02</flt> <flt>2.0523232e+00</flt>
<flt>-1.9961590e+00</flt> <flt>1.8970382e-02</flt> <flt>5.8315038e-01</flt>
<flt>-2.3205757e+00</flt> <flt>-1.7413932e-02</flt> <flt>-7.2030768e-01</flt>
<flt>-1.4847924e+00</flt> <flt>-7.4753664e-03</flt> <flt>-8.4597826e-02</flt>
<flt>-3.0562761e+00</flt> <flt>-1.7413932e-02</flt> <flt>-1.2320180e+00</flt>
<flt>-8.6922874e-01</flt> <flt>2.2307845e-02</flt> <flt>6.8940573e+01</flt>
<flt>3.7841499e+01</flt> <flt>-1.2085635e+00</flt> <flt>2.5446043e+01</flt>
<flt>2.5978210e-01</flt> <flt>3.1584159e-01</flt> <flt>2.5512676e+01</flt>
<flt>-7.6348217e-01</flt> <flt>3.1584159e-01</flt> <flt>3.2884584e+00</flt>
<flt>2.8193848e+00</flt> <flt>2.6112350e-02</flt> <flt>1.8363700e+00</flt>
<flt>3.2941573e+01</flt> <flt>3.5571910e+00</flt> <flt>-7.5843299e+00</flt>
<flt>4.2828392e+01</flt> <flt>1.8070297e-01</flt> <flt>-9.5754604e+00</flt>
<flt>4.6149288e+01</flt> <flt>1.6501364e+00</flt> <flt>-3.2985818e-02</flt>
<flt>3.1156176e+02</flt> <flt>8.1874201e+02</flt> <flt>7.4273228e+02</flt>
<flt>6.1423694e+02</flt> <flt>5.4618753e+02</flt> <flt>4.0035742e+02</flt>
<flt>3.4100962e+02</flt> <flt>2.8707679e+02</flt> <flt>2.3770621e+02</flt>
<flt>1.8787268e+02</flt> <flt>1.3973175e+02</flt> <flt>1.0079434e+02</flt>
<flt>7.1337705e+01</flt> <flt>6.5369892e+01</flt> <flt>4.3439933e+01</flt>
<flt>1.5733798e+03</flt> <flt>2.0555207e+03</flt> <flt>2.3341871e+03</flt>
<flt>2.4921374e+03</flt> <flt>2.6553623e+03</flt> <flt>2.7254053e+03</flt>
<flt>2.7260905e+03</flt> <flt>2.4690118e+03</flt> <flt>3.3929017e+03</flt>
<flt>3.9505143e+03</flt> <flt>3.9121046e+03</flt> <flt>2.5490320e+01</flt>
<flt>-2.6773576e+00</flt> <flt>-1.2496530e+01</flt> <flt>2.5426047e+01</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-1.0137050e+00</flt> <flt>-1.1933692e+00</flt> <flt>8.7734765e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.9970223e+00</flt> <flt>-9.6479936e-01</flt> <flt>5.2279267e+00</flt>
<flt>-1.8774654e+00</flt> <flt>-4.9257907e+00</flt> <flt>1.1039696e+01</flt>
<flt>-4.4584574e+00</flt> <flt>-6.6797050e+00</flt> <flt>1.9713845e+01</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-1.8109315e+00</flt> <flt>-1.4623020e+00</flt> <flt>-9.9569432e-01</flt>
<flt>-8.0064977e-01</flt> <flt>-8.8805507e-01</flt> <flt>-2.2833164e+02</flt>
<flt>-6.1837488e+02</flt> <flt>-8.4074446e+02</flt> <flt>-9.0499179e+02</flt>
<flt>1.2754766e+02</flt> <flt>-7.3077653e+00</flt> <flt>2.7527648e+01</flt>
<flt>1.9474306e+01</flt> <flt>-1.0722422e+01</flt> <flt>7.0106349e-02</flt>
<flt>1.0111853e+01</flt> <flt>-9.9224440e+00</flt> <flt>-1.6434888e-01</flt>
<flt>1.0531689e+01</flt> <flt>-7.9577267e+00</flt> <flt>1.7175948e-02</flt>
<flt>8.5908486e+00</flt> <flt>-5.8758714e+00</flt> <flt>-1.5151296e-01</flt>
<flt>6.4652883e+00</flt> <flt>-1.5524260e+00</flt> <flt>-1.4627439e-01</flt>
<flt>3.3745951e+00</flt> <flt>-5.3395871e+00</flt> <flt>-1.5417915e-01</flt>
<flt>3.5859051e+00</flt> <flt>-9.2671044e+00</flt> <flt>-1.6238097e-01</flt>
<flt>7.5507772e-02</flt> <flt>-9.6179617e+00</flt> <flt>-2.0111353e-02</flt>
<flt>-3.8835047e+00</flt> <flt>-6.9035412e+00</flt> <flt>6.7917786e-02</flt>
<flt>-1.6994563e+00</flt> <flt>-1.1573552e+01</flt> <flt>-2.0111353e-02</flt>
<flt>-5.9200559e+00</flt> <flt>-4.5146902e+00</flt> <flt>1.4842175e-01</flt>
<flt>1.8677072e+01</flt> <flt>-4.6928464e+00</flt> <flt>-1.0447624e+00</flt>
<flt>2.9982443e+01</flt> <flt>-7.7379274e+00</flt> <flt>7.4967232e-02</flt>
<flt>3.0041781e+01</flt> <flt>-8.6491699e+00</flt> <flt>7.4967232e-02</flt>
<flt>6.1276821e+00</flt> <flt>-1.0796984e+00</flt> <flt>-1.4627439e-01</flt>
<flt>4.7194444e+01</flt> <flt>7.0032897e-01</flt> <flt>5.9683320e+00</flt>
<flt>6.1807214e+01</flt> <flt>4.5556053e+01</flt> <flt>-1.7311024e+01</flt>
<flt>7.8022306e+01</flt> <flt>6.0823932e+01</flt> <flt>-5.2640000e+01</flt>
<flt>-1.2884823e-01</flt> <flt>5.7659886e+02</flt> <flt>6.9612712e+02</flt>
<flt>6.6142175e+02</flt> <flt>6.2629837e+02</flt> <flt>6.0669152e+02</flt>
<flt>5.4626893e+02</flt> <flt>5.1282914e+02</flt> <flt>4.6491868e+02</flt>
<flt>4.1620907e+02</flt> <flt>3.8784479e+02</flt> <flt>3.7142568e+02</flt>
<flt>3.4700037e+02</flt> <flt>3.0534726e+02</flt> <flt>3.7804654e+02</flt>
<flt>2.7022520e+02</flt> <flt>4.8315571e+02</flt> <flt>2.4822318e+02</flt>
<flt>-1.6858927e+02</flt> <flt>-8.8369407e+02</flt> <flt>-2.2413227e+03</flt>
<flt>-3.2617198e+03</flt> <flt>-3.4731108e+03</flt> <flt>4.1996896e+03</flt>
<flt>6.8225463e+03</flt> <flt>7.6893501e+03</flt> <flt>1.1999516e+04</flt>
<flt>5.7693643e+01</flt> <flt>-1.9891277e+01</flt> <flt>1.0966771e+01</flt>
<flt>-1.2478879e+00</flt> <flt>2.6209689e-01</flt> <flt>4.1412021e+00</flt>
<flt>-1.0618867e+00</flt> <flt>3.7134608e-01</flt> <flt>4.8470994e+00</flt>
<flt>2.9633002e-03</flt> <flt>8.7634113e-02</flt> <flt>3.7223974e+00</flt>
<flt>9.3441988e-01</flt> <flt>1.3701219e-01</flt> <flt>2.6943428e+00</flt>
<flt>2.9246889e+00</flt> <flt>1.4006307e-01</flt> <flt>1.4856438e+00</flt>
<flt>1.0417237e+00</flt> <flt>1.4067262e-01</flt> <flt>1.6519268e+00</flt>
<flt>-5.6163688e-01</flt> <flt>1.3981638e-01</flt> <flt>6.4553236e-01</flt>
<flt>-9.0664785e-01</flt> <flt>4.9276312e-02</flt> <flt>-1.6252895e-01</flt>
<flt>-5.0033520e-01</flt> <flt>1.2703458e-02</flt> <flt>2.1154060e-01</flt>
<flt>-1.3848040e+00</flt> <flt>4.9276312e-02</flt> <flt>-4.4251345e-01</flt>
<flt>-2.5822096e-01</flt> <flt>-6.4584801e-03</flt> <flt>5.3361203e+01</flt>
<flt>3.3937450e+01</flt> <flt>-1.2041533e+00</flt> <flt>1.9811991e+01</flt>
<flt>1.8064658e+00</flt> <flt>2.6607272e-01</flt> <flt>1.9864851e+01</flt>
<flt>9.9471006e-01</flt> <flt>2.6607272e-01</flt> <flt>2.5386243e+00</flt>
<flt>3.1427312e+00</flt> <flt>1.4006307e-01</flt> <flt>1.4856757e+00</flt>
<flt>2.9362541e+01</flt> <flt>3.2347535e+00</flt> <flt>-5.6698936e+00</flt>
<flt>4.0498663e+01</flt> <flt>-3.2361463e+00</flt> <flt>-5.3599247e+00</flt>
<flt>4.4493952e+01</flt> <flt>-7.9026313e+00</flt> <flt>-2.4047902e-02</flt>
<flt>2.2074366e+02</flt> <flt>6.4708117e+02</flt> <flt>5.8920963e+02</flt>
<flt>4.8122013e+02</flt> <flt>4.2212867e+02</flt> <flt>2.9872070e+02</flt>
<flt>2.5157900e+02</flt> <flt>2.1444047e+02</flt> <flt>1.8074156e+02</flt>
<flt>1.3782089e+02</flt> <flt>9.0816310e+01</flt> <flt>5.3550158e+01</flt>
<flt>3.0247885e+01</flt> <flt>2.3059190e+01</flt> <flt>1.5572943e+01</flt>
<flt>1.2793175e+03</flt> <flt>1.6659877e+03</flt> <flt>1.8502845e+03</flt>
<flt>1.9149005e+03</flt> <flt>1.9215769e+03</flt> <flt>1.8341264e+03</flt>
<flt>1.7400836e+03</flt> <flt>2.2093855e+03</flt> <flt>3.2059289e+03</flt>
<flt>3.7824154e+03</flt> <flt>3.8950925e+03</flt> <flt>7.5070965e+01</flt>
<flt>-2.0195458e-01</flt> <flt>1.4660464e-01</flt> <flt>3.4359170e+00</flt>
<flt>-3.6003774e-01</flt> <flt>4.6620464e-01</flt> <flt>2.8750578e+00</flt>
<flt>6.0034845e-01</flt> <flt>2.0116202e-01</flt> <flt>1.9529829e+00</flt>
<flt>7.5535787e-01</flt> <flt>5.0719546e-01</flt> <flt>1.6675005e+00</flt>
<flt>6.2595879e-01</flt> <flt>6.2599075e-01</flt> <flt>1.5759268e+00</flt>
<flt>5.0924592e-01</flt> <flt>5.2075216e-01</flt> <flt>1.4693117e+00</flt>
<flt>5.1746855e-01</flt> <flt>4.0226838e-01</flt> <flt>1.3850446e+00</flt>
<flt>4.3904414e-01</flt> <flt>1.6095780e-01</flt> <flt>1.1255226e+00</flt>
<flt>1.7798158e-01</flt> <flt>6.2406019e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.7754401e-01</flt> <flt>9.3199224e-02</flt> <flt>1.1255226e+00</flt>
<flt>-7.9384601e-02</flt> <flt>-5.8345880e-02</flt> <flt>4.5149554e-01</flt>
<flt>-6.7649210e-01</flt> <flt>-1.1748691e+00</flt> <flt>8.7306256e+00</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>6.2095329e+00</flt> <flt>2.2752406e+00</flt> <flt>1.1144110e+01</flt>
<flt>8.6988775e+00</flt> <flt>1.3055786e+01</flt> <flt>1.8022179e+01</flt>
<flt>5.0479429e+00</flt> <flt>1.4973389e+01</flt> <flt>3.5242840e+01</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>9.4158488e+00</flt> <flt>3.2072005e+01</flt> <flt>7.6294122e+01</flt>
<flt>1.1049561e+02</flt> <flt>1.1837255e+02</flt> <flt>1.3673012e+03</flt>
<flt>2.1391882e+03</flt> <flt>2.3401321e+03</flt> <flt>3.9426973e+03</flt>
<flt>3.1503905e+01</flt> <flt>-1.6024159e+01</flt> <flt>6.2272980e-01</flt>
<flt>1.8534087e+01</flt> <flt>-1.4562286e+01</flt> <flt>-5.8132164e-02</flt>
<flt>1.8727615e+01</flt> <flt>-1.1534704e+01</flt> <flt>5.6350408e-01</flt>
<flt>1.5787862e+01</flt> <flt>-8.2207616e+00</flt> <flt>2.0510503e-01</flt>
<flt>1.2294267e+01</flt> <flt>-1.4323839e+00</flt> <flt>1.6522986e-01</flt>
<flt>7.1744385e+00</flt> <flt>-7.2131398e+00</flt> <flt>1.1897060e-01</flt>
<flt>7.2855953e+00</flt> <flt>-1.3386028e+01</flt> <flt>8.5213911e-02</flt>
<flt>1.6321706e+00</flt> <flt>-1.3808993e+01</flt> <flt>3.4865477e-01</flt>
<flt>-4.7378870e+00</flt> <flt>-9.4962034e+00</flt> <flt>3.7887657e-01</flt>
<flt>-1.2134389e+00</flt> <flt>-1.6944181e+01</flt> <flt>3.4865477e-01</flt>
<flt>-7.9049226e+00</flt> <flt>-5.9730089e+00</flt> <flt>3.7018166e-01</flt>
<flt>5.5655258e+01</flt> <flt>7.9865266e+00</flt> <flt>-2.0195458e-01</flt>
<flt>4.3727881e+01</flt> <flt>-1.0028918e+01</flt> <flt>8.0156770e-01</flt>
<flt>4.3814316e+01</flt> <flt>-1.1356267e+01</flt> <flt>8.0156770e-01</flt>
<flt>1.1760598e+01</flt> <flt>-6.8512224e-01</flt> <flt>1.6522986e-01</flt>
<flt>2.1706743e+01</flt> <flt>6.7538228e+00</flt> <flt>-2.0195458e-01</flt>
<flt>1.8753167e+01</flt> <flt>9.4180684e+00</flt> <flt>-2.0195458e-01</flt>
<flt>1.8409800e+01</flt> <flt>1.0447492e+01</flt> <flt>-2.0195458e-01</flt>
<flt>-7.7125807e-03</flt> <flt>7.7720750e+02</flt> <flt>1.1354811e+03</flt>
<flt>9.6345115e+02</flt> <flt>8.3994092e+02</flt> <flt>8.5578704e+02</flt>
<flt>8.3386082e+02</flt> <flt>8.0428997e+02</flt> <flt>7.3491764e+02</flt>
<flt>6.5443511e+02</flt> <flt>6.1496476e+02</flt> <flt>5.9546695e+02</flt>
<flt>5.4097134e+02</flt> <flt>4.3274810e+02</flt> <flt>4.6987396e+02</flt>
<flt>3.2630289e+02</flt> <flt>1.1439084e+03</flt> <flt>1.1439084e+03</flt>
<flt>1.1439084e+03</flt> <flt>1.1439084e+03</flt> <flt>1.1439084e+03</flt>
<flt>1.1439084e+03</flt> <flt>1.1439084e+03</flt> <flt>1.1439084e+03</flt>
<flt>1.1439084e+03</flt> <flt>1.1439084e+03</flt> <flt>1.1439084e+03</flt>
<flt>2.4980126e+01</flt> <flt>1.5488438e+00</flt> <flt>-3.6539294e+00</flt>
<flt>2.2455635e+01</flt> <flt>2.6668105e+00</flt> <flt>-3.7803534e+00</flt>
<flt>1.9723212e+01</flt> <flt>2.0261479e+00</flt> <flt>-2.4117799e+00</flt>
<flt>1.6263018e+01</flt> <flt>3.1677862e+00</flt> <flt>-1.2367450e+00</flt>
<flt>1.1336135e+01</flt> <flt>3.0008304e+00</flt> <flt>1.2499454e+00</flt>
<flt>1.3266820e+01</flt> <flt>2.9779342e+00</flt> <flt>6.5391988e-01</flt>
<flt>1.5079996e+01</flt> <flt>2.9908734e+00</flt> <flt>3.1705482e+00</flt>
<flt>1.3670128e+01</flt> <flt>1.9227915e+00</flt> <flt>6.0594030e+00</flt>
<flt>9.7005276e+00</flt> <flt>9.2031204e-01</flt> <flt>4.5696048e+00</flt>
<flt>1.5211557e+01</flt> <flt>1.9227915e+00</flt> <flt>7.3752730e+00</flt>
<flt>5.9477354e+00</flt> <flt>-8.9065194e-02</flt> <flt>-3.5078126e+01</flt>
<flt>7.5830444e-01</flt> <flt>1.4660464e-01</flt> <flt>-2.8807748e+01</flt>
<flt>1.7151478e+01</flt> <flt>1.4437494e+00</flt> <flt>-2.8890087e+01</flt>
<flt>1.8415918e+01</flt> <flt>1.4437494e+00</flt> <flt>-9.5537770e-01</flt>
<flt>1.0942154e+01</flt> <flt>3.0008304e+00</flt> <flt>-1.2225218e+01</flt>
<flt>1.5881158e+00</flt> <flt>1.4660464e-01</flt> <flt>-1.0236978e+01</flt>
<flt>-2.0535756e-01</flt> <flt>1.4660464e-01</flt> <flt>-1.0005835e+01</flt>
<flt>-8.9832815e-01</flt> <flt>1.4660464e-01</flt> <flt>2.6020100e-01</flt>
<flt>-5.1596817e+02</flt> <flt>-8.3641812e+02</flt> <flt>-9.1778860e+02</flt>
<flt>-8.5423511e+02</flt> <flt>-8.0458119e+02</flt> <flt>-6.6770581e+02</flt>
<flt>-5.6512300e+02</flt> <flt>-3.8747202e+02</flt> <flt>-2.2844824e+02</flt>
<flt>-2.1316335e+02</flt> <flt>-2.9276398e+02</flt> <flt>-3.6399069e+02</flt>
<flt>-3.6205359e+02</flt> <flt>-3.5541049e+02</flt> <flt>-2.1874700e+02</flt>
<flt>-7.7003758e+02</flt> <flt>-7.7003758e+02</flt> <flt>-7.7003758e+02</flt>
<flt>-7.7003758e+02</flt> <flt>-7.7003758e+02</flt> <flt>-7.7003758e+02</flt>
<flt>-7.7003758e+02</flt> <flt>-7.7003758e+02</flt> <flt>-7.7003758e+02</flt>
<flt>-7.7003758e+02</flt> <flt>-7.7003758e+02</flt> <flt>7.3818443e+00</flt>
<flt>-8.9956407e-02</flt> <flt>2.0779990e+00</flt> <flt>6.3004644e+00</flt>
<flt>2.0446584e+00</flt> <flt>1.5352983e+00</flt> <flt>4.2719052e+00</flt>
<flt>2.2378736e+00</flt> <flt>2.1247300e+00</flt> <flt>3.7620634e+00</flt>
<flt>1.8257716e+00</flt> <flt>2.4524692e+00</flt> <flt>3.5578825e+00</flt>
<flt>1.4745077e+00</flt> <flt>1.9481304e+00</flt> <flt>3.3321559e+00</flt>
<flt>1.4823164e+00</flt> <flt>1.4365493e+00</flt> <flt>3.1557917e+00</flt>
<flt>1.2094427e+00</flt> <flt>7.4980699e-01</flt> <flt>2.5187979e+00</flt>
<flt>5.7971658e-01</flt> <flt>4.2057667e-01</flt> <flt>1.6809243e+00</flt>
<flt>1.0439070e+00</flt> <flt>5.6742581e-01</flt> <flt>2.5187979e+00</flt>
<flt>-5.3247780e-03</flt> <flt>3.4019640e-02</flt> <flt>9.4715549e-01</flt>
<flt>6.0923300e-01</flt> <flt>2.1768874e-01</flt> <flt>3.4359170e+00</flt>
<flt>1.3000168e+00</flt> <flt>1.6727030e+00</flt> <flt>5.9750560e+00</flt>
<flt>1.3031294e+00</flt> <flt>1.6249036e+00</flt> <flt>5.9750560e+00</flt>
<flt>1.7879663e+00</flt> <flt>2.5054056e+00</flt> <flt>3.5578825e+00</flt>
<flt>1.0337154e-01</flt> <flt>1.9932042e-01</flt> <flt>3.4359170e+00</flt>
<flt>5.9360783e-02</flt> <flt>2.3901992e-01</flt> <flt>3.4359170e+00</flt>
<flt>5.4244311e-02</flt> <flt>2.5435920e-01</flt> <flt>3.4359170e+00</flt>
<flt>8.9732443e-01</flt> <flt>7.2949425e+00</flt> <flt>2.2598186e+01</flt>
<flt>3.4695044e+01</flt> <flt>4.6405053e+01</flt> <flt>4.7784505e+01</flt>
<flt>4.7086411e+01</flt> <flt>4.8449063e+01</flt> <flt>5.2061932e+01</flt>
<flt>5.3177433e+01</flt> <flt>4.6732127e+01</flt> <flt>3.4639700e+01</flt>
<flt>1.9974941e+01</flt> <flt>6.1233411e+00</flt> <flt>1.3904077e+00</flt>
<flt>1.5688789e+00</flt> <flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt>
<flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt>
<flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt>
<flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt> <flt>1.7045197e+01</flt>
<flt>2.4578390e+01</flt> <flt>-3.2626554e+00</flt> <flt>-8.2470528e-01</flt>
<flt>2.1627375e+01</flt> <flt>-2.5125838e+00</flt> <flt>1.7120958e+00</flt>
<flt>2.0245305e+01</flt> <flt>-1.8513933e+00</flt> <flt>1.9764058e+00</flt>
<flt>1.7317327e+01</flt> <flt>1.3152736e+00</flt> <flt>1.7594288e+00</flt>
<flt>1.2847161e+01</flt> <flt>-2.4891346e+00</flt> <flt>1.6897843e+00</flt>
<flt>1.1798468e+01</flt> <flt>-7.9749888e+00</flt> <flt>1.6776620e+00</flt>
<flt>6.1669413e+00</flt> <flt>-8.6411308e+00</flt> <flt>1.7600526e+00</flt>
<flt>-7.1240503e-01</flt> <flt>-5.1501725e+00</flt> <flt>1.2009510e+00</flt>
<flt>3.3162554e+00</flt> <flt>-1.1781912e+01</flt> <flt>1.7600526e+00</flt>
<flt>-4.2107430e+00</flt> <flt>-2.9396135e+00</flt> <flt>4.4328096e-01</flt>
<flt>2.4595328e+01</flt> <flt>2.9481905e+00</flt> <flt>-3.6003774e-01</flt>
<flt>1.6448604e+01</flt> <flt>-2.8729953e+00</flt> <flt>1.3086667e-01</flt>
<flt>1.6455120e+01</flt> <flt>-2.9730568e+00</flt> <flt>1.3086667e-01</flt>
<flt>1.6976892e+01</flt> <flt>1.7919627e+00</flt> <flt>1.7594288e+00</flt>
<flt>1.1005512e+01</flt> <flt>2.4547310e+00</flt> <flt>-3.6003774e-01</flt>
<flt>9.8231766e+00</flt> <flt>3.5212462e+00</flt> <flt>-3.6003774e-01</flt>
<flt>9.6857241e+00</flt> <flt>3.9333313e+00</flt> <flt>-3.6003774e-01</flt>
<flt>2.3554001e-01</flt> <flt>3.8016685e+02</flt> <flt>3.6849053e+02</flt>
<flt>7.2629261e+01</flt> <flt>-3.1794298e+02</flt> <flt>-2.9705577e+02</flt>
<flt>1.7447911e+02</flt> <flt>3.5079352e+02</flt> <flt>4.6881465e+02</flt>
<flt>5.2865101e+02</flt> <flt>5.7825699e+02</flt> <flt>5.9652925e+02</flt>
<flt>5.0251540e+02</flt> <flt>2.9998306e+02</flt> <flt>2.5627788e+02</flt>
<flt>1.8155222e+02</flt> <flt>4.5791411e+02</flt> <flt>4.5791411e+02</flt>
<flt>4.5791411e+02</flt> <flt>4.5791411e+02</flt> <flt>4.5791411e+02</flt>
<flt>4.5791411e+02</flt> <flt>4.5791411e+02</flt> <flt>4.5791411e+02</flt>
<flt>4.5791411e+02</flt> <flt>4.5791411e+02</flt> <flt>4.5791411e+02</flt>
<flt>2.3922171e+01</flt> <flt>1.0880073e+00</flt> <flt>-3.6734612e+00</flt>
<flt>2.1433939e+01</flt> <flt>7.9984273e-01</flt> <flt>-2.6628944e+00</flt>
<flt>1.7678778e+01</flt> <flt>2.3052403e+00</flt> <flt>-1.5639064e+00</flt>
<flt>1.2787320e+01</flt> <flt>2.1972881e+00</flt> <flt>9.5512509e-01</flt>
<flt>1.4323508e+01</flt> <flt>2.2542756e+00</flt> <flt>4.1101294e-01</flt>
<flt>1.5879961e+01</flt> <flt>2.3315383e+00</flt> <flt>2.9589506e+00</flt>
<flt>1.4321075e+01</flt> <flt>1.2776947e+00</flt> <flt>6.1068984e+00</flt>
<flt>1.0107491e+01</flt> <flt>4.2866464e-01</flt> <flt>4.4224402e+00</flt>
<flt>1.5933494e+01</flt> <flt>1.2776947e+00</flt> <flt>7.6281144e+00</flt>
<flt>6.1830591e+00</flt> <flt>-4.4657244e-01</flt> <flt>-3.1757567e+01</flt>
<flt>7.3668403e-01</flt> <flt>4.6620464e-01</flt> <flt>-2.6033210e+01</flt>
<flt>1.5542745e+01</flt> <flt>1.8486367e+00</flt> <flt>-2.6106731e+01</flt>
<flt>1.6671782e+01</flt> <flt>1.8486367e+00</flt> <flt>-1.2946101e+00</flt>
<flt>1.2410243e+01</flt> <flt>2.1972881e+00</flt> <flt>-1.1269715e+01</flt>
<flt>1.4806179e+00</flt> <flt>4.6620464e-01</flt> <flt>-9.4872388e+00</flt>
<flt>-1.2724823e-01</flt> <flt>4.6620464e-01</flt> <flt>-9.2800170e+00</flt>
<flt>-7.4850302e-01</flt> <flt>4.6620464e-01</flt> <flt>-6.5508474e-02</flt>
<flt>-4.7196646e+02</flt> <flt>-7.4796451e+02</flt> <flt>-8.1950684e+02</flt>
<flt>-7.6589567e+02</flt> <flt>-7.3347668e+02</flt> <flt>-6.4671145e+02</flt>
<flt>-5.5551054e+02</flt> <flt>-3.7084890e+02</flt> <flt>-2.0216844e+02</flt>
<flt>-2.0035200e+02</flt> <flt>-3.0624712e+02</flt> <flt>-3.9121844e+02</flt>
<flt>-3.7996875e+02</flt> <flt>-3.4638040e+02</flt> <flt>-2.0480449e+02</flt>
<flt>-6.9034610e+02</flt> <flt>-6.9034610e+02</flt> <flt>-6.9034610e+02</flt>
<flt>-6.9034610e+02</flt> <flt>-6.9034610e+02</flt> <flt>-6.9034610e+02</flt>
<flt>-6.9034610e+02</flt> <flt>-6.9034610e+02</flt> <flt>-6.9034610e+02</flt>
<flt>-6.9034610e+02</flt> <flt>-6.9034610e+02</flt> <flt>9.6940389e+00</flt>
<flt>2.3788238e+00</flt> <flt>2.4876015e-01</flt> <flt>6.6241833e+00</flt>
<flt>2.8801522e+00</flt> <flt>1.3735449e+00</flt> <flt>5.6208055e+00</flt>
<flt>2.3920785e+00</flt> <flt>1.9014484e+00</flt> <flt>5.3094419e+00</flt>
<flt>1.8987179e+00</flt> <flt>1.5035390e+00</flt> <flt>4.9453459e+00</flt>
<flt>1.9175236e+00</flt> <flt>1.0392025e+00</flt> <flt>4.6574853e+00</flt>
<flt>1.5554059e+00</flt> <flt>2.6523035e-01</flt> <flt>3.8082441e+00</flt>
<flt>5.5533530e-01</flt> <flt>4.9815720e-02</flt> <flt>2.5968893e+00</flt>
<flt>1.2954344e+00</flt> <flt>-2.1196673e-02</flt> <flt>3.8082441e+00</flt>
<flt>-3.6458076e-01</flt> <flt>-2.7357239e-01</flt> <flt>1.5468797e+00</flt>
<flt>-6.2518442e-01</flt> <flt>4.0930535e-01</flt> <flt>2.8750578e+00</flt>
<flt>2.9013740e-01</flt> <flt>2.3517680e+00</flt> <flt>5.1188630e+00</flt>
<flt>2.9022899e-01</flt> <flt>2.3503614e+00</flt> <flt>5.1188630e+00</flt>
<flt>2.3463500e+00</flt> <flt>1.9654790e+00</flt> <flt>5.3094419e+00</flt>
<flt>-1.9278336e-01</flt> <flt>4.2500625e-01</flt> <flt>2.8750578e+00</flt>
<flt>-1.5516377e-01</flt> <flt>3.9107185e-01</flt> <flt>2.8750578e+00</flt>
<flt>-1.5079030e-01</flt> <flt>3.7796012e-01</flt> <flt>2.8750578e+00</flt>
<flt>1.4477044e+00</flt> <flt>-9.9254766e+00</flt> <flt>-1.1331647e+01</flt>
<flt>1.0209839e+00</flt> <flt>3.4694498e+01</flt> <flt>5.0104706e+01</flt>
<flt>6.9343573e+01</flt> <flt>7.1773935e+01</flt> <flt>6.2972880e+01</flt>
<flt>5.0838576e+01</flt> <flt>4.9945064e+01</flt> <flt>5.4401153e+01</flt>
<flt>4.8692899e+01</flt> <flt>2.7682471e+01</flt> <flt>3.3241570e+00</flt>
<flt>-3.2836498e+00</flt> <flt>-1.4569921e+01</flt> <flt>-1.4569921e+01</flt>
<flt>-1.4569921e+01</flt> <flt>-1.4569921e+01</flt> <flt>-1.4569921e+01</flt>
<flt>-1.4569921e+01</flt> <flt>-1.4569921e+01</flt> <flt>-1.4569921e+01</flt>
<flt>-1.4569921e+01</flt> <flt>-1.4569921e+01</flt> <flt>-1.4569921e+01</flt>
<flt>2.7545187e+01</flt> <flt>-4.9373586e+00</flt> <flt>-2.6685854e+00</flt>
<flt>2.4765593e+01</flt> <flt>-3.8922066e+00</flt> <flt>-1.8283338e+00</flt>
<flt>2.0897312e+01</flt> <flt>1.2592373e+00</flt> <flt>-1.8546779e+00</flt>
<flt>1.4954657e+01</flt> <flt>-4.1452496e+00</flt> <flt>-1.6907789e+00</flt>
<flt>1.3830877e+01</flt> <flt>-1.1275206e+01</flt> <flt>-1.5146720e+00</flt>
<flt>6.7050013e+00</flt> <flt>-1.1452377e+01</flt> <flt>-7.2306208e-01</flt>
<flt>-1.2819265e+00</flt> <flt>-6.5862443e+00</flt> <flt>-4.4913901e-01</flt>
<flt>3.1953720e+00</flt> <flt>-1.5319157e+01</flt> <flt>-7.2306208e-01</flt>
<flt>-4.8796187e+00</flt> <flt>-3.3759000e+00</flt> <flt>-5.1442230e-01</flt>
<flt>2.6365708e+01</flt> <flt>3.5428428e+00</flt> <flt>6.0034845e-01</flt>
<flt>1.8699169e+01</flt> <flt>-2.6111281e+00</flt> <flt>1.8668200e+00</flt>
<flt>1.8714842e+01</flt> <flt>-2.8518192e+00</flt> <flt>1.8668200e+00</flt>
<flt>2.0405046e+01</flt> <flt>1.9485246e+00</flt> <flt>-1.8546779e+00</flt>
<flt>1.1508680e+01</flt> <flt>3.0033696e+00</flt> <flt>6.0034845e-01</flt>
<flt>1.0216094e+01</flt> <flt>4.1693344e+00</flt> <flt>6.0034845e-01</flt>
<flt>1.0065825e+01</flt> <flt>4.6198452e+00</flt> <flt>6.0034845e-01</flt>
<flt>-6.9933844e-01</flt> <flt>3.9832896e+02</flt> <flt>4.2850141e+02</flt>
<flt>1.7470468e+02</flt> <flt>-1.3573020e+02</flt> <flt>-7.6153452e+01</flt>
<flt>4.2108648e+02</flt> <flt>5.8441500e+02</flt> <flt>6.7790095e+02</flt>
<flt>7.0773253e+02</flt> <flt>7.3546776e+02</flt> <flt>7.3441851e+02</flt>
<flt>6.0765780e+02</flt> <flt>3.5519005e+02</flt> <flt>2.7305413e+02</flt>
<flt>1.8668016e+02</flt> <flt>5.0061331e+02</flt> <flt>5.0061331e+02</flt>
<flt>5.0061331e+02</flt> <flt>5.0061331e+02</flt> <flt>5.0061331e+02</flt>
<flt>5.0061331e+02</flt> <flt>5.0061331e+02</flt> <flt>5.0061331e+02</flt>
<flt>5.0061331e+02</flt> <flt>5.0061331e+02</flt> <flt>5.0061331e+02</flt>
<flt>2.0452878e+01</flt> <flt>1.9585544e+00</flt> <flt>-4.1661839e+00</flt>
<flt>1.7418293e+01</flt> <flt>3.1718757e+00</flt> <flt>-3.1803332e+00</flt>
<flt>1.3255381e+01</flt> <flt>3.0450142e+00</flt> <flt>-6.4818420e-01</flt>
<flt>1.4308919e+01</flt> <flt>3.0344399e+00</flt> <flt>-8.4852980e-01</flt>
<flt>1.5794375e+01</flt> <flt>3.0476054e+00</flt> <flt>1.9358952e+00</flt>
<flt>1.4009870e+01</flt> <flt>1.7649151e+00</flt> <flt>5.3989715e+00</flt>
<flt>9.5870747e+00</flt> <flt>7.6655391e-01</flt> <flt>3.5176838e+00</flt>
<flt>1.5752626e+01</flt> <flt>1.7649151e+00</flt> <flt>6.9883638e+00</flt>
<flt>5.6495993e+00</flt> <flt>-1.6970902e-01</flt> <flt>-2.5589291e+01</flt>
<flt>1.4552847e+00</flt> <flt>2.0116202e-01</flt> <flt>-2.1035929e+01</flt>
<flt>1.3775874e+01</flt> <flt>1.4234138e+00</flt> <flt>-2.1096865e+01</flt>
<flt>1.4711651e+01</flt> <flt>1.4234138e+00</flt> <flt>-2.9493049e+00</flt>
<flt>1.2931887e+01</flt> <flt>3.0450142e+00</flt> <flt>-9.0456295e+00</flt>
<flt>2.0560012e+00</flt> <flt>2.0116202e-01</flt> <flt>-7.6063043e+00</flt>
<flt>7.5767113e-01</flt> <flt>2.0116202e-01</flt> <flt>-7.4389756e+00</flt>
<flt>2.5601635e-01</flt> <flt>2.0116202e-01</flt> <flt>1.6618146e-01</flt>
<flt>-3.8842419e+02</flt> <flt>-6.0805660e+02</flt> <flt>-6.7923003e+02</flt>
<flt>-6.2045504e+02</flt> <flt>-5.5902339e+02</flt> <flt>-4.9075706e+02</flt>
<flt>-4.5763070e+02</flt> <flt>-3.1814990e+02</flt> <flt>-1.8075197e+02</flt>
<flt>-2.0623003e+02</flt> <flt>-3.3100215e+02</flt> <flt>-4.0851654e+02</flt>
<flt>-3.6507503e+02</flt> <flt>-3.0178936e+02</flt> <flt>-1.7219485e+02</flt>
<flt>-5.5744508e+02</flt> <flt>-5.5744508e+02</flt> <flt>-5.5744508e+02</flt>
<flt>-5.5744508e+02</flt> <flt>-5.5744508e+02</flt> <flt>-5.5744508e+02</flt>
<flt>-5.5744508e+02</flt> <flt>-5.5744508e+02</flt> <flt>-5.5744508e+02</flt>
<flt>-5.5744508e+02</flt> <flt>-5.5744508e+02</flt> <flt>1.0806615e+01</flt>
<flt>-1.0712925e+00</flt> <flt>3.0186503e+00</flt> <flt>9.2086068e+00</flt>
<flt>-8.4716580e-01</flt> <flt>2.1536738e+00</flt> <flt>8.7227021e+00</flt>
<flt>-1.6205517e-01</flt> <flt>2.9098730e+00</flt> <flt>8.1335035e+00</flt>
<flt>1.1573890e-02</flt> <flt>3.7433419e+00</flt> <flt>7.6618581e+00</flt>
<flt>9.1215791e-01</flt> <flt>2.4761129e+00</flt> <flt>6.1352523e+00</flt>
<flt>8.5159466e-01</flt> <flt>1.0770128e+00</flt> <flt>4.1503492e+00</flt>
<flt>1.2080025e+00</flt> <flt>2.8020637e+00</flt> <flt>6.1352523e+00</flt>
<flt>-1.1744468e-02</flt> <flt>-7.6850148e-02</flt> <flt>2.4724930e+00</flt>
<flt>-4.3324279e-01</flt> <flt>1.2473535e-01</flt> <flt>1.9529829e+00</flt>
<flt>-2.2125076e-01</flt> <flt>1.6480056e+00</flt> <flt>3.4744463e+00</flt>
<flt>-2.2522274e-01</flt> <flt>1.7090019e+00</flt> <flt>3.4744463e+00</flt>
<flt>-7.8181342e-01</flt> <flt>2.0621652e+00</flt> <flt>8.7227021e+00</flt>
<flt>-1.0615791e-02</flt> <flt>1.4008134e-01</flt> <flt>1.9529829e+00</flt>
<flt>2.6153439e-02</flt> <flt>1.0691400e-01</flt> <flt>1.9529829e+00</flt>
<flt>3.0428047e-02</flt> <flt>9.4098646e-02</flt> <flt>1.9529829e+00</flt>
<flt>2.3378707e+00</flt> <flt>-2.6769234e+00</flt> <flt>-2.3061148e+01</flt>
<flt>-4.4273888e+01</flt> <flt>-7.2757542e+01</flt> <flt>-8.0208213e+01</flt>
<flt>-8.5897655e+01</flt> <flt>-8.8479252e+01</flt> <flt>-8.9997005e+01</flt>
<flt>-8.6797550e+01</flt> <flt>-7.7280573e+01</flt> <flt>-6.1907900e+01</flt>
<flt>-3.9163548e+01</flt> <flt>-1.1837273e+01</flt> <flt>1.8838304e+00</flt>
<flt>1.1788269e+00</flt> <flt>-1.4240580e+01</flt> <flt>-1.4240580e+01</flt>
<flt>-1.4240580e+01</flt> <flt>-1.4240580e+01</flt> <flt>-1.4240580e+01</flt>
<flt>-1.4240580e+01</flt> <flt>-1.4240580e+01</flt> <flt>-1.4240580e+01</flt>
<flt>-1.4240580e+01</flt> <flt>-1.4240580e+01</flt> <flt>-1.4240580e+01</flt>
<flt>2.4775956e+01</flt> <flt>-2.2211954e+00</flt> <flt>-1.9923489e+00</flt>
<flt>2.1439376e+01</flt> <flt>1.0780348e+00</flt> <flt>-2.0368226e+00</flt>
<flt>1.6115016e+01</flt> <flt>-3.1564105e+00</flt> <flt>-1.8298750e+00</flt>
<flt>1.4564346e+01</flt> <flt>-9.6246936e+00</flt> <flt>-1.6057166e+00</flt>
<flt>7.7237535e+00</flt> <flt>-9.7415187e+00</flt> <flt>-7.6005677e-01</flt>
<flt>-1.5070790e-01</flt> <flt>-5.2283795e+00</flt> <flt>-5.2285787e-01</flt>
<flt>4.3402921e+00</flt> <flt>-1.3469292e+01</flt> <flt>-7.6005677e-01</flt>
<flt>-3.7233233e+00</flt> <flt>-2.4456967e+00</flt> <flt>-7.0306406e-01</flt>
<flt>2.1022780e+01</flt> <flt>2.6983726e+00</flt> <flt>7.5535787e-01</flt>
<flt>1.4434245e+01</flt> <flt>-1.7443142e+00</flt> <flt>1.9893699e+00</flt>
<flt>1.4441354e+01</flt> <flt>-1.8534964e+00</flt> <flt>1.9893699e+00</flt>
<flt>2.1059788e+01</flt> <flt>1.6095481e+00</flt> <flt>-2.0368226e+00</flt>
<flt>9.3579237e+00</flt> <flt>2.2748102e+00</flt> <flt>7.5535787e-01</flt>
<flt>8.3430624e+00</flt> <flt>3.1902565e+00</flt> <flt>7.5535787e-01</flt>
<flt>8.2250797e+00</flt> <flt>3.5439709e+00</flt> <flt>7.5535787e-01</flt>
<flt>-8.2394544e-01</flt> <flt>3.2305245e+02</flt> <flt>3.2083931e+02</flt>
<flt>7.9249461e+01</flt> <flt>-2.3320122e+02</flt> <flt>-2.0659244e+02</flt>
<flt>1.7136552e+02</flt> <flt>3.5097015e+02</flt> <flt>5.2273327e+02</flt>
<flt>6.1490807e+02</flt> <flt>6.8525791e+02</flt> <flt>7.0801687e+02</flt>
<flt>5.7965576e+02</flt> <flt>3.0887311e+02</flt> <flt>2.1856509e+02</flt>
<flt>1.5360072e+02</flt> <flt>3.9305185e+02</flt> <flt>3.9305185e+02</flt>
<flt>3.9305185e+02</flt> <flt>3.9305185e+02</flt> <flt>3.9305185e+02</flt>
<flt>3.9305185e+02</flt> <flt>3.9305185e+02</flt> <flt>3.9305185e+02</flt>
<flt>3.9305185e+02</flt> <flt>3.9305185e+02</flt> <flt>3.9305185e+02</flt>
<flt>1.7757133e+01</flt> <flt>2.1002568e+00</flt> <flt>-2.1308873e+00</flt>
<flt>1.5699219e+01</flt> <flt>2.0578083e+00</flt> <flt>-6.0162354e-01</flt>
<flt>1.4820485e+01</flt> <flt>2.1207069e+00</flt> <flt>-4.7533713e-01</flt>
<flt>1.4862598e+01</flt> <flt>2.1853797e+00</flt> <flt>1.5617179e+00</flt>
<flt>1.2852561e+01</flt> <flt>9.4611035e-01</flt> <flt>4.6855999e+00</flt>
<flt>8.7804244e+00</flt> <flt>1.9004794e-01</flt> <flt>2.8580482e+00</flt>
<flt>1.4280810e+01</flt> <flt>9.4611035e-01</flt> <flt>6.2958181e+00</flt>
<flt>5.1722613e+00</flt> <flt>-4.9001627e-01</flt> <flt>-1.8713132e+01</flt>
<flt>1.9918319e+00</flt> <flt>5.0719546e-01</flt> <flt>-1.5322456e+01</flt>
<flt>1.1594188e+01</flt> <flt>1.8976554e+00</flt> <flt>-1.5368101e+01</flt>
<flt>1.2295153e+01</flt> <flt>1.8976554e+00</flt> <flt>-2.0543688e+00</flt>
<flt>1.5592075e+01</flt> <flt>2.0578083e+00</flt> <flt>-6.6679561e+00</flt>
<flt>2.4292040e+00</flt> <flt>5.0719546e-01</flt> <flt>-5.6200064e+00</flt>
<flt>1.4839106e+00</flt> <flt>5.0719546e-01</flt> <flt>-5.4981770e+00</flt>
<flt>1.1186638e+00</flt> <flt>5.0719546e-01</flt> <flt>-1.6709750e-01</flt>
<flt>-2.9437672e+02</flt> <flt>-4.4552181e+02</flt> <flt>-5.0879251e+02</flt>
<flt>-4.4893226e+02</flt> <flt>-3.6770458e+02</flt> <flt>-2.0968550e+02</flt>
<flt>-1.9021340e+02</flt> <flt>-1.0537400e+02</flt> <flt>-1.1364930e+01</flt>
<flt>-9.0884025e+01</flt> <flt>-2.7126768e+02</flt> <flt>-3.7869281e+02</flt>
<flt>-3.3447238e+02</flt> <flt>-2.5337976e+02</flt> <flt>-1.3603103e+02</flt>
<flt>-4.0586686e+02</flt> <flt>-4.0586686e+02</flt> <flt>-4.0586686e+02</flt>
<flt>-4.0586686e+02</flt> <flt>-4.0586686e+02</flt> <flt>-4.0586686e+02</flt>
<flt>-4.0586686e+02</flt> <flt>-4.0586686e+02</flt> <flt>-4.0586686e+02</flt>
<flt>-4.0586686e+02</flt> <flt>-4.0586686e+02</flt> <flt>1.0042609e+01</flt>
<flt>-1.5702940e+00</flt> <flt>1.0341804e+00</flt> <flt>9.5103862e+00</flt>
<flt>-6.7211870e-01</flt> <flt>2.2289736e+00</flt> <flt>8.8497030e+00</flt>
<flt>-4.6543626e-01</flt> <flt>3.4852673e+00</flt> <flt>8.3183204e+00</flt>
<flt>6.7763277e-01</flt> <flt>2.2794370e+00</flt> <flt>6.7133544e+00</flt>
<flt>7.0655839e-01</flt> <flt>8.5637753e-01</flt> <flt>4.5769422e+00</flt>
<flt>1.0538009e+00</flt> <flt>2.6938852e+00</flt> <flt>6.7133544e+00</flt>
<flt>-2.1135524e-01</flt> <flt>-2.7835381e-01</flt> <flt>2.7831317e+00</flt>
<flt>-1.5010857e+00</flt> <flt>2.4817722e-01</flt> <flt>1.6675005e+00</flt>
<flt>-1.1938085e+00</flt> <flt>2.3578126e+00</flt> <flt>3.0794826e+00</flt>
<flt>-1.2016813e+00</flt> <flt>2.4787124e+00</flt> <flt>3.0794826e+00</flt>
<flt>-1.4793883e+00</flt> <flt>9.0689111e-01</flt> <flt>9.5103862e+00</flt>
<flt>-2.3478430e-01</flt> <flt>2.9415786e-01</flt> <flt>1.6675005e+00</flt>
<flt>-1.2461404e-01</flt> <flt>1.9477979e-01</flt> <flt>1.6675005e+00</flt>
<flt>-1.1180619e-01</flt> <flt>1.5638162e-01</flt> <flt>1.6675005e+00</flt>
<flt>2.6214517e+00</flt> <flt>-1.6294016e+01</flt> <flt>-5.7042348e+01</flt>
<flt>-8.7754695e+01</flt> <flt>-1.1474412e+02</flt> <flt>-1.1636896e+02</flt>
<flt>-1.1161960e+02</flt> <flt>-1.1472655e+02</flt> <flt>-1.2518661e+02</flt>
<flt>-1.2934470e+02</flt> <flt>-1.1191367e+02</flt> <flt>-7.8716248e+01</flt>
<flt>-3.9819640e+01</flt> <flt>-4.9030753e+00</flt> <flt>2.6176650e+00</flt>
<flt>-2.0792801e+00</flt> <flt>-4.2668517e+01</flt> <flt>-4.2668517e+01</flt>
<flt>-4.2668517e+01</flt> <flt>-4.2668517e+01</flt> <flt>-4.2668517e+01</flt>
<flt>-4.2668517e+01</flt> <flt>-4.2668517e+01</flt> <flt>-4.2668517e+01</flt>
<flt>-4.2668517e+01</flt> <flt>-4.2668517e+01</flt> <flt>-4.2668517e+01</flt>
<flt>2.2292385e+01</flt> <flt>7.1588179e-01</flt> <flt>-1.1846256e+00</flt>
<flt>1.7718252e+01</flt> <flt>-1.9918267e+00</flt> <flt>-1.0031446e+00</flt>
<flt>1.5644934e+01</flt> <flt>-7.5958766e+00</flt> <flt>-7.8249283e-01</flt>
<flt>9.1512693e+00</flt> <flt>-7.7430899e+00</flt> <flt>-2.5967045e-02</flt>
<flt>1.2457560e+00</flt> <flt>-3.6872075e+00</flt> <flt>-7.2348095e-02</flt>
<flt>5.8934194e+00</flt> <flt>-1.1332469e+01</flt> <flt>-2.5967045e-02</flt>
<flt>-2.4848447e+00</flt> <flt>-1.4568857e+00</flt> <flt>-5.9814002e-01</flt>
<flt>1.5452471e+01</flt> <flt>1.9540638e+00</flt> <flt>6.2595879e-01</flt>
<flt>1.0186425e+01</flt> <flt>-9.8289800e-01</flt> <flt>1.6197842e+00</flt>
<flt>1.0187133e+01</flt> <flt>-9.9377609e-01</flt> <flt>1.6197842e+00</flt>
<flt>2.2053807e+01</flt> <flt>1.0499462e+00</flt> <flt>-1.1846256e+00</flt>
<flt>7.0198155e+00</flt> <flt>1.6478658e+00</flt> <flt>6.2595879e-01</flt>
<flt>6.2861609e+00</flt> <flt>2.3096522e+00</flt> <flt>6.2595879e-01</flt>
<flt>6.2008698e+00</flt> <flt>2.5653563e+00</flt> <flt>6.2595879e-01</flt>
<flt>-6.6705753e-01</flt> <flt>2.4084995e+02</flt> <flt>2.1875437e+02</flt>
<flt>7.8958214e+00</flt> <flt>-2.7359241e+02</flt> <flt>-2.6776065e+02</flt>
<flt>5.2403287e+00</flt> <flt>1.3801603e+02</flt> <flt>3.2854603e+02</flt>
<flt>4.9535486e+02</flt> <flt>6.2217002e+02</flt> <flt>6.8173161e+02</flt>
<flt>5.5601238e+02</flt> <flt>2.6163710e+02</flt> <flt>1.5781250e+02</flt>
<flt>1.1572510e+02</flt> <flt>2.8414158e+02</flt> <flt>2.8414158e+02</flt>
<flt>2.8414158e+02</flt> <flt>2.8414158e+02</flt> <flt>2.8414158e+02</flt>
<flt>2.8414158e+02</flt> <flt>2.8414158e+02</flt> <flt>2.8414158e+02</flt>
<flt>2.8414158e+02</flt> <flt>2.8414158e+02</flt> <flt>2.8414158e+02</flt>
<flt>2.0319719e+01</flt> <flt>1.3625308e+00</flt> <flt>-4.3971935e-01</flt>
<flt>1.4812647e+01</flt> <flt>1.4474786e+00</flt> <flt>5.7934695e-01</flt>
<flt>1.1443561e+01</flt> <flt>1.5069667e+00</flt> <flt>7.0824396e-01</flt>
<flt>8.9416371e+00</flt> <flt>2.1952974e-01</flt> <flt>2.6460971e+00</flt>
<flt>6.0315404e+00</flt> <flt>-2.7374084e-01</flt> <flt>1.2047716e+00</flt>
<flt>9.4886929e+00</flt> <flt>2.1952974e-01</flt> <flt>3.9956259e+00</flt>
<flt>3.4744417e+00</flt> <flt>-5.8360629e-01</flt> <flt>-6.0002504e+00</flt>
<flt>3.2910586e+00</flt> <flt>6.2599075e-01</flt> <flt>-5.1157374e+00</flt>
<flt>8.4031191e+00</flt> <flt>2.1959829e+00</flt> <flt>-5.1385726e+00</flt>
<flt>8.7537907e+00</flt> <flt>2.1959829e+00</flt> <flt>3.9178711e-01</flt>
<flt>2.0773528e+01</flt> <flt>1.3625308e+00</flt> <flt>-1.8268657e+00</flt>
<flt>3.4425983e+00</flt> <flt>6.2599075e-01</flt> <flt>-1.4637745e+00</flt>
<flt>3.1150752e+00</flt> <flt>6.2599075e-01</flt> <flt>-1.4215633e+00</flt>
<flt>2.9885253e+00</flt> <flt>6.2599075e-01</flt> <flt>-3.5876880e-01</flt>
<flt>-1.1395337e+02</flt> <flt>-1.7418336e+02</flt> <flt>-2.5453357e+02</flt>
<flt>-2.1296640e+02</flt> <flt>-8.6632213e+01</flt> <flt>2.7128281e+02</flt>
<flt>3.8554837e+02</flt> <flt>4.4631199e+02</flt> <flt>3.9993211e+02</flt>
<flt>1.8920275e+02</flt> <flt>-1.0390245e+02</flt> <flt>-2.6750239e+02</flt>
<flt>-2.2662063e+02</flt> <flt>-1.3521862e+02</flt> <flt>-5.9355589e+01</flt>
<flt>-1.4062381e+02</flt> <flt>-1.4062381e+02</flt> <flt>-1.4062381e+02</flt>
<flt>-1.4062381e+02</flt> <flt>-1.4062381e+02</flt> <flt>-1.4062381e+02</flt>
<flt>-1.4062381e+02</flt> <flt>-1.4062381e+02</flt> <flt>-1.4062381e+02</flt>
<flt>-1.4062381e+02</flt> <flt>-1.4062381e+02</flt> <flt>9.8629568e+00</flt>
<flt>-3.8346596e-01</flt> <flt>2.4402804e+00</flt> <flt>9.1802419e+00</flt>
<flt>-1.8205525e-01</flt> <flt>3.5725982e+00</flt> <flt>8.6319684e+00</flt>
<flt>8.7140312e-01</flt> <flt>2.2920486e+00</flt> <flt>6.9666531e+00</flt>
<flt>7.7451370e-01</flt> <flt>8.7214161e-01</flt> <flt>4.7459892e+00</flt>
<flt>1.2018189e+00</flt> <flt>2.6560885e+00</flt> <flt>6.9666531e+00</flt>
<flt>-2.2676742e-01</flt> <flt>-2.8189047e-01</flt> <flt>2.8763646e+00</flt>
<flt>-1.4222794e+00</flt> <flt>2.4516828e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.1105230e+00</flt> <flt>2.2371708e+00</flt> <flt>2.9124827e+00</flt>
<flt>-1.1178003e+00</flt> <flt>2.3489257e+00</flt> <flt>2.9124827e+00</flt>
<flt>-1.1035106e+00</flt> <flt>1.2489509e+00</flt> <flt>9.8629568e+00</flt>
<flt>-2.2500646e-01</flt> <flt>2.8864243e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.2084178e-01</flt> <flt>1.9468164e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.0873212e-01</flt> <flt>1.5837664e-01</flt> <flt>1.5759268e+00</flt>
<flt>2.7092260e+00</flt> <flt>-1.5592342e+01</flt> <flt>-5.3454931e+01</flt>
<flt>-8.1116874e+01</flt> <flt>-1.0392399e+02</flt> <flt>-1.0441213e+02</flt>
<flt>-9.8725241e+01</flt> <flt>-1.0143749e+02</flt> <flt>-1.1170373e+02</flt>
<flt>-1.1634419e+02</flt> <flt>-1.0022859e+02</flt> <flt>-6.9142186e+01</flt>
<flt>-3.3436161e+01</flt> <flt>-2.4226799e+00</flt> <flt>2.8700124e+00</flt>
<flt>-2.0481978e+00</flt> <flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt>
<flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt>
<flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt>
<flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt>
<flt>1.8096273e+01</flt> <flt>-1.6775954e+00</flt> <flt>-2.7778256e-01</flt>
<flt>1.5247902e+01</flt> <flt>-4.7011575e+00</flt> <flt>-5.3384583e-02</flt>
<flt>1.0147316e+01</flt> <flt>-4.5389143e+00</flt> <flt>7.0221708e-01</flt>
<flt>3.0096391e+00</flt> <flt>-1.4142338e+00</flt> <flt>3.8441283e-01</flt>
<flt>7.4639835e+00</flt> <flt>-7.4953117e+00</flt> <flt>7.0221708e-01</flt>
<flt>-6.1938950e-01</flt> <flt>-5.9539385e-02</flt> <flt>-5.0607331e-01</flt>
<flt>7.1976203e+00</flt> <flt>1.1707391e+00</flt> <flt>5.0924592e-01</flt>
<flt>3.9479486e+00</flt> <flt>7.1736140e-01</flt> <flt>1.3001010e+00</flt>
<flt>3.9387300e+00</flt> <flt>8.5892669e-01</flt> <flt>1.3001010e+00</flt>
<flt>1.7715685e+01</flt> <flt>-4.3612584e-01</flt> <flt>-3.8346596e-01</flt>
<flt>3.6104834e+00</flt> <flt>1.0404867e+00</flt> <flt>5.0924592e-01</flt>
<flt>3.2983967e+00</flt> <flt>1.3220016e+00</flt> <flt>5.0924592e-01</flt>
<flt>3.2621151e+00</flt> <flt>1.4307747e+00</flt> <flt>5.0924592e-01</flt>
<flt>-4.9574517e-01</flt> <flt>1.1714198e+02</flt> <flt>6.4639043e+01</flt>
<flt>-1.0275460e+02</flt> <flt>-3.2619168e+02</flt> <flt>-3.3669415e+02</flt>
<flt>-1.8298459e+02</flt> <flt>-1.0800958e+02</flt> <flt>3.5341488e+00</flt>
<flt>1.7819289e+02</flt> <flt>4.1327627e+02</flt> <flt>5.6150926e+02</flt>
<flt>4.7538402e+02</flt> <flt>1.7712201e+02</flt> <flt>6.6954426e+01</flt>
<flt>5.8659595e+01</flt> <flt>1.2086997e+02</flt> <flt>1.2086997e+02</flt>
<flt>1.2086997e+02</flt> <flt>1.2086997e+02</flt> <flt>1.2086997e+02</flt>
<flt>1.2086997e+02</flt> <flt>1.2086997e+02</flt> <flt>1.2086997e+02</flt>
<flt>1.2086997e+02</flt> <flt>1.2086997e+02</flt> <flt>1.2086997e+02</flt>
<flt>1.6384897e+01</flt> <flt>2.5505194e+00</flt> <flt>-1.6094811e+00</flt>
<flt>1.7219181e+01</flt> <flt>2.6241163e+00</flt> <flt>1.2372196e+00</flt>
<flt>1.4961462e+01</flt> <flt>1.1751836e+00</flt> <flt>5.1613780e+00</flt>
<flt>1.0010350e+01</flt> <flt>2.7155696e-01</flt> <flt>2.9349617e+00</flt>
<flt>1.6831972e+01</flt> <flt>1.1751836e+00</flt> <flt>7.0423255e+00</flt>
<flt>5.7510680e+00</flt> <flt>-5.4765586e-01</flt> <flt>-1.5724235e+01</flt>
<flt>1.8971127e+00</flt> <flt>5.2075216e-01</flt> <flt>-1.2782196e+01</flt>
<flt>9.6545526e+00</flt> <flt>1.7214484e+00</flt> <flt>-1.2817956e+01</flt>
<flt>1.0203719e+01</flt> <flt>1.7214484e+00</flt> <flt>-1.9247201e+00</flt>
<flt>1.4718682e+01</flt> <flt>2.4402804e+00</flt> <flt>-5.9803406e+00</flt>
<flt>2.2509231e+00</flt> <flt>5.2075216e-01</flt> <flt>-5.1326061e+00</flt>
<flt>1.4862320e+00</flt> <flt>5.2075216e-01</flt> <flt>-5.0340528e+00</flt>
<flt>1.1907671e+00</flt> <flt>5.2075216e-01</flt> <flt>-1.8742882e-01</flt>
<flt>-2.5815988e+02</flt> <flt>-3.5502070e+02</flt> <flt>-3.9861006e+02</flt>
<flt>-3.3907346e+02</flt> <flt>-2.6194207e+02</flt> <flt>-9.7260022e+01</flt>
<flt>-6.4139681e+01</flt> <flt>-9.2412732e+01</flt> <flt>-1.0632728e+02</flt>
<flt>-1.7154033e+02</flt> <flt>-3.5526636e+02</flt> <flt>-4.5681631e+02</flt>
<flt>-3.8427877e+02</flt> <flt>-2.5910962e+02</flt> <flt>-1.2809602e+02</flt>
<flt>-3.2832429e+02</flt> <flt>-3.2832429e+02</flt> <flt>-3.2832429e+02</flt>
<flt>-3.2832429e+02</flt> <flt>-3.2832429e+02</flt> <flt>-3.2832429e+02</flt>
<flt>-3.2832429e+02</flt> <flt>-3.2832429e+02</flt> <flt>-3.2832429e+02</flt>
<flt>-3.2832429e+02</flt> <flt>-3.2832429e+02</flt> <flt>9.5338275e+00</flt>
<flt>-7.3725610e-02</flt> <flt>3.6643960e+00</flt> <flt>8.9649655e+00</flt>
<flt>9.6746009e-01</flt> <flt>2.3287774e+00</flt> <flt>7.2378368e+00</flt>
<flt>8.1338877e-01</flt> <flt>8.8422691e-01</flt> <flt>4.9306582e+00</flt>
<flt>1.2858419e+00</flt> <flt>2.6795588e+00</flt> <flt>7.2378368e+00</flt>
<flt>-2.4781429e-01</flt> <flt>-2.9835104e-01</flt> <flt>2.9864393e+00</flt>
<flt>-1.4614588e+00</flt> <flt>2.4835394e-01</flt> <flt>1.4693117e+00</flt>
<flt>-1.1527149e+00</flt> <flt>2.2052391e+00</flt> <flt>2.7301537e+00</flt>
<flt>-1.1600270e+00</flt> <flt>2.3175297e+00</flt> <flt>2.7301537e+00</flt>
<flt>-9.2401414e-01</flt> <flt>1.3366774e+00</flt> <flt>9.1802419e+00</flt>
<flt>-2.3484093e-01</flt> <flt>2.9289363e-01</flt> <flt>1.4693117e+00</flt>
<flt>-1.2812320e-01</flt> <flt>1.9662988e-01</flt> <flt>1.4693117e+00</flt>
<flt>-1.1571673e-01</flt> <flt>1.5943505e-01</flt> <flt>1.4693117e+00</flt>
<flt>2.8124461e+00</flt> <flt>-1.6196503e+01</flt> <flt>-5.4345021e+01</flt>
<flt>-8.1505677e+01</flt> <flt>-1.0265199e+02</flt> <flt>-1.0232416e+02</flt>
<flt>-9.5582616e+01</flt> <flt>-9.8180453e+01</flt> <flt>-1.0897089e+02</flt>
<flt>-1.1428095e+02</flt> <flt>-9.8121843e+01</flt> <flt>-6.6623980e+01</flt>
<flt>-3.1020207e+01</flt> <flt>-9.4765556e-01</flt> <flt>3.0762761e+00</flt>
<flt>-2.2282242e+00</flt> <flt>-4.1331363e+01</flt> <flt>-4.1331363e+01</flt>
<flt>-4.1331363e+01</flt> <flt>-4.1331363e+01</flt> <flt>-4.1331363e+01</flt>
<flt>-4.1331363e+01</flt> <flt>-4.1331363e+01</flt> <flt>-4.1331363e+01</flt>
<flt>-4.1331363e+01</flt> <flt>-4.1331363e+01</flt> <flt>-4.1331363e+01</flt>
<flt>1.6885700e+01</flt> <flt>-5.4734479e+00</flt> <flt>-3.7483975e-02</flt>
<flt>1.0943073e+01</flt> <flt>-5.4446770e+00</flt> <flt>7.2973238e-01</flt>
<flt>3.0099659e+00</flt> <flt>-1.8567154e+00</flt> <flt>4.0193457e-01</flt>
<flt>7.8734608e+00</flt> <flt>-8.8266624e+00</flt> <flt>7.2973238e-01</flt>
<flt>-9.2377697e-01</flt> <flt>-2.3459105e-01</flt> <flt>-5.0970147e-01</flt>
<flt>8.0694911e+00</flt> <flt>1.2826115e+00</flt> <flt>5.1746855e-01</flt>
<flt>4.8742089e+00</flt> <flt>3.6613002e-01</flt> <flt>1.3030204e+00</flt>
<flt>4.8689259e+00</flt> <flt>4.4725895e-01</flt> <flt>1.3030204e+00</flt>
<flt>1.5564176e+01</flt> <flt>6.9242641e-01</flt> <flt>-1.8205525e-01</flt>
<flt>3.8625514e+00</flt> <flt>1.1298534e+00</flt> <flt>5.1746855e-01</flt>
<flt>3.4965408e+00</flt> <flt>1.4600098e+00</flt> <flt>5.1746855e-01</flt>
<flt>3.4539903e+00</flt> <flt>1.5875772e+00</flt> <flt>5.1746855e-01</flt>
<flt>-5.1144473e-01</flt> <flt>1.2755989e+02</flt> <flt>9.2393192e+01</flt>
<flt>-5.8887107e+01</flt> <flt>-2.5673387e+02</flt> <flt>-2.5687967e+02</flt>
<flt>-8.6278225e+01</flt> <flt>-4.8386510e+00</flt> <flt>1.1121150e+02</flt>
<flt>2.8782537e+02</flt> <flt>5.1415051e+02</flt> <flt>6.4234130e+02</flt>
<flt>5.3153303e+02</flt> <flt>2.0451799e+02</flt> <flt>7.5625184e+01</flt>
<flt>6.2199438e+01</flt> <flt>1.4175446e+02</flt> <flt>1.4175446e+02</flt>
<flt>1.4175446e+02</flt> <flt>1.4175446e+02</flt> <flt>1.4175446e+02</flt>
<flt>1.4175446e+02</flt> <flt>1.4175446e+02</flt> <flt>1.4175446e+02</flt>
<flt>1.4175446e+02</flt> <flt>1.4175446e+02</flt> <flt>1.4175446e+02</flt>
<flt>2.3774766e+01</flt> <flt>3.7402827e+00</flt> <flt>1.0878214e+00</flt>
<flt>2.2002207e+01</flt> <flt>2.1606206e+00</flt> <flt>7.8097772e+00</flt>
<flt>1.4519253e+01</flt> <flt>8.4303697e-01</flt> <flt>4.4222519e+00</flt>
<flt>2.5675959e+01</flt> <flt>2.1606206e+00</flt> <flt>1.0486159e+01</flt>
<flt>8.2597994e+00</flt> <flt>-4.9896588e-01</flt> <flt>-2.5330693e+01</flt>
<flt>7.6152953e-01</flt> <flt>4.0226838e-01</flt> <flt>-2.0071524e+01</flt>
<flt>1.0947230e+01</flt> <flt>1.2427109e+00</flt> <flt>-2.0116912e+01</flt>
<flt>1.1644245e+01</flt> <flt>1.2427109e+00</flt> <flt>-7.2420888e+00</flt>
<flt>1.0948175e+01</flt> <flt>3.5725982e+00</flt> <flt>-1.0258260e+01</flt>
<flt>1.3088243e+00</flt> <flt>4.0226838e-01</flt> <flt>-8.9469340e+00</flt>
<flt>1.2595477e-01</flt> <flt>4.0226838e-01</flt> <flt>-8.7944858e+00</flt>
<flt>-3.3108784e-01</flt> <flt>4.0226838e-01</flt> <flt>1.2075185e-02</flt>
<flt>-4.0695881e+02</flt> <flt>-5.1925419e+02</flt> <flt>-5.0592539e+02</flt>
<flt>-3.9092124e+02</flt> <flt>-3.4484729e+02</flt> <flt>-3.4034997e+02</flt>
<flt>-3.7670556e+02</flt> <flt>-4.8720248e+02</flt> <flt>-6.1576833e+02</flt>
<flt>-6.6353170e+02</flt> <flt>-6.9775673e+02</flt> <flt>-7.0305059e+02</flt>
<flt>-5.7201109e+02</flt> <flt>-3.9542047e+02</flt> <flt>-2.0253512e+02</flt>
<flt>-5.0787147e+02</flt> <flt>-5.0787147e+02</flt> <flt>-5.0787147e+02</flt>
<flt>-5.0787147e+02</flt> <flt>-5.0787147e+02</flt> <flt>-5.0787147e+02</flt>
<flt>-5.0787147e+02</flt> <flt>-5.0787147e+02</flt> <flt>-5.0787147e+02</flt>
<flt>-5.0787147e+02</flt> <flt>-5.0787147e+02</flt> <flt>9.2224520e+00</flt>
<flt>1.0150256e+00</flt> <flt>2.3670937e+00</flt> <flt>7.4476675e+00</flt>
<flt>8.3644117e-01</flt> <flt>8.9510648e-01</flt> <flt>5.0742163e+00</flt>
<flt>1.3334399e+00</flt> <flt>2.7179108e+00</flt> <flt>7.4476675e+00</flt>
<flt>-2.6358019e-01</flt> <flt>-3.1276078e-01</flt> <flt>3.0736564e+00</flt>
<flt>-1.5155984e+00</flt> <flt>2.5128162e-01</flt> <flt>1.3850446e+00</flt>
<flt>-1.2126218e+00</flt> <flt>2.1992420e+00</flt> <flt>2.5881351e+00</flt>
<flt>-1.2201086e+00</flt> <flt>2.3142152e+00</flt> <flt>2.5881351e+00</flt>
<flt>-7.0281267e-01</flt> <flt>1.3953959e+00</flt> <flt>8.6319684e+00</flt>
<flt>-2.4587720e-01</flt> <flt>2.9738644e-01</flt> <flt>1.3850446e+00</flt>
<flt>-1.3540940e-01</flt> <flt>1.9773999e-01</flt> <flt>1.3850446e+00</flt>
<flt>-1.2256697e-01</flt> <flt>1.5923813e-01</flt> <flt>1.3850446e+00</flt>
<flt>2.8942162e+00</flt> <flt>-1.6907306e+01</flt> <flt>-5.6012020e+01</flt>
<flt>-8.3452821e+01</flt> <flt>-1.0409746e+02</flt> <flt>-1.0330136e+02</flt>
<flt>-9.5825630e+01</flt> <flt>-9.8414216e+01</flt> <flt>-1.0972784e+02</flt>
<flt>-1.1553009e+02</flt> <flt>-9.9013236e+01</flt> <flt>-6.6630778e+01</flt>
<flt>-3.0349027e+01</flt> <flt>-1.8939398e-01</flt> <flt>3.2140916e+00</flt>
<flt>-2.3948141e+00</flt> <flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt>
<flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt>
<flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt>
<flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt> <flt>-4.2783749e+01</flt>
<flt>9.5544029e+00</flt> <flt>1.2029939e+00</flt> <flt>1.3465588e+00</flt>
<flt>5.0775382e+00</flt> <flt>2.2021889e+00</flt> <flt>7.7591792e-01</flt>
<flt>8.4230904e+00</flt> <flt>-4.3444573e-02</flt> <flt>1.3465588e+00</flt>
<flt>2.2174459e+00</flt> <flt>1.9423152e+00</flt> <flt>-4.7647418e-01</flt>
<flt>-6.2303741e-01</flt> <flt>7.0307190e-01</flt> <flt>4.3904414e-01</flt>
<flt>-1.5750424e+00</flt> <flt>2.2272194e+00</flt> <flt>1.0461357e+00</flt>
<flt>-1.5887371e+00</flt> <flt>2.4375246e+00</flt> <flt>1.0461357e+00</flt>
<flt>9.2370522e+00</flt> <flt>5.8812779e-01</flt> <flt>8.7140312e-01</flt>
<flt>3.2406135e-02</flt> <flt>7.2687170e-01</flt> <flt>4.3904414e-01</flt>
<flt>8.9430779e-02</flt> <flt>6.7543314e-01</flt> <flt>4.3904414e-01</flt>
<flt>9.6060180e-02</flt> <flt>6.5555807e-01</flt> <flt>4.3904414e-01</flt>
<flt>-3.4314610e-01</flt> <flt>-1.0610882e+01</flt> <flt>-5.6449305e+01</flt>
<flt>-1.5264920e+02</flt> <flt>-2.7361479e+02</flt> <flt>-2.7911342e+02</flt>
<flt>-2.0167266e+02</flt> <flt>-1.6678913e+02</flt> <flt>-1.1813198e+02</flt>
<flt>-3.5801743e+01</flt> <flt>8.2364500e+01</flt> <flt>2.3673636e+02</flt>
<flt>2.5744831e+02</flt> <flt>1.8827570e+01</flt> <flt>-4.9542846e+01</flt>
<flt>-7.3392036e+00</flt> <flt>-2.2085424e+01</flt> <flt>-2.2085424e+01</flt>
<flt>-2.2085424e+01</flt> <flt>-2.2085424e+01</flt> <flt>-2.2085424e+01</flt>
<flt>-2.2085424e+01</flt> <flt>-2.2085424e+01</flt> <flt>-2.2085424e+01</flt>
<flt>-2.2085424e+01</flt> <flt>-2.2085424e+01</flt> <flt>-2.2085424e+01</flt>
<flt>2.4334589e+01</flt> <flt>3.0456684e+00</flt> <flt>8.5888881e+00</flt>
<flt>1.5939391e+01</flt> <flt>1.3813320e+00</flt> <flt>4.9340395e+00</flt>
<flt>2.8445317e+01</flt> <flt>3.0456684e+00</flt> <flt>1.1385162e+01</flt>
<flt>8.9476298e+00</flt> <flt>-2.8943817e-01</flt> <flt>-2.5450938e+01</flt>
<flt>3.9752289e-01</flt> <flt>1.6095780e-01</flt> <flt>-2.0179248e+01</flt>
<flt>9.9669451e+00</flt> <flt>6.5628220e-01</flt> <flt>-2.0222298e+01</flt>
<flt>1.0628050e+01</flt> <flt>6.5628220e-01</flt> <flt>-7.3612220e+00</flt>
<flt>8.4069327e+00</flt> <flt>2.2920486e+00</flt> <flt>-1.0594888e+01</flt>
<flt>9.3696059e-01</flt> <flt>1.6095780e-01</flt> <flt>-9.3023878e+00</flt>
<flt>-2.2892741e-01</flt> <flt>1.6095780e-01</flt> <flt>-9.1521281e+00</flt>
<flt>-6.7940863e-01</flt> <flt>1.6095780e-01</flt> <flt>2.5136184e-01</flt>
<flt>-4.1195537e+02</flt> <flt>-5.0563006e+02</flt> <flt>-4.7986040e+02</flt>
<flt>-3.7048651e+02</flt> <flt>-3.3914961e+02</flt> <flt>-3.7141826e+02</flt>
<flt>-4.1678118e+02</flt> <flt>-5.2587163e+02</flt> <flt>-6.5756548e+02</flt>
<flt>-7.3166824e+02</flt> <flt>-7.8075168e+02</flt> <flt>-7.7511894e+02</flt>
<flt>-6.2439130e+02</flt> <flt>-4.1863535e+02</flt> <flt>-2.0936033e+02</flt>
<flt>-5.0058036e+02</flt> <flt>-5.0058036e+02</flt> <flt>-5.0058036e+02</flt>
<flt>-5.0058036e+02</flt> <flt>-5.0058036e+02</flt> <flt>-5.0058036e+02</flt>
<flt>-5.0058036e+02</flt> <flt>-5.0058036e+02</flt> <flt>-5.0058036e+02</flt>
<flt>-5.0058036e+02</flt> <flt>-5.0058036e+02</flt> <flt>8.2184576e+00</flt>
<flt>1.1155868e+00</flt> <flt>1.2958935e+00</flt> <flt>5.5677592e+00</flt>
<flt>1.6749221e+00</flt> <flt>3.4074470e+00</flt> <flt>8.2184576e+00</flt>
<flt>-1.0216068e-01</flt> <flt>-1.6664145e-01</flt> <flt>3.3243031e+00</flt>
<flt>-7.6689989e-01</flt> <flt>1.1078968e-01</flt> <flt>1.1255226e+00</flt>
<flt>-6.8033512e-01</flt> <flt>1.4264386e+00</flt> <flt>2.0594869e+00</flt>
<flt>-6.8568890e-01</flt> <flt>1.5086546e+00</flt> <flt>2.0594869e+00</flt>
<flt>4.9571379e-02</flt> <flt>1.1375826e-01</flt> <flt>6.9666531e+00</flt>
<flt>-6.6189702e-02</flt> <flt>1.3623315e-01</flt> <flt>1.1255226e+00</flt>
<flt>-5.2267877e-03</flt> <flt>8.1242118e-02</flt> <flt>1.1255226e+00</flt>
<flt>1.8604568e-03</flt> <flt>5.9994426e-02</flt> <flt>1.1255226e+00</flt>
<flt>3.1394428e+00</flt> <flt>-6.7406007e+00</flt> <flt>-3.4578223e+01</flt>
<flt>-5.9676181e+01</flt> <flt>-8.8616860e+01</flt> <flt>-9.4357296e+01</flt>
<flt>-9.6691188e+01</flt> <flt>-9.9506125e+01</flt> <flt>-1.0402425e+02</flt>
<flt>-1.0312961e+02</flt> <flt>-9.0604220e+01</flt> <flt>-6.8712706e+01</flt>
<flt>-3.9745157e+01</flt> <flt>-8.8861531e+00</flt> <flt>2.9603145e+00</flt>
<flt>4.5783294e-01</flt> <flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt>
<flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt>
<flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt>
<flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt>
<flt>7.4209388e+00</flt> <flt>7.6567603e+00</flt> <flt>1.4379240e+00</flt>
<flt>6.0867543e+00</flt> <flt>9.7008052e+00</flt> <flt>1.1155868e+00</flt>
<flt>6.3176190e+00</flt> <flt>4.6787171e+00</flt> <flt>-2.6454725e-01</flt>
<flt>-1.0129437e+01</flt> <flt>3.5195184e-01</flt> <flt>1.7798158e-01</flt>
<flt>-8.5608512e+00</flt> <flt>4.4294112e+00</flt> <flt>5.0559696e-01</flt>
<flt>-8.5826292e+00</flt> <flt>4.7638487e+00</flt> <flt>5.0559696e-01</flt>
<flt>1.4366113e+00</flt> <flt>2.3788549e+00</flt> <flt>7.7451370e-01</flt>
<flt>-4.2688912e+00</flt> <flt>5.6475399e-01</flt> <flt>1.7798158e-01</flt>
<flt>-3.7590143e+00</flt> <flt>1.0482419e-01</flt> <flt>1.7798158e-01</flt>
<flt>-3.6997386e+00</flt> <flt>-7.2885615e-02</flt> <flt>1.7798158e-01</flt>
<flt>3.3160298e-02</flt> <flt>-1.6728345e+02</flt> <flt>-2.1238455e+02</flt>
<flt>-2.4275010e+02</flt> <flt>-2.6247164e+02</flt> <flt>-2.5930733e+02</flt>
<flt>-2.4704383e+02</flt> <flt>-2.4921763e+02</flt> <flt>-2.6282760e+02</flt>
<flt>-2.7030406e+02</flt> <flt>-2.5035504e+02</flt> <flt>-2.1118669e+02</flt>
<flt>-1.6849516e+02</flt> <flt>-2.4455469e+02</flt> <flt>-2.0336674e+02</flt>
<flt>-8.9311219e+01</flt> <flt>-1.9747336e+02</flt> <flt>-1.9747336e+02</flt>
<flt>-1.9747336e+02</flt> <flt>-1.9747336e+02</flt> <flt>-1.9747336e+02</flt>
<flt>-1.9747336e+02</flt> <flt>-1.9747336e+02</flt> <flt>-1.9747336e+02</flt>
<flt>-1.9747336e+02</flt> <flt>-1.9747336e+02</flt> <flt>-1.9747336e+02</flt>
<flt>1.3062190e+01</flt> <flt>1.5372561e+00</flt> <flt>4.4101492e+00</flt>
<flt>1.8372041e+01</flt> <flt>1.2958935e+00</flt> <flt>9.0587134e+00</flt>
<flt>7.4956761e+00</flt> <flt>-1.8085297e-01</flt> <flt>-1.7927362e+01</flt>
<flt>4.0770284e-01</flt> <flt>6.2406019e-02</flt> <flt>-1.4447003e+01</flt>
<flt>7.1124315e+00</flt> <flt>3.8056625e-01</flt> <flt>-1.4478681e+01</flt>
<flt>7.5989004e+00</flt> <flt>3.8056625e-01</flt> <flt>-3.4225952e+00</flt>
<flt>5.6610212e+00</flt> <flt>8.7214161e-01</flt> <flt>-7.5837330e+00</flt>
<flt>7.8329013e-01</flt> <flt>6.2406019e-02</flt> <flt>-6.6838206e+00</flt>
<flt>-2.8467582e-02</flt> <flt>6.2406019e-02</flt> <flt>-6.5792013e+00</flt>
<flt>-3.4211830e-01</flt> <flt>6.2406019e-02</flt> <flt>2.5723400e-01</flt>
<flt>-2.9439740e+02</flt> <flt>-3.5600306e+02</flt> <flt>-3.5310155e+02</flt>
<flt>-3.0153336e+02</flt> <flt>-2.8148460e+02</flt> <flt>-2.8562547e+02</flt>
<flt>-3.0650978e+02</flt> <flt>-3.6439866e+02</flt> <flt>-4.3105409e+02</flt>
<flt>-4.5695801e+02</flt> <flt>-4.6203368e+02</flt> <flt>-4.9737208e+02</flt>
<flt>-4.6476641e+02</flt> <flt>-3.2287241e+02</flt> <flt>-1.5363802e+02</flt>
<flt>-3.4853260e+02</flt> <flt>-3.4853260e+02</flt> <flt>-3.4853260e+02</flt>
<flt>-3.4853260e+02</flt> <flt>-3.4853260e+02</flt> <flt>-3.4853260e+02</flt>
<flt>-3.4853260e+02</flt> <flt>-3.4853260e+02</flt> <flt>-3.4853260e+02</flt>
<flt>-3.4853260e+02</flt> <flt>-3.4853260e+02</flt> <flt>6.2452079e+00</flt>
<flt>9.8195526e-01</flt> <flt>1.6083364e+00</flt> <flt>5.5677592e+00</flt>
<flt>-5.9908558e-02</flt> <flt>-9.9379636e-02</flt> <flt>3.6849170e+00</flt>
<flt>-1.5804202e-01</flt> <flt>3.1315888e-02</flt> <flt>7.6426621e-01</flt>
<flt>-1.6568995e-01</flt> <flt>7.0580018e-01</flt> <flt>1.3697429e+00</flt>
<flt>-1.6827122e-01</flt> <flt>7.4543988e-01</flt> <flt>1.3697429e+00</flt>
<flt>-2.6274604e-02</flt> <flt>-3.3825452e-01</flt> <flt>4.7459892e+00</flt>
<flt>5.3975613e-02</flt> <flt>3.9014455e-02</flt> <flt>7.6426621e-01</flt>
<flt>7.2421488e-02</flt> <flt>2.2375523e-02</flt> <flt>7.6426621e-01</flt>
<flt>7.4565914e-02</flt> <flt>1.5946495e-02</flt> <flt>7.6426621e-01</flt>
<flt>3.4836685e+00</flt> <flt>4.9530800e-01</flt> <flt>-1.3411190e+01</flt>
<flt>-2.8772311e+01</flt> <flt>-5.0366520e+01</flt> <flt>-5.6344546e+01</flt>
<flt>-6.1181499e+01</flt> <flt>-6.3014086e+01</flt> <flt>-6.3447977e+01</flt>
<flt>-6.0408377e+01</flt> <flt>-5.3639053e+01</flt> <flt>-4.3114991e+01</flt>
<flt>-2.6871864e+01</flt> <flt>-6.5464646e+00</flt> <flt>3.4972224e+00</flt>
<flt>2.0177324e+00</flt> <flt>-7.1440162e+00</flt> <flt>-7.1440162e+00</flt>
<flt>-7.1440162e+00</flt> <flt>-7.1440162e+00</flt> <flt>-7.1440162e+00</flt>
<flt>-7.1440162e+00</flt> <flt>-7.1440162e+00</flt> <flt>-7.1440162e+00</flt>
<flt>-7.1440162e+00</flt> <flt>-7.1440162e+00</flt> <flt>-7.1440162e+00</flt>
<flt>2.3090388e+01</flt> <flt>-6.4501515e+00</flt> <flt>1.6244418e+00</flt>
<flt>3.9080912e+00</flt> <flt>3.0853663e+00</flt> <flt>-4.3638916e-01</flt>
<flt>-5.0155752e+00</flt> <flt>4.8469109e-01</flt> <flt>3.7754401e-01</flt>
<flt>-4.8388738e+00</flt> <flt>3.2670233e+00</flt> <flt>8.9777712e-01</flt>
<flt>-4.8569285e+00</flt> <flt>3.5442827e+00</flt> <flt>8.9777712e-01</flt>
<flt>6.0500933e+00</flt> <flt>9.8539145e-01</flt> <flt>1.2018189e+00</flt>
<flt>-1.9040675e+00</flt> <flt>5.9767298e-01</flt> <flt>3.7754401e-01</flt>
<flt>-1.6333613e+00</flt> <flt>3.5348495e-01</flt> <flt>3.7754401e-01</flt>
<flt>-1.6018903e+00</flt> <flt>2.5913445e-01</flt> <flt>3.7754401e-01</flt>
<flt>-2.3234386e-01</flt> <flt>-8.1232545e+01</flt> <flt>-1.3189411e+02</flt>
<flt>-2.0124765e+02</flt> <flt>-2.8186148e+02</flt> <flt>-2.8696911e+02</flt>
<flt>-2.4753177e+02</flt> <flt>-2.3290534e+02</flt> <flt>-2.1575620e+02</flt>
<flt>-1.7751917e+02</flt> <flt>-1.0769365e+02</flt> <flt>-9.6690897e+00</flt>
<flt>9.2573423e+01</flt> <flt>-8.6425912e+01</flt> <flt>-1.1516413e+02</flt>
<flt>-4.3226843e+01</flt> <flt>-1.0484346e+02</flt> <flt>-1.0484346e+02</flt>
<flt>-1.0484346e+02</flt> <flt>-1.0484346e+02</flt> <flt>-1.0484346e+02</flt>
<flt>-1.0484346e+02</flt> <flt>-1.0484346e+02</flt> <flt>-1.0484346e+02</flt>
<flt>-1.0484346e+02</flt> <flt>-1.0484346e+02</flt> <flt>-1.0484346e+02</flt>
<flt>4.6386643e+01</flt> <flt>3.4532648e+00</flt> <flt>1.3247853e+01</flt>
<flt>1.0207001e+01</flt> <flt>-2.4527397e-01</flt> <flt>-3.0290475e+01</flt>
<flt>1.5691896e-01</flt> <flt>9.3199224e-02</flt> <flt>-2.3775218e+01</flt>
<flt>1.1112563e+01</flt> <flt>4.9282616e-01</flt> <flt>-2.3823071e+01</flt>
<flt>1.1847435e+01</flt> <flt>4.9282616e-01</flt> <flt>-1.0872496e+01</flt>
<flt>8.8446231e+00</flt> <flt>2.6560885e+00</flt> <flt>-1.2728423e+01</flt>
<flt>7.9461419e-01</flt> <flt>9.3199224e-02</flt> <flt>-1.1200497e+01</flt>
<flt>-5.8363807e-01</flt> <flt>9.3199224e-02</flt> <flt>-1.1022867e+01</flt>
<flt>-1.1161736e+00</flt> <flt>9.3199224e-02</flt> <flt>3.7343966e-01</flt>
<flt>-4.8976372e+02</flt> <flt>-5.8875238e+02</flt> <flt>-5.3340438e+02</flt>
<flt>-3.7957241e+02</flt> <flt>-3.4780472e+02</flt> <flt>-4.2194415e+02</flt>
<flt>-4.8962559e+02</flt> <flt>-6.3343040e+02</flt> <flt>-8.1370452e+02</flt>
<flt>-9.4106731e+02</flt> <flt>-1.0522321e+03</flt> <flt>-9.5677202e+02</flt>
<flt>-7.4035571e+02</flt> <flt>-4.9093447e+02</flt> <flt>-2.4890001e+02</flt>
<flt>-5.9176012e+02</flt> <flt>-5.9176012e+02</flt> <flt>-5.9176012e+02</flt>
<flt>-5.9176012e+02</flt> <flt>-5.9176012e+02</flt> <flt>-5.9176012e+02</flt>
<flt>-5.9176012e+02</flt> <flt>-5.9176012e+02</flt> <flt>-5.9176012e+02</flt>
<flt>-5.9176012e+02</flt> <flt>-5.9176012e+02</flt> <flt>1.0240993e+01</flt>
<flt>-1.0216068e-01</flt> <flt>-1.6664145e-01</flt> <flt>3.3243031e+00</flt>
<flt>-7.6689989e-01</flt> <flt>1.1078968e-01</flt> <flt>1.1255226e+00</flt>
<flt>-6.8033512e-01</flt> <flt>1.4264386e+00</flt> <flt>2.0594869e+00</flt>
<flt>-6.8568890e-01</flt> <flt>1.5086546e+00</flt> <flt>2.0594869e+00</flt>
<flt>4.9571379e-02</flt> <flt>1.1375826e-01</flt> <flt>6.9666531e+00</flt>
<flt>-6.6189702e-02</flt> <flt>1.3623315e-01</flt> <flt>1.1255226e+00</flt>
<flt>-5.2267877e-03</flt> <flt>8.1242118e-02</flt> <flt>1.1255226e+00</flt>
<flt>1.8604568e-03</flt> <flt>5.9994426e-02</flt> <flt>1.1255226e+00</flt>
<flt>3.1394428e+00</flt> <flt>-6.7406007e+00</flt> <flt>-3.4578223e+01</flt>
<flt>-5.9676181e+01</flt> <flt>-8.8616860e+01</flt> <flt>-9.4357296e+01</flt>
<flt>-9.6691188e+01</flt> <flt>-9.9506125e+01</flt> <flt>-1.0402425e+02</flt>
<flt>-1.0312961e+02</flt> <flt>-9.0604220e+01</flt> <flt>-6.8712706e+01</flt>
<flt>-3.9745157e+01</flt> <flt>-8.8861531e+00</flt> <flt>2.9603145e+00</flt>
<flt>4.5783294e-01</flt> <flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt>
<flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt>
<flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt>
<flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt> <flt>-2.3610701e+01</flt>
<flt>8.9580616e+00</flt> <flt>6.3888523e+00</flt> <flt>-3.8665768e-02</flt>
<flt>-1.4760823e+01</flt> <flt>2.8570524e-01</flt> <flt>-7.9384601e-02</flt>
<flt>-1.1995227e+01</flt> <flt>5.4731403e+00</flt> <flt>1.8562027e-02</flt>
<flt>-1.2020542e+01</flt> <flt>5.8619010e+00</flt> <flt>1.8562027e-02</flt>
<flt>-2.2723379e+00</flt> <flt>3.6980665e+00</flt> <flt>-2.2676742e-01</flt>
<flt>-6.4655489e+00</flt> <flt>5.8691474e-01</flt> <flt>-7.9384601e-02</flt>
<flt>-5.7438467e+00</flt> <flt>-6.4090079e-02</flt> <flt>-7.9384601e-02</flt>
<flt>-5.6599452e+00</flt> <flt>-3.1562834e-01</flt> <flt>-7.9384601e-02</flt>
<flt>3.5867524e-01</flt> <flt>-2.4711678e+02</flt> <flt>-2.8395727e+02</flt>
<flt>-2.8218039e+02</flt> <flt>-2.5196233e+02</flt> <flt>-2.4064162e+02</flt>
<flt>-2.4475695e+02</flt> <flt>-2.5776993e+02</flt> <flt>-2.9264396e+02</flt>
<flt>-3.3288058e+02</flt> <flt>-3.4935054e+02</flt> <flt>-3.5378129e+02</flt>
<flt>-3.7635759e+02</flt> <flt>-4.2791746e+02</flt> <flt>-2.9355990e+02</flt>
<flt>-1.3360955e+02</flt> <flt>-2.7951246e+02</flt> <flt>-2.7951246e+02</flt>
<flt>-2.7951246e+02</flt> <flt>-2.7951246e+02</flt> <flt>-2.7951246e+02</flt>
<flt>-2.7951246e+02</flt> <flt>-2.7951246e+02</flt> <flt>-2.7951246e+02</flt>
<flt>-2.7951246e+02</flt> <flt>-2.7951246e+02</flt> <flt>-2.7951246e+02</flt>
<flt>5.8817827e+00</flt> <flt>-4.1401292e-02</flt> <flt>-1.1356675e+01</flt>
<flt>3.0535694e-01</flt> <flt>-5.8345880e-02</flt> <flt>-9.2771602e+00</flt>
<flt>4.4008943e+00</flt> <flt>5.1842217e-02</flt> <flt>-9.2974036e+00</flt>
<flt>4.7117649e+00</flt> <flt>5.1842217e-02</flt> <flt>-1.2976312e+00</flt>
<flt>3.2514481e+00</flt> <flt>-2.8189047e-01</flt> <flt>-4.9368544e+00</flt>
<flt>5.3846688e-01</flt> <flt>-5.8345880e-02</flt> <flt>-4.3783197e+00</flt>
<flt>3.4645800e-02</flt> <flt>-5.8345880e-02</flt> <flt>-4.3133872e+00</flt>
<flt>-1.6002293e-01</flt> <flt>-5.8345880e-02</flt> <flt>2.7947023e-01</flt>
<flt>-1.9015542e+02</flt> <flt>-2.2175278e+02</flt> <flt>-2.2564417e+02</flt>
<flt>-2.0608673e+02</flt> <flt>-1.9512519e+02</flt> <flt>-1.8859064e+02</flt>
<flt>-1.9521186e+02</flt> <flt>-2.1930998e+02</flt> <flt>-2.4543272e+02</flt>
<flt>-2.4876038e+02</flt> <flt>-2.3919275e+02</flt> <flt>-2.4083722e+02</flt>
<flt>-2.6404250e+02</flt> <flt>-2.2627483e+02</flt> <flt>-1.0261262e+02</flt>
<flt>-2.1631832e+02</flt> <flt>-2.1631832e+02</flt> <flt>-2.1631832e+02</flt>
<flt>-2.1631832e+02</flt> <flt>-2.1631832e+02</flt> <flt>-2.1631832e+02</flt>
<flt>-2.1631832e+02</flt> <flt>-2.1631832e+02</flt> <flt>-2.1631832e+02</flt>
<flt>-2.1631832e+02</flt> <flt>-2.1631832e+02</flt> <flt>3.9966334e+00</flt>
<flt>4.7054325e-01</flt> <flt>-3.2991800e-02</flt> <flt>4.5149554e-01</flt>
<flt>4.1184326e-01</flt> <flt>-2.6246843e-03</flt> <flt>7.6382312e-01</flt>
<flt>4.1245468e-01</flt> <flt>-1.2014009e-02</flt> <flt>7.6382312e-01</flt>
<flt>-5.9052441e-01</flt> <flt>-5.9426993e-01</flt> <flt>2.8763646e+00</flt>
<flt>1.6829729e-01</flt> <flt>-4.3966646e-02</flt> <flt>4.5149554e-01</flt>
<flt>1.4200141e-01</flt> <flt>-2.0246685e-02</flt> <flt>4.5149554e-01</flt>
<flt>1.3894438e-01</flt> <flt>-1.1081656e-02</flt> <flt>4.5149554e-01</flt>
<flt>3.7808423e+00</flt> <flt>7.6330783e+00</flt> <flt>9.6754140e+00</flt>
<flt>6.8152038e+00</flt> <flt>-2.8911981e+00</flt> <flt>-7.5955054e+00</flt>
<flt>-1.3409209e+01</flt> <flt>-1.3872481e+01</flt> <flt>-1.0487490e+01</flt>
<flt>-6.2098967e+00</flt> <flt>-6.2022143e+00</flt> <flt>-8.3881160e+00</flt>
<flt>-7.4546354e+00</flt> <flt>-1.4556671e+00</flt> <flt>4.1514777e+00</flt>
<flt>3.3610804e+00</flt> <flt>1.0184295e+01</flt> <flt>1.0184295e+01</flt>
<flt>1.0184295e+01</flt> <flt>1.0184295e+01</flt> <flt>1.0184295e+01</flt>
<flt>1.0184295e+01</flt> <flt>1.0184295e+01</flt> <flt>1.0184295e+01</flt>
<flt>1.0184295e+01</flt> <flt>1.0184295e+01</flt> <flt>1.0184295e+01</flt>
<flt>1.9768922e+02</flt> <flt>4.8235457e+01</flt> <flt>-1.5584791e+01</flt>
<flt>9.3071809e+01</flt> <flt>-2.5057486e+01</flt> <flt>6.3227241e-01</flt>
<flt>9.3285377e+01</flt> <flt>-2.8337174e+01</flt> <flt>6.3227241e-01</flt>
<flt>1.4524225e+01</flt> <flt>-4.7004891e+00</flt> <flt>-1.4222794e+00</flt>
<flt>3.6665396e+01</flt> <flt>3.5104901e+01</flt> <flt>-2.0628735e+00</flt>
<flt>2.2702358e+01</flt> <flt>4.1960720e+01</flt> <flt>1.0152140e+00</flt>
<flt>1.8876898e+01</flt> <flt>4.4608924e+01</flt> <flt>6.9754577e+00</flt>
<flt>-2.2893383e-01</flt> <flt>1.5935679e+03</flt> <flt>2.6183624e+03</flt>
<flt>2.3805481e+03</flt> <flt>2.1158030e+03</flt> <flt>1.9958863e+03</flt>
<flt>1.6843835e+03</flt> <flt>1.5142614e+03</flt> <flt>1.2782905e+03</flt>
<flt>1.0540917e+03</flt> <flt>9.4831804e+02</flt> <flt>9.1917431e+02</flt>
<flt>8.7603445e+02</flt> <flt>7.6546563e+02</flt> <flt>8.5183619e+02</flt>
<flt>5.8227606e+02</flt> <flt>3.7760271e+03</flt> <flt>4.6101629e+03</flt>
<flt>5.2295253e+03</flt> <flt>5.5189148e+03</flt> <flt>5.5080943e+03</flt>
<flt>5.4997406e+03</flt> <flt>5.4978285e+03</flt> <flt>4.2954131e+03</flt>
<flt>4.1422182e+03</flt> <flt>4.1131623e+03</flt> <flt>3.7283113e+03</flt>
<flt>5.1045300e+01</flt> <flt>-3.2439222e+01</flt> <flt>1.4615286e+01</flt>
<flt>3.2330871e+00</flt> <flt>2.2016720e-01</flt> <flt>1.4655442e+01</flt>
<flt>2.6164215e+00</flt> <flt>2.2016720e-01</flt> <flt>1.8469966e+00</flt>
<flt>3.4409777e+00</flt> <flt>2.4516828e-01</flt> <flt>5.4599006e-01</flt>
<flt>2.2711803e+01</flt> <flt>2.0384482e+00</flt> <flt>-4.1507979e+00</flt>
<flt>2.8009997e+01</flt> <flt>1.0589107e+00</flt> <flt>-5.1245421e+00</flt>
<flt>2.9797950e+01</flt> <flt>2.1242147e+00</flt> <flt>-1.5803798e-02</flt>
<flt>1.3697538e+02</flt> <flt>4.8874562e+02</flt> <flt>4.4760428e+02</flt>
<flt>3.5852884e+02</flt> <flt>3.0769995e+02</flt> <flt>2.0497360e+02</flt>
<flt>1.6909049e+02</flt> <flt>1.4744260e+02</flt> <flt>1.2819883e+02</flt>
<flt>9.1654412e+01</flt> <flt>4.5697963e+01</flt> <flt>9.9733374e+00</flt>
<flt>-7.6523111e+00</flt> <flt>-1.5967117e+01</flt> <flt>-1.0130853e+01</flt>
<flt>1.0080819e+03</flt> <flt>1.3066924e+03</flt> <flt>1.4040504e+03</flt>
<flt>1.3818884e+03</flt> <flt>1.3812593e+03</flt> <flt>1.3809256e+03</flt>
<flt>1.3809707e+03</flt> <flt>1.5079327e+03</flt> <flt>1.8640092e+03</flt>
<flt>2.0680899e+03</flt> <flt>2.1201027e+03</flt> <flt>6.3462963e+01</flt>
<flt>-1.3327118e-01</flt> <flt>1.3872770e-01</flt> <flt>3.6143548e+00</flt>
<flt>-1.3311799e-01</flt> <flt>1.3637531e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.1481511e-01</flt> <flt>6.4159452e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.6481353e+00</flt> <flt>6.2657485e-01</flt> <flt>5.4534276e+00</flt>
<flt>-1.4951131e+00</flt> <flt>4.1421464e-01</flt> <flt>6.1356879e+00</flt>
<flt>-1.7488185e+00</flt> <flt>2.7865652e-01</flt> <flt>7.1584424e+00</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>-1.9285712e+00</flt> <flt>-1.3551989e+00</flt> <flt>-2.6522976e-01</flt>
<flt>5.5512587e-01</flt> <flt>7.2600478e-01</flt> <flt>-1.2649543e+00</flt>
<flt>-3.6576079e+01</flt> <flt>-6.2256940e+01</flt> <flt>-3.3832113e+01</flt>
<flt>8.0723189e+01</flt> <flt>-1.3720703e+01</flt> <flt>8.2107975e+00</flt>
<flt>7.8314073e+01</flt> <flt>-2.2284793e+01</flt> <flt>1.3394813e+00</flt>
<flt>9.4562316e+00</flt> <flt>-4.0932958e+00</flt> <flt>-1.1105230e+00</flt>
<flt>3.3875183e+01</flt> <flt>1.2465799e+01</flt> <flt>-1.3327118e-01</flt>
<flt>2.8724981e+01</flt> <flt>1.7111491e+01</flt> <flt>-1.3327118e-01</flt>
<flt>2.8126244e+01</flt> <flt>1.8906515e+01</flt> <flt>-1.3327118e-01</flt>
<flt>-1.5949347e-01</flt> <flt>1.2338769e+03</flt> <flt>2.1291362e+03</flt>
<flt>2.2226386e+03</flt> <flt>1.8869228e+03</flt> <flt>1.7371098e+03</flt>
<flt>1.3932893e+03</flt> <flt>1.2208978e+03</flt> <flt>1.0055519e+03</flt>
<flt>8.1018551e+02</flt> <flt>7.1270062e+02</flt> <flt>6.8298332e+02</flt>
<flt>6.6204654e+02</flt> <flt>6.0587875e+02</flt> <flt>6.9880347e+02</flt>
<flt>4.7939906e+02</flt> <flt>1.9946532e+03</flt> <flt>1.9946532e+03</flt>
<flt>1.9946532e+03</flt> <flt>1.9946532e+03</flt> <flt>1.9946532e+03</flt>
<flt>1.9946532e+03</flt> <flt>1.9946532e+03</flt> <flt>1.9946532e+03</flt>
<flt>1.9946532e+03</flt> <flt>1.9946532e+03</flt> <flt>1.9946532e+03</flt>
<flt>3.9443184e+01</flt> <flt>2.9725570e+01</flt> <flt>-1.9273494e+01</flt>
<flt>1.6575775e+01</flt> <flt>1.7611568e+00</flt> <flt>-7.9888530e-01</flt>
<flt>8.1454582e+00</flt> <flt>2.2371708e+00</flt> <flt>-8.8065789e+00</flt>
<flt>3.8231734e+00</flt> <flt>1.3872770e-01</flt> <flt>-7.3927237e+00</flt>
<flt>2.5478184e+00</flt> <flt>1.3872770e-01</flt> <flt>-7.2283560e+00</flt>
<flt>2.0550408e+00</flt> <flt>1.3872770e-01</flt> <flt>2.5281247e-01</flt>
<flt>-3.9696016e+02</flt> <flt>-5.7155983e+02</flt> <flt>-5.6664651e+02</flt>
<flt>-4.8724705e+02</flt> <flt>-4.7192630e+02</flt> <flt>-4.1568860e+02</flt>
<flt>-3.6092277e+02</flt> <flt>-2.5340458e+02</flt> <flt>-1.5625455e+02</flt>
<flt>-1.5554881e+02</flt> <flt>-2.1758742e+02</flt> <flt>-2.6977852e+02</flt>
<flt>-2.6861852e+02</flt> <flt>-2.7868773e+02</flt> <flt>-1.7736384e+02</flt>
<flt>-5.4758062e+02</flt> <flt>-5.4758062e+02</flt> <flt>-5.4758062e+02</flt>
<flt>-5.4758062e+02</flt> <flt>-5.4758062e+02</flt> <flt>-5.4758062e+02</flt>
<flt>-5.4758062e+02</flt> <flt>-5.4758062e+02</flt> <flt>-5.4758062e+02</flt>
<flt>-5.4758062e+02</flt> <flt>-5.4758062e+02</flt> <flt>4.6256405e+01</flt>
<flt>1.3425485e+00</flt> <flt>1.7140543e+00</flt> <flt>6.2845098e+00</flt>
<flt>1.5850671e+00</flt> <flt>2.2445950e+00</flt> <flt>2.9124827e+00</flt>
<flt>1.0935408e-01</flt> <flt>2.0117952e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.3859341e-02</flt> <flt>2.4221763e-01</flt> <flt>3.6143548e+00</flt>
<flt>5.8570350e-02</flt> <flt>2.5807413e-01</flt> <flt>3.6143548e+00</flt>
<flt>7.2487073e-01</flt> <flt>7.7116806e+00</flt> <flt>2.2927944e+01</flt>
<flt>3.4189186e+01</flt> <flt>4.3848088e+01</flt> <flt>4.4329491e+01</flt>
<flt>4.2530719e+01</flt> <flt>4.3736144e+01</flt> <flt>4.7809142e+01</flt>
<flt>4.9601078e+01</flt> <flt>4.3269832e+01</flt> <flt>3.1045244e+01</flt>
<flt>1.6855203e+01</flt> <flt>4.3429826e+00</flt> <flt>1.0875483e+00</flt>
<flt>1.6982193e+00</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>8.4590750e+01</flt> <flt>-1.3059430e+01</flt> <flt>1.3289871e+01</flt>
<flt>9.4555483e+00</flt> <flt>-4.1141824e+00</flt> <flt>-1.1178003e+00</flt>
<flt>3.3944038e+01</flt> <flt>1.2500700e+01</flt> <flt>-1.3311799e-01</flt>
<flt>2.8781246e+01</flt> <flt>1.7157749e+01</flt> <flt>-1.3311799e-01</flt>
<flt>2.8181045e+01</flt> <flt>1.8957162e+01</flt> <flt>-1.3311799e-01</flt>
<flt>-1.6009248e-01</flt> <flt>1.2364475e+03</flt> <flt>2.1349037e+03</flt>
<flt>2.2301288e+03</flt> <flt>1.8926554e+03</flt> <flt>1.7421019e+03</flt>
<flt>1.3967610e+03</flt> <flt>1.2236452e+03</flt> <flt>1.0074683e+03</flt>
<flt>8.1140836e+02</flt> <flt>7.1362052e+02</flt> <flt>6.8389568e+02</flt>
<flt>6.6310094e+02</flt> <flt>6.0704997e+02</flt> <flt>7.0011894e+02</flt>
<flt>4.8024668e+02</flt> <flt>1.9995294e+03</flt> <flt>1.9995294e+03</flt>
<flt>1.9995294e+03</flt> <flt>1.9995294e+03</flt> <flt>1.9995294e+03</flt>
<flt>1.9995294e+03</flt> <flt>1.9995294e+03</flt> <flt>1.9995294e+03</flt>
<flt>1.9995294e+03</flt> <flt>1.9995294e+03</flt> <flt>1.9995294e+03</flt>
<flt>3.7957623e+01</flt> <flt>2.6059445e+01</flt> <flt>-7.8839224e-01</flt>
<flt>8.4662052e+00</flt> <flt>2.3489257e+00</flt> <flt>-9.8639592e+00</flt>
<flt>3.2872019e+00</flt> <flt>1.3637531e-01</flt> <flt>-8.2567598e+00</flt>
<flt>1.8374425e+00</flt> <flt>1.3637531e-01</flt> <flt>-8.0699148e+00</flt>
<flt>1.2772777e+00</flt> <flt>1.3637531e-01</flt> <flt>2.6201118e-01</flt>
<flt>-4.3643490e+02</flt> <flt>-6.6012907e+02</flt> <flt>-6.8167051e+02</flt>
<flt>-5.7528097e+02</flt> <flt>-5.4858801e+02</flt> <flt>-4.6900164e+02</flt>
<flt>-4.0311498e+02</flt> <flt>-2.8283487e+02</flt> <flt>-1.7503343e+02</flt>
<flt>-1.6967538e+02</flt> <flt>-2.3159814e+02</flt> <flt>-2.8597044e+02</flt>
<flt>-2.8660441e+02</flt> <flt>-2.9888890e+02</flt> <flt>-1.9038041e+02</flt>
<flt>-6.2246212e+02</flt> <flt>-6.2246212e+02</flt> <flt>-6.2246212e+02</flt>
<flt>-6.2246212e+02</flt> <flt>-6.2246212e+02</flt> <flt>-6.2246212e+02</flt>
<flt>-6.2246212e+02</flt> <flt>-6.2246212e+02</flt> <flt>-6.2246212e+02</flt>
<flt>-6.2246212e+02</flt> <flt>-6.2246212e+02</flt> <flt>4.2900499e+01</flt>
<flt>1.5850671e+00</flt> <flt>2.2445950e+00</flt> <flt>2.9124827e+00</flt>
<flt>1.0935408e-01</flt> <flt>2.0117952e-01</flt> <flt>3.6143548e+00</flt>
<flt>6.3859341e-02</flt> <flt>2.4221763e-01</flt> <flt>3.6143548e+00</flt>
<flt>5.8570350e-02</flt> <flt>2.5807413e-01</flt> <flt>3.6143548e+00</flt>
<flt>7.2487073e-01</flt> <flt>7.7116806e+00</flt> <flt>2.2927944e+01</flt>
<flt>3.4189186e+01</flt> <flt>4.3848088e+01</flt> <flt>4.4329491e+01</flt>
<flt>4.2530719e+01</flt> <flt>4.3736144e+01</flt> <flt>4.7809142e+01</flt>
<flt>4.9601078e+01</flt> <flt>4.3269832e+01</flt> <flt>3.1045244e+01</flt>
<flt>1.6855203e+01</flt> <flt>4.3429826e+00</flt> <flt>1.0875483e+00</flt>
<flt>1.6982193e+00</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt> <flt>1.7619936e+01</flt>
<flt>3.8427089e+01</flt> <flt>1.2471212e+01</flt> <flt>-2.2064952e+01</flt>
<flt>6.6457657e+00</flt> <flt>1.5609220e+00</flt> <flt>6.1481511e-01</flt>
<flt>5.9603270e+00</flt> <flt>2.1792157e+00</flt> <flt>6.1481511e-01</flt>
<flt>5.8806413e+00</flt> <flt>2.4181148e+00</flt> <flt>6.1481511e-01</flt>
<flt>-6.5025889e-01</flt> <flt>2.2733388e+02</flt> <flt>2.0035224e+02</flt>
<flt>-7.6163432e+00</flt> <flt>-2.8637386e+02</flt> <flt>-2.8398201e+02</flt>
<flt>-2.6715753e+01</flt> <flt>9.8896723e+01</flt> <flt>2.8056413e+02</flt>
<flt>4.6042263e+02</flt> <flt>5.9841971e+02</flt> <flt>6.6689710e+02</flt>
<flt>5.4545770e+02</flt> <flt>2.5153272e+02</flt> <flt>1.4788731e+02</flt>
<flt>1.0964998e+02</flt> <flt>2.6546774e+02</flt> <flt>2.6546774e+02</flt>
<flt>2.6546774e+02</flt> <flt>2.6546774e+02</flt> <flt>2.6546774e+02</flt>
<flt>2.6546774e+02</flt> <flt>2.6546774e+02</flt> <flt>2.6546774e+02</flt>
<flt>2.6546774e+02</flt> <flt>2.6546774e+02</flt> <flt>2.6546774e+02</flt>
<flt>2.9781080e+01</flt> <flt>-1.3721003e+01</flt> <flt>-1.3031084e+00</flt>
<flt>3.5643399e+00</flt> <flt>6.4159452e-01</flt> <flt>-1.0075308e+00</flt>
<flt>3.2977169e+00</flt> <flt>6.4159452e-01</flt> <flt>-9.7316843e-01</flt>
<flt>3.1946978e+00</flt> <flt>6.4159452e-01</flt> <flt>-3.8229083e-01</flt>
<flt>-9.5027717e+01</flt> <flt>-1.4841607e+02</flt> <flt>-2.3281291e+02</flt>
<flt>-1.9506939e+02</flt> <flt>-6.3918510e+01</flt> <flt>3.1602881e+02</flt>
<flt>4.4032455e+02</flt> <flt>5.1349790e+02</flt> <flt>4.4884542e+02</flt>
<flt>2.2245874e+02</flt> <flt>-8.3130656e+01</flt> <flt>-2.5272336e+02</flt>
<flt>-2.1247213e+02</flt> <flt>-1.2132103e+02</flt> <flt>-5.0849003e+01</flt>
<flt>-1.1447606e+02</flt> <flt>-1.1447606e+02</flt> <flt>-1.1447606e+02</flt>
<flt>-1.1447606e+02</flt> <flt>-1.1447606e+02</flt> <flt>-1.1447606e+02</flt>
<flt>-1.1447606e+02</flt> <flt>-1.1447606e+02</flt> <flt>-1.1447606e+02</flt>
<flt>-1.1447606e+02</flt> <flt>-1.1447606e+02</flt> <flt>3.6667625e+01</flt>
<flt>-2.2500646e-01</flt> <flt>2.8864243e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.2084178e-01</flt> <flt>1.9468164e-01</flt> <flt>1.5759268e+00</flt>
<flt>-1.0873212e-01</flt> <flt>1.5837664e-01</flt> <flt>1.5759268e+00</flt>
<flt>2.7092260e+00</flt> <flt>-1.5592342e+01</flt> <flt>-5.3454931e+01</flt>
<flt>-8.1116874e+01</flt> <flt>-1.0392399e+02</flt> <flt>-1.0441213e+02</flt>
<flt>-9.8725241e+01</flt> <flt>-1.0143749e+02</flt> <flt>-1.1170373e+02</flt>
<flt>-1.1634419e+02</flt> <flt>-1.0022859e+02</flt> <flt>-6.9142186e+01</flt>
<flt>-3.3436161e+01</flt> <flt>-2.4226799e+00</flt> <flt>2.8700124e+00</flt>
<flt>-2.0481978e+00</flt> <flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt>
<flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt>
<flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt>
<flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt> <flt>-4.0342576e+01</flt>
<flt>6.1308841e+02</flt> <flt>-3.7606718e+02</flt> <flt>-4.1082316e+02</flt>
<flt>2.3686736e+02</flt> <flt>-2.4782217e+02</flt> <flt>-2.2043649e+02</flt>
<flt>5.4161998e+01</flt> <flt>-2.1325401e+02</flt> <flt>1.9292920e+02</flt>
<flt>-1.3502371e-01</flt> <flt>6.3934788e+02</flt> <flt>8.1473289e+02</flt>
<flt>7.6749529e+02</flt> <flt>7.1820379e+02</flt> <flt>6.9240762e+02</flt>
<flt>6.1649288e+02</flt> <flt>5.7461951e+02</flt> <flt>5.1510536e+02</flt>
<flt>4.5556771e+02</flt> <flt>4.2242712e+02</flt> <flt>4.0522287e+02</flt>
<flt>3.7964283e+02</flt> <flt>3.3373749e+02</flt> <flt>4.0728031e+02</flt>
<flt>2.8947936e+02</flt> <flt>6.8633248e+02</flt> <flt>5.1736360e+02</flt>
<flt>4.3336926e+02</flt> <flt>2.7642156e+02</flt> <flt>-2.7465730e+01</flt>
<flt>-2.6058865e+02</flt> <flt>-3.1275966e+02</flt> <flt>4.6975042e+04</flt>
<flt>9.9077163e+04</flt> <flt>1.0027412e+05</flt> <flt>9.0193469e+04</flt>
<flt>5.7578606e+02</flt> <flt>2.9713124e+02</flt> <flt>-3.1642588e+02</flt>
<flt>4.0958801e+02</flt> <flt>2.5751301e+02</flt> <flt>-1.0578552e+02</flt>
<flt>4.1563870e+02</flt> <flt>-3.5793252e+02</flt> <flt>-1.2393830e-02</flt>
<flt>1.0232672e+02</flt> <flt>4.2325407e+02</flt> <flt>3.8903275e+02</flt>
<flt>3.0778065e+02</flt> <flt>2.6036936e+02</flt> <flt>1.6619745e+02</flt>
<flt>1.3497118e+02</flt> <flt>1.1973060e+02</flt> <flt>1.0646584e+02</flt>
<flt>7.2558799e+01</flt> <flt>2.7035884e+01</flt> <flt>-8.0511273e+00</flt>
<flt>-2.3328782e+01</flt> <flt>-3.2109376e+01</flt> <flt>-2.0762587e+01</flt>
<flt>8.9589207e+02</flt> <flt>1.1580788e+03</flt> <flt>1.2055756e+03</flt>
<flt>1.2156855e+03</flt> <flt>1.2019678e+03</flt> <flt>1.1654217e+03</flt>
<flt>1.1363084e+03</flt> <flt>4.0986662e+03</flt> <flt>-1.9304476e+04</flt>
<flt>-5.4478050e+04</flt> <flt>-6.7668453e+04</flt> <flt>9.0140487e+02</flt>
<flt>-2.0556548e+02</flt> <flt>1.2764734e+02</flt> <flt>6.9102541e+02</flt>
<flt>5.7082347e+01</flt> <flt>1.2533495e+02</flt> <flt>-6.0246675e+01</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>1.0185315e+01</flt> <flt>-1.3557624e+01</flt> <flt>-7.9427045e+01</flt>
<flt>-1.4551036e+02</flt> <flt>-1.7281086e+02</flt> <flt>-2.4899591e+04</flt>
<flt>-6.2402378e+04</flt> <flt>-8.3196765e+04</flt> <flt>-9.2993112e+04</flt>
<flt>8.2581697e+02</flt> <flt>-1.2325863e+02</flt> <flt>-9.7132761e+02</flt>
<flt>3.6621264e+02</flt> <flt>-3.7127033e+02</flt> <flt>4.3852668e+02</flt>
<flt>-1.2685338e-01</flt> <flt>5.5632921e+02</flt> <flt>6.5781422e+02</flt>
<flt>6.2715710e+02</flt> <flt>5.9661041e+02</flt> <flt>5.7900288e+02</flt>
<flt>5.2358468e+02</flt> <flt>4.9286916e+02</flt> <flt>4.4870702e+02</flt>
<flt>4.0349516e+02</flt> <flt>3.7667376e+02</flt> <flt>3.6050827e+02</flt>
<flt>3.3645596e+02</flt> <flt>2.9617644e+02</flt> <flt>3.6860323e+02</flt>
<flt>2.6400558e+02</flt> <flt>4.1752407e+02</flt> <flt>1.6128347e+02</flt>
<flt>-9.5887629e+00</flt> <flt>-2.8693859e+02</flt> <flt>-8.0619953e+02</flt>
<flt>-1.1906672e+03</flt> <flt>-1.2655449e+03</flt> <flt>-3.7129512e+03</flt>
<flt>-4.7910728e+04</flt> <flt>-9.1630996e+04</flt> <flt>-1.0206517e+05</flt>
<flt>7.3481536e+02</flt> <flt>-7.1006112e+02</flt> <flt>-2.0217257e+02</flt>
<flt>6.8481997e+02</flt> <flt>-6.1361645e+02</flt> <flt>-1.9763802e-02</flt>
<flt>1.7721295e+02</flt> <flt>5.6480112e+02</flt> <flt>5.1562353e+02</flt>
<flt>4.1746284e+02</flt> <flt>3.6266507e+02</flt> <flt>2.5000443e+02</flt>
<flt>2.0871333e+02</flt> <flt>1.7962461e+02</flt> <flt>1.5343740e+02</flt>
<flt>1.1383019e+02</flt> <flt>6.7370280e+01</flt> <flt>3.0905192e+01</flt>
<flt>1.0552812e+01</flt> <flt>2.7789264e+00</flt> <flt>2.2158056e+00</flt>
<flt>1.1383682e+03</flt> <flt>1.4792776e+03</flt> <flt>1.4341811e+03</flt>
<flt>1.1771243e+03</flt> <flt>6.0625008e+02</flt> <flt>1.1113373e+02</flt>
<flt>-4.5667623e+01</flt> <flt>6.2161484e+03</flt> <flt>2.3115394e+04</flt>
<flt>6.1872493e+03</flt> <flt>-4.0732617e+04</flt> <flt>3.8235666e+03</flt>
<flt>1.6455161e+02</flt> <flt>-3.5134162e+02</flt> <flt>4.1282949e+02</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>9.6180433e+01</flt> <flt>2.6334615e+02</flt> <flt>5.7991519e+02</flt>
<flt>8.1721508e+02</flt> <flt>8.6585468e+02</flt> <flt>-1.7631767e+03</flt>
<flt>-1.4331206e+04</flt> <flt>-2.3093553e+04</flt> <flt>-1.5309173e+04</flt>
<flt>3.7744460e+02</flt> <flt>-3.0791533e+02</flt> <flt>3.6575135e+02</flt>
<flt>-1.2590354e-01</flt> <flt>5.4667787e+02</flt> <flt>6.3957164e+02</flt>
<flt>6.1084208e+02</flt> <flt>5.8247457e+02</flt> <flt>5.6581901e+02</flt>
<flt>5.1278363e+02</flt> <flt>4.8336527e+02</flt> <flt>4.4098788e+02</flt>
<flt>3.9744146e+02</flt> <flt>3.7135470e+02</flt> <flt>3.5530997e+02</flt>
<flt>3.3143527e+02</flt> <flt>2.9180979e+02</flt> <flt>3.6410683e+02</flt>
<flt>2.6104412e+02</flt> <flt>3.8627374e+02</flt> <flt>1.1988737e+02</flt>
<flt>-1.3944132e+02</flt> <flt>-5.6018753e+02</flt> <flt>-1.3478304e+03</flt>
<flt>-1.9309403e+03</flt> <flt>-2.0444454e+03</flt> <flt>-7.0167184e+03</flt>
<flt>-4.9477187e+04</flt> <flt>-9.7343516e+04</flt> <flt>-1.2064001e+05</flt>
<flt>7.6443303e+02</flt> <flt>-7.2545059e+02</flt> <flt>-2.2611446e-02</flt>
<flt>2.0614785e+02</flt> <flt>6.1949272e+02</flt> <flt>5.6453626e+02</flt>
<flt>4.5984236e+02</flt> <flt>4.0219056e+02</flt> <flt>2.8238617e+02</flt>
<flt>2.3720617e+02</flt> <flt>2.0276674e+02</flt> <flt>1.7158649e+02</flt>
<flt>1.2977683e+02</flt> <flt>8.2954872e+01</flt> <flt>4.5957315e+01</flt>
<flt>2.3644140e+01</flt> <flt>1.6259230e+01</flt> <flt>1.1094304e+01</flt>
<flt>1.2320573e+03</flt> <flt>1.6033839e+03</flt> <flt>1.5185413e+03</flt>
<flt>1.1622802e+03</flt> <flt>3.8876604e+02</flt> <flt>-2.7005458e+02</flt>
<flt>-4.7013000e+02</flt> <flt>1.2747784e+04</flt> <flt>5.4340865e+04</flt>
<flt>7.2036059e+04</flt> <flt>3.6853704e+04</flt> <flt>8.8316978e+02</flt>
<flt>4.2380310e-01</flt> <flt>-1.6936693e+00</flt> <flt>-1.3594833e+00</flt>
<flt>1.7074710e+00</flt> <flt>9.2026074e+00</flt> <flt>1.2472656e+01</flt>
<flt>1.6462339e+01</flt> <flt>1.7028275e+01</flt> <flt>1.5346008e+01</flt>
<flt>1.2868426e+01</flt> <flt>1.2426079e+01</flt> <flt>1.2869403e+01</flt>
<flt>1.1091603e+01</flt> <flt>6.1595873e+00</flt> <flt>8.5400448e-01</flt>
<flt>-5.7595179e-01</flt> <flt>-2.2609769e+00</flt> <flt>-2.2609769e+00</flt>
<flt>3.0708060e+02</flt> <flt>8.1870949e+02</flt> <flt>1.7812348e+03</flt>
<flt>2.4976532e+03</flt> <flt>2.6403079e+03</flt> <flt>-1.0659931e+04</flt>
<flt>-6.1094161e+04</flt> <flt>-9.4626081e+04</flt> <flt>-7.3448623e+04</flt>
<flt>4.2623691e+00</flt> <flt>-4.0648719e+00</flt> <flt>-3.9049282e+00</flt>
<flt>-6.6768478e+00</flt> <flt>-1.4586169e+01</flt> <flt>-1.8459334e+01</flt>
<flt>-2.3881171e+01</flt> <flt>-2.4820118e+01</flt> <flt>-2.3133476e+01</flt>
<flt>-2.0788670e+01</flt> <flt>-2.1274683e+01</flt> <flt>-2.3186270e+01</flt>
<flt>-2.2897987e+01</flt> <flt>-1.9118644e+01</flt> <flt>-9.4926979e+00</flt>
<flt>-2.9172097e+00</flt> <flt>-3.1643377e+00</flt> <flt>-3.1643377e+00</flt>
<flt>-3.1643377e+00</flt> <flt>-3.1643377e+00</flt> <flt>-3.1643377e+00</flt>
<flt>-3.1643377e+00</flt> <flt>-3.1643377e+00</flt> <flt>-3.1643377e+00</flt>
<flt>-3.1643377e+00</flt> <flt>-3.1643377e+00</flt> <flt>-3.1643377e+00</flt>
<flt>3.5558893e+04</flt> <flt>3.0894971e+04</flt> <flt>2.8652578e+04</flt>
<flt>2.6656316e+04</flt> <flt>2.5780160e+04</flt> <flt>2.3019987e+04</flt>
<flt>2.1303477e+04</flt> <flt>1.8613025e+04</flt> <flt>1.5978430e+04</flt>
<flt>1.4897066e+04</flt> <flt>1.4778158e+04</flt> <flt>1.4280047e+04</flt>
<flt>1.2700459e+04</flt> <flt>1.5038690e+04</flt> <flt>1.0525669e+04</flt>
<flt>3.2152812e+04</flt> <flt>3.2152812e+04</flt> <flt>3.2152812e+04</flt>
<flt>3.2152812e+04</flt> <flt>3.2152812e+04</flt> <flt>3.2152812e+04</flt>
<flt>3.2152812e+04</flt> <flt>3.2152812e+04</flt> <flt>3.2152812e+04</flt>
<flt>3.2152812e+04</flt> <flt>3.2152812e+04</flt> <flt>7.3205355e+04</flt>
<flt>6.4287631e+04</flt> <flt>5.3399961e+04</flt> <flt>4.8727732e+04</flt>
<flt>3.8010272e+04</flt> <flt>3.2475911e+04</flt> <flt>2.5341640e+04</flt>
<flt>1.8925958e+04</flt> <flt>1.6113130e+04</flt> <flt>1.5787441e+04</flt>
<flt>1.5751545e+04</flt> <flt>1.4385202e+04</flt> <flt>1.4895104e+04</flt>
<flt>9.6857765e+03</flt> <flt>6.0773996e+04</flt> <flt>6.0773996e+04</flt>
<flt>6.0773996e+04</flt> <flt>6.0773996e+04</flt> <flt>6.0773996e+04</flt>
<flt>6.0773996e+04</flt> <flt>6.0773996e+04</flt> <flt>6.0773996e+04</flt>
<flt>6.0773996e+04</flt> <flt>6.0773996e+04</flt> <flt>6.0773996e+04</flt>
<flt>8.3489705e+04</flt> <flt>6.3899073e+04</flt> <flt>5.5644597e+04</flt>
<flt>3.8697060e+04</flt> <flt>3.0625045e+04</flt> <flt>2.1361860e+04</flt>
<flt>1.3630577e+04</flt> <flt>1.0253718e+04</flt> <flt>1.0169621e+04</flt>
<flt>1.1752841e+04</flt> <flt>1.3054993e+04</flt> <flt>1.4662935e+04</flt>
<flt>9.4480192e+03</flt> <flt>5.4352438e+04</flt> <flt>5.4352438e+04</flt>
<flt>5.4352438e+04</flt> <flt>5.4352438e+04</flt> <flt>5.4352438e+04</flt>
<flt>5.4352438e+04</flt> <flt>5.4352438e+04</flt> <flt>5.4352438e+04</flt>
<flt>5.4352438e+04</flt> <flt>5.4352438e+04</flt> <flt>5.4352438e+04</flt>
<flt>8.5782363e+04</flt> <flt>7.0558621e+04</flt> <flt>4.1594483e+04</flt>
<flt>2.9269147e+04</flt> <flt>1.7601371e+04</flt> <flt>8.7148638e+03</flt>
<flt>3.5077377e+03</flt> <flt>1.7256868e+03</flt> <flt>4.3043179e+03</flt>
<flt>9.6193557e+03</flt> <flt>1.4196123e+04</flt> <flt>9.5063415e+03</flt>
<flt>4.7092645e+04</flt> <flt>4.7092645e+04</flt> <flt>4.7092645e+04</flt>
<flt>4.7092645e+04</flt> <flt>4.7092645e+04</flt> <flt>4.7092645e+04</flt>
<flt>4.7092645e+04</flt> <flt>4.7092645e+04</flt> <flt>4.7092645e+04</flt>
<flt>4.7092645e+04</flt> <flt>4.7092645e+04</flt> <flt>8.5596857e+04</flt>
<flt>4.9994353e+04</flt> <flt>3.5346621e+04</flt> <flt>2.2338496e+04</flt>
<flt>1.2500685e+04</flt> <flt>5.5230781e+03</flt> <flt>1.6438660e+03</flt>
<flt>3.1561866e+03</flt> <flt>8.8123545e+03</flt> <flt>1.3996340e+04</flt>
<flt>9.5295828e+03</flt> <flt>4.3921219e+04</flt> <flt>4.3921219e+04</flt>
<flt>4.3921219e+04</flt> <flt>4.3921219e+04</flt> <flt>4.3921219e+04</flt>
<flt>4.3921219e+04</flt> <flt>4.3921219e+04</flt> <flt>4.3921219e+04</flt>
<flt>4.3921219e+04</flt> <flt>4.3921219e+04</flt> <flt>4.3921219e+04</flt>
<flt>8.0644128e+04</flt> <flt>6.0852969e+04</flt> <flt>4.4006840e+04</flt>
<flt>3.0701876e+04</flt> <flt>1.8922806e+04</flt> <flt>9.5963932e+03</flt>
<flt>6.8187802e+03</flt> <flt>9.9517861e+03</flt> <flt>1.3715628e+04</flt>
<flt>9.2438877e+03</flt> <flt>3.5982986e+04</flt> <flt>3.5982986e+04</flt>
<flt>3.5982986e+04</flt> <flt>3.5982986e+04</flt> <flt>3.5982986e+04</flt>
<flt>3.5982986e+04</flt> <flt>3.5982986e+04</flt> <flt>3.5982986e+04</flt>
<flt>3.5982986e+04</flt> <flt>3.5982986e+04</flt> <flt>3.5982986e+04</flt>
<flt>7.2733310e+04</flt> <flt>5.3871338e+04</flt> <flt>3.8660998e+04</flt>
<flt>2.4993002e+04</flt> <flt>1.3835355e+04</flt> <flt>9.4406287e+03</flt>
<flt>1.1164835e+04</flt> <flt>1.3643279e+04</flt> <flt>8.9584233e+03</flt>
<flt>3.1661597e+04</flt> <flt>3.1661597e+04</flt> <flt>3.1661597e+04</flt>
<flt>3.1661597e+04</flt> <flt>3.1661597e+04</flt> <flt>3.1661597e+04</flt>
<flt>3.1661597e+04</flt> <flt>3.1661597e+04</flt> <flt>3.1661597e+04</flt>
<flt>3.1661597e+04</flt> <flt>3.1661597e+04</flt> <flt>6.6076059e+04</flt>
<flt>4.8105310e+04</flt> <flt>3.2706639e+04</flt> <flt>2.0428663e+04</flt>
<flt>1.4534886e+04</flt> <flt>1.3914788e+04</flt> <flt>1.3668015e+04</flt>
<flt>8.3660653e+03</flt> <flt>2.5715820e+04</flt> <flt>2.5715820e+04</flt>
<flt>2.5715820e+04</flt> <flt>2.5715820e+04</flt> <flt>2.5715820e+04</flt>
<flt>2.5715820e+04</flt> <flt>2.5715820e+04</flt> <flt>2.5715820e+04</flt>
<flt>2.5715820e+04</flt> <flt>2.5715820e+04</flt> <flt>2.5715820e+04</flt>
<flt>6.0961595e+04</flt> <flt>4.3514806e+04</flt> <flt>2.9655525e+04</flt>
<flt>2.1466634e+04</flt> <flt>1.7415806e+04</flt> <flt>1.3739988e+04</flt>
<flt>7.7382119e+03</flt> <flt>2.0167498e+04</flt> <flt>2.0167498e+04</flt>
<flt>2.0167498e+04</flt> <flt>2.0167498e+04</flt> <flt>2.0167498e+04</flt>
<flt>2.0167498e+04</flt> <flt>2.0167498e+04</flt> <flt>2.0167498e+04</flt>
<flt>2.0167498e+04</flt> <flt>2.0167498e+04</flt> <flt>2.0167498e+04</flt>
<flt>5.7050323e+04</flt> <flt>3.9771216e+04</flt> <flt>2.7775107e+04</flt>
<flt>1.9873323e+04</flt> <flt>1.3745694e+04</flt> <flt>7.5107348e+03</flt>
<flt>1.7720098e+04</flt> <flt>1.7720098e+04</flt> <flt>1.7720098e+04</flt>
<flt>1.7720098e+04</flt> <flt>1.7720098e+04</flt> <flt>1.7720098e+04</flt>
<flt>1.7720098e+04</flt> <flt>1.7720098e+04</flt> <flt>1.7720098e+04</flt>
<flt>1.7720098e+04</flt> <flt>1.7720098e+04</flt> <flt>5.1562347e+04</flt>
<flt>3.4501414e+04</flt> <flt>2.2025148e+04</flt> <flt>1.3731789e+04</flt>
<flt>7.5097809e+03</flt> <flt>1.7317793e+04</flt> <flt>1.7317793e+04</flt>
<flt>1.7317793e+04</flt> <flt>1.7317793e+04</flt> <flt>1.7317793e+04</flt>
<flt>1.7317793e+04</flt> <flt>1.7317793e+04</flt> <flt>1.7317793e+04</flt>
<flt>1.7317793e+04</flt> <flt>1.7317793e+04</flt> <flt>1.7317793e+04</flt>
<flt>4.5072351e+04</flt> <flt>2.5997322e+04</flt> <flt>1.3832572e+04</flt>
<flt>7.3120256e+03</flt> <flt>1.6726108e+04</flt> <flt>1.6726108e+04</flt>
<flt>1.6726108e+04</flt> <flt>1.6726108e+04</flt> <flt>1.6726108e+04</flt>
<flt>1.6726108e+04</flt> <flt>1.6726108e+04</flt> <flt>1.6726108e+04</flt>
<flt>1.6726108e+04</flt> <flt>1.6726108e+04</flt> <flt>1.6726108e+04</flt>
<flt>3.2273350e+04</flt> <flt>1.4078740e+04</flt> <flt>6.7357038e+03</flt>
<flt>1.4547247e+04</flt> <flt>1.4547247e+04</flt> <flt>1.4547247e+04</flt>
<flt>1.4547247e+04</flt> <flt>1.4547247e+04</flt> <flt>1.4547247e+04</flt>
<flt>1.4547247e+04</flt> <flt>1.4547247e+04</flt> <flt>1.4547247e+04</flt>
<flt>1.4547247e+04</flt> <flt>1.4547247e+04</flt> <flt>2.1175512e+04</flt>
<flt>8.8352889e+03</flt> <flt>1.4979483e+04</flt> <flt>1.4979483e+04</flt>
<flt>1.4979483e+04</flt> <flt>1.4979483e+04</flt> <flt>1.4979483e+04</flt>
<flt>1.4979483e+04</flt> <flt>1.4979483e+04</flt> <flt>1.4979483e+04</flt>
<flt>1.4979483e+04</flt> <flt>1.4979483e+04</flt> <flt>1.4979483e+04</flt>
<flt>1.3372923e+04</flt> <flt>9.8658982e+03</flt> <flt>9.8658982e+03</flt>
<flt>9.8658982e+03</flt> <flt>9.8658982e+03</flt> <flt>9.8658982e+03</flt>
<flt>9.8658982e+03</flt> <flt>9.8658982e+03</flt> <flt>9.8658982e+03</flt>
<flt>9.8658982e+03</flt> <flt>9.8658982e+03</flt> <flt>9.8658982e+03</flt>
<flt>1.0410846e+05</flt> <flt>1.0410846e+05</flt> <flt>1.0410846e+05</flt>
<flt>1.0410846e+05</flt> <flt>1.0410846e+05</flt> <flt>1.0410846e+05</flt>
<flt>1.0410846e+05</flt> <flt>1.0410846e+05</flt> <flt>1.0410846e+05</flt>
<flt>1.0410846e+05</flt> <flt>1.0410846e+05</flt> <flt>1.3790846e+05</flt>
<flt>1.3790846e+05</flt> <flt>1.3790846e+05</flt> <flt>1.3790846e+05</flt>
<flt>1.3790846e+05</flt> <flt>1.3790846e+05</flt> <flt>1.3790846e+05</flt>
<flt>1.3790846e+05</flt> <flt>1.3790846e+05</flt> <flt>1.3790846e+05</flt>
<flt>1.7160768e+05</flt> <flt>1.7142090e+05</flt> <flt>1.7105991e+05</flt>
<flt>1.7078349e+05</flt> <flt>1.7072203e+05</flt> <flt>1.3069086e+05</flt>
<flt>1.3103837e+05</flt> <flt>1.3314635e+05</flt> <flt>1.2141939e+05</flt>
<flt>2.0467115e+05</flt> <flt>2.0360144e+05</flt> <flt>2.0277670e+05</flt>
<flt>2.0258882e+05</flt> <flt>1.0840912e+05</flt> <flt>9.5945424e+04</flt>
<flt>9.4584579e+04</flt> <flt>5.7084417e+04</flt> <flt>2.5804499e+05</flt>
<flt>2.5614514e+05</flt> <flt>2.5570755e+05</flt> <flt>6.1542934e+04</flt>
<flt>1.8575128e+04</flt> <flt>7.3617270e+03</flt> <flt>-8.1675824e+04</flt>
<flt>3.1031000e+05</flt> <flt>3.0967702e+05</flt> <flt>2.2679752e+04</flt>
<flt>-4.8143061e+04</flt> <flt>-6.9365978e+04</flt> <flt>-1.9921728e+05</flt>
<flt>3.4279722e+05</flt> <flt>1.1641118e+04</flt> <flt>-6.8998714e+04</flt>
<flt>-9.4433661e+04</flt> <flt>-2.3444651e+05</flt> <flt>2.0289246e+07</flt>
<flt>1.3187932e+07</flt> <flt>9.4325962e+06</flt> <flt>6.4535855e+06</flt>
<flt>4.5317863e+07</flt> <flt>3.5652902e+07</flt> <flt>2.9482136e+07</flt>
<flt>7.2708404e+07</flt> <flt>6.5011171e+07</flt> <flt>1.0497909e+08</flt>
</cov-mat>

<!-- original indexes from the adjustment -->
<original-index>
<ind>76</ind>
<ind>77</ind>
<ind>78</ind>
<ind>15</ind>
<ind>16</ind>
<ind>22</ind>
<ind>28</ind>
<ind>29</ind>
<ind>31</ind>
<ind>58</ind>
<ind>59</ind>
<ind>61</ind>
<ind>91</ind>
<ind>92</ind>
<ind>96</ind>
<ind>100</ind>
<ind>101</ind>
<ind>105</ind>
<ind>102</ind>
<ind>103</ind>
<ind>106</ind>
<ind>2</ind>
<ind>3</ind>
<ind>6</ind>
<ind>4</ind>
<ind>5</ind>
<ind>7</ind>
<ind>9</ind>
<ind>10</ind>
<ind>11</ind>
<ind>81</ind>
<ind>82</ind>
<ind>83</ind>
<ind>85</ind>
<ind>86</ind>
<ind>93</ind>
<ind>87</ind>
<ind>88</ind>
<ind>94</ind>
<ind>89</ind>
<ind>90</ind>
<ind>95</ind>
<ind>98</ind>
<ind>99</ind>
<ind>104</ind>
<ind>110</ind>
<ind>111</ind>
<ind>115</ind>
<ind>108</ind>
<ind>109</ind>
<ind>114</ind>
<ind>118</ind>
<ind>119</ind>
<ind>120</ind>
<ind>124</ind>
<ind>125</ind>
<ind>129</ind>
<ind>126</ind>
<ind>127</ind>
<ind>130</ind>
<ind>122</ind>
<ind>123</ind>
<ind>128</ind>
<ind>132</ind>
<ind>133</ind>
<ind>134</ind>
<ind>13</ind>
<ind>14</ind>
<ind>21</ind>
<ind>26</ind>
<ind>27</ind>
<ind>30</ind>
<ind>33</ind>
<ind>34</ind>
<ind>35</ind>
<ind>37</ind>
<ind>38</ind>
<ind>39</ind>
<ind>41</ind>
<ind>42</ind>
<ind>43</ind>
<ind>45</ind>
<ind>46</ind>
<ind>49</ind>
<ind>52</ind>
<ind>53</ind>
<ind>54</ind>
<ind>56</ind>
<ind>57</ind>
<ind>60</ind>
<ind>63</ind>
<ind>64</ind>
<ind>67</ind>
<ind>65</ind>
<ind>66</ind>
<ind>68</ind>
<ind>70</ind>
<ind>71</ind>
<ind>72</ind>
<ind>112</ind>
<ind>113</ind>
<ind>116</ind>
<ind>19</ind>
<ind>20</ind>
<ind>24</ind>
<ind>17</ind>
<ind>18</ind>
<ind>23</ind>
<ind>47</ind>
<ind>48</ind>
<ind>50</ind>
<ind>136</ind>
<ind>137</ind>
<ind>138</ind>
<ind>140</ind>
<ind>141</ind>
<ind>142</ind>
<ind>144</ind>
<ind>145</ind>
<ind>146</ind>
<ind>74</ind>
<ind>1</ind>
<ind>8</ind>
<ind>12</ind>
<ind>25</ind>
<ind>32</ind>
<ind>36</ind>
<ind>40</ind>
<ind>44</ind>
<ind>51</ind>
<ind>55</ind>
<ind>62</ind>
<ind>69</ind>
<ind>73</ind>
<ind>75</ind>
<ind>79</ind>
<ind>80</ind>
<ind>84</ind>
<ind>97</ind>
<ind>107</ind>
<ind>117</ind>
<ind>121</ind>
<ind>131</ind>
<ind>135</ind>
<ind>139</ind>
<ind>143</ind>
<ind>147</ind>
</original-index>

</coordinates>

<observations>

<direction> <from>300</from> <to>5001</to>
   <obs>0.0000000000000000</obs> <adj>0.0027578184871619</adj> <stdev>126.7755466024868696</stdev>
   <qrr>827.961</qrr> <f>2.480</f> <std-residual>0.958</std-residual>
   </direction>
<direction> <from>300</from> <to>301</to>
   <obs>216.2908999999999935</obs> <adj>216.2843726189652784</adj> <stdev>188.0471394141279688</stdev>
   <qrr>4638.273</qrr> <f>5.976</f> <std-residual>0.958</std-residual>
   <err-obs>-562.915</err-obs> <err-adj>-497.641</err-adj>
   </direction>
<zenith-angle> <from>300</from> <to>5001</to>
   <obs>108.1979000000000042</obs><adj>108.1870281575914134</adj> <stdev>72.3134235409394250</stdev>
   <qrr>11670.769</qrr> <f>44.374</f> <std-residual>1.006</std-residual>
   <err-obs>-157.431</err-obs> <err-adj>-48.713</err-adj>
   </zenith-angle>
<zenith-angle> <from>300</from> <to>301</to>
   <obs>108.2809000000000026</obs><adj>108.2950849561855620</adj> <stdev>94.4116811924573653</stdev>
   <qrr>31086.434</qrr> <f>52.794</f> <std-residual>0.805</std-residual>
   <err-obs>182.523</err-obs> <err-adj>40.673</err-adj>
   </zenith-angle>
<distance> <from>300</from> <to>5001</to>
   <obs>14.6346699999999998</obs> <adj>14.6332238156342456</adj> <stdev>1.6940039201674706</stdev>
   <qrr>6.130</qrr> <f>43.533</f> <std-residual>0.584</std-residual>
   <err-obs>-2.123</err-obs> <err-adj>-0.677</err-adj>
   </distance>
<distance> <from>300</from> <to>301</to>
   <obs>7.0193700000000003</obs> <adj>7.0231642422441221</adj> <stdev>2.1941429644170429</stdev>
   <qrr>20.186</qrr> <f>56.117</f> <std-residual>0.845</std-residual>
   <err-obs>4.699</err-obs> <err-adj>0.905</err-adj>
   </distance>
<direction> <from>301</from> <to>300</to>
   <obs>0.0000000000000000</obs> <adj>0.0014796294168141</adj> <stdev>125.5620210306836952</stdev>
   <qrr>1134.179</qrr> <f>3.414</f> <std-residual>0.439</std-residual>
   </direction>
<direction> <from>301</from> <to>302</to>
   <obs>193.2513999999999612</obs> <adj>193.2499203705831405</adj> <stdev>125.5620210306836668</stdev>
   <qrr>1134.179</qrr> <f>3.414</f> <std-residual>0.439</std-residual>
   </direction>
<zenith-angle> <from>301</from> <to>300</to>
   <obs>91.6902000000000044</obs><adj>91.7049150438144380</adj> <stdev>94.4116811924573796</stdev>
   <qrr>7986.434</qrr> <f>27.376</f> <std-residual>1.647</std-residual>
   <err-obs>311.383</err-obs> <err-adj>164.233</err-adj>
   </zenith-angle>
<zenith-angle> <from>301</from> <to>302</to>
   <obs>133.1564999999999941</obs><adj>133.1697971928921618</adj> <stdev>89.9568373877165328</stdev>
   <qrr>8807.767</qrr> <f>30.802</f> <std-residual>1.417</std-residual>
   <err-obs>255.141</err-obs> <err-adj>122.169</err-adj>
   </zenith-angle>
<distance> <from>301</from> <to>300</to>
   <obs>7.0259299999999998</obs> <adj>7.0231642422441221</adj> <stdev>2.1941429644170429</stdev>
   <qrr>4.186</qrr> <f>26.862</f> <std-residual>1.352</std-residual>
   <err-obs>-5.947</err-obs> <err-adj>-3.181</err-adj>
   </distance>
<distance> <from>301</from> <to>302</to>
   <obs>7.0217900000000002</obs> <adj>7.0202349075964063</adj> <stdev>2.0251362436822755</stdev>
   <qrr>4.899</qrr> <f>32.495</f> <std-residual>0.703</std-residual>
   <err-obs>-2.857</err-obs> <err-adj>-1.302</err-adj>
   </distance>
<direction> <from>302</from> <to>301</to>
   <obs>0.0000000000000000</obs> <adj>399.9999014021313428</adj> <stdev>122.7923034619200848</stdev>
   <qrr>1822.050</qrr> <f>5.544</f> <std-residual>0.023</std-residual>
   <err-obs>-9.145</err-obs> <err-adj>-8.159</err-adj>
   </direction>
<direction> <from>302</from> <to>320</to>
   <obs>57.4457999999999984</obs> <adj>57.4458985978686769</adj> <stdev>122.7923034619198148</stdev>
   <qrr>1822.050</qrr> <f>5.544</f> <std-residual>0.023</std-residual>
   <err-obs>9.145</err-obs> <err-adj>8.159</err-adj>
   </direction>
<direction> <from>302</from> <to>120</to>
   <obs>49.2811999999999983</obs> <adj>49.2811999999999983</adj> <stdev>199.9999999999952820</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<direction> <from>302</from> <to>516</to>
   <obs>192.7809000000000026</obs> <adj>192.7809000000000026</adj> <stdev>199.9999999999988916</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<direction> <from>302</from> <to>515</to>
   <obs>206.4854999999999734</obs> <adj>206.4854999999999734</adj> <stdev>200.0000000000003126</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<zenith-angle> <from>302</from> <to>301</to>
   <obs>66.8229999999999933</obs><adj>66.8302028071078524</adj> <stdev>89.9568373877165754</stdev>
   <qrr>8807.767</qrr> <f>30.802</f> <std-residual>0.767</std-residual>
   <err-obs>138.205</err-obs> <err-adj>66.177</err-adj>
   </zenith-angle>
<zenith-angle> <from>302</from> <to>320</to>
   <obs>97.8071999999999946</obs><adj>97.7973236532838541</adj> <stdev>106.7105432128047511</stdev>
   <qrr>5512.860</qrr> <f>17.915</f> <std-residual>1.330</std-residual>
   <err-obs>-302.765</err-obs> <err-adj>-204.002</err-adj>
   </zenith-angle>
<zenith-angle> <from>302</from> <to>120</to>
   <obs>141.8141999999999996</obs><adj>141.8141999999999996</adj> <stdev>200.0000000000017621</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<zenith-angle> <from>302</from> <to>516</to>
   <obs>152.5867999999999824</obs><adj>152.5867999999999824</adj> <stdev>200.0000000000002274</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<zenith-angle> <from>302</from> <to>515</to>
   <obs>154.4849999999999852</obs><adj>154.4849999999999852</adj> <stdev>199.9999999999998579</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<distance> <from>302</from> <to>301</to>
   <obs>7.0187400000000002</obs> <adj>7.0202349075964063</adj> <stdev>2.0251362436822751</stdev>
   <qrr>4.899</qrr> <f>32.495</f> <std-residual>0.675</std-residual>
   <err-obs>2.746</err-obs> <err-adj>1.252</err-adj>
   </distance>
<distance> <from>302</from> <to>320</to>
   <obs>7.7842900000000004</obs> <adj>7.7854969866269501</adj> <stdev>2.4558495861352077</stdev>
   <qrr>2.969</qrr> <f>18.138</f> <std-residual>0.701</std-residual>
   <err-obs>3.659</err-obs> <err-adj>2.452</err-adj>
   </distance>
<distance> <from>302</from> <to>120</to>
   <obs>1.5711400000000000</obs> <adj>1.5711400000000000</adj> <stdev>4.9999999999999787</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<distance> <from>302</from> <to>516</to>
   <obs>3.9235000000000002</obs> <adj>3.9235000000000002</adj> <stdev>5.0000000000000009</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<distance> <from>302</from> <to>515</to>
   <obs>3.5681900000000000</obs> <adj>3.5681900000000000</adj> <stdev>4.9999999999999982</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<direction> <from>320</from> <to>302</to>
   <obs>0.0000000000000000</obs> <adj>399.9966573821605493</adj> <stdev>181.3891907388605489</stdev>
   <qrr>7097.961</qrr> <f>9.305</f> <std-residual>0.397</std-residual>
   <err-obs>-188.371</err-obs> <err-adj>-154.944</err-adj>
   </direction>
<direction> <from>320</from> <to>321</to>
   <obs>161.1322000000000116</obs> <adj>161.1336122560371678</adj> <stdev>125.0318739882241630</stdev>
   <qrr>1267.030</qrr> <f>3.822</f> <std-residual>0.397</std-residual>
   </direction>
<direction> <from>320</from> <to>125</to>
   <obs>156.0421000000000049</obs> <adj>156.0421000000000049</adj> <stdev>200.0000000000004547</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<zenith-angle> <from>320</from> <to>302</to>
   <obs>102.2381000000000029</obs><adj>102.2026763467161459</adj> <stdev>106.7105432128047511</stdev>
   <qrr>28612.860</qrr> <f>46.645</f> <std-residual>2.094</std-residual>
   <err-obs>-495.213</err-obs> <err-adj>-140.977</err-adj>
   </zenith-angle>
<zenith-angle> <from>320</from> <to>321</to>
   <obs>134.8650000000000091</obs><adj>134.8742864254726044</adj> <stdev>87.8945742586788725</stdev>
   <qrr>9174.544</qrr> <f>32.389</f> <std-residual>0.970</std-residual>
   <err-obs>171.061</err-obs> <err-adj>78.197</err-adj>
   </zenith-angle>
<zenith-angle> <from>320</from> <to>125</to>
   <obs>134.5133999999999617</obs><adj>134.5133999999999617</adj> <stdev>200.0000000000012506</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<distance> <from>320</from> <to>302</to>
   <obs>7.7851100000000004</obs> <adj>7.7854969866269501</adj> <stdev>2.4558495861352068</stdev>
   <qrr>18.969</qrr> <f>50.883</f> <std-residual>0.089</std-residual>
   <err-obs>0.510</err-obs> <err-adj>0.123</err-adj>
   </distance>
<distance> <from>320</from> <to>321</to>
   <obs>9.6743600000000001</obs> <adj>9.6787272656630048</adj> <stdev>1.9801781594946848</stdev>
   <qrr>5.079</qrr> <f>33.994</f> <std-residual>1.938</std-residual>
   <err-obs>7.739</err-obs> <err-adj>3.372</err-adj>
   </distance>
<distance> <from>320</from> <to>125</to>
   <obs>2.0708000000000002</obs> <adj>2.0708000000000002</adj> <stdev>5.0000000000000009</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<direction> <from>321</from> <to>320</to>
   <obs>0.0000000000000000</obs> <adj>399.9995782619990905</adj> <stdev>127.3780022613289162</stdev>
   <qrr>674.845</qrr> <f>2.017</f> <std-residual>0.162</std-residual>
   </direction>
<direction> <from>321</from> <to>322</to>
   <obs>82.8256999999999834</obs> <adj>82.8266981964518152</adj> <stdev>190.3141894094883639</stdev>
   <qrr>3780.509</qrr> <f>4.843</f> <std-residual>0.162</std-residual>
   </direction>
<zenith-angle> <from>321</from> <to>320</to>
   <obs>65.1251000000000033</obs><adj>65.1257135745273956</adj> <stdev>87.8945742586788867</stdev>
   <qrr>9174.544</qrr> <f>32.389</f> <std-residual>0.064</std-residual>
   <err-obs>11.302</err-obs> <err-adj>5.167</err-adj>
   </zenith-angle>
<zenith-angle> <from>321</from> <to>322</to>
   <obs>145.0046000000000106</obs><adj>145.0293784989982555</adj> <stdev>140.2482128130793342</stdev>
   <qrr>20330.439</qrr> <f>29.876</f> <std-residual>1.738</std-residual>
   <err-obs>487.515</err-obs> <err-adj>239.730</err-adj>
   </zenith-angle>
<distance> <from>321</from> <to>320</to>
   <obs>9.6802499999999991</obs> <adj>9.6787272656630048</adj> <stdev>1.9801781594946841</stdev>
   <qrr>5.079</qrr> <f>33.994</f> <std-residual>0.676</std-residual>
   <err-obs>-2.698</err-obs> <err-adj>-1.176</err-adj>
   </distance>
<distance> <from>321</from> <to>322</to>
   <obs>2.1800899999999999</obs> <adj>2.1894062677869406</adj> <stdev>3.0565217654827475</stdev>
   <qrr>15.658</qrr> <f>38.870</f> <std-residual>2.354</std-residual>
   <err-obs>14.875</err-obs> <err-adj>5.559</err-adj>
   </distance>
<direction> <from>322</from> <to>321</to>
   <obs>0.0000000000000000</obs> <adj>0.0010612478472365</adj> <stdev>191.7406745028972637</stdev>
   <qrr>3235.514</qrr> <f>4.130</f> <std-residual>0.187</std-residual>
   </direction>
<direction> <from>322</from> <to>323</to>
   <obs>273.4031999999999698</obs> <adj>273.4027516227845354</adj> <stdev>127.7593071961485265</stdev>
   <qrr>577.559</qrr> <f>1.724</f> <std-residual>0.187</std-residual>
   </direction>
<zenith-angle> <from>322</from> <to>321</to>
   <obs>54.9517000000000024</obs><adj>54.9706215010017587</adj> <stdev>140.2482128130798742</stdev>
   <qrr>20330.439</qrr> <f>29.876</f> <std-residual>1.327</std-residual>
   <err-obs>372.279</err-obs> <err-adj>183.064</err-adj>
   </zenith-angle>
<zenith-angle> <from>322</from> <to>323</to>
   <obs>138.8983000000000061</obs><adj>138.8959027857116553</adj> <stdev>91.3495874212360093</stdev>
   <qrr>8555.253</qrr> <f>29.731</f> <std-residual>0.259</std-residual>
   <err-obs>-47.354</err-obs> <err-adj>-23.382</err-adj>
   </zenith-angle>
<distance> <from>322</from> <to>321</to>
   <obs>2.1955000000000000</obs> <adj>2.1894062677869406</adj> <stdev>3.0565217654827452</stdev>
   <qrr>15.658</qrr> <f>38.870</f> <std-residual>1.540</std-residual>
   <err-obs>-9.730</err-obs> <err-adj>-3.636</err-adj>
   </distance>
<distance> <from>322</from> <to>323</to>
   <obs>3.3945699999999999</obs> <adj>3.3961324043994408</adj> <stdev>2.0012259054746311</stdev>
   <qrr>4.995</qrr> <f>33.292</f> <std-residual>0.699</std-residual>
   <err-obs>2.815</err-obs> <err-adj>1.253</err-adj>
   </distance>
<direction> <from>323</from> <to>322</to>
   <obs>0.0000000000000000</obs> <adj>0.0016666805088387</adj> <stdev>127.9454801104720616</stdev>
   <qrr>529.954</qrr> <f>1.580</f> <std-residual>0.724</std-residual>
   </direction>
<direction> <from>323</from> <to>324</to>
   <obs>177.5120999999999754</obs> <adj>177.5104333194911419</adj> <stdev>127.9454801104726585</stdev>
   <qrr>529.954</qrr> <f>1.580</f> <std-residual>0.724</std-residual>
   </direction>
<zenith-angle> <from>323</from> <to>322</to>
   <obs>61.1097999999999999</obs><adj>61.1040972142883447</adj> <stdev>91.3495874212360661</stdev>
   <qrr>8555.253</qrr> <f>29.731</f> <std-residual>0.617</std-residual>
   <err-obs>-112.653</err-obs> <err-adj>-55.625</err-adj>
   </zenith-angle>
<zenith-angle> <from>323</from> <to>324</to>
   <obs>91.8217000000000070</obs><adj>91.8134609086031759</adj> <stdev>91.0293860250893800</stdev>
   <qrr>8613.651</qrr> <f>29.977</f> <std-residual>0.888</std-residual>
   <err-obs>-161.651</err-obs> <err-adj>-79.260</err-adj>
   </zenith-angle>
<distance> <from>323</from> <to>322</to>
   <obs>3.3952100000000001</obs> <adj>3.3961324043994408</adj> <stdev>2.0012259054746315</stdev>
   <qrr>4.995</qrr> <f>33.292</f> <std-residual>0.413</std-residual>
   <err-obs>1.662</err-obs> <err-adj>0.740</err-adj>
   </distance>
<distance> <from>323</from> <to>324</to>
   <obs>6.2089499999999997</obs> <adj>6.2081647409487184</adj> <stdev>2.0852292966679995</stdev>
   <qrr>4.652</qrr> <f>30.492</f> <std-residual>0.364</std-residual>
   <err-obs>-1.519</err-obs> <err-adj>-0.734</err-adj>
   </distance>
<direction> <from>324</from> <to>323</to>
   <obs>0.0000000000000000</obs> <adj>0.0043481086400702</adj> <stdev>125.9713675575077332</stdev>
   <qrr>1031.215</qrr> <f>3.099</f> <std-residual>1.354</std-residual>
   </direction>
<direction> <from>324</from> <to>325</to>
   <obs>328.5249999999999773</obs> <adj>328.5206518913599325</adj> <stdev>125.9713675575081027</stdev>
   <qrr>1031.215</qrr> <f>3.099</f> <std-residual>1.354</std-residual>
   </direction>
<direction> <from>324</from> <to>3024</to>
   <obs>208.9895999999999674</obs> <adj>208.9895999999999674</adj> <stdev>199.9999999999989484</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<zenith-angle> <from>324</from> <to>323</to>
   <obs>108.1988999999999947</obs><adj>108.1865390913968099</adj> <stdev>91.0293860250893090</stdev>
   <qrr>8613.651</qrr> <f>29.977</f> <std-residual>1.332</std-residual>
   <err-obs>-242.521</err-obs> <err-adj>-118.912</err-adj>
   </zenith-angle>
<zenith-angle> <from>324</from> <to>325</to>
   <obs>99.0455000000000041</obs><adj>99.0425794599957641</adj> <stdev>90.7795160183443670</stdev>
   <qrr>8659.079</qrr> <f>30.170</f> <std-residual>0.314</std-residual>
   <err-obs>-57.000</err-obs> <err-adj>-27.795</err-adj>
   </zenith-angle>
<zenith-angle> <from>324</from> <to>3024</to>
   <obs>150.9507999999999868</obs><adj>150.9507999999999868</adj> <stdev>199.9999999999989200</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<distance> <from>324</from> <to>323</to>
   <obs>6.2072099999999999</obs> <adj>6.2081647409487184</adj> <stdev>2.0852292966679995</stdev>
   <qrr>4.652</qrr> <f>30.492</f> <std-residual>0.443</std-residual>
   <err-obs>1.847</err-obs> <err-adj>0.892</err-adj>
   </distance>
<distance> <from>324</from> <to>325</to>
   <obs>7.1320800000000002</obs> <adj>7.1328495887361081</adj> <stdev>2.0754037385509556</stdev>
   <qrr>4.693</qrr> <f>30.820</f> <std-residual>0.355</std-residual>
   <err-obs>1.476</err-obs> <err-adj>0.706</err-adj>
   </distance>
<distance> <from>324</from> <to>3024</to>
   <obs>0.7954400000000000</obs> <adj>0.7954400000000000</adj> <stdev>5.0000000000000764</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<direction> <from>325</from> <to>324</to>
   <obs>0.0000000000000000</obs> <adj>0.0021495228947203</adj> <stdev>127.3986892579787877</stdev>
   <qrr>669.574</qrr> <f>2.001</f> <std-residual>0.831</std-residual>
   </direction>
<direction> <from>325</from> <to>326</to>
   <obs>244.5515000000000043</obs> <adj>244.5493504771052926</adj> <stdev>127.3986892579786030</stdev>
   <qrr>669.574</qrr> <f>2.001</f> <std-residual>0.831</std-residual>
   </direction>
<zenith-angle> <from>325</from> <to>324</to>
   <obs>100.9650000000000034</obs><adj>100.9574205400042359</adj> <stdev>90.7795160183443102</stdev>
   <qrr>8659.079</qrr> <f>30.170</f> <std-residual>0.815</std-residual>
   <err-obs>-147.929</err-obs> <err-adj>-72.134</err-adj>
   </zenith-angle>
<zenith-angle> <from>325</from> <to>326</to>
   <obs>97.2818000000000040</obs><adj>97.2775157478493213</adj> <stdev>91.0251595785356500</stdev>
   <qrr>8614.420</qrr> <f>29.981</f> <std-residual>0.462</std-residual>
   <err-obs>-84.050</err-obs> <err-adj>-41.207</err-adj>
   </zenith-angle>
<distance> <from>325</from> <to>324</to>
   <obs>7.1325300000000000</obs> <adj>7.1328495887361081</adj> <stdev>2.0754037385509556</stdev>
   <qrr>4.693</qrr> <f>30.820</f> <std-residual>0.148</std-residual>
   <err-obs>0.613</err-obs> <err-adj>0.293</err-adj>
   </distance>
<distance> <from>325</from> <to>326</to>
   <obs>6.3148200000000001</obs> <adj>6.3152254805312804</adj> <stdev>2.0967222098625928</stdev>
   <qrr>4.604</qrr> <f>30.109</f> <std-residual>0.189</std-residual>
   <err-obs>0.793</err-obs> <err-adj>0.387</err-adj>
   </distance>
<direction> <from>326</from> <to>325</to>
   <obs>0.0000000000000000</obs> <adj>399.9993138109621782</adj> <stdev>126.2158496694112699</stdev>
   <qrr>969.559</qrr> <f>2.911</f> <std-residual>0.220</std-residual>
   </direction>
<direction> <from>326</from> <to>327</to>
   <obs>107.6492999999999824</obs> <adj>107.6499861890378327</adj> <stdev>126.2158496694113268</stdev>
   <qrr>969.559</qrr> <f>2.911</f> <std-residual>0.220</std-residual>
   </direction>
<direction> <from>326</from> <to>132</to>
   <obs>191.9473999999999876</obs> <adj>191.9473999999999876</adj> <stdev>200.0000000000000000</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<zenith-angle> <from>326</from> <to>325</to>
   <obs>102.7309000000000196</obs><adj>102.7224842521506929</adj> <stdev>91.0251595785357210</stdev>
   <qrr>8614.420</qrr> <f>29.981</f> <std-residual>0.907</std-residual>
   <err-obs>-165.102</err-obs> <err-adj>-80.945</err-adj>
   </zenith-angle>
<zenith-angle> <from>326</from> <to>327</to>
   <obs>66.6835999999999842</obs><adj>66.6805202977391360</adj> <stdev>90.5287420506202665</stdev>
   <qrr>8704.547</qrr> <f>30.363</f> <std-residual>0.330</std-residual>
   <err-obs>-59.793</err-obs> <err-adj>-28.996</err-adj>
   </zenith-angle>
<zenith-angle> <from>326</from> <to>132</to>
   <obs>108.5764000000000067</obs><adj>108.5764000000000067</adj> <stdev>200.0000000000001421</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<distance> <from>326</from> <to>325</to>
   <obs>6.3155400000000004</obs> <adj>6.3152254805312804</adj> <stdev>2.0967222098625928</stdev>
   <qrr>4.604</qrr> <f>30.109</f> <std-residual>0.147</std-residual>
   <err-obs>-0.615</err-obs> <err-adj>-0.300</err-adj>
   </distance>
<distance> <from>326</from> <to>327</to>
   <obs>5.9051299999999998</obs> <adj>5.9055430275333096</adj> <stdev>2.0221071592093147</stdev>
   <qrr>4.911</qrr> <f>32.596</f> <std-residual>0.186</std-residual>
   <err-obs>0.757</err-obs> <err-adj>0.344</err-adj>
   </distance>
<distance> <from>326</from> <to>132</to>
   <obs>1.9677700000000000</obs> <adj>1.9677700000000000</adj> <stdev>5.0000000000000000</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<direction> <from>327</from> <to>326</to>
   <obs>0.0000000000000000</obs> <adj>399.9993170304525734</adj> <stdev>124.2523516855616350</stdev>
   <qrr>1461.353</qrr> <f>4.421</f> <std-residual>0.179</std-residual>
   </direction>
<direction> <from>327</from> <to>328</to>
   <obs>153.3454999999999586</obs> <adj>153.3461829695473568</adj> <stdev>124.2523516855615640</stdev>
   <qrr>1461.353</qrr> <f>4.421</f> <std-residual>0.179</std-residual>
   </direction>
<direction> <from>327</from> <to>329</to>
   <obs>241.8691000000000031</obs> <adj>241.8691000000000031</adj> <stdev>199.9999999999998295</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<zenith-angle> <from>327</from> <to>326</to>
   <obs>133.3276999999999930</obs><adj>133.3194797022608498</adj> <stdev>90.5287420506202807</stdev>
   <qrr>8704.547</qrr> <f>30.363</f> <std-residual>0.881</std-residual>
   <err-obs>-159.598</err-obs> <err-adj>-77.395</err-adj>
   </zenith-angle>
<zenith-angle> <from>327</from> <to>328</to>
   <obs>68.9177999999999997</obs><adj>68.9286136561032947</adj> <stdev>89.2990205842005338</stdev>
   <qrr>8925.685</qrr> <f>31.308</f> <std-residual>1.145</std-residual>
   <err-obs>204.747</err-obs> <err-adj>96.611</err-adj>
   </zenith-angle>
<zenith-angle> <from>327</from> <to>329</to>
   <obs>99.8264000000000209</obs><adj>99.8264000000000209</adj> <stdev>200.0000000000000568</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<distance> <from>327</from> <to>326</to>
   <obs>5.9057000000000004</obs> <adj>5.9055430275333096</adj> <stdev>2.0221071592093138</stdev>
   <qrr>4.911</qrr> <f>32.596</f> <std-residual>0.071</std-residual>
   <err-obs>-0.288</err-obs> <err-adj>-0.131</err-adj>
   </distance>
<distance> <from>327</from> <to>328</to>
   <obs>8.3924099999999999</obs> <adj>8.3950466469376082</adj> <stdev>2.0368524250017774</stdev>
   <qrr>4.851</qrr> <f>32.105</f> <std-residual>1.197</std-residual>
   <err-obs>4.892</err-obs> <err-adj>2.255</err-adj>
   </distance>
<distance> <from>327</from> <to>329</to>
   <obs>4.5266299999999999</obs> <adj>4.5266299999999999</adj> <stdev>5.0000000000000000</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<direction> <from>328</from> <to>327</to>
   <obs>0.0000000000000000</obs> <adj>0.0018608878935919</adj> <stdev>122.7286545002141764</stdev>
   <qrr>1837.677</qrr> <f>5.593</f> <std-residual>0.434</std-residual>
   <err-obs>171.135</err-obs> <err-adj>152.526</err-adj>
   </direction>
<direction> <from>328</from> <to>330</to>
   <obs>183.5285999999999831</obs> <adj>183.5267391121063838</adj> <stdev>122.7286545002144180</stdev>
   <qrr>1837.677</qrr> <f>5.593</f> <std-residual>0.434</std-residual>
   <err-obs>-171.135</err-obs> <err-adj>-152.526</err-adj>
   </direction>
<zenith-angle> <from>328</from> <to>327</to>
   <obs>131.0675999999999988</obs><adj>131.0713863438967053</adj> <stdev>89.2990205842005338</stdev>
   <qrr>8925.685</qrr> <f>31.308</f> <std-residual>0.401</std-residual>
   <err-obs>71.691</err-obs> <err-adj>33.828</err-adj>
   </zenith-angle>
<zenith-angle> <from>328</from> <to>330</to>
   <obs>64.8281999999999954</obs><adj>64.8328724311230218</adj> <stdev>90.3572278161728377</stdev>
   <qrr>8735.571</qrr> <f>30.494</f> <std-residual>0.500</std-residual>
   <err-obs>90.394</err-obs> <err-adj>43.669</err-adj>
   </zenith-angle>
<distance> <from>328</from> <to>327</to>
   <obs>8.3977199999999996</obs> <adj>8.3950466469376082</adj> <stdev>2.0368524250017770</stdev>
   <qrr>4.851</qrr> <f>32.105</f> <std-residual>1.214</std-residual>
   <err-obs>-4.960</err-obs> <err-adj>-2.286</err-adj>
   </distance>
<distance> <from>328</from> <to>330</to>
   <obs>6.0417500000000004</obs> <adj>6.0421715825874482</adj> <stdev>2.0370383782387891</stdev>
   <qrr>4.850</qrr> <f>32.099</f> <std-residual>0.191</std-residual>
   <err-obs>0.782</err-obs> <err-adj>0.361</err-adj>
   </distance>
<direction> <from>330</from> <to>328</to>
   <obs>0.0000000000000000</obs> <adj>0.0041501474929258</adj> <stdev>119.8547114487787439</stdev>
   <qrr>2534.848</qrr> <f>7.804</f> <std-residual>0.824</std-residual>
   <err-obs>276.693</err-obs> <err-adj>235.192</err-adj>
   </direction>
<direction> <from>330</from> <to>5001</to>
   <obs>84.8996999999999957</obs> <adj>84.8895765983487820</adj> <stdev>117.7440162929257212</stdev>
   <qrr>3036.347</qrr> <f>9.428</f> <std-residual>1.837</std-residual>
   <err-obs>-563.458</err-obs> <err-adj>-462.224</err-adj>
   </direction>
<direction> <from>330</from> <to>5002</to>
   <obs>6.0370999999999997</obs> <adj>6.0512378796645754</adj> <stdev>187.1730783939947855</stdev>
   <qrr>4966.239</qrr> <f>6.413</f> <std-residual>2.006</std-residual>
   <err-obs>1138.719</err-obs> <err-adj>997.340</err-adj>
   </direction>
<zenith-angle> <from>330</from> <to>328</to>
   <obs>135.1679000000000030</obs><adj>135.1671275688769924</adj> <stdev>90.3572278161728661</stdev>
   <qrr>8735.571</qrr> <f>30.494</f> <std-residual>0.083</std-residual>
   <err-obs>-14.944</err-obs> <err-adj>-7.219</err-adj>
   </zenith-angle>
<zenith-angle> <from>330</from> <to>5001</to>
   <obs>99.4005800000000050</obs><adj>99.3871319308478149</adj> <stdev>70.7595017623983864</stdev>
   <qrr>11893.093</qrr> <f>45.570</f> <std-residual>1.233</std-residual>
   <err-obs>-191.096</err-obs> <err-adj>-56.615</err-adj>
   </zenith-angle>
<zenith-angle> <from>330</from> <to>5002</to>
   <obs>97.5074999999999932</obs><adj>97.5192678546882803</adj> <stdev>196.2453258549057864</stdev>
   <qrr>1487.772</qrr> <f>1.877</f> <std-residual>3.051</std-residual>
   <err-obs>3163.886</err-obs> <err-adj>3046.208</err-adj>
   </zenith-angle>
<distance> <from>330</from> <to>328</to>
   <obs>6.0431200000000000</obs> <adj>6.0421715825874482</adj> <stdev>2.0370383782387895</stdev>
   <qrr>4.850</qrr> <f>32.099</f> <std-residual>0.431</std-residual>
   <err-obs>-1.760</err-obs> <err-adj>-0.811</err-adj>
   </distance>
<distance> <from>330</from> <to>5001</to>
   <obs>17.9886699999999990</obs> <adj>17.9841698467190305</adj> <stdev>1.0676009870176497</stdev>
   <qrr>7.860</qrr> <f>64.413</f> <std-residual>1.605</std-residual>
   <err-obs>-5.153</err-obs> <err-adj>-0.653</err-adj>
   </distance>
<distance> <from>330</from> <to>5002</to>
   <obs>2.6679900000000001</obs> <adj>2.6684174523185207</adj> <stdev>3.6818655935370397</stdev>
   <qrr>11.444</qrr> <f>26.363</f> <std-residual>0.126</std-residual>
   <err-obs>0.934</err-obs> <err-adj>0.506</err-adj>
   </distance>
<direction> <from>5001</from> <to>330</to>
   <obs>0.0000000000000000</obs> <adj>0.0017084893977115</adj> <stdev>111.1505459353279406</stdev>
   <qrr>4545.556</qrr> <f>14.500</f> <std-residual>0.253</std-residual>
   <err-obs>63.520</err-obs> <err-adj>46.435</err-adj>
   </direction>
<direction> <from>5001</from> <to>300</to>
   <obs>135.6831999999999994</obs> <adj>135.6797762005973880</adj> <stdev>108.4304899768197856</stdev>
   <qrr>5142.829</qrr> <f>16.592</f> <std-residual>0.477</std-residual>
   <err-obs>-112.510</err-obs> <err-adj>-78.272</err-adj>
   </direction>
<direction> <from>5001</from> <to>100</to>
   <obs>147.6413000000000011</obs> <adj>147.6453599053370453</adj> <stdev>155.6260402154590849</stdev>
   <qrr>15780.536</qrr> <f>22.187</f> <std-residual>0.323</std-residual>
   <err-obs>102.909</err-obs> <err-adj>62.310</err-adj>
   </direction>
<zenith-angle> <from>5001</from> <to>330</to>
   <obs>100.6045999999999907</obs><adj>100.6128680691521708</adj> <stdev>70.7595017623983864</stdev>
   <qrr>11893.093</qrr> <f>45.570</f> <std-residual>0.758</std-residual>
   <err-obs>117.489</err-obs> <err-adj>34.808</err-adj>
   </zenith-angle>
<zenith-angle> <from>5001</from> <to>300</to>
   <obs>91.8092999999999932</obs><adj>91.8129718424085866</adj> <stdev>72.3134235409394250</stdev>
   <qrr>11670.769</qrr> <f>44.374</f> <std-residual>0.340</std-residual>
   <err-obs>53.171</err-obs> <err-adj>16.452</err-adj>
   </zenith-angle>
<zenith-angle> <from>5001</from> <to>100</to>
   <obs>91.5407999999999902</obs><adj>91.5519999999999925</adj> <stdev>141.4213562373095101</stdev>
   <qrr>20000.000</qrr> <f>29.289</f> <std-residual>0.792</std-residual>
   <err-obs>224.000</err-obs> <err-adj>112.000</err-adj>
   </zenith-angle>
<distance> <from>5001</from> <to>330</to>
   <obs>17.9883799999999994</obs> <adj>17.9841698467190305</adj> <stdev>1.0676009870176495</stdev>
   <qrr>7.860</qrr> <f>64.413</f> <std-residual>1.502</std-residual>
   <err-obs>-4.821</err-obs> <err-adj>-0.610</err-adj>
   </distance>
<distance> <from>5001</from> <to>300</to>
   <obs>14.6346699999999998</obs> <adj>14.6332238156342456</adj> <stdev>1.6940039201674706</stdev>
   <qrr>6.130</qrr> <f>43.533</f> <std-residual>0.584</std-residual>
   <err-obs>-2.123</err-obs> <err-adj>-0.677</err-adj>
   </distance>
<distance> <from>5001</from> <to>100</to>
   <obs>10.9902499999999996</obs> <adj>10.9900700000000011</adj> <stdev>3.5355339059327386</stdev>
   <qrr>12.500</qrr> <f>29.289</f> <std-residual>0.051</std-residual>
   <err-obs>-0.360</err-obs> <err-adj>-0.180</err-adj>
   </distance>
<direction> <from>5001</from> <to>5002</to>
   <obs>0.0000000000000000</obs> <adj>0.0051589200816183</adj> <stdev>115.6413566923301772</stdev>
   <qrr>3527.077</qrr> <f>11.045</f> <std-residual>0.869</std-residual>
   <err-obs>247.190</err-obs> <err-adj>195.601</err-adj>
   </direction>
<direction> <from>5001</from> <to>300</to>
   <obs>126.3705999999999818</obs> <adj>126.3671563899232666</adj> <stdev>111.6832562503480943</stdev>
   <qrr>4426.850</qrr> <f>14.090</f> <std-residual>0.518</std-residual>
   <err-obs>-131.464</err-obs> <err-adj>-97.028</err-adj>
   </direction>
<direction> <from>5001</from> <to>100</to>
   <obs>138.3368000000000109</obs> <adj>138.3327400946629666</adj> <stdev>155.6260402154590849</stdev>
   <qrr>15780.536</qrr> <f>22.187</f> <std-residual>0.323</std-residual>
   <err-obs>-102.909</err-obs> <err-adj>-62.310</err-adj>
   </direction>
<zenith-angle> <from>5001</from> <to>5002</to>
   <obs>100.2864999999999895</obs><adj>100.2543174098053811</adj> <stdev>75.9792974473481877</stdev>
   <qrr>11127.146</qrr> <f>41.554</f> <std-residual>3.051</std-residual>
   <err-obs>-488.792</err-obs> <err-adj>-166.966</err-adj>
   </zenith-angle>
<zenith-angle> <from>5001</from> <to>300</to>
   <obs>91.8178000000000054</obs><adj>91.8129718424085723</adj> <stdev>72.3134235409394250</stdev>
   <qrr>11670.769</qrr> <f>44.374</f> <std-residual>0.447</std-residual>
   <err-obs>-69.915</err-obs> <err-adj>-21.633</err-adj>
   </zenith-angle>
<zenith-angle> <from>5001</from> <to>100</to>
   <obs>91.5631999999999806</obs><adj>91.5519999999999783</adj> <stdev>141.4213562373095101</stdev>
   <qrr>20000.000</qrr> <f>29.289</f> <std-residual>0.792</std-residual>
   <err-obs>-224.000</err-obs> <err-adj>-112.000</err-adj>
   </zenith-angle>
<distance> <from>5001</from> <to>5002</to>
   <obs>17.3074399999999997</obs> <adj>17.2983007836011353</adj> <stdev>0.0000000000000000</stdev>
   <qrr>9.000</qrr> <f>100.000</f> <std-residual>3.046</std-residual>
   <err-obs>-9.139</err-obs> <err-adj>0.000</err-adj>
   </distance>
<distance> <from>5001</from> <to>300</to>
   <obs>14.6318199999999994</obs> <adj>14.6332238156342456</adj> <stdev>1.6940039201674706</stdev>
   <qrr>6.130</qrr> <f>43.533</f> <std-residual>0.567</std-residual>
   <err-obs>2.061</err-obs> <err-adj>0.657</err-adj>
   </distance>
<distance> <from>5001</from> <to>100</to>
   <obs>10.9898900000000008</obs> <adj>10.9900700000000011</adj> <stdev>3.5355339059327386</stdev>
   <qrr>12.500</qrr> <f>29.289</f> <std-residual>0.051</std-residual>
   <err-obs>0.360</err-obs> <err-adj>0.180</err-adj>
   </distance>
<direction> <from>301</from> <to>300</to>
   <obs>0.0000000000000000</obs> <adj>0.0000000000000000</adj> <stdev>200.0000000000025295</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<direction> <from>301</from> <to>303</to>
   <obs>296.2941999999999325</obs> <adj>296.2941999999999325</adj> <stdev>130.0000000000006821</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<zenith-angle> <from>301</from> <to>300</to>
   <obs>91.7365999999999957</obs><adj>91.7049150438144238</adj> <stdev>94.4116811924573796</stdev>
   <qrr>31086.434</qrr> <f>52.794</f> <std-residual>1.797</std-residual>
   <err-obs>-407.701</err-obs> <err-adj>-90.852</err-adj>
   </zenith-angle>
<zenith-angle> <from>301</from> <to>303</to>
   <obs>125.0721999999999952</obs><adj>125.0616999999999877</adj> <stdev>91.9238815542511531</stdev>
   <qrr>8450.000</qrr> <f>29.289</f> <std-residual>1.142</std-residual>
   <err-obs>-210.000</err-obs> <err-adj>-105.000</err-adj>
   </zenith-angle>
<distance> <from>301</from> <to>300</to>
   <obs>7.0223699999999996</obs> <adj>7.0231642422441221</adj> <stdev>2.1941429644170425</stdev>
   <qrr>20.186</qrr> <f>56.117</f> <std-residual>0.177</std-residual>
   <err-obs>0.984</err-obs> <err-adj>0.189</err-adj>
   </distance>
<distance> <from>301</from> <to>303</to>
   <obs>4.9401599999999997</obs> <adj>4.9396350000000000</adj> <stdev>2.1213203435596313</stdev>
   <qrr>4.500</qrr> <f>29.289</f> <std-residual>0.247</std-residual>
   <err-obs>-1.050</err-obs> <err-adj>-0.525</err-adj>
   </distance>
<direction> <from>303</from> <to>301</to>
   <obs>0.0000000000000000</obs> <adj>0.0000000000000000</adj> <stdev>130.0000000000000853</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<direction> <from>303</from> <to>304</to>
   <obs>144.8169000000000040</obs> <adj>144.8169480313414113</adj> <stdev>129.9662100260392492</stdev>
   <qrr>8.784</qrr> <f>0.026</f>
   </direction>
<direction> <from>303</from> <to>305</to>
   <obs>307.3878999999999451</obs> <adj>307.3888283742566614</adj> <stdev>199.9474274082611771</stdev>
   <qrr>21.026</qrr> <f>0.026</f>
   </direction>
<direction> <from>303</from> <to>306</to>
   <obs>300.1662000000000035</obs> <adj>300.1651579420949929</adj> <stdev>199.8116753285859772</stdev>
   <qrr>75.294</qrr> <f>0.094</f>
   </direction>
<direction> <from>303</from> <to>200</to>
   <obs>375.4477999999999724</obs> <adj>375.4477999999999724</adj> <stdev>199.9999999999997726</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<zenith-angle> <from>303</from> <to>301</to>
   <obs>74.9488000000000056</obs><adj>74.9382999999999981</adj> <stdev>91.9238815542510963</stdev>
   <qrr>8450.000</qrr> <f>29.289</f> <std-residual>1.142</std-residual>
   <err-obs>-210.000</err-obs> <err-adj>-105.000</err-adj>
   </zenith-angle>
<zenith-angle> <from>303</from> <to>304</to>
   <obs>71.7540999999999940</obs><adj>71.7476984901334305</adj> <stdev>91.9149699747835882</stdev>
   <qrr>8451.638</qrr> <f>29.296</f> <std-residual>0.696</std-residual>
   <err-obs>-128.005</err-obs> <err-adj>-63.990</err-adj>
   </zenith-angle>
<zenith-angle> <from>303</from> <to>305</to>
   <obs>159.2785000000000082</obs><adj>159.2780133849856838</adj> <stdev>199.5720171845626680</stdev>
   <qrr>171.010</qrr> <f>0.214</f> <std-residual>0.372</std-residual>
   </zenith-angle>
<zenith-angle> <from>303</from> <to>306</to>
   <obs>156.3412999999999613</obs><adj>156.3435661163695158</adj> <stdev>198.6877276667835304</stdev>
   <qrr>523.187</qrr> <f>0.656</f> <std-residual>0.991</std-residual>
   </zenith-angle>
<zenith-angle> <from>303</from> <to>200</to>
   <obs>128.9629999999999654</obs><adj>128.9629999999999654</adj> <stdev>200.0000000000011653</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<distance> <from>303</from> <to>301</to>
   <obs>4.9391100000000003</obs> <adj>4.9396350000000000</adj> <stdev>2.1213203435596313</stdev>
   <qrr>4.500</qrr> <f>29.289</f> <std-residual>0.247</std-residual>
   <err-obs>1.050</err-obs> <err-adj>0.525</err-adj>
   </distance>
<distance> <from>303</from> <to>304</to>
   <obs>7.1348200000000004</obs> <adj>7.1341622315215556</adj> <stdev>2.1204809771228939</stdev>
   <qrr>4.504</qrr> <f>29.317</f> <std-residual>0.310</std-residual>
   <err-obs>-1.314</err-obs> <err-adj>-0.657</err-adj>
   </distance>
<distance> <from>303</from> <to>305</to>
   <obs>3.0512800000000002</obs> <adj>3.0516631398948628</adj> <stdev>4.9710983010401169</stdev>
   <qrr>0.288</qrr> <f>0.578</f> <std-residual>0.714</std-residual>
   </distance>
<distance> <from>303</from> <to>306</to>
   <obs>5.4793500000000002</obs> <adj>5.4784423147514696</adj> <stdev>4.9558693332749479</stdev>
   <qrr>0.439</qrr> <f>0.883</f> <std-residual>1.369</std-residual>
   </distance>
<distance> <from>303</from> <to>200</to>
   <obs>1.6037600000000001</obs> <adj>1.6037600000000001</adj> <stdev>4.9999999999999991</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<direction> <from>304</from> <to>303</to>
   <obs>0.0000000000000000</obs> <adj>0.0008263448075520</adj> <stdev>129.7882716955652427</stdev>
   <qrr>55.005</qrr> <f>0.163</f> <std-residual>1.114</std-residual>
   </direction>
<direction> <from>304</from> <to>307</to>
   <obs>191.8248000000000104</obs> <adj>191.8239736551924466</adj> <stdev>129.7882716955668343</stdev>
   <qrr>55.005</qrr> <f>0.163</f> <std-residual>1.114</std-residual>
   </direction>
<direction> <from>304</from> <to>203</to>
   <obs>120.9428999999999803</obs> <adj>120.9428999999999803</adj> <stdev>200.0000000000025295</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<direction> <from>304</from> <to>208</to>
   <obs>165.7870999999999810</obs> <adj>165.7870999999999810</adj> <stdev>200.0000000000076454</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<zenith-angle> <from>304</from> <to>303</to>
   <obs>128.2582999999999913</obs><adj>128.2523015098665837</adj> <stdev>91.9149699747836308</stdev>
   <qrr>8451.638</qrr> <f>29.296</f> <std-residual>0.652</std-residual>
   <err-obs>-119.947</err-obs> <err-adj>-59.962</err-adj>
   </zenith-angle>
<zenith-angle> <from>304</from> <to>307</to>
   <obs>98.1978000000000009</obs><adj>98.1977112148696989</adj> <stdev>91.9196545093439568</stdev>
   <qrr>8450.777</qrr> <f>29.293</f> <std-residual>0.010</std-residual>
   <err-obs>-1.776</err-obs> <err-adj>-0.888</err-adj>
   </zenith-angle>
<zenith-angle> <from>304</from> <to>203</to>
   <obs>112.9198999999999984</obs><adj>112.9198999999999984</adj> <stdev>199.9999999999992042</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<zenith-angle> <from>304</from> <to>208</to>
   <obs>99.0948000000000064</obs><adj>99.0948000000000064</adj> <stdev>199.9999999999985505</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<distance> <from>304</from> <to>303</to>
   <obs>7.1336300000000001</obs> <adj>7.1341622315215556</adj> <stdev>2.1204809771228939</stdev>
   <qrr>4.504</qrr> <f>29.317</f> <std-residual>0.251</std-residual>
   <err-obs>1.064</err-obs> <err-adj>0.531</err-adj>
   </distance>
<distance> <from>304</from> <to>307</to>
   <obs>6.0199900000000000</obs> <adj>6.0191965212072542</adj> <stdev>2.1204335357395614</stdev>
   <qrr>4.504</qrr> <f>29.319</f> <std-residual>0.374</std-residual>
   <err-obs>-1.586</err-obs> <err-adj>-0.792</err-adj>
   </distance>
<distance> <from>304</from> <to>203</to>
   <obs>1.5731200000000001</obs> <adj>1.5731200000000001</adj> <stdev>5.0000000000000018</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<distance> <from>304</from> <to>208</to>
   <obs>1.1030500000000001</obs> <adj>1.1030500000000001</adj> <stdev>4.9999999999999591</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<direction> <from>307</from> <to>304</to>
   <obs>0.0000000000000000</obs> <adj>0.0015125539847229</adj> <stdev>129.4764967174999697</stdev>
   <qrr>135.837</qrr> <f>0.403</f> <std-residual>1.298</std-residual>
   </direction>
<direction> <from>307</from> <to>309</to>
   <obs>362.8212999999999511</obs> <adj>362.8177199905686621</adj> <stdev>198.0884554453675435</stdev>
   <qrr>760.964</qrr> <f>0.956</f> <std-residual>1.298</std-residual>
   </direction>
<direction> <from>307</from> <to>308</to>
   <obs>231.4562999999999988</obs> <adj>231.4562999999999988</adj> <stdev>130.0000000000010800</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<direction> <from>307</from> <to>514</to>
   <obs>154.3451000000000022</obs> <adj>154.3451000000000022</adj> <stdev>200.0000000000069349</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<zenith-angle> <from>307</from> <to>304</to>
   <obs>101.8020999999999958</obs><adj>101.8022887851302727</adj> <stdev>91.9196545093438999</stdev>
   <qrr>8450.777</qrr> <f>29.293</f> <std-residual>0.021</std-residual>
   <err-obs>3.775</err-obs> <err-adj>1.888</err-adj>
   </zenith-angle>
<zenith-angle> <from>307</from> <to>309</to>
   <obs>116.8917000000000002</obs><adj>116.8209282849734194</adj> <stdev>108.9949401189078486</stdev>
   <qrr>28120.103</qrr> <f>45.503</f> <std-residual>4.220</std-residual>
   <err-obs>-1006.706</err-obs> <err-adj>-298.989</err-adj>
   </zenith-angle>
<zenith-angle> <from>307</from> <to>308</to>
   <obs>96.4399999999999977</obs><adj>96.4399999999999977</adj> <stdev>129.9999999999997442</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<zenith-angle> <from>307</from> <to>514</to>
   <obs>39.9515000000000029</obs><adj>39.9515000000000029</adj> <stdev>199.9999999999988347</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<distance> <from>307</from> <to>304</to>
   <obs>6.0186500000000001</obs> <adj>6.0191965212072542</adj> <stdev>2.1204335357395614</stdev>
   <qrr>4.504</qrr> <f>29.319</f> <std-residual>0.258</std-residual>
   <err-obs>1.092</err-obs> <err-adj>0.546</err-adj>
   </distance>
<distance> <from>307</from> <to>309</to>
   <obs>3.4985900000000001</obs> <adj>3.4937301284114799</adj> <stdev>2.5694128342417311</stdev>
   <qrr>18.398</qrr> <f>48.612</f> <std-residual>1.133</std-residual>
   <err-obs>-6.604</err-obs> <err-adj>-1.744</err-adj>
   </distance>
<distance> <from>307</from> <to>308</to>
   <obs>3.4372199999999999</obs> <adj>3.4372199999999999</adj> <stdev>2.9999999999999831</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<distance> <from>307</from> <to>514</to>
   <obs>2.9390000000000001</obs> <adj>2.9390000000000001</adj> <stdev>4.9999999999999947</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<direction> <from>309</from> <to>307</to>
   <obs>0.0000000000000000</obs> <adj>0.0013231366881007</adj> <stdev>129.6407192925300649</stdev>
   <qrr>93.284</qrr> <f>0.276</f> <std-residual>1.370</std-residual>
   </direction>
<direction> <from>309</from> <to>310</to>
   <obs>207.2209000000000003</obs> <adj>207.2177683155311172</adj> <stdev>198.6892533850857490</stdev>
   <qrr>522.581</qrr> <f>0.655</f> <std-residual>1.370</std-residual>
   </direction>
<zenith-angle> <from>309</from> <to>307</to>
   <obs>83.2087999999999965</obs><adj>83.1790717150265806</adj> <stdev>108.9949401189081044</stdev>
   <qrr>5020.103</qrr> <f>16.158</f> <std-residual>4.196</std-residual>
   <err-obs>-1000.792</err-obs> <err-adj>-703.509</err-adj>
   </zenith-angle>
<zenith-angle> <from>309</from> <to>310</to>
   <obs>145.7807999999999993</obs><adj>145.7361045660746299</adj> <stdev>108.9766602997876106</stdev>
   <qrr>28124.088</qrr> <f>45.512</f> <std-residual>2.665</std-residual>
   <err-obs>-635.689</err-obs> <err-adj>-188.735</err-adj>
   </zenith-angle>
<distance> <from>309</from> <to>307</to>
   <obs>3.4916000000000000</obs> <adj>3.4937301284114799</adj> <stdev>2.5694128342417306</stdev>
   <qrr>2.398</qrr> <f>14.353</f> <std-residual>1.376</std-residual>
   <err-obs>7.994</err-obs> <err-adj>5.864</err-adj>
   </distance>
<distance> <from>309</from> <to>310</to>
   <obs>5.8936799999999998</obs> <adj>5.8951158516077573</adj> <stdev>2.5706515168097388</stdev>
   <qrr>18.392</qrr> <f>48.587</f> <std-residual>0.335</std-residual>
   <err-obs>1.952</err-obs> <err-adj>0.516</err-adj>
   </distance>
<direction> <from>310</from> <to>309</to>
   <obs>0.0000000000000000</obs> <adj>0.0009224108528775</adj> <stdev>129.8587592110977198</stdev>
   <qrr>36.703</qrr> <f>0.109</f> <std-residual>1.523</std-residual>
   </direction>
<direction> <from>310</from> <to>313</to>
   <obs>211.6634999999999707</obs> <adj>211.6625775891471051</adj> <stdev>129.8587592110982882</stdev>
   <qrr>36.703</qrr> <f>0.109</f> <std-residual>1.523</std-residual>
   </direction>
<direction> <from>310</from> <to>311</to>
   <obs>70.3949000000000069</obs> <adj>70.3949000000000069</adj> <stdev>199.9999999999997442</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<direction> <from>310</from> <to>312</to>
   <obs>213.8753999999999849</obs> <adj>213.8753999999999849</adj> <stdev>200.0000000000011084</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </direction>
<zenith-angle> <from>310</from> <to>309</to>
   <obs>54.2822999999999993</obs><adj>54.2638954339253843</adj> <stdev>108.9766602997875395</stdev>
   <qrr>5024.088</qrr> <f>16.172</f> <std-residual>2.597</std-residual>
   <err-obs>-619.092</err-obs> <err-adj>-435.046</err-adj>
   </zenith-angle>
<zenith-angle> <from>310</from> <to>313</to>
   <obs>145.9199999999999591</obs><adj>145.9146251941580203</adj> <stdev>91.9007266299118015</stdev>
   <qrr>8454.256</qrr> <f>29.307</f> <std-residual>0.585</std-residual>
   <err-obs>-107.442</err-obs> <err-adj>-53.694</err-adj>
   </zenith-angle>
<zenith-angle> <from>310</from> <to>311</to>
   <obs>83.0490999999999815</obs><adj>83.0490999999999815</adj> <stdev>199.9999999999997442</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<zenith-angle> <from>310</from> <to>312</to>
   <obs>130.1027999999999736</obs><adj>130.1027999999999736</adj> <stdev>199.9999999999997158</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </zenith-angle>
<distance> <from>310</from> <to>309</to>
   <obs>5.8953699999999998</obs> <adj>5.8951158516077573</adj> <stdev>2.5706515168097415</stdev>
   <qrr>2.392</qrr> <f>14.312</f> <std-residual>0.164</std-residual>
   <err-obs>-0.956</err-obs> <err-adj>-0.702</err-adj>
   </distance>
<distance> <from>310</from> <to>313</to>
   <obs>7.9513299999999996</obs> <adj>7.9514116612779597</adj> <stdev>2.1204682247941280</stdev>
   <qrr>4.504</qrr> <f>29.318</f> <std-residual>0.038</std-residual>
   <err-obs>0.163</err-obs> <err-adj>0.082</err-adj>
   </distance>
<distance> <from>310</from> <to>311</to>
   <obs>3.4376799999999998</obs> <adj>3.4376799999999998</adj> <stdev>5.0000000000000009</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<distance> <from>310</from> <to>312</to>
   <obs>4.0315300000000001</obs> <adj>4.0315300000000001</adj> <stdev>5.0000000000000036</stdev>
   <qrr>0.000</qrr> <f>0.000</f>
   </distance>
<direction> <from>313</from> <to>310</to>
   <obs>0.0000000000000000</obs> <adj>0.0002203442764183</adj> <stdev>129.9964078207753175</stdev>
   <qrr>0.934</qrr> <f>0.003</f>
   </direction>
<direction> <from>313</from> <to>314</to>
   <obs>286.5647999999999342</obs> <adj>286.5642784750853593</adj> <stdev>199.9869194462777671</stdev>
   <qrr>5.232</qrr> <f>0.007</f>
   </direction>
<zenith-angle> <from>313</from> <to>310</to>
   <obs>54.0900999999999996</obs><adj>54.0853748058419725</adj> <stdev>91.9007266299118015</stdev>
   <qrr>8454.256</qrr> <f>29.307</f> <std-residual>0.514</std-residual>
   <err-obs>-94.456</err-obs> <err-adj>-47.204</err-adj>
   </zenith-angle>
<zenith-angle> <from>313</from> <to>314</to>
   <obs>160.3153000000000077</obs><adj>160.3147106097102039</adj> <stdev>199.9649584457488629</stdev>
   <qrr>14.015</qrr> <f>0.018</f>
   </zenith-angle>
<distance> <from>313</from> <to>310</to>
   <obs>7.9512799999999997</obs> <adj>7.9514116612779597</adj> <stdev>2.1204682247941284</stdev>
   <qrr>4.504</qrr> <f>29.318</f> <std-residual>0.062</std-residual>
   <err-obs>0.263</err-obs> <err-adj>0.131</err-adj>
   </distance>
<distance> <from>313</from> <to>314</to>
   <obs>1.8430000000000000</obs> <adj>1.8417874952663451</adj> <stdev>4.9237367455180774</stdev>
   <qrr>0.757</qrr> <f>1.525</f> <std-residual>1.394</std-residual>
   </distance>
<direction> <from>306</from> <to>305</to>
   <obs>0.0000000000000000</obs> <adj>0.5216599556109163</adj> <stdev>4465.5297053093336217</stdev>
   <qrr>5059044.451</qrr> <f>10.689</f> <std-residual>2.319</std-residual>
   <err-obs>25778.581</err-obs> <err-adj>20561.982</err-adj>
   </direction>
<direction> <from>306</from> <to>3061</to>
   <obs>69.1599999999999966</obs> <adj>68.6383400443890821</adj> <stdev>4465.5297053093336217</stdev>
   <qrr>5059044.451</qrr> <f>10.689</f> <std-residual>2.319</std-residual>
   <err-obs>-25778.581</err-obs> <err-adj>-20561.982</err-adj>
   </direction>
<zenith-angle> <from>306</from> <to>305</to>
   <obs>48.2667000000000002</obs><adj>48.4511448694074147</adj> <stdev>656.6753781543731066</stdev>
   <qrr>24568777.448</qrr> <f>86.866</f> <std-residual>0.372</std-residual>
   <err-obs>1876.822</err-obs> <err-adj>32.373</err-adj>
   </zenith-angle>
<zenith-angle> <from>306</from> <to>3061</to>
   <obs>132.2299999999999898</obs><adj>133.4901422189981872</adj> <stdev>6800.2442729340009464</stdev>
   <qrr>53756677.828</qrr> <f>31.998</f> <std-residual>1.719</std-residual>
   <err-obs>23441.594</err-obs> <err-adj>10840.172</err-adj>
   </zenith-angle>
<distance> <from>306</from> <to>305</to>
   <obs>2.4583100000000000</obs> <adj>2.4706839834706273</adj> <stdev>6.8387806200348411</stdev>
   <qrr>2453.231</qrr> <f>86.322</f> <std-residual>0.250</std-residual>
   <err-obs>12.610</err-obs> <err-adj>0.236</err-adj>
   </distance>
<distance> <from>306</from> <to>3061</to>
   <obs>1.6709900000000000</obs> <adj>1.6739586139963165</adj> <stdev>30.3795564433752432</stdev>
   <qrr>1577.083</qrr> <f>39.241</f> <std-residual>0.075</std-residual>
   <err-obs>4.706</err-obs> <err-adj>1.737</err-adj>
   </distance>
<direction> <from>3061</from> <to>306</to>
   <obs>0.0000000000000000</obs> <adj>0.1930060117886018</adj> <stdev>4806.6978388861707572</stdev>
   <qrr>1895655.886</qrr> <f>3.866</f> <std-residual>1.402</std-residual>
   </direction>
<direction> <from>3061</from> <to>3062</to>
   <obs>313.0899999999999181</obs> <adj>312.8969939882113067</adj> <stdev>4806.6978388861716667</stdev>
   <qrr>1895655.886</qrr> <f>3.866</f> <std-residual>1.402</std-residual>
   </direction>
<zenith-angle> <from>3061</from> <to>306</to>
   <obs>65.8599999999999852</obs><adj>66.5098577810017986</adj> <stdev>6800.2442729340009464</stdev>
   <qrr>53756677.828</qrr> <f>31.998</f> <std-residual>0.886</std-residual>
   <err-obs>12088.875</err-obs> <err-adj>5590.298</err-adj>
   </zenith-angle>
<zenith-angle> <from>3061</from> <to>3062</to>
   <obs>162.7800000000000011</obs><adj>163.4187465881211381</adj> <stdev>3141.3916483622306259</stdev>
   <qrr>15131658.512</qrr> <f>37.172</f> <std-residual>1.642</std-residual>
   <err-obs>10553.149</err-obs> <err-adj>4165.683</err-adj>
   </zenith-angle>
<distance> <from>3061</from> <to>306</to>
   <obs>1.6237900000000001</obs> <adj>1.6739586139963165</adj> <stdev>30.3795564433752432</stdev>
   <qrr>1577.083</qrr> <f>39.241</f> <std-residual>1.263</std-residual>
   <err-obs>79.528</err-obs> <err-adj>29.359</err-adj>
   </distance>
<distance> <from>3061</from> <to>3062</to>
   <obs>2.2585199999999999</obs> <adj>2.2137154462218191</adj> <stdev>27.7225976749852663</stdev>
   <qrr>1731.458</qrr> <f>44.555</f> <std-residual>1.077</std-residual>
   <err-obs>-64.692</err-obs> <err-adj>-19.887</err-adj>
   </distance>
<direction> <from>3062</from> <to>3061</to>
   <obs>0.0000000000000000</obs> <adj>0.1839372001684745</adj> <stdev>4927.7247312579766003</stdev>
   <qrr>717528.973</qrr> <f>1.446</f> <std-residual>2.171</std-residual>
   <err-obs>64087.029</err-obs> <err-adj>62247.657</err-adj>
   </direction>
<direction> <from>3062</from> <to>3063</to>
   <obs>167.5867000000000360</obs> <adj>167.4027627998315495</adj> <stdev>4927.7247312579984282</stdev>
   <qrr>717528.973</qrr> <f>1.446</f> <std-residual>2.171</std-residual>
   <err-obs>-64087.029</err-obs> <err-adj>-62247.657</err-adj>
   </direction>
<zenith-angle> <from>3062</from> <to>3061</to>
   <obs>36.4532999999999987</obs><adj>36.5812534118788264</adj> <stdev>3141.3916483622310807</stdev>
   <qrr>15131658.512</qrr> <f>37.172</f> <std-residual>0.329</std-residual>
   <err-obs>2114.002</err-obs> <err-adj>834.468</err-adj>
   </zenith-angle>
<zenith-angle> <from>3062</from> <to>3063</to>
   <obs>177.1399999999999864</obs><adj>177.3039800283069098</adj> <stdev>3368.6723253440904955</stdev>
   <qrr>13652046.764</qrr> <f>32.627</f> <std-residual>0.444</std-residual>
   <err-obs>3002.847</err-obs> <err-adj>1363.047</err-adj>
   </zenith-angle>
<distance> <from>3062</from> <to>3061</to>
   <obs>2.2299400000000000</obs> <adj>2.2137154462218191</adj> <stdev>27.7225976749852734</stdev>
   <qrr>1731.458</qrr> <f>44.555</f> <std-residual>0.390</std-residual>
   <err-obs>-23.426</err-obs> <err-adj>-7.202</err-adj>
   </distance>
<distance> <from>3062</from> <to>3063</to>
   <obs>0.6008100000000000</obs> <adj>0.6039355434845043</adj> <stdev>22.8490568769929006</stdev>
   <qrr>1977.921</qrr> <f>54.302</f> <std-residual>0.070</std-residual>
   <err-obs>3.951</err-obs> <err-adj>0.825</err-adj>
   </distance>
<direction> <from>3063</from> <to>3062</to>
   <obs>0.0000000000000000</obs> <adj>0.1219645210459105</adj> <stdev>4949.6366933044382677</stdev>
   <qrr>501096.604</qrr> <f>1.007</f> <std-residual>1.723</std-residual>
   </direction>
<direction> <from>3063</from> <to>314</to>
   <obs>108.6399999999999864</obs> <adj>108.5180354789540758</adj> <stdev>4949.6366933044364487</stdev>
   <qrr>501096.604</qrr> <f>1.007</f> <std-residual>1.723</std-residual>
   </direction>
<zenith-angle> <from>3063</from> <to>3062</to>
   <obs>22.8699999999999974</obs><adj>22.6960199716931044</adj> <stdev>3368.6723253440918597</stdev>
   <qrr>13652046.764</qrr> <f>32.627</f> <std-residual>0.471</std-residual>
   <err-obs>-3185.970</err-obs> <err-adj>-1446.169</err-adj>
   </zenith-angle>
<zenith-angle> <from>3063</from> <to>314</to>
   <obs>51.9532999999999987</obs><adj>52.0377564536786110</adj> <stdev>4971.1384075510395633</stdev>
   <qrr>287782.933</qrr> <f>0.577</f> <std-residual>1.574</std-residual>
   </zenith-angle>
<distance> <from>3063</from> <to>3062</to>
   <obs>0.6007050000000000</obs> <adj>0.6039355434845043</adj> <stdev>22.8490568769929006</stdev>
   <qrr>1977.921</qrr> <f>54.302</f> <std-residual>0.073</std-residual>
   <err-obs>4.083</err-obs> <err-adj>0.853</err-adj>
   </distance>
<distance> <from>3063</from> <to>314</to>
   <obs>0.6495600000000000</obs> <adj>0.6591303905625829</adj> <stdev>30.8451670705616650</stdev>
   <qrr>1548.576</qrr> <f>38.310</f> <std-residual>0.243</std-residual>
   <err-obs>15.450</err-obs> <err-adj>5.880</err-adj>
   </distance>

</observations>

</gama-local-adjustment>
