# drake_cpg learned LCPGNN set (docs/cpg.md)
schema_version: 1
method: two-stage
frequency: 6.2833575533509665
oscillator:
  gamma: 8.0
  mu: 1.0
  coupling: 5.0
networks:
- name: LShoulderPitch
  offset: 1.449994843250454
  neurons:
  - ratio: 1.0
    amplitude: 0.17035752735468374
    phase: 0.0
  - ratio: 2.0
    amplitude: 4.744289572216951e-06
    phase: -0.2004950409263182
  - ratio: 3.0
    amplitude: 0.019747806830300103
    phase: -3.1415286768608457
  - ratio: 4.0
    amplitude: 1.0534752388152122e-06
    phase: -2.7486948250952437
  - ratio: 5.0
    amplitude: 0.001083155864735015
    phase: -3.14127322288925
  - ratio: 6.0
    amplitude: 6.239053853234871e-07
    phase: -2.806150794058773
  - ratio: 7.0
    amplitude: 0.00017737770701887687
    phase: -0.000660983456393982
  - ratio: 8.0
    amplitude: 3.9896897998934087e-07
    phase: -2.8018870178794897
  - ratio: 9.0
    amplitude: 0.00018341789112123812
    phase: -1.014320045056305e-05
  - ratio: 10.0
    amplitude: 2.0688783094664046e-07
    phase: 2.809616166504992
- name: LHipRoll
  offset: 0.0019401985403053469
  neurons:
  - ratio: 1.0
    amplitude: 0.15195181258767176
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002474123004251995
    phase: 0.0038907184976699756
  - ratio: 3.0
    amplitude: 0.007316256537536465
    phase: 3.1405659351806787
  - ratio: 4.0
    amplitude: 0.000426081678634516
    phase: 0.008155492054146873
  - ratio: 5.0
    amplitude: 0.0015429188794511108
    phase: -0.0021766426406879765
  - ratio: 6.0
    amplitude: 8.162166183318115e-05
    phase: 3.1089475712925885
  - ratio: 7.0
    amplitude: 0.0003680717612853366
    phase: 3.1314944906316007
  - ratio: 8.0
    amplitude: 1.9698093088199756e-05
    phase: 0.01252924374127091
  - ratio: 9.0
    amplitude: 8.889331476662451e-05
    phase: -0.03067778935811787
  - ratio: 10.0
    amplitude: 3.1452606982623665e-06
    phase: -2.9032861108817096
- name: LHipPitch
  offset: -0.3802914197862496
  neurons:
  - ratio: 1.0
    amplitude: 0.16712048761499088
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.12151171149697328
    phase: 1.6340452370311056
  - ratio: 3.0
    amplitude: 0.03920539747898261
    phase: 2.9183301449939134
  - ratio: 4.0
    amplitude: 0.012946230966520108
    phase: -1.7640105124637446
  - ratio: 5.0
    amplitude: 0.0032430020039018793
    phase: -2.645173499758037
  - ratio: 6.0
    amplitude: 0.004293741267630668
    phase: -1.149046470242847
  - ratio: 7.0
    amplitude: 0.00032131538401703233
    phase: -0.9250835570574579
  - ratio: 8.0
    amplitude: 0.0017651934844847771
    phase: -0.41952850128828245
  - ratio: 9.0
    amplitude: 0.0004410132693361838
    phase: 1.404340696438028
  - ratio: 10.0
    amplitude: 0.0006048068000304475
    phase: 0.161483293377921
