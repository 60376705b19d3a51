# drake_cpg learned LCPGNN set (docs/cpg.md)
schema_version: 1
method: two-stage
frequency: 12.566905499335276
oscillator:
  gamma: 8.0
  mu: 1.0
  coupling: 5.0
networks:
- name: LShoulderPitch
  offset: 1.4499936132160864
  neurons:
  - ratio: 1.0
    amplitude: 0.17253800223417223
    phase: 0.0
  - ratio: 2.0
    amplitude: 8.386969390088721e-06
    phase: -0.0005176288814330021
  - ratio: 3.0
    amplitude: 0.02297620725407858
    phase: 3.14157643634852
  - ratio: 4.0
    amplitude: 1.5523198911423642e-06
    phase: 3.1364926121000494
  - ratio: 5.0
    amplitude: 0.0003285637258232977
    phase: 3.1408394749684727
  - ratio: 6.0
    amplitude: 5.128831580294894e-07
    phase: 3.1349976425473653
  - ratio: 7.0
    amplitude: 0.0005087601137374963
    phase: -6.932908281953587e-05
  - ratio: 8.0
    amplitude: 5.8438191489538213e-08
    phase: -3.011460386251379
  - ratio: 9.0
    amplitude: 0.00024195707012806224
    phase: -0.001404330188096159
  - ratio: 10.0
    amplitude: 6.748347867540952e-08
    phase: -0.3388171886638597
- name: LHipRoll
  offset: 0.0012078639252170093
  neurons:
  - ratio: 1.0
    amplitude: 0.05967393836364199
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0017009634903658467
    phase: 0.0019204274882778094
  - ratio: 3.0
    amplitude: 0.0003030158828429854
    phase: -3.119812750584417
  - ratio: 4.0
    amplitude: 0.00048760649921228714
    phase: 0.005892509843291127
  - ratio: 5.0
    amplitude: 0.0002339929371191939
    phase: -0.03342763191505618
  - ratio: 6.0
    amplitude: 2.2357706749502444e-05
    phase: 3.0498728048451613
  - ratio: 7.0
    amplitude: 5.401690378773012e-05
    phase: 3.1398448911364567
  - ratio: 8.0
    amplitude: 7.75922130631275e-06
    phase: 3.0071158142655565
  - ratio: 9.0
    amplitude: 1.4773990791202956e-05
    phase: -0.004454751902045963
  - ratio: 10.0
    amplitude: 9.020436090779444e-06
    phase: -0.04914881309720136
- name: LHipPitch
  offset: -0.3920953628976254
  neurons:
  - ratio: 1.0
    amplitude: 0.2048082680534524
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.14985814590266464
    phase: 1.404847124198316
  - ratio: 3.0
    amplitude: 0.055829118800951615
    phase: 2.9024008088953406
  - ratio: 4.0
    amplitude: 0.025494384644265095
    phase: -1.5215690919831686
  - ratio: 5.0
    amplitude: 0.0012010041520529409
    phase: 2.3624698778050623
  - ratio: 6.0
    amplitude: 0.007266224420766265
    phase: -1.4173938414929375
  - ratio: 7.0
    amplitude: 0.002640026686965964
    phase: 0.31076802732415204
  - ratio: 8.0
    amplitude: 0.001178241016749412
    phase: -0.6957492243573843
  - ratio: 9.0
    amplitude: 0.001739034383709273
    phase: 1.0329454050183504
  - ratio: 10.0
    amplitude: 0.0008612748243565218
    phase: 2.8373651714887322
- name: LKneePitch
  offset: 0.8187120180485169
  neurons:
  - ratio: 1.0
    amplitude: 0.1101068685262955
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.18017225086637395
    phase: -0.3029264570247401
  - ratio: 3.0
    amplitude: 0.09703820695008385
    phase: -0.7498075046311696
  - ratio: 4.0
    amplitude: 0.0400972380685989
    phase: -0.9169886082815861
  - ratio: 5.0
    amplitude: 0.004051916786036117
    phase: 3.0800382851752643
  - ratio: 6.0
    amplitude: 0.013200714838318132
    phase: 1.7345931781232655
  - ratio: 7.0
    amplitude: 0.005274862861076541
    phase: 1.3116087878520426
  - ratio: 8.0
    amplitude: 0.0021157705749776778
    phase: -1.6859311859607744
  - ratio: 9.0
    amplitude: 0.0034077466818420105
    phase: -2.1079146048618562
  - ratio: 10.0
    amplitude: 0.001564849337754987
    phase: -2.448023171347542
