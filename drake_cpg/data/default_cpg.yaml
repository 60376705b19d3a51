# drake_cpg learned LCPGNN set (docs/cpg.md)
schema_version: 1
method: two-stage
frequency: 7.480217931706967
oscillator:
  gamma: 8.0
  mu: 1.0
  coupling: 5.0
networks:
- name: LShoulderPitch
  offset: 1.4499940904374506
  neurons:
  - ratio: 1.0
    amplitude: 0.16796481073207783
    phase: 0.0
  - ratio: 2.0
    amplitude: 5.234879593011435e-06
    phase: -0.24744750840765606
  - ratio: 3.0
    amplitude: 0.01660077991697725
    phase: -3.1414961791159652
  - ratio: 4.0
    amplitude: 8.9944404185428e-07
    phase: -2.364479907998529
  - ratio: 5.0
    amplitude: 0.001451676601696233
    phase: -3.141162858880868
  - ratio: 6.0
    amplitude: 5.949802157704072e-07
    phase: -2.398788614692477
  - ratio: 7.0
    amplitude: 0.00010084957222647711
    phase: -3.1382735059548104
  - ratio: 8.0
    amplitude: 4.142243722623977e-07
    phase: -2.4180109977743056
  - ratio: 9.0
    amplitude: 6.26578554439581e-05
    phase: -0.003483558027962741
- name: LHipRoll
  offset: -0.011887952818888924
  neurons:
  - ratio: 1.0
    amplitude: 0.11659799513148163
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00170094137074106
    phase: -0.03212765742970669
  - ratio: 3.0
    amplitude: 0.005089407778105057
    phase: 3.133839291847713
  - ratio: 4.0
    amplitude: 0.0002494098653250483
    phase: -0.04735359660211393
  - ratio: 5.0
    amplitude: 0.0010272076206524693
    phase: -0.0014968691857346846
  - ratio: 6.0
    amplitude: 4.71959588682015e-05
    phase: 3.088723147746675
  - ratio: 7.0
    amplitude: 0.00023188109375756071
    phase: 3.13066955548002
  - ratio: 8.0
    amplitude: 1.1943255575822908e-05
    phase: -0.04075896832715435
  - ratio: 9.0
    amplitude: 5.770486499621401e-05
    phase: -0.030763201605168922
- name: LHipPitch
  offset: -0.37566606100879174
  neurons:
  - ratio: 1.0
    amplitude: 0.22426346154252788
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.15312285132799397
    phase: 1.410639682634118
  - ratio: 3.0
    amplitude: 0.04998023239302218
    phase: 2.5552546633178417
  - ratio: 4.0
    amplitude: 0.01391669631150807
    phase: -2.306337823349288
  - ratio: 5.0
    amplitude: 0.0048011027330935275
    phase: -3.0530504710179414
  - ratio: 6.0
    amplitude: 0.004009858029477698
    phase: -1.8588078146332905
  - ratio: 7.0
    amplitude: 0.001206362486853474
    phase: -2.008822805929614
  - ratio: 8.0
    amplitude: 0.0018065375110664897
    phase: -1.0575060496368023
  - ratio: 9.0
    amplitude: 0.00024524873531846074
    phase: -0.5747175780337334
- name: LKneePitch
  offset: 0.7641195441109777
  neurons:
  - ratio: 1.0
    amplitude: 0.06538456609795681
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.13262891283974967
    phase: -0.5428502703658578
  - ratio: 3.0
    amplitude: 0.08548686625765545
    phase: -1.2822192698613544
  - ratio: 4.0
    amplitude: 0.023682952911443147
    phase: -1.8004189770394723
  - ratio: 5.0
    amplitude: 0.008745295631429752
    phase: 1.8787612547634074
  - ratio: 6.0
    amplitude: 0.006587447631553934
    phase: 0.7878783851304145
  - ratio: 7.0
    amplitude: 0.0021705213041720026
    phase: -1.3433314533034288
  - ratio: 8.0
    amplitude: 0.0026634419132397164
    phase: -2.753046824685392
  - ratio: 9.0
    amplitude: 0.0006645375347417218
    phase: 1.6677859527200505