- name: LKneePitch
  offset: 0.7806957270900183
  neurons:
  - ratio: 1.0
    amplitude: 0.07854721057520603
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.10067706947258857
    phase: -0.1876320951743269
  - ratio: 3.0
    amplitude: 0.06377451241989239
    phase: -0.7619181019659342
  - ratio: 4.0
    amplitude: 0.020802105420760542
    phase: -1.0379692717007398
  - ratio: 5.0
    amplitude: 0.006306575295016097
    phase: 2.6641778079965803
  - ratio: 6.0
    amplitude: 0.006899673981215468
    phase: 1.874097846362618
  - ratio: 7.0
    amplitude: 0.0010495663250639972
    phase: -0.006066987850339234
  - ratio: 8.0
    amplitude: 0.0028422767407272017
    phase: -1.5542136611626867
  - ratio: 9.0
    amplitude: 0.0006976607551193947
    phase: -2.2202465851433772
  - ratio: 10.0
    amplitude: 0.0010692444844956467
    phase: 1.2060882092963428
- name: LAnklePitch
  offset: -0.4004043073037683
  neurons:
  - ratio: 1.0
    amplitude: 0.1444636130661554
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.08519908613595199
    phase: -1.5260941835350095
  - ratio: 3.0
    amplitude: 0.03574131542479746
    phase: -2.797320236629028
  - ratio: 4.0
    amplitude: 0.009288262000689981
    phase: 1.8313883628160588
  - ratio: 5.0
    amplitude: 0.003094095328964273
    phase: -1.7515801336124954
  - ratio: 6.0
    amplitude: 0.0026529678556674596
    phase: 1.9611451485314861
  - ratio: 7.0
    amplitude: 0.000730408161168717
    phase: -1.344776486934543
  - ratio: 8.0
    amplitude: 0.0010832253145935022
    phase: 1.8172691348575978
  - ratio: 9.0
    amplitude: 0.0003537210782940036
    phase: -0.8595491716371657
  - ratio: 10.0
    amplitude: 0.0004656919517330671
    phase: 1.6534700378780622
- name: LAnkleRoll
  offset: -0.0019401985403053284
  neurons:
  - ratio: 1.0
    amplitude: 0.15195181258767176
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0024741230042519915
    phase: -3.137701935092122
  - ratio: 3.0
    amplitude: 0.007316256537536467
    phase: 3.1405659351806787
  - ratio: 4.0
    amplitude: 0.0004260816786345106
    phase: -3.133437161535642
  - ratio: 5.0
    amplitude: 0.001542918879451111
    phase: -0.0021766426406821574
  - ratio: 6.0
    amplitude: 8.16216618331782e-05
    phase: -0.0326450822972339
  - ratio: 7.0
    amplitude: 0.0003680717612853418
    phase: 3.131494490631605
  - ratio: 8.0
    amplitude: 1.96980930882066e-05
    phase: -3.129063409848271
  - ratio: 9.0
    amplitude: 8.889331476662768e-05
    phase: -0.03067778935816816
  - ratio: 10.0
    amplitude: 3.145260698262277e-06
    phase: 0.23830654270806734
- name: RHipRoll
  offset: -0.0019432164577614136
  neurons:
  - ratio: 1.0
    amplitude: 0.15195154938850833
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002468447316934656
    phase: 3.1412598491093595
  - ratio: 3.0
    amplitude: 0.00731618371004554
    phase: 3.140625132648582
  - ratio: 4.0
    amplitude: 0.0004309432724195474
    phase: -3.12459077378185
  - ratio: 5.0
    amplitude: 0.001542901789060352
    phase: -0.0021338133079640506
  - ratio: 6.0
    amplitude: 8.549372484134073e-05
    phase: -0.019541672034142612
  - ratio: 7.0
    amplitude: 0.00036807882236694633
    phase: 3.1315715238576476
  - ratio: 8.0
    amplitude: 2.253461337514367e-05
    phase: 3.123021986924859
  - ratio: 9.0
    amplitude: 8.8910907206003e-05
    phase: -0.030388838470570213
  - ratio: 10.0
    amplitude: 4.85806235732693e-06
    phase: -0.171318171649189