- name: LAnklePitch
  offset: -0.42661665515089037
  neurons:
  - ratio: 1.0
    amplitude: 0.17908987312541247
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.11502877399053892
    phase: -1.3928111813845918
  - ratio: 3.0
    amplitude: 0.057559707311097365
    phase: -3.026416209555391
  - ratio: 4.0
    amplitude: 0.021509788029193472
    phase: 1.392988395543431
  - ratio: 5.0
    amplitude: 0.004365520649651214
    phase: -1.6412659766696063
  - ratio: 6.0
    amplitude: 0.005978999997904855
    phase: 1.3016356543923824
  - ratio: 7.0
    amplitude: 0.0026899137458632
    phase: -0.8013498374382952
  - ratio: 8.0
    amplitude: 0.0009416889240395976
    phase: 0.9288538084488887
  - ratio: 9.0
    amplitude: 0.0016968135563765075
    phase: -1.1805000961943284
  - ratio: 10.0
    amplitude: 0.00073747444400411
    phase: 3.04108341158138
- name: LAnkleRoll
  offset: -0.0012078639252170056
  neurons:
  - ratio: 1.0
    amplitude: 0.05967393836364199
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0017009634903658475
    phase: -3.139672226101519
  - ratio: 3.0
    amplitude: 0.0003030158828429847
    phase: -3.1198127505844244
  - ratio: 4.0
    amplitude: 0.00048760649921228655
    phase: -3.1357001437465075
  - ratio: 5.0
    amplitude: 0.00023399293711919356
    phase: -0.03342763191505568
  - ratio: 6.0
    amplitude: 2.235770674950321e-05
    phase: -0.09171984874455981
  - ratio: 7.0
    amplitude: 5.4016903787729354e-05
    phase: 3.1398448911364203
  - ratio: 8.0
    amplitude: 7.759221306310943e-06
    phase: -0.13447683932431737
  - ratio: 9.0
    amplitude: 1.4773990791202028e-05
    phase: -0.004454751902108932
  - ratio: 10.0
    amplitude: 9.020436090780715e-06
    phase: 3.092443840492437
- name: RHipRoll
  offset: -0.0012098642591999828
  neurons:
  - ratio: 1.0
    amplitude: 0.05967393762056104
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0016973425914815557
    phase: 3.140452258857488
  - ratio: 3.0
    amplitude: 0.00030302511817890466
    phase: -3.1184042431491217
  - ratio: 4.0
    amplitude: 0.0004901823589646177
    phase: -3.1353173174224036
  - ratio: 5.0
    amplitude: 0.00023399707671376235
    phase: -0.0337684080786558
  - ratio: 6.0
    amplitude: 2.372948229676292e-05
    phase: -0.12955855532605945
  - ratio: 7.0
    amplitude: 5.4016457166188965e-05
    phase: 3.1392247622914833
  - ratio: 8.0
    amplitude: 7.60759621994002e-06
    phase: 0.016528824853316814
  - ratio: 9.0
    amplitude: 1.477520760770496e-05
    phase: -0.005311762779035823
  - ratio: 10.0
    amplitude: 9.638998976764337e-06
    phase: -3.118181015078304