- name: LAnklePitch
  offset: -0.38845348310218614
  neurons:
  - ratio: 1.0
    amplitude: 0.1956044523140908
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.10952347196116759
    phase: -1.2844366864159915
  - ratio: 3.0
    amplitude: 0.047930330103360376
    phase: -2.449648800742699
  - ratio: 4.0
    amplitude: 0.010977635273099045
    phase: 2.21970115022661
  - ratio: 5.0
    amplitude: 0.003947835041155488
    phase: -1.2610894634229979
  - ratio: 6.0
    amplitude: 0.002626790124102116
    phase: 2.486053190259386
  - ratio: 7.0
    amplitude: 0.000972972679599683
    phase: -0.6569200665586288
  - ratio: 8.0
    amplitude: 0.000896245199801708
    phase: 2.610403982843427
  - ratio: 9.0
    amplitude: 0.0004368014160089463
    phase: -0.44044234562385004
- name: LAnkleRoll
  offset: 0.011887952818888922
  neurons:
  - ratio: 1.0
    amplitude: 0.11659799513148163
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0017009413707410727
    phase: 3.1094649961600913
  - ratio: 3.0
    amplitude: 0.005089407778105061
    phase: 3.1338392918477127
  - ratio: 4.0
    amplitude: 0.0002494098653250484
    phase: 3.094239056987647
  - ratio: 5.0
    amplitude: 0.0010272076206524771
    phase: -0.0014968691857377475
  - ratio: 6.0
    amplitude: 4.7195958868191876e-05
    phase: -0.05286950584323464
  - ratio: 7.0
    amplitude: 0.00023188109375755906
    phase: 3.130669555480005
  - ratio: 8.0
    amplitude: 1.1943255575821268e-05
    phase: 3.100833685262118
  - ratio: 9.0
    amplitude: 5.770486499621061e-05
    phase: -0.030763201605217436
- name: RHipRoll
  offset: 0.011886231797123519
  neurons:
  - ratio: 1.0
    amplitude: 0.11659800074978159
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0016982200382320992
    phase: 3.10405121425979
  - ratio: 3.0
    amplitude: 0.005089420886166135
    phase: 3.133894956964089
  - ratio: 4.0
    amplitude: 0.0002520576030227347
    phase: 3.1110314074979395
  - ratio: 5.0
    amplitude: 0.0010272117022141478
    phase: -0.001480546540221251
  - ratio: 6.0
    amplitude: 4.969344677045045e-05
    phase: -0.008051257526776179
  - ratio: 7.0
    amplitude: 0.00023188249742151979
    phase: 3.1306483293789173
  - ratio: 8.0
    amplitude: 1.421181468081474e-05
    phase: -3.1134645774885077
  - ratio: 9.0
    amplitude: 5.7706206373898954e-05
    phase: -0.030873032839587245
- name: RHipPitch
  offset: -0.3756901084184449
  neurons:
  - ratio: 1.0
    amplitude: 0.22426412332760978
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.15310690847552977
    phase: 1.4104989058122055
  - ratio: 3.0
    amplitude: 0.04999421177033646
    phase: 2.5547173696907284
  - ratio: 4.0
    amplitude: 0.013919345001106278
    phase: -2.3064234147338194
  - ratio: 5.0
    amplitude: 0.004803972110746402
    phase: -3.0552112528183675
  - ratio: 6.0
    amplitude: 0.004012220763457492
    phase: -1.858945616385073
  - ratio: 7.0
    amplitude: 0.0012031013014682295
    phase: -2.013785710057748
  - ratio: 8.0
    amplitude: 0.00180863603195979
    phase: -1.058235330400904
  - ratio: 9.0
    amplitude: 0.00024089444287192141
    phase: -0.5696451363863964