- name: RHipPitch
  offset: -0.38031241791780773
  neurons:
  - ratio: 1.0
    amplitude: 0.16712788969512343
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.12149270076530629
    phase: 1.6337716279781578
  - ratio: 3.0
    amplitude: 0.03921401504762247
    phase: 2.917422704875433
  - ratio: 4.0
    amplitude: 0.012952883035292042
    phase: -1.7644017774684821
  - ratio: 5.0
    amplitude: 0.0032427937691002586
    phase: -2.648637055872251
  - ratio: 6.0
    amplitude: 0.004298590719849717
    phase: -1.149973471159801
  - ratio: 7.0
    amplitude: 0.0003156996349220763
    phase: -0.9258738988146131
  - ratio: 8.0
    amplitude: 0.0017682900181142092
    phase: -0.42168688268436383
  - ratio: 9.0
    amplitude: 0.0004439485783632803
    phase: 1.4110467951770818
  - ratio: 10.0
    amplitude: 0.0006062522230033948
    phase: 0.15599144685464061
- name: RKneePitch
  offset: 0.7807185664927273
  neurons:
  - ratio: 1.0
    amplitude: 0.07852504395199948
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.10065245493275188
    phase: -0.18833444495314985
  - ratio: 3.0
    amplitude: 0.06378697416741624
    phase: -0.7628355342244626
  - ratio: 4.0
    amplitude: 0.020809696437456213
    phase: -1.0386523679119806
  - ratio: 5.0
    amplitude: 0.006305709547737128
    phase: 2.661852326526948
  - ratio: 6.0
    amplitude: 0.006907398182340498
    phase: 1.8726282109201535
  - ratio: 7.0
    amplitude: 0.001045405821343339
    phase: -0.008151233353291551
  - ratio: 8.0
    amplitude: 0.0028472161227923753
    phase: -1.5571613759911798
  - ratio: 9.0
    amplitude: 0.0006983042270638581
    phase: -2.2176824131956354
  - ratio: 10.0
    amplitude: 0.0010716451398804158
    phase: 1.1996951358824972
- name: RAnklePitch
  offset: -0.40040614857492096
  neurons:
  - ratio: 1.0
    amplitude: 0.14446312866426436
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.08520703702727876
    phase: -1.5261527627686962
  - ratio: 3.0
    amplitude: 0.0357376401366225
    phase: -2.7972782034470556
  - ratio: 4.0
    amplitude: 0.009289261549400584
    phase: 1.8318014453823996
  - ratio: 5.0
    amplitude: 0.0030944854451125654
    phase: -1.7508039670589253
  - ratio: 6.0
    amplitude: 0.0026558344918857424
    phase: 1.9614478376190738
  - ratio: 7.0
    amplitude: 0.0007318389175778809
    phase: -1.344329492224415
  - ratio: 8.0
    amplitude: 0.0010850754771784964
    phase: 1.8165831553489824
  - ratio: 9.0
    amplitude: 0.00035391949437024283
    phase: -0.8626665294820671
  - ratio: 10.0
    amplitude: 0.00046665659895758185
    phase: 1.650031271520823
- name: RAnkleRoll
  offset: 0.0019432164577614193
  neurons:
  - ratio: 1.0
    amplitude: 0.15195154938850827
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002468447316934665
    phase: -0.0003328044804280277
  - ratio: 3.0
    amplitude: 0.007316183710045526
    phase: 3.140625132648585
  - ratio: 4.0
    amplitude: 0.0004309432724195361
    phase: 0.01700187980791437
  - ratio: 5.0
    amplitude: 0.0015429017890603574
    phase: -0.002133813307958232
  - ratio: 6.0
    amplitude: 8.549372484132818e-05
    phase: 3.1220509815555713
  - ratio: 7.0
    amplitude: 0.00036807882236694
    phase: 3.131571523857675
  - ratio: 8.0
    amplitude: 2.2534613375128417e-05
    phase: -0.018570666664821055
  - ratio: 9.0
    amplitude: 8.891090720601275e-05
    phase: -0.03038883847049616
  - ratio: 10.0
    amplitude: 4.858062357319269e-06
    phase: 2.970274481941222