- name: RHipPitch
  offset: -0.39210777200498
  neurons:
  - ratio: 1.0
    amplitude: 0.20480536247039674
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.14985994266643904
    phase: 1.4048048105488837
  - ratio: 3.0
    amplitude: 0.05583257991651578
    phase: 2.901943697348851
  - ratio: 4.0
    amplitude: 0.02549099858810604
    phase: -1.5216043552175518
  - ratio: 5.0
    amplitude: 0.0012020126219039072
    phase: 2.3578867860624944
  - ratio: 6.0
    amplitude: 0.007265154579642704
    phase: -1.417356706309378
  - ratio: 7.0
    amplitude: 0.002643354141104763
    phase: 0.3107140863963376
  - ratio: 8.0
    amplitude: 0.0011787483232219562
    phase: -0.6948328322966038
  - ratio: 9.0
    amplitude: 0.0017413209147680627
    phase: 1.031356186304681
  - ratio: 10.0
    amplitude: 0.0008603846435610836
    phase: 2.836290881063541
- name: RKneePitch
  offset: 0.8187099438464788
  neurons:
  - ratio: 1.0
    amplitude: 0.11010334106352375
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.18017487520492012
    phase: -0.3025891351211525
  - ratio: 3.0
    amplitude: 0.09704610754489999
    phase: -0.7494529432833514
  - ratio: 4.0
    amplitude: 0.040088300161668776
    phase: -0.9163725245487775
  - ratio: 5.0
    amplitude: 0.004050798449556871
    phase: 3.080829987790468
  - ratio: 6.0
    amplitude: 0.013198712942554062
    phase: 1.7357338027193578
  - ratio: 7.0
    amplitude: 0.00527514496364079
    phase: 1.3124567430260012
  - ratio: 8.0
    amplitude: 0.002116714531905767
    phase: -1.6834470424960677
  - ratio: 9.0
    amplitude: 0.0034077777910687416
    phase: -2.106860350866883
  - ratio: 10.0
    amplitude: 0.0015633423132381417
    phase: -2.4474606844110793
- name: RAnklePitch
  offset: -0.42660217184149957
  neurons:
  - ratio: 1.0
    amplitude: 0.17910831008362438
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.11503102246261929
    phase: -1.3928183462017023
  - ratio: 3.0
    amplitude: 0.057553226343894724
    phase: -3.0264610042274023
  - ratio: 4.0
    amplitude: 0.021506597264262673
    phase: 1.392750422848175
  - ratio: 5.0
    amplitude: 0.004369721692091103
    phase: -1.6415379422706189
  - ratio: 6.0
    amplitude: 0.005978118453748183
    phase: 1.3016732795862036
  - ratio: 7.0
    amplitude: 0.002687334331628723
    phase: -0.8024735716868648
  - ratio: 8.0
    amplitude: 0.0009421224119446449
    phase: 0.9299879114632353
  - ratio: 9.0
    amplitude: 0.001694229172945323
    phase: -1.1804410283874214
  - ratio: 10.0
    amplitude: 0.0007369173903322736
    phase: 3.039636178653736
- name: RAnkleRoll
  offset: 0.0012098642591999828
  neurons:
  - ratio: 1.0
    amplitude: 0.05967393762056104
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.001697342591481547
    phase: -0.0011403947323029623
  - ratio: 3.0
    amplitude: 0.000303025118178904
    phase: -3.1184042431491212
  - ratio: 4.0
    amplitude: 0.0004901823589646162
    phase: 0.006275336167388868
  - ratio: 5.0
    amplitude: 0.0002339970767137624
    phase: -0.03376840807865176
  - ratio: 6.0
    amplitude: 2.3729482296764496e-05
    phase: 3.01203409826376
  - ratio: 7.0
    amplitude: 5.4016457166191316e-05
    phase: 3.1392247622914913
  - ratio: 8.0
    amplitude: 7.607596219938293e-06
    phase: -3.1250638287362924
  - ratio: 9.0
    amplitude: 1.477520760770422e-05
    phase: -0.005311762778985107
  - ratio: 10.0
    amplitude: 9.638998976763555e-06
    phase: 0.023411638511363034