- name: RKneePitch
  offset: 0.7641373874636846
  neurons:
  - ratio: 1.0
    amplitude: 0.06536945867912501
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.13261398906450264
    phase: -0.5431892839348869
  - ratio: 3.0
    amplitude: 0.08549906894437675
    phase: -1.2826128594726212
  - ratio: 4.0
    amplitude: 0.023682976814222764
    phase: -1.800769720915184
  - ratio: 5.0
    amplitude: 0.008747002016283329
    phase: 1.877668938293692
  - ratio: 6.0
    amplitude: 0.006589679424743942
    phase: 0.7873343166654476
  - ratio: 7.0
    amplitude: 0.0021686474807343114
    phase: -1.3455448717222924
  - ratio: 8.0
    amplitude: 0.002665507837460507
    phase: -2.754030304426862
  - ratio: 9.0
    amplitude: 0.0006619236660938189
    phase: 1.666532987920356
- name: RAnklePitch
  offset: -0.3884472790452387
  neurons:
  - ratio: 1.0
    amplitude: 0.19560761273678048
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.10952896392897997
    phase: -1.2844654683125578
  - ratio: 3.0
    amplitude: 0.04792324689897908
    phase: -2.4496983750085612
  - ratio: 4.0
    amplitude: 0.010976611945076603
    phase: 2.2195162992555044
  - ratio: 5.0
    amplitude: 0.003947027726683799
    phase: -1.2600998945844786
  - ratio: 6.0
    amplitude: 0.0026269130198631647
    phase: 2.485772426399311
  - ratio: 7.0
    amplitude: 0.0009749719231538657
    phase: -0.655149699352173
  - ratio: 8.0
    amplitude: 0.0008962821235881851
    phase: 2.6100506033142095
  - ratio: 9.0
    amplitude: 0.00043876613759863636
    phase: -0.4401142455558196
- name: RAnkleRoll
  offset: -0.01188623179712351
  neurons:
  - ratio: 1.0
    amplitude: 0.11659800074978151
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0016982200382321057
    phase: -0.03754143932998908
  - ratio: 3.0
    amplitude: 0.005089420886166125
    phase: 3.133894956964089
  - ratio: 4.0
    amplitude: 0.0002520576030227352
    phase: -0.030561246091870695
  - ratio: 5.0
    amplitude: 0.001027211702214146
    phase: -0.0014805465402154322
  - ratio: 6.0
    amplitude: 4.9693446770444804e-05
    phase: 3.133541396062983
  - ratio: 7.0
    amplitude: 0.00023188249742151675
    phase: 3.1306483293789378
  - ratio: 8.0
    amplitude: 1.4211814680811691e-05
    phase: 0.028128076101030568
  - ratio: 9.0
    amplitude: 5.7706206373895904e-05
    phase: -0.030873032839564704
- name: RShoulderPitch
  offset: 1.4500059092981925
  neurons:
  - ratio: 1.0
    amplitude: 0.16796481115677922
    phase: 0.0
  - ratio: 2.0
    amplitude: 5.235185460129311e-06
    phase: 2.8940905634160763
  - ratio: 3.0
    amplitude: 0.016600779852676592
    phase: -3.1414961543519717
  - ratio: 4.0
    amplitude: 8.996652163084777e-07
    phase: 0.7773022297222716
  - ratio: 5.0
    amplitude: 0.0014516766968065762
    phase: -3.1411627082662763
  - ratio: 6.0
    amplitude: 5.95165545812626e-07
    phase: 0.7428435543912492
  - ratio: 7.0
    amplitude: 0.00010084969641012893
    phase: -3.1382726444582625
  - ratio: 8.0
    amplitude: 4.143354773790151e-07
    phase: 0.7234805791076714
  - ratio: 9.0
    amplitude: 6.265776667166315e-05
    phase: -0.0034837732747457855