- name: RShoulderPitch
  offset: 1.4500051565358902
  neurons:
  - ratio: 1.0
    amplitude: 0.1703575276994135
    phase: 0.0
  - ratio: 2.0
    amplitude: 4.744520359165108e-06
    phase: 2.9410399474233313
  - ratio: 3.0
    amplitude: 0.019747806815830365
    phase: -3.141528657724472
  - ratio: 4.0
    amplitude: 1.0536481724691584e-06
    phase: 0.393074385340856
  - ratio: 5.0
    amplitude: 0.0010831560058051331
    phase: -3.1412730701071565
  - ratio: 6.0
    amplitude: 6.240803218723025e-07
    phase: 0.33548695893148944
  - ratio: 7.0
    amplitude: 0.00017737756197696184
    phase: -0.0006611067833056226
  - ratio: 8.0
    amplitude: 3.99074150346132e-07
    phase: 0.3395607140944027
  - ratio: 9.0
    amplitude: 0.00018341780563227534
    phase: -9.897428023022904e-06
  - ratio: 10.0
    amplitude: 2.0695630557650646e-07
    phase: -0.3321157348112974
- name: turn:LShoulderPitch
  offset: -0.00038201226075764344
  neurons:
  - ratio: 1.0
    amplitude: 1.41363087744035e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.000497483954949763
    phase: 1.3691715442186283
  - ratio: 3.0
    amplitude: 8.379402502428105e-06
    phase: 1.7035461104447038
  - ratio: 4.0
    amplitude: 0.00010285976355886888
    phase: -0.0661684732047489
  - ratio: 5.0
    amplitude: 5.1764388789115065e-06
    phase: -0.5887712948181512
  - ratio: 6.0
    amplitude: 2.8362183240022586e-05
    phase: 0.37885993117483785
  - ratio: 7.0
    amplitude: 2.7843003773771235e-07
    phase: 1.370577710671882
  - ratio: 8.0
    amplitude: 9.513570581616011e-06
    phase: 0.6954662170372937
  - ratio: 9.0
    amplitude: 3.651167470439225e-07
    phase: 0.892601946516849
  - ratio: 10.0
    amplitude: 4.553345976139195e-06
    phase: 0.8634880316113658
- name: turn:LHipYawPitch
  offset: 1.210505994932322e-05
  neurons:
  - ratio: 1.0
    amplitude: 0.03950780426383534
    phase: 0.0
  - ratio: 2.0
    amplitude: 3.2135259642596455e-05
    phase: 1.1086140653447953
  - ratio: 3.0
    amplitude: 0.0038112815367561995
    phase: 3.1415127783929218
  - ratio: 4.0
    amplitude: 4.114604735193536e-05
    phase: 1.5274291284722987
  - ratio: 5.0
    amplitude: 0.00036048625911204094
    phase: -3.1407738399840435
  - ratio: 6.0
    amplitude: 1.2108859618276121e-05
    phase: -1.8151583286443944
  - ratio: 7.0
    amplitude: 3.010169005402231e-05
    phase: 3.138793207875465
  - ratio: 8.0
    amplitude: 7.992747892202553e-07
    phase: -2.062036037627
  - ratio: 9.0
    amplitude: 1.2256727691475495e-05
    phase: 0.000627445138156177
  - ratio: 10.0
    amplitude: 5.709673465541892e-08
    phase: -2.2332357629459714
- name: turn:LHipRoll
  offset: -0.0018812558352133315
  neurons:
  - ratio: 1.0
    amplitude: 0.0009476643759845044
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0030952596702926625
    phase: -1.070984199036399
  - ratio: 3.0
    amplitude: 0.0022734492100176837
    phase: -2.1615930637267518
  - ratio: 4.0
    amplitude: 0.0010075077754058879
    phase: -2.879162380445664
  - ratio: 5.0
    amplitude: 0.000327397970799993
    phase: 2.5585763787552103
  - ratio: 6.0
    amplitude: 3.2125079752592844e-05
    phase: 1.8245881756931945
  - ratio: 7.0
    amplitude: 4.532432773021082e-05
    phase: -2.1683423691766244
  - ratio: 8.0
    amplitude: 2.165876455315094e-05
    phase: -2.7910346774952934
  - ratio: 9.0
    amplitude: 8.35308122381447e-06
    phase: -0.4941135518083686
  - ratio: 10.0
    amplitude: 1.0265337360278452e-05
    phase: -1.1250949281715414