- name: RShoulderPitch
  offset: 1.4500063862614527
  neurons:
  - ratio: 1.0
    amplitude: 0.17253800268356112
    phase: 0.0
  - ratio: 2.0
    amplitude: 8.386788935713209e-06
    phase: 3.141000752435261
  - ratio: 3.0
    amplitude: 0.022976207648768416
    phase: 3.1415764619289095
  - ratio: 4.0
    amplitude: 1.5527003423346857e-06
    phase: -0.005091856861473111
  - ratio: 5.0
    amplitude: 0.00032856399169025463
    phase: 3.14083901831389
  - ratio: 6.0
    amplitude: 5.130041957674095e-07
    phase: -0.0070363379366654285
  - ratio: 7.0
    amplitude: 0.0005087601285322468
    phase: -6.88746807718375e-05
  - ratio: 8.0
    amplitude: 5.831306510237841e-08
    phase: 0.1278841630269899
  - ratio: 9.0
    amplitude: 0.00024195720900509725
    phase: -0.00140407566258203
  - ratio: 10.0
    amplitude: 6.759568163511335e-08
    phase: 2.8029627135726143
- name: turn:LHipYawPitch
  offset: 2.5524448594367146e-05
  neurons:
  - ratio: 1.0
    amplitude: 0.048762910017466105
    phase: 0.0
  - ratio: 2.0
    amplitude: 6.030514635059743e-05
    phase: 1.2885074086838306
  - ratio: 3.0
    amplitude: 0.0064652043766740405
    phase: 3.141579232561449
  - ratio: 4.0
    amplitude: 5.580044718552314e-05
    phase: 1.6563935100416933
  - ratio: 5.0
    amplitude: 0.00010673358260212819
    phase: -3.1411904912718134
  - ratio: 6.0
    amplitude: 3.080080628332967e-05
    phase: -1.5942903554504653
  - ratio: 7.0
    amplitude: 0.00014400249788460375
    phase: 0.0002911645255593711
  - ratio: 8.0
    amplitude: 2.800230358746473e-06
    phase: 1.5398786237303517
  - ratio: 9.0
    amplitude: 6.891733534194344e-05
    phase: -0.0013800729141887152
  - ratio: 10.0
    amplitude: 9.703236528127602e-07
    phase: 1.4099700783816034
- name: turn:LHipRoll
  offset: -0.011265089391868266
  neurons:
  - ratio: 1.0
    amplitude: 0.0011655848745524067
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.003659280145831217
    phase: -1.632049644941782
  - ratio: 3.0
    amplitude: 0.0029967707743861565
    phase: -3.0250940993862643
  - ratio: 4.0
    amplitude: 0.001697884570266522
    phase: 2.361116056179198
  - ratio: 5.0
    amplitude: 0.0008431456767672527
    phase: 1.1683437592885575
  - ratio: 6.0
    amplitude: 0.00025750427477047805
    phase: 0.1514196005063626
  - ratio: 7.0
    amplitude: 8.030458219127409e-06
    phase: 1.042053446110684
  - ratio: 8.0
    amplitude: 4.645923212279572e-05
    phase: 1.49044110570174
  - ratio: 9.0
    amplitude: 1.6858599753024076e-05
    phase: 0.15574910657530314
  - ratio: 10.0
    amplitude: 9.135957732940617e-06
    phase: 2.970740863529848
- name: turn:LHipPitch
  offset: -0.0020716360847450412
  neurons:
  - ratio: 1.0
    amplitude: 0.046219035840456356
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0020858298619378128
    phase: 2.77693370803773
  - ratio: 3.0
    amplitude: 0.006486426284062974
    phase: 2.728133515951293
  - ratio: 4.0
    amplitude: 0.0006959391906949848
    phase: -0.6140654529795364
  - ratio: 5.0
    amplitude: 0.0001703426945333352
    phase: -2.815740337571521
  - ratio: 6.0
    amplitude: 0.000163314322572601
    phase: -0.2872631993152257
  - ratio: 7.0
    amplitude: 0.00012149504105955104
    phase: -1.3339900059915333
  - ratio: 8.0
    amplitude: 4.387181972509894e-05
    phase: 0.9513870179789083
  - ratio: 9.0
    amplitude: 8.991498826667294e-05
    phase: -1.1127558935125488
  - ratio: 10.0
    amplitude: 3.436385580339503e-05
    phase: 2.139037546937213