- name: turn:LShoulderPitch
  offset: -0.000384283819386034
  neurons:
  - ratio: 1.0
    amplitude: 2.5522889501977287e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00047338022145361247
    phase: 1.5024758330556216
  - ratio: 3.0
    amplitude: 1.7558613150433625e-05
    phase: 1.8737416738026025
  - ratio: 4.0
    amplitude: 7.610088369515554e-05
    phase: 0.335501003910093
  - ratio: 5.0
    amplitude: 8.41573156237281e-06
    phase: -0.4308759880626644
  - ratio: 6.0
    amplitude: 2.382680880824683e-05
    phase: 0.9731287532202771
  - ratio: 7.0
    amplitude: 1.1056423135822425e-07
    phase: 1.0124879415294117
  - ratio: 8.0
    amplitude: 8.896649630528019e-06
    phase: 1.6429103261928484
  - ratio: 9.0
    amplitude: 4.155465972487696e-08
    phase: 3.1229001283489177
- name: turn:LHipYawPitch
  offset: 2.0541503131673645e-05
  neurons:
  - ratio: 1.0
    amplitude: 0.055165932760568616
    phase: 0.0
  - ratio: 2.0
    amplitude: 6.267377200381896e-05
    phase: 1.026398902994632
  - ratio: 3.0
    amplitude: 0.004397203012115525
    phase: -3.141309135846971
  - ratio: 4.0
    amplitude: 0.00011093378017236191
    phase: 1.481167356237076
  - ratio: 5.0
    amplitude: 0.0005250576082803026
    phase: -3.141131318418336
  - ratio: 6.0
    amplitude: 2.3646821014020018e-05
    phase: -1.8410831091657485
  - ratio: 7.0
    amplitude: 9.970818583264344e-05
    phase: 3.141019290789152
  - ratio: 8.0
    amplitude: 2.940038411999547e-06
    phase: -2.0626337505949204
  - ratio: 9.0
    amplitude: 1.9565160682142677e-05
    phase: 3.141313131785167
- name: turn:LHipRoll
  offset: -0.0049091862333206
  neurons:
  - ratio: 1.0
    amplitude: 0.002125743316551746
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.005742180878759499
    phase: -0.5778273871855082
  - ratio: 3.0
    amplitude: 0.004145664851623365
    phase: -1.2246419215388349
  - ratio: 4.0
    amplitude: 0.001697758136090296
    phase: -1.6209479407483818
  - ratio: 5.0
    amplitude: 0.00042758474798400097
    phase: -2.145698228032573
  - ratio: 6.0
    amplitude: 2.4115776245723646e-05
    phase: 0.5945995104064152
  - ratio: 7.0
    amplitude: 8.0157274676631e-05
    phase: 0.04777807466040127
  - ratio: 8.0
    amplitude: 1.3464473921456473e-05
    phase: -0.1694991007294011
  - ratio: 9.0
    amplitude: 2.4870402822697152e-05
    phase: 2.3946482444090886
- name: turn:LHipPitch
  offset: -0.0010651013764094402
  neurons:
  - ratio: 1.0
    amplitude: 0.04850233113439151
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0035912939866707023
    phase: 2.535309772550569
  - ratio: 3.0
    amplitude: 0.004426032578637538
    phase: 2.5352509796640166
  - ratio: 4.0
    amplitude: 0.000832242691354969
    phase: -0.6989667777012565
  - ratio: 5.0
    amplitude: 0.0005831329437512447
    phase: 3.0263521457427447
  - ratio: 6.0
    amplitude: 0.00021643769775064788
    phase: -0.3745118250548823
  - ratio: 7.0
    amplitude: 0.00020710380581531135
    phase: -3.0654572849552517
  - ratio: 8.0
    amplitude: 7.003819793445943e-05
    phase: 0.3654267648405713
  - ratio: 9.0
    amplitude: 5.881299247484196e-05
    phase: -2.5718154514886282