- name: turn:LHipPitch
  offset: -0.000309709275931627
  neurons:
  - ratio: 1.0
    amplitude: 0.033953905467719314
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0024284948796276184
    phase: 2.3358160445130847
  - ratio: 3.0
    amplitude: 0.0037060606714396115
    phase: 2.7782019311032036
  - ratio: 4.0
    amplitude: 0.0005200334161906842
    phase: -0.4156404934809698
  - ratio: 5.0
    amplitude: 0.00042203887581517864
    phase: -2.9078097320785945
  - ratio: 6.0
    amplitude: 8.217936583081727e-05
    phase: 0.04538392374112821
  - ratio: 7.0
    amplitude: 7.905138576781048e-05
    phase: -2.64388608518853
  - ratio: 8.0
    amplitude: 2.4794590625305293e-05
    phase: 1.0162488998870816
  - ratio: 9.0
    amplitude: 2.0903768214944687e-05
    phase: -1.06538221555087
  - ratio: 10.0
    amplitude: 8.187353112431095e-06
    phase: 1.9146203570467721
- name: turn:LKneePitch
  offset: 0.0013110710154235672
  neurons:
  - ratio: 1.0
    amplitude: 0.0028797266557647697
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002423900020661148
    phase: -0.8213108869579522
  - ratio: 3.0
    amplitude: 0.002054433440859676
    phase: 0.5972712614979485
  - ratio: 4.0
    amplitude: 0.0009874758075521604
    phase: 1.1665498595798656
  - ratio: 5.0
    amplitude: 0.000297969755323009
    phase: 2.0177780083231958
  - ratio: 6.0
    amplitude: 0.00013082182629970307
    phase: 1.0435212905266211
  - ratio: 7.0
    amplitude: 0.00010573190732551327
    phase: 1.3362431271721988
  - ratio: 8.0
    amplitude: 4.110694600782664e-05
    phase: 1.6780340103020663
  - ratio: 9.0
    amplitude: 2.5225231463166413e-05
    phase: 1.1397024734504866
  - ratio: 10.0
    amplitude: 2.3059624142897888e-05
    phase: 1.5714933141047664
- name: turn:LAnklePitch
  offset: -0.0010088485808492928
  neurons:
  - ratio: 1.0
    amplitude: 0.003455802145545906
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0016563104773721043
    phase: -1.2908919347300658
  - ratio: 3.0
    amplitude: 0.0008277005135043662
    phase: -1.1238621706092038
  - ratio: 4.0
    amplitude: 0.0004943897136152281
    phase: 0.7079048221706477
  - ratio: 5.0
    amplitude: 0.0001228202008578744
    phase: 2.6807012802768293
  - ratio: 6.0
    amplitude: 5.051158466212373e-05
    phase: 2.3014057790540905
  - ratio: 7.0
    amplitude: 4.624682147558919e-05
    phase: -3.0455165795168417
  - ratio: 8.0
    amplitude: 1.9895557144085097e-05
    phase: -1.5646777553254578
  - ratio: 9.0
    amplitude: 1.2449579400826453e-05
    phase: -2.6171581904181904
  - ratio: 10.0
    amplitude: 1.4896381641244023e-05
    phase: -0.6265727389978993