- name: turn:LKneePitch
  offset: 0.0038947998688485634
  neurons:
  - ratio: 1.0
    amplitude: 0.006670834832084373
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.004134263345128996
    phase: -1.4676809352398463
  - ratio: 3.0
    amplitude: 0.0029922548803501194
    phase: -0.6204675561090591
  - ratio: 4.0
    amplitude: 0.0014130514076480295
    phase: -0.3833687585475816
  - ratio: 5.0
    amplitude: 0.00028071354406725076
    phase: -0.009256862728831685
  - ratio: 6.0
    amplitude: 0.00031383774927956626
    phase: -1.4932636444296894
  - ratio: 7.0
    amplitude: 0.00019783882927834558
    phase: -1.3146737022101618
  - ratio: 8.0
    amplitude: 8.41711636166022e-05
    phase: -1.8245524990692708
  - ratio: 9.0
    amplitude: 9.400470482172341e-05
    phase: -2.284399884999204
  - ratio: 10.0
    amplitude: 7.121275758393625e-05
    phase: -2.155843689889566
- name: turn:LAnklePitch
  offset: -0.0018406311838552358
  neurons:
  - ratio: 1.0
    amplitude: 0.007304349295871386
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0023410290553283392
    phase: -2.0751511814777643
  - ratio: 3.0
    amplitude: 0.0017733289047802464
    phase: -1.3603986741236171
  - ratio: 4.0
    amplitude: 0.0007333696700023259
    phase: 0.8489108535423414
  - ratio: 5.0
    amplitude: 0.0001643288283639616
    phase: 2.228859457347988
  - ratio: 6.0
    amplitude: 0.00015756457478522065
    phase: 2.150496096517746
  - ratio: 7.0
    amplitude: 9.845398103660283e-05
    phase: 3.0265740969298074
  - ratio: 8.0
    amplitude: 3.869610329665454e-05
    phase: -2.507138520879468
  - ratio: 9.0
    amplitude: 4.312843092409925e-05
    phase: -2.2579063893897056
  - ratio: 10.0
    amplitude: 3.672470982089799e-05
    phase: -0.6596493625894256
- name: turn:LAnkleRoll
  offset: 0.011564735055895255
  neurons:
  - ratio: 1.0
    amplitude: 0.0011596051247067096
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0038573426868092103
    phase: 1.4702042671477191
  - ratio: 3.0
    amplitude: 0.0030064392141672318
    phase: -3.0519017982205088
  - ratio: 4.0
    amplitude: 0.0017761185265413638
    phase: -0.8220525463698123
  - ratio: 5.0
    amplitude: 0.000845461286242943
    phase: 1.1238424713609274
  - ratio: 6.0
    amplitude: 0.0002632565508714586
    phase: -3.042328806906901
  - ratio: 7.0
    amplitude: 8.058836891401375e-06
    phase: 0.9921001522890486
  - ratio: 8.0
    amplitude: 4.8980685800023895e-05
    phase: -1.7320524289562649
  - ratio: 9.0
    amplitude: 1.6961319683247433e-05
    phase: 0.0762835026180869
  - ratio: 10.0
    amplitude: 9.834278931809075e-06
    phase: -0.30330028269001275
- name: turn:RHipRoll
  offset: -0.01186430899340381
  neurons:
  - ratio: 1.0
    amplitude: 0.001319187306303146
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.004411523322216404
    phase: -1.2497026720028062
  - ratio: 3.0
    amplitude: 0.003187879343674633
    phase: -2.3516316878728087
  - ratio: 4.0
    amplitude: 0.001999149099471696
    phase: -3.042856385080341
  - ratio: 5.0
    amplitude: 0.0008934333404070769
    phase: 2.3025507487835495
  - ratio: 6.0
    amplitude: 0.00028306114226402275
    phase: 1.5080722722784976
  - ratio: 7.0
    amplitude: 8.592244826915558e-06
    phase: 2.600557635946477
  - ratio: 8.0
    amplitude: 5.493422683898051e-05
    phase: -3.0385160671625213
  - ratio: 9.0
    amplitude: 1.7161481200765843e-05
    phase: 2.1998772663535613
  - ratio: 10.0
    amplitude: 1.1801214842191639e-05
    phase: -1.2118572893584476