- name: turn:LKneePitch
  offset: 0.003030135663198005
  neurons:
  - ratio: 1.0
    amplitude: 0.0049958596448747864
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.004835120991838765
    phase: -1.4874647273451782
  - ratio: 3.0
    amplitude: 0.003753923050769226
    phase: -0.5972606071526967
  - ratio: 4.0
    amplitude: 0.0016248787005414148
    phase: -0.3430425613468738
  - ratio: 5.0
    amplitude: 0.00030832124144565944
    phase: -0.3743978109268001
  - ratio: 6.0
    amplitude: 0.00041665683322031653
    phase: -1.34366902573885
  - ratio: 7.0
    amplitude: 0.00022418940777745144
    phase: -1.2864121782032472
  - ratio: 8.0
    amplitude: 0.00010888070132902403
    phase: -1.9183791631413643
  - ratio: 9.0
    amplitude: 8.876739372879451e-05
    phase: -2.28011140878347
- name: turn:LAnklePitch
  offset: -0.001978963511648293
  neurons:
  - ratio: 1.0
    amplitude: 0.00612491216565231
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0023121975542760645
    phase: -1.6085962760204822
  - ratio: 3.0
    amplitude: 0.0016384751885593128
    phase: -0.8746859620099242
  - ratio: 4.0
    amplitude: 0.0008473551815105957
    phase: 0.8549130673885413
  - ratio: 5.0
    amplitude: 9.312272538254591e-05
    phase: 2.266721933517805
  - ratio: 6.0
    amplitude: 0.0001997689728163785
    phase: 2.2584477407285393
  - ratio: 7.0
    amplitude: 9.055651042880571e-05
    phase: -2.6444977840553845
  - ratio: 8.0
    amplitude: 4.0589732620956496e-05
    phase: -2.372085073402988
  - ratio: 9.0
    amplitude: 4.0587804206207375e-05
    phase: -1.7148358925282379
- name: turn:LAnkleRoll
  offset: 0.005284690051844298
  neurons:
  - ratio: 1.0
    amplitude: 0.0021003542704990975
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.006050855904921114
    phase: 2.546219495546736
  - ratio: 3.0
    amplitude: 0.0041713191008076215
    phase: -1.2382871439048928
  - ratio: 4.0
    amplitude: 0.001763860364365323
    phase: 1.5075716477851118
  - ratio: 5.0
    amplitude: 0.0004292771836683685
    phase: -2.1683271580243897
  - ratio: 6.0
    amplitude: 2.9405360513561506e-05
    phase: -2.5099233358159707
  - ratio: 7.0
    amplitude: 8.057015348636631e-05
    phase: 0.016385044802632854
  - ratio: 8.0
    amplitude: 1.2485204852996059e-05
    phase: 2.902460485705844
  - ratio: 9.0
    amplitude: 2.4922646678384605e-05
    phase: 2.352496213108677
- name: turn:RHipRoll
  offset: -0.005511598963134969
  neurons:
  - ratio: 1.0
    amplitude: 0.0024944994959264243
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0067623908845603955
    phase: -0.42478930966012185
  - ratio: 3.0
    amplitude: 0.004350064207692932
    phase: -0.9541893070431119
  - ratio: 4.0
    amplitude: 0.0019393971065611762
    phase: -1.2519029059593965
  - ratio: 5.0
    amplitude: 0.00046040830112105527
    phase: -1.6699999874949325
  - ratio: 6.0
    amplitude: 3.7663864974094996e-05
    phase: 1.2096191456356125
  - ratio: 7.0
    amplitude: 8.29085693175727e-05
    phase: 0.6867738849729546
  - ratio: 8.0
    amplitude: 1.0461174943220074e-05
    phase: 0.4068703269727977
  - ratio: 9.0
    amplitude: 2.6407141153462172e-05
    phase: -3.0770599597616335
- name: turn:RHipPitch
  offset: 0.0009759305368784134
  neurons:
  - ratio: 1.0
    amplitude: 0.04813899569450213
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0037252047819555474
    phase: -0.6380714679791233
  - ratio: 3.0
    amplitude: 0.004472012963392416
    phase: 2.553863663189903
  - ratio: 4.0
    amplitude: 0.0007192673987973069
    phase: 2.806828220345702
  - ratio: 5.0
    amplitude: 0.0005331832517408175
    phase: 2.9883128215612476
  - ratio: 6.0
    amplitude: 0.00025022760538809545
    phase: 2.4874808457091575
  - ratio: 7.0
    amplitude: 0.00021713497812382186
    phase: -3.0624031895857966
  - ratio: 8.0
    amplitude: 6.956773577406566e-05
    phase: -2.882039344602785
  - ratio: 9.0
    amplitude: 6.464441885109224e-05
    phase: -2.5715098996905925