- name: turn:LAnkleRoll
  offset: 0.0020778946524032766
  neurons:
  - ratio: 1.0
    amplitude: 0.0009332419716487524
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.003245255374348807
    phase: 2.0303650312849584
  - ratio: 3.0
    amplitude: 0.0022904030406400047
    phase: -2.199615073178933
  - ratio: 4.0
    amplitude: 0.0010484224970524563
    phase: 0.21609874616230632
  - ratio: 5.0
    amplitude: 0.0003292768619300479
    phase: 2.4956611775829107
  - ratio: 6.0
    amplitude: 3.038317422540594e-05
    phase: -1.4145845177354928
  - ratio: 7.0
    amplitude: 4.550851047972917e-05
    phase: -2.2569802278521567
  - ratio: 8.0
    amplitude: 2.1784091036986753e-05
    phase: 0.2501902933611369
  - ratio: 9.0
    amplitude: 8.355237279047083e-06
    phase: -0.6103137564779779
  - ratio: 10.0
    amplitude: 1.0510281795141012e-05
    phase: 1.9015875192344796
- name: turn:RHipRoll
  offset: -0.0021756468408035056
  neurons:
  - ratio: 1.0
    amplitude: 0.0011086579185750635
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0035750640699749145
    phase: -0.8180869620224269
  - ratio: 3.0
    amplitude: 0.002384027818710891
    phase: -1.7149433745554405
  - ratio: 4.0
    amplitude: 0.0011526572983396937
    phase: -2.2752463930021736
  - ratio: 5.0
    amplitude: 0.0003509308767366613
    phase: -2.9619937288477742
  - ratio: 6.0
    amplitude: 2.9978722975503286e-05
    phase: 2.6992709732365165
  - ratio: 7.0
    amplitude: 4.7152881202124845e-05
    phase: -1.1279879730501352
  - ratio: 8.0
    amplitude: 2.266334184725876e-05
    phase: -1.6035232555447394
  - ratio: 9.0
    amplitude: 8.896457239031149e-06
    phase: 0.8422549325345023
  - ratio: 10.0
    amplitude: 1.1606026048027615e-05
    phase: 0.3924474098775877
- name: turn:RHipPitch
  offset: 0.00022840032135315838
  neurons:
  - ratio: 1.0
    amplitude: 0.03385062556903198
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0025016408827729965
    phase: -0.81731741143514
  - ratio: 3.0
    amplitude: 0.003723392664803947
    phase: 2.7915196870977965
  - ratio: 4.0
    amplitude: 0.0004990988941474709
    phase: 2.9449186323835703
  - ratio: 5.0
    amplitude: 0.0004031437309567437
    phase: -2.8948775916629907
  - ratio: 6.0
    amplitude: 8.547490954256055e-05
    phase: 2.782955502744896
  - ratio: 7.0
    amplitude: 8.317251718223425e-05
    phase: -2.6417570109939055
  - ratio: 8.0
    amplitude: 2.3251916132788424e-05
    phase: -2.11001103459557
  - ratio: 9.0
    amplitude: 2.0834953583036367e-05
    phase: -1.0957112275447627
  - ratio: 10.0
    amplitude: 8.791125402268625e-06
    phase: -1.1665701373997082
- name: turn:RKneePitch
  offset: -0.0013181245168498083
  neurons:
  - ratio: 1.0
    amplitude: 0.0028019332301526876
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00254335453623795
    phase: 2.3823436716377384
  - ratio: 3.0
    amplitude: 0.002061478802679255
    phase: 0.6872702311658451
  - ratio: 4.0
    amplitude: 0.0010076242999581834
    phase: -1.8290078057417891
  - ratio: 5.0
    amplitude: 0.0003029611029702189
    phase: 2.147488018713664
  - ratio: 6.0
    amplitude: 0.00013920351154922555
    phase: -1.9236805527222642
  - ratio: 7.0
    amplitude: 0.00011109783943075182
    phase: 1.5905387418866141
  - ratio: 8.0
    amplitude: 4.304762872275152e-05
    phase: -1.1752957664041874
  - ratio: 9.0
    amplitude: 2.672739937229812e-05
    phase: 1.4684773581168349
  - ratio: 10.0
    amplitude: 2.4521161348392588e-05
    phase: -1.202998714885017