- name: turn:RHipPitch
  offset: 0.001974432595259727
  neurons:
  - ratio: 1.0
    amplitude: 0.045538535531933856
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0024242299794330242
    phase: -0.48882527183671964
  - ratio: 3.0
    amplitude: 0.006452516597202454
    phase: 2.731474472011306
  - ratio: 4.0
    amplitude: 0.0006940030818283083
    phase: 2.7414920854893152
  - ratio: 5.0
    amplitude: 0.00012177280626339695
    phase: -2.850276805092851
  - ratio: 6.0
    amplitude: 0.00020702017636314895
    phase: 2.3789001510705727
  - ratio: 7.0
    amplitude: 0.00011897540782350938
    phase: -1.4893984652144265
  - ratio: 8.0
    amplitude: 5.523738919496664e-05
    phase: -2.195150580123697
  - ratio: 9.0
    amplitude: 9.301401654454746e-05
    phase: -1.1621733531859686
  - ratio: 10.0
    amplitude: 3.97871871645251e-05
    phase: -1.054803393985381
- name: turn:RKneePitch
  offset: -0.004448901274913127
  neurons:
  - ratio: 1.0
    amplitude: 0.006357479402394872
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.004568763084640816
    phase: 1.6789627364328217
  - ratio: 3.0
    amplitude: 0.0030834600015561243
    phase: -0.6090101931783888
  - ratio: 4.0
    amplitude: 0.0014949750684408523
    phase: 2.8212550465193598
  - ratio: 5.0
    amplitude: 0.0002761548410572546
    phase: -0.15538858810014713
  - ratio: 6.0
    amplitude: 0.00035933830797668436
    phase: 1.6870942873563997
  - ratio: 7.0
    amplitude: 0.00021704087787654145
    phase: -1.2239880038605842
  - ratio: 8.0
    amplitude: 9.261441073690357e-05
    phase: 1.3766076612498488
  - ratio: 9.0
    amplitude: 0.0001078910497989919
    phase: -2.182658068048686
  - ratio: 10.0
    amplitude: 7.906097685353787e-05
    phase: 1.1132493769334701
- name: turn:RAnklePitch
  offset: 0.002457491426688668
  neurons:
  - ratio: 1.0
    amplitude: 0.006786417090206152
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002642696829500085
    phase: 1.1510379822472283
  - ratio: 3.0
    amplitude: 0.001845518203654751
    phase: -1.3166486784844371
  - ratio: 4.0
    amplitude: 0.0007966640719048004
    phase: -2.3201061043516376
  - ratio: 5.0
    amplitude: 0.00021991886710465914
    phase: 2.000378402189342
  - ratio: 6.0
    amplitude: 0.0001970564450882842
    phase: -0.7399238390693512
  - ratio: 7.0
    amplitude: 9.835845398363215e-05
    phase: -3.043909086126905
  - ratio: 8.0
    amplitude: 3.913533350846965e-05
    phase: 0.6526772641140336
  - ratio: 9.0
    amplitude: 4.8882092438891926e-05
    phase: -2.0997498780380317
  - ratio: 10.0
    amplitude: 3.94806995095614e-05
    phase: 2.6161020671999586
- name: turn:RAnkleRoll
  offset: 0.011556699442231179
  neurons:
  - ratio: 1.0
    amplitude: 0.0013274741951850091
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0042033061295508505
    phase: 1.9202060477716922
  - ratio: 3.0
    amplitude: 0.0031796507671108284
    phase: -2.334330053474239
  - ratio: 4.0
    amplitude: 0.001918782278723155
    phase: 0.12655124504598358
  - ratio: 5.0
    amplitude: 0.0008909315533335604
    phase: 2.331177656596424
  - ratio: 6.0
    amplitude: 0.00027763570248275624
    phase: -1.5994962395651415
  - ratio: 7.0
    amplitude: 8.68254163572161e-06
    phase: 2.676692219029225
  - ratio: 8.0
    amplitude: 5.210952835081167e-05
    phase: 0.15605090101561522
  - ratio: 9.0
    amplitude: 1.715148106846571e-05
    phase: 2.2513794870463997
  - ratio: 10.0
    amplitude: 1.1039757269633567e-05
    phase: 2.0160603242136865