- name: turn:RKneePitch
  offset: -0.0032221610399278005
  neurons:
  - ratio: 1.0
    amplitude: 0.004823472917980631
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.005087579878862167
    phase: 1.6626836662744426
  - ratio: 3.0
    amplitude: 0.0037686822797571673
    phase: -0.5923640636977752
  - ratio: 4.0
    amplitude: 0.0016270791896616148
    phase: 2.8263994026027155
  - ratio: 5.0
    amplitude: 0.00033451687352229284
    phase: -0.5018166279003151
  - ratio: 6.0
    amplitude: 0.0004598752208067965
    phase: 1.824130670304116
  - ratio: 7.0
    amplitude: 0.00024224543934846208
    phase: -1.248118904580928
  - ratio: 8.0
    amplitude: 0.00012060894067561324
    phase: 1.2530277045315465
  - ratio: 9.0
    amplitude: 9.943813980988306e-05
    phase: -2.208142333088266
- name: turn:RAnklePitch
  offset: 0.0022328490818993517
  neurons:
  - ratio: 1.0
    amplitude: 0.005864914795131006
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002477019850029694
    phase: 1.5263249723513506
  - ratio: 3.0
    amplitude: 0.0017624410586572201
    phase: -0.9146845876028074
  - ratio: 4.0
    amplitude: 0.0009712810207756955
    phase: -2.3786024932509484
  - ratio: 5.0
    amplitude: 0.00017391555180620857
    phase: 2.038106888108403
  - ratio: 6.0
    amplitude: 0.0002190473115169921
    phase: -0.7125241087818239
  - ratio: 7.0
    amplitude: 9.764444038864576e-05
    phase: -2.623488900325248
  - ratio: 8.0
    amplitude: 4.961262831205342e-05
    phase: 0.8438052608373293
  - ratio: 9.0
    amplitude: 4.5345246168604165e-05
    phase: -1.6234534524609492
- name: turn:RAnkleRoll
  offset: 0.005130065537325564
  neurons:
  - ratio: 1.0
    amplitude: 0.0025203395411259526
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00644575185528983
    phase: 2.728029498690984
  - ratio: 3.0
    amplitude: 0.004326750090200209
    phase: -0.9471581902165113
  - ratio: 4.0
    amplitude: 0.001873234074062726
    phase: 1.894651983990522
  - ratio: 5.0
    amplitude: 0.00045762163482253906
    phase: -1.6588770633769132
  - ratio: 6.0
    amplitude: 3.152841385050001e-05
    phase: -1.9743394551741693
  - ratio: 7.0
    amplitude: 8.296077984286822e-05
    phase: 0.7045619006007244
  - ratio: 8.0
    amplitude: 1.134900662965278e-05
    phase: -2.66647053640968
  - ratio: 9.0
    amplitude: 2.639496171698266e-05
    phase: -3.054410844786482