- name: turn:RAnklePitch
  offset: 0.0010822643744748857
  neurons:
  - ratio: 1.0
    amplitude: 0.0033765774733188754
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0017037764473514343
    phase: 1.8030267305830032
  - ratio: 3.0
    amplitude: 0.0008877215055993509
    phase: -1.1748134117714464
  - ratio: 4.0
    amplitude: 0.0005474371566101934
    phase: -2.5309599306382715
  - ratio: 5.0
    amplitude: 0.0001466906285600804
    phase: 2.4370713226426455
  - ratio: 6.0
    amplitude: 6.126787562299025e-05
    phase: -0.6337126115810526
  - ratio: 7.0
    amplitude: 4.709699260488475e-05
    phase: -3.0215767195548855
  - ratio: 8.0
    amplitude: 2.188285543307811e-05
    phase: 1.4856066829646268
  - ratio: 9.0
    amplitude: 1.2244889252679025e-05
    phase: -2.5687929353701646
  - ratio: 10.0
    amplitude: 1.5662573157203776e-05
    phase: 2.457980623496526
- name: turn:RAnkleRoll
  offset: 0.001977696309951061
  neurons:
  - ratio: 1.0
    amplitude: 0.0011248013646031323
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0034219246567749628
    phase: 2.35149887167922
  - ratio: 3.0
    amplitude: 0.0023678007206969563
    phase: -1.6909726649627832
  - ratio: 4.0
    amplitude: 0.0011117248849333258
    phase: 0.8944414898420123
  - ratio: 5.0
    amplitude: 0.00034880555115558454
    phase: -2.9225766473227854
  - ratio: 6.0
    amplitude: 3.19170258436631e-05
    phase: -0.36871022926512365
  - ratio: 7.0
    amplitude: 4.7130435855337395e-05
    phase: -1.0709488554289728
  - ratio: 8.0
    amplitude: 2.2505623730688452e-05
    phase: 1.6007923314762589
  - ratio: 9.0
    amplitude: 8.89553408037894e-06
    phase: 0.916222321704496
  - ratio: 10.0
    amplitude: 1.1351432046918377e-05
    phase: -2.679890078258499
- name: turn:RShoulderPitch
  offset: 0.0003820122607576435
  neurons:
  - ratio: 1.0
    amplitude: 1.41363087744035e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.000497483954949763
    phase: -1.772421109371165
  - ratio: 3.0
    amplitude: 8.379402502428105e-06
    phase: 1.7035461104447027
  - ratio: 4.0
    amplitude: 0.00010285976355886891
    phase: 3.0754241803850433
  - ratio: 5.0
    amplitude: 5.1764388789115065e-06
    phase: -0.5887712948181523
  - ratio: 6.0
    amplitude: 2.8362183240022586e-05
    phase: -2.762732722414955
  - ratio: 7.0
    amplitude: 2.784300377377123e-07
    phase: 1.37057771067188
  - ratio: 8.0
    amplitude: 9.513570581616011e-06
    phase: -2.4461264365525013
  - ratio: 9.0
    amplitude: 3.651167470439225e-07
    phase: 0.892601946516851
  - ratio: 10.0
    amplitude: 4.553345976139195e-06
    phase: -2.278104621978431