- name: load_balance
  offset: -0.034490441393852656
  neurons:
  - ratio: 1.0
    amplitude: 1.086244390578022
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.07429948925036352
    phase: -1.2085912087734512
  - ratio: 3.0
    amplitude: 0.13216126932218344
    phase: -1.4043272594422154
  - ratio: 4.0
    amplitude: 0.08058181300105874
    phase: 0.859975429962309
  - ratio: 5.0
    amplitude: 0.32395854765858445
    phase: 2.2481135598264115
  - ratio: 6.0
    amplitude: 0.07904309498414767
    phase: 2.962980609127785
  - ratio: 7.0
    amplitude: 0.25293310249182765
    phase: -1.1591446330948023
  - ratio: 8.0
    amplitude: 0.07412124533345929
    phase: -1.269442707341255
  - ratio: 9.0
    amplitude: 0.08275441468186583
    phase: 1.0279794803548234
  - ratio: 10.0
    amplitude: 0.07096021490721852
    phase: 0.7642873346135425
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
  offset: -7.311550001372857e-20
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
couplings:
- source: 0
  target: 1
  phase_offset: -1.5690702705476902
  weight: 1.0
- source: 0
  target: 2
  phase_offset: 2.8710372058664215
  weight: 1.0
- source: 0
  target: 3
  phase_offset: -1.3318802630371962
  weight: 1.0
- source: 0
  target: 4
  phase_offset: 0.2960056333469545
  weight: 1.0
- source: 0
  target: 5
  phase_offset: 1.5725223830421031
  weight: 1.0
- source: 0
  target: 6
  phase_offset: -1.5690752352064805
  weight: 1.0
- source: 0
  target: 7
  phase_offset: -0.2706313759837983
  weight: 1.0
- source: 0
  target: 8
  phase_offset: 1.8094446032305196
  weight: 1.0
- source: 0
  target: 9
  phase_offset: -2.845680644714529
  weight: 1.0
- source: 0
  target: 10
  phase_offset: 1.5725174183833128
  weight: 1.0
- source: 0
  target: 11
  phase_offset: -3.1415926580028826
  weight: 1.0
- source: 0
  target: 12
  phase_offset: -3.141590642471831
  weight: 1.0
- source: 0
  target: 13
  phase_offset: -0.5567002357125619
  weight: 1.0
- source: 0
  target: 14
  phase_offset: 0.05553365927393472
  weight: 1.0
- source: 0
  target: 15
  phase_offset: -2.3489633747944794
  weight: 1.0
- source: 0
  target: 16
  phase_offset: 2.837759972672862
  weight: 1.0
- source: 0
  target: 17
  phase_offset: 2.5938092571765163
  weight: 1.0
- source: 0
  target: 18
  phase_offset: 2.3597199184241657
  weight: 1.0
- source: 0
  target: 19
  phase_offset: 0.05214658161143226
  weight: 1.0
- source: 0
  target: 20
  phase_offset: -2.362444303170084
  weight: 1.0
- source: 0
  target: 21
  phase_offset: 2.8278219255476698
  weight: 1.0
- source: 0
  target: 22
  phase_offset: -0.7876298029143037
  weight: 1.0
- source: 0
  target: 23
  phase_offset: 1.6037980334579023
  weight: 1.0
- source: 0
  target: 24
  phase_offset: 0.0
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
metrics:
  cpg_speed_mps: 0.24541141148070172
  flow_batch_max_diff: 6.714434769267141e-06
  gait_period_s: 0.5
  relative_rms_error: 0.2556750488160343
  requested_turn_radius_m: 1.0
  taught_curvature: 1.0132601102255692
  teacher_speed_mps: 0.22669306103787681
  teaching_periods: 6.999956164802133