- name: turn:RShoulderPitch
  offset: 0.0003842838193860341
  neurons:
  - ratio: 1.0
    amplitude: 2.5522889501977287e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0004733802214536126
    phase: -1.6391168205341722
  - ratio: 3.0
    amplitude: 1.755861315043362e-05
    phase: 1.8737416738026034
  - ratio: 4.0
    amplitude: 7.610088369515552e-05
    phase: -2.806091649679701
  - ratio: 5.0
    amplitude: 8.415731562372809e-06
    phase: -0.4308759880626649
  - ratio: 6.0
    amplitude: 2.382680880824683e-05
    phase: -2.1684639003695123
  - ratio: 7.0
    amplitude: 1.1056423135822425e-07
    phase: 1.0124879415294128
  - ratio: 8.0
    amplitude: 8.896649630528019e-06
    phase: -1.4986823273969458
  - ratio: 9.0
    amplitude: 4.155465972487696e-08
    phase: 3.1229001283489195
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
  offset: 7.588252910985162e-19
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
  offset: -0.0373134200391099
  neurons:
  - ratio: 1.0
    amplitude: 0.9870881443132015
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0517910366778915
    phase: -0.6326858138797311
  - ratio: 3.0
    amplitude: 0.31976561843677725
    phase: -0.7010596968206053
  - ratio: 4.0
    amplitude: 0.026049756659340558
    phase: 0.8325152295984461
  - ratio: 5.0
    amplitude: 0.5628212693215892
    phase: 2.3885392583154084
  - ratio: 6.0
    amplitude: 0.04134177323026513
    phase: 2.783161039133214
  - ratio: 7.0
    amplitude: 0.41824251815657487
    phase: -0.9868782311349302
  - ratio: 8.0
    amplitude: 0.02480490702987626
    phase: -1.0062582691041349
  - ratio: 9.0
    amplitude: 0.15378951663589827
    phase: 1.7732550793277724
couplings:
- source: 0
  target: 1
  phase_offset: -1.4836957768454926
  weight: 1.0
- source: 0
  target: 2
  phase_offset: 3.0023696766547485
  weight: 1.0
- source: 0
  target: 3
  phase_offset: -1.1203522414130183
  weight: 1.0
- source: 0
  target: 4
  phase_offset: 0.1423009166238483
  weight: 1.0
- source: 0
  target: 5
  phase_offset: 1.6578968767443005
  weight: 1.0
- source: 0
  target: 6
  phase_offset: -1.483697988767195
  weight: 1.0
- source: 0
  target: 7
  phase_offset: -0.1392204322394769
  weight: 1.0
- source: 0
  target: 8
  phase_offset: 2.0212759930754176
  weight: 1.0
- source: 0
  target: 9
  phase_offset: -2.9993670762429474
  weight: 1.0
- source: 0
  target: 10
  phase_offset: 1.6578946648225985
  weight: 1.0
- source: 0
  target: 11
  phase_offset: -3.14159265508982
  weight: 1.0
- source: 0
  target: 12
  phase_offset: 2.644420169462734
  weight: 1.0
- source: 0
  target: 13
  phase_offset: -3.056769344060859
  weight: 1.0
- source: 0
  target: 14
  phase_offset: -1.1202399239777798
  weight: 1.0
- source: 0
  target: 15
  phase_offset: 0.0966633054706154
  weight: 1.0
- source: 0
  target: 16
  phase_offset: -2.3702869715241457
  weight: 1.0
- source: 0
  target: 17
  phase_offset: 2.7894607502181294
  weight: 1.0
- source: 0
  target: 18
  phase_offset: 2.02614614536008
  weight: 1.0
- source: 0
  target: 19
  phase_offset: 1.9295000909685602
  weight: 1.0
- source: 0
  target: 20
  phase_offset: 0.09537132156926555
  weight: 1.0
- source: 0
  target: 21
  phase_offset: -2.3788375300960363
  weight: 1.0
- source: 0
  target: 22
  phase_offset: 2.7828257252495128
  weight: 1.0
- source: 0
  target: 23
  phase_offset: -1.214698276982181
  weight: 1.0
- source: 0
  target: 24
  phase_offset: -0.4971724841270596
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
  phase_offset: 1.5786654027787013
  weight: 1.0
metrics:
  cpg_speed_mps: 0.15838910900984782
  flow_batch_max_diff: 2.830189637597724e-07
  gait_period_s: 0.84
  planned_speed_mps: 0.16666666666666669
  relative_rms_error: 0.009656215278877573
  replaced_fraction: 0.0
  requested_turn_radius_m: 1.0
  taught_curvature: 0.9785819492428117
  teaching_periods: 6.999968209756796
  trend_ratio: 0.0002343258987969943