- name: HeadYaw
  offset: 0.0
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: HeadPitch
  offset: 0.0
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: LShoulderRoll
  offset: 0.15
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: LElbowYaw
  offset: -1.2
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: LElbowRoll
  offset: -0.5
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: LWristYaw
  offset: 0.0
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: LHand
  offset: 0.25
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: LHipYawPitch
  offset: 1.198856458190215e-18
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: RShoulderRoll
  offset: -0.15
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: RElbowYaw
  offset: 1.2
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: RElbowRoll
  offset: 0.5
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: RWristYaw
  offset: 0.0
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: RHand
  offset: 0.25
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: load_balance
  offset: -0.0016508690404712463
  neurons:
  - ratio: 1.0
    amplitude: 1.0621694946410036
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.013779307998270228
    phase: 1.1721938072062994
  - ratio: 3.0
    amplitude: 0.17548471115388858
    phase: -1.0372197060174686
  - ratio: 4.0
    amplitude: 0.01802385525480035
    phase: -2.0475766941662794
  - ratio: 5.0
    amplitude: 0.43138512444189353
    phase: 2.326080617076727
  - ratio: 6.0
    amplitude: 0.010163158139321952
    phase: 0.9754326731981267
  - ratio: 7.0
    amplitude: 0.3895979482081856
    phase: -1.0696559774490484
  - ratio: 8.0
    amplitude: 0.005202899749340158
    phase: 0.4900717503484864
  - ratio: 9.0
    amplitude: 0.2096482462573034
    phase: 1.5905646363351953
  - ratio: 10.0
    amplitude: 0.017594658033818607
    phase: -2.730114168660101
couplings:
- source: 0
  target: 1
  phase_offset: -1.4897622690609946
  weight: 1.0
- source: 0
  target: 2
  phase_offset: 2.9068395280309476
  weight: 1.0
- source: 0
  target: 3
  phase_offset: -1.2774437253838986
  weight: 1.0
- source: 0
  target: 4
  phase_offset: 0.25413214687597363
  weight: 1.0
- source: 0
  target: 5
  phase_offset: 1.6518303845287985
  weight: 1.0
- source: 0
  target: 6
  phase_offset: -1.4897629853425802
  weight: 1.0
- source: 0
  target: 7
  phase_offset: -0.23466454114114121
  weight: 1.0
- source: 0
  target: 8
  phase_offset: 1.8643380787374702
  weight: 1.0
- source: 0
  target: 9
  phase_offset: -2.887551455610898
  weight: 1.0
- source: 0
  target: 10
  phase_offset: 1.6518296682472133
  weight: 1.0
- source: 0
  target: 11
  phase_offset: -3.14159265485467
  weight: 1.0
- source: 0
  target: 12
  phase_offset: 2.694466765252765
  weight: 1.0
- source: 0
  target: 13
  phase_offset: -3.0614546791729236
  weight: 1.0
- source: 0
  target: 14
  phase_offset: -0.8044486904665411
  weight: 1.0
- source: 0
  target: 15
  phase_offset: 0.07092993309003671
  weight: 1.0
- source: 0
  target: 16
  phase_offset: -2.719180819518519
  weight: 1.0
- source: 0
  target: 17
  phase_offset: 2.84273636439623
  weight: 1.0
- source: 0
  target: 18
  phase_offset: 2.350065295465932
  weight: 1.0
- source: 0
  target: 19
  phase_offset: 2.1860689871514594
  weight: 1.0
- source: 0
  target: 20
  phase_offset: 0.06882010358042533
  weight: 1.0
- source: 0
  target: 21
  phase_offset: -2.754572943956391
  weight: 1.0
- source: 0
  target: 22
  phase_offset: 2.8489381144355126
  weight: 1.0
- source: 0
  target: 23
  phase_offset: -0.9637753355484655
  weight: 1.0
- source: 0
  target: 24
  phase_offset: -0.447125888337028
  weight: 1.0
- source: 0
  target: 25
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 26
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 27
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 28
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 29
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 30
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 31
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 32
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 33
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 34
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 35
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 36
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 37
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 38
  phase_offset: 1.5447194276029848
  weight: 1.0
metrics:
  cpg_speed_mps: 0.09805687225785023
  flow_batch_max_diff: 1.8651674191241742e-07
  gait_period_s: 1.0
  planned_speed_mps: 0.1
  relative_rms_error: 0.009829721652842745
  replaced_fraction: 0.0
  requested_turn_radius_m: 1.0
  taught_curvature: 1.0154673906266676
  teaching_periods: 6.999972117203695
  trend_ratio: 0.0003934962271224339
