# drake_cpg learned LCPGNN set (docs/cpg.md)
schema_version: 1
method: two-stage
frequency: 7.480217532991555
oscillator:
  gamma: 8.0
  mu: 1.0
  coupling: 5.0
networks:
- name: LShoulderPitch
  offset: 1.4499941237054885
  neurons:
  - ratio: 1.0
    amplitude: 0.16796482205046007
    phase: 0.0
  - ratio: 2.0
    amplitude: 5.233432604517879e-06
    phase: -0.24436181900162007
  - ratio: 3.0
    amplitude: 0.016600786453065616
    phase: -3.14149647761134
  - ratio: 4.0
    amplitude: 8.849440417654191e-07
    phase: -2.3687864279800834
  - ratio: 5.0
    amplitude: 0.0014517295618263954
    phase: -3.1411413886466852
  - ratio: 6.0
    amplitude: 5.904484308982486e-07
    phase: -2.4841190047017245
  - ratio: 7.0
    amplitude: 0.00010081186618467529
    phase: -3.13895887884211
  - ratio: 8.0
    amplitude: 4.0819234496280185e-07
    phase: -2.4152082191809647
  - ratio: 9.0
    amplitude: 6.272418661701544e-05
    phase: -0.0026442765321508244
- name: LHipRoll
  offset: 0.0016898014230341204
  neurons:
  - ratio: 1.0
    amplitude: 0.12590059983424556
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002064618481420884
    phase: 0.004351907301455071
  - ratio: 3.0
    amplitude: 0.005400818367746104
    phase: 3.1411471068468986
  - ratio: 4.0
    amplitude: 0.00028324572735044913
    phase: 0.011916730530431718
  - ratio: 5.0
    amplitude: 0.0010895270602490927
    phase: -0.0025373928567422824
  - ratio: 6.0
    amplitude: 5.9272436877032995e-05
    phase: 3.086452737464682
  - ratio: 7.0
    amplitude: 0.00024587535920441605
    phase: 3.133969943478158
  - ratio: 8.0
    amplitude: 1.8012014459166313e-05
    phase: -0.03137936268319535
  - ratio: 9.0
    amplitude: 6.130470512075148e-05
    phase: -0.028725611428667853
- name: LHipPitch
  offset: -0.3747282607359554
  neurons:
  - ratio: 1.0
    amplitude: 0.2234521707093021
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.15232850250295932
    phase: 1.3832883874782909
  - ratio: 3.0
    amplitude: 0.05046911218631922
    phase: 2.5033421618977614
  - ratio: 4.0
    amplitude: 0.014236226673704843
    phase: -2.3741811909115795
  - ratio: 5.0
    amplitude: 0.004866782131512815
    phase: -3.1263239266092344
  - ratio: 6.0
    amplitude: 0.004110537035051635
    phase: -1.9495185887776776
  - ratio: 7.0
    amplitude: 0.001211442601220978
    phase: -2.093537864014368
  - ratio: 8.0
    amplitude: 0.001824366527820266
    phase: -1.1788382450412083
  - ratio: 9.0
    amplitude: 0.00025329634411040545
    phase: -0.6700209377127199
- name: LKneePitch
  offset: 0.7624475364384242
  neurons:
  - ratio: 1.0
    amplitude: 0.058943635922899605
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.13094965243103207
    phase: -0.6323268082409625
  - ratio: 3.0
    amplitude: 0.08655659287921443
    phase: -1.414567461563146
  - ratio: 4.0
    amplitude: 0.024266497462431258
    phase: -1.9775397284396787
  - ratio: 5.0
    amplitude: 0.008865380196912092
    phase: 1.6557611667870906
  - ratio: 6.0
    amplitude: 0.006765879557260534
    phase: 0.5205138403187026
  - ratio: 7.0
    amplitude: 0.002190368707414751
    phase: -1.634025256310957
  - ratio: 8.0
    amplitude: 0.0026947142173098996
    phase: -3.1100524177302646
  - ratio: 9.0
    amplitude: 0.0006732801190515139
    phase: 1.298634442637917
- name: LAnklePitch
  offset: -0.3877192757024685
  neurons:
  - ratio: 1.0
    amplitude: 0.195221157997743
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.10907836717865486
    phase: -1.255033575600317
  - ratio: 3.0
    amplitude: 0.04822108890559846
    phase: -2.3858761765394965
  - ratio: 4.0
    amplitude: 0.011185522453610658
    phase: 2.305685385659944
  - ratio: 5.0
    amplitude: 0.004002063913419067
    phase: -1.170442924907588
  - ratio: 6.0
    amplitude: 0.00270358790044838
    phase: 2.599987323705684
  - ratio: 7.0
    amplitude: 0.0009882739636159644
    phase: -0.5051913764536942
  - ratio: 8.0
    amplitude: 0.0009082764140227953
    phase: 2.763002407187624
  - ratio: 9.0
    amplitude: 0.00043894582431144597
    phase: -0.25123169649185373
- name: LAnkleRoll
  offset: -0.001689801423034113
  neurons:
  - ratio: 1.0
    amplitude: 0.12590059983424556
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0020646184814208917
    phase: -3.1372407462883403
  - ratio: 3.0
    amplitude: 0.005400818367746104
    phase: 3.141147106846898
  - ratio: 4.0
    amplitude: 0.00028324572735045737
    phase: -3.129675923059352
  - ratio: 5.0
    amplitude: 0.001089527060249092
    phase: -0.002537392856742681
  - ratio: 6.0
    amplitude: 5.927243687702985e-05
    phase: -0.05513991612518461
  - ratio: 7.0
    amplitude: 0.0002458753592044184
    phase: 3.1339699434781676
  - ratio: 8.0
    amplitude: 1.8012014459169257e-05
    phase: 3.11021329090653
  - ratio: 9.0
    amplitude: 6.130470512074887e-05
    phase: -0.028725611428700382
- name: RHipRoll
  offset: -0.0016916767697656339
  neurons:
  - ratio: 1.0
    amplitude: 0.12590054389987193
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0020613297982370513
    phase: 3.14118365530046
  - ratio: 3.0
    amplitude: 0.005400798367266374
    phase: 3.141211832151013
  - ratio: 4.0
    amplitude: 0.00028633759323062994
    phase: -3.1143509910982043
  - ratio: 5.0
    amplitude: 0.0010895183231823377
    phase: -0.0025025329281496375
  - ratio: 6.0
    amplitude: 6.192521773069343e-05
    phase: -0.01615336422975513
  - ratio: 7.0
    amplitude: 0.0002458721684471273
    phase: 3.1340049597837036
  - ratio: 8.0
    amplitude: 2.0364416847025488e-05
    phase: -3.1219787550394167
  - ratio: 9.0
    amplitude: 6.130315928063711e-05
    phase: -0.028683141519695133
- name: RHipPitch
  offset: -0.37475221699632194
  neurons:
  - ratio: 1.0
    amplitude: 0.2234530759145269
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.15231273143753482
    phase: 1.3831467646404974
  - ratio: 3.0
    amplitude: 0.050483192311396426
    phase: 2.5028098399352676
  - ratio: 4.0
    amplitude: 0.014238699607469095
    phase: -2.374282590834561
  - ratio: 5.0
    amplitude: 0.004869800311816415
    phase: -3.1284877113011
  - ratio: 6.0
    amplitude: 0.004112991633326228
    phase: -1.9497116622491972
  - ratio: 7.0
    amplitude: 0.0012082764234868882
    phase: -2.098338996778693
  - ratio: 8.0
    amplitude: 0.0018264525342105802
    phase: -1.1796036895055635
  - ratio: 9.0
    amplitude: 0.0002491371692659321
    phase: -0.665228689745495
- name: RKneePitch
  offset: 0.7624653558809876
  neurons:
  - ratio: 1.0
    amplitude: 0.05892877652722887
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.13093506859732082
    phase: -0.632714370222305
  - ratio: 3.0
    amplitude: 0.08656880583283645
    phase: -1.4150295188399544
  - ratio: 4.0
    amplitude: 0.024266393245486628
    phase: -1.9780017017086917
  - ratio: 5.0
    amplitude: 0.008867429881211744
    phase: 1.6545507723762847
  - ratio: 6.0
    amplitude: 0.006768267433024487
    phase: 0.5198078995956235
  - ratio: 7.0
    amplitude: 0.002188534963828498
    phase: -1.6363716363207241
  - ratio: 8.0
    amplitude: 0.0026968055147132816
    phase: -3.111279167703834
  - ratio: 9.0
    amplitude: 0.0006707443973205396
    phase: 1.297007823786832
- name: RAnklePitch
  offset: -0.387713138884665
  neurons:
  - ratio: 1.0
    amplitude: 0.19522432839171952
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.10908393512464395
    phase: -1.2550606215448854
  - ratio: 3.0
    amplitude: 0.048213962944584486
    phase: -2.3859211037457517
  - ratio: 4.0
    amplitude: 0.011184499138318992
    phase: 2.3054911565200076
  - ratio: 5.0
    amplitude: 0.004001445370639304
    phase: -1.169452774490847
  - ratio: 6.0
    amplitude: 0.0027037411265916555
    phase: 2.599741787417766
  - ratio: 7.0
    amplitude: 0.0009902056821917136
    phase: -0.5035796977688961
  - ratio: 8.0
    amplitude: 0.0009083593441152004
    phase: 2.7625771607393856
  - ratio: 9.0
    amplitude: 0.0004408182633143194
    phase: -0.25118888627771796
- name: RAnkleRoll
  offset: 0.0016916767697656545
  neurons:
  - ratio: 1.0
    amplitude: 0.125900543899872
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0020613297982370483
    phase: -0.00040899828933380555
  - ratio: 3.0
    amplitude: 0.0054007983672663745
    phase: 3.1412118321510136
  - ratio: 4.0
    amplitude: 0.00028633759323062706
    phase: 0.027241662491581907
  - ratio: 5.0
    amplitude: 0.0010895183231823349
    phase: -0.0025025329281553647
  - ratio: 6.0
    amplitude: 6.1925217730695e-05
    phase: 3.1254392893600333
  - ratio: 7.0
    amplitude: 0.0002458721684471235
    phase: 3.134004959783694
  - ratio: 8.0
    amplitude: 2.03644168470268e-05
    phase: 0.019613898550357823
  - ratio: 9.0
    amplitude: 6.13031592806387e-05
    phase: -0.028683141519656605
- name: RShoulderPitch
  offset: 1.450005876030198
  neurons:
  - ratio: 1.0
    amplitude: 0.16796482247516017
    phase: 0.0
  - ratio: 2.0
    amplitude: 5.233737587673526e-06
    phase: 2.897176057822696
  - ratio: 3.0
    amplitude: 0.016600786388765124
    phase: -3.1414964528473477
  - ratio: 4.0
    amplitude: 8.851644799569678e-07
    phase: 0.772999887628749
  - ratio: 5.0
    amplitude: 0.0014517296569413766
    phase: -3.14114123803902
  - ratio: 6.0
    amplitude: 5.906310830740331e-07
    phase: 0.6575400654625547
  - ratio: 7.0
    amplitude: 0.0001008119903096634
    phase: -3.138958016184781
  - ratio: 8.0
    amplitude: 4.0830333200290976e-07
    phase: 0.7262811023738242
  - ratio: 9.0
    amplitude: 6.272409783301004e-05
    phase: -0.0026444903432728344
- name: turn:LShoulderPitch
  offset: -0.00040447482290612247
  neurons:
  - ratio: 1.0
    amplitude: 2.5600418032144113e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.000498325946777122
    phase: 1.501192011495781
  - ratio: 3.0
    amplitude: 1.757936615368399e-05
    phase: 1.8677273284842948
  - ratio: 4.0
    amplitude: 8.016804932741689e-05
    phase: 0.33356990305365614
  - ratio: 5.0
    amplitude: 8.427240115499955e-06
    phase: -0.4247049122100335
  - ratio: 6.0
    amplitude: 2.514740346474271e-05
    phase: 0.970304316755741
  - ratio: 7.0
    amplitude: 1.8299150290554733e-07
    phase: 1.165325781696606
  - ratio: 8.0
    amplitude: 9.43298853018523e-06
    phase: 1.638027777160727
  - ratio: 9.0
    amplitude: 9.402935800440374e-08
    phase: 2.241967534045071
- name: turn:LHipYawPitch
  offset: 1.9874720154585477e-05
  neurons:
  - ratio: 1.0
    amplitude: 0.05442496853303302
    phase: 0.0
  - ratio: 2.0
    amplitude: 6.097508856579184e-05
    phase: 1.0288097113228714
  - ratio: 3.0
    amplitude: 0.004326196983270727
    phase: 3.1414691001743527
  - ratio: 4.0
    amplitude: 0.00010795557318277063
    phase: 1.4812823358427774
  - ratio: 5.0
    amplitude: 0.0005198951548772076
    phase: -3.1402681068454017
  - ratio: 6.0
    amplitude: 2.2984663181086858e-05
    phase: -1.8432443952605952
  - ratio: 7.0
    amplitude: 9.879605139468397e-05
    phase: 3.1402401884753166
  - ratio: 8.0
    amplitude: 2.87770302433893e-06
    phase: -2.0615194550120153
  - ratio: 9.0
    amplitude: 1.9496454575563336e-05
    phase: 3.140824673515314
- name: turn:LHipRoll
  offset: -0.0049278111666477865
  neurons:
  - ratio: 1.0
    amplitude: 0.002116280301809625
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.005730261845233559
    phase: -0.5788798389011012
  - ratio: 3.0
    amplitude: 0.004124516628950018
    phase: -1.223366071483791
  - ratio: 4.0
    amplitude: 0.0016844351318585963
    phase: -1.6179812433617384
  - ratio: 5.0
    amplitude: 0.00042167223430333845
    phase: -2.1479851470562217
  - ratio: 6.0
    amplitude: 2.5412554102044043e-05
    phase: 0.5930332538746217
  - ratio: 7.0
    amplitude: 8.046133763775161e-05
    phase: 0.05192532098046574
  - ratio: 8.0
    amplitude: 1.3486984749510942e-05
    phase: -0.15070914100124913
  - ratio: 9.0
    amplitude: 2.4914330153797526e-05
    phase: 2.4012051931994804
- name: turn:LHipPitch
  offset: -0.0011285835461972288
  neurons:
  - ratio: 1.0
    amplitude: 0.04761260296063552
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0038219136932092133
    phase: 2.55329249177609
  - ratio: 3.0
    amplitude: 0.004468663861871348
    phase: 2.4962887729611642
  - ratio: 4.0
    amplitude: 0.0008982889462564174
    phase: -0.6607634515663879
  - ratio: 5.0
    amplitude: 0.0005856310399373136
    phase: 3.0358502185800136
  - ratio: 6.0
    amplitude: 0.00023617252128520675
    phase: -0.3623951379920679
  - ratio: 7.0
    amplitude: 0.00021762596061075738
    phase: -3.025691449035419
  - ratio: 8.0
    amplitude: 7.512266118189303e-05
    phase: 0.40307150869519864
  - ratio: 9.0
    amplitude: 6.326083308069837e-05
    phase: -2.514206096338905
- name: turn:LKneePitch
  offset: 0.0032095045027492066
  neurons:
  - ratio: 1.0
    amplitude: 0.0048688960263199785
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.005204752606994163
    phase: -1.4425411483749377
  - ratio: 3.0
    amplitude: 0.004073240218069062
    phase: -0.5645954454205155
  - ratio: 4.0
    amplitude: 0.0017664818921906613
    phase: -0.2782131319562054
  - ratio: 5.0
    amplitude: 0.0003324605495325227
    phase: -0.32367023297414527
  - ratio: 6.0
    amplitude: 0.00045416761162773604
    phase: -1.2573694560476896
  - ratio: 7.0
    amplitude: 0.0002450314151293621
    phase: -1.1802185362332451
  - ratio: 8.0
    amplitude: 0.0001179923628554884
    phase: -1.798124024532236
  - ratio: 9.0
    amplitude: 9.70735207306579e-05
    phase: -2.14430507082517
- name: turn:LAnklePitch
  offset: -0.002093971140051006
  neurons:
  - ratio: 1.0
    amplitude: 0.005850403840752439
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002552799868758721
    phase: -1.5430338333453546
  - ratio: 3.0
    amplitude: 0.0017407873477598807
    phase: -0.7664547787270412
  - ratio: 4.0
    amplitude: 0.0009207172194331132
    phase: 0.9636105350489168
  - ratio: 5.0
    amplitude: 0.00010988068042424718
    phase: 2.3475536624551205
  - ratio: 6.0
    amplitude: 0.00021776059436861834
    phase: 2.4222605429696005
  - ratio: 7.0
    amplitude: 0.00010008397940302355
    phase: -2.46718523361747
  - ratio: 8.0
    amplitude: 4.4564171585151946e-05
    phase: -2.151149726193249
  - ratio: 9.0
    amplitude: 4.410158762737256e-05
    phase: -1.4743670590194382
- name: turn:LAnkleRoll
  offset: 0.005298307449305483
  neurons:
  - ratio: 1.0
    amplitude: 0.0020896430297469
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0060350249395218335
    phase: 2.5448396793755617
  - ratio: 3.0
    amplitude: 0.004151354231105736
    phase: -1.2377593774219988
  - ratio: 4.0
    amplitude: 0.0017495959448366365
    phase: 1.5094132310227004
  - ratio: 5.0
    amplitude: 0.0004235075018298938
    phase: -2.1717982396355833
  - ratio: 6.0
    amplitude: 3.065098221028401e-05
    phase: -2.5152416548365983
  - ratio: 7.0
    amplitude: 8.087873421158914e-05
    phase: 0.018756173035428026
  - ratio: 8.0
    amplitude: 1.2512894835466772e-05
    phase: 2.9206391126857847
  - ratio: 9.0
    amplitude: 2.4968522941644966e-05
    phase: 2.3567355620885566
- name: turn:RHipRoll
  offset: -0.0054939720391449535
  neurons:
  - ratio: 1.0
    amplitude: 0.0025022721824239703
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.006746349765853353
    phase: -0.41839962711179063
  - ratio: 3.0
    amplitude: 0.004334517631271735
    phase: -0.9419782235781697
  - ratio: 4.0
    amplitude: 0.0019264488827249672
    phase: -1.2350148969346957
  - ratio: 5.0
    amplitude: 0.0004564538254030533
    phase: -1.6515413869003177
  - ratio: 6.0
    amplitude: 3.819703436244456e-05
    phase: 1.2260856587951054
  - ratio: 7.0
    amplitude: 8.29449456979222e-05
    phase: 0.7160906708434074
  - ratio: 8.0
    amplitude: 1.0292314613355517e-05
    phase: 0.4508481253043904
  - ratio: 9.0
    amplitude: 2.6513397738999612e-05
    phase: -3.0380912804380666
- name: turn:RHipPitch
  offset: 0.0010262915819611025
  neurons:
  - ratio: 1.0
    amplitude: 0.047255218691869966
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.003968372220599738
    phase: -0.6133164580672233
  - ratio: 3.0
    amplitude: 0.004514993098004784
    phase: 2.5143799162794496
  - ratio: 4.0
    amplitude: 0.0007961367104527704
    phase: 2.8090050022415745
  - ratio: 5.0
    amplitude: 0.0005378126134297667
    phase: 2.9975781222087114
  - ratio: 6.0
    amplitude: 0.00027171045691146975
    phase: 2.529330949064631
  - ratio: 7.0
    amplitude: 0.00022927682943819203
    phase: -3.0185792100154085
  - ratio: 8.0
    amplitude: 7.572664676121003e-05
    phase: -2.830688141398514
  - ratio: 9.0
    amplitude: 7.007400390320967e-05
    phase: -2.5069793553358624
- name: turn:RKneePitch
  offset: -0.003374081839936398
  neurons:
  - ratio: 1.0
    amplitude: 0.004664855635802772
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0054889020184242104
    phase: 1.7241820001451345
  - ratio: 3.0
    amplitude: 0.004107939918395359
    phase: -0.5337641297615242
  - ratio: 4.0
    amplitude: 0.001777575172419574
    phase: 2.9252789824986674
  - ratio: 5.0
    amplitude: 0.00036134151602936095
    phase: -0.4066492733395113
  - ratio: 6.0
    amplitude: 0.0005026925405345304
    phase: 1.9601980129907672
  - ratio: 7.0
    amplitude: 0.0002662050067915118
    phase: -1.083106615903788
  - ratio: 8.0
    amplitude: 0.00013158894285661464
    phase: 1.4406377885551216
  - ratio: 9.0
    amplitude: 0.00010977710326531733
    phase: -1.9956324306393336
- name: turn:RAnklePitch
  offset: 0.00233494848330967
  neurons:
  - ratio: 1.0
    amplitude: 0.005580602499506958
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002725066710292115
    phase: 1.583286327781469
  - ratio: 3.0
    amplitude: 0.0018708066250727631
    phase: -0.8131926936667424
  - ratio: 4.0
    amplitude: 0.0010465948928094478
    phase: -2.274019844048322
  - ratio: 5.0
    amplitude: 0.00019300634692419268
    phase: 2.1317689922997127
  - ratio: 6.0
    amplitude: 0.000240219849788747
    phase: -0.5782496315487143
  - ratio: 7.0
    amplitude: 0.00010860467786184251
    phase: -2.465016506720068
  - ratio: 8.0
    amplitude: 5.44673989573416e-05
    phase: 1.034434580291017
  - ratio: 9.0
    amplitude: 4.9902557395323044e-05
    phase: -1.406895574034258
- name: turn:RAnkleRoll
  offset: 0.005117613016375467
  neurons:
  - ratio: 1.0
    amplitude: 0.002529438481092569
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.006433840549872661
    phase: 2.734469303656698
  - ratio: 3.0
    amplitude: 0.004309960821332889
    phase: -0.9346432995176238
  - ratio: 4.0
    amplitude: 0.00186125245163341
    phase: 1.9120309118857177
  - ratio: 5.0
    amplitude: 0.00045355275207622337
    phase: -1.6399434475815708
  - ratio: 6.0
    amplitude: 3.215586424656033e-05
    phase: -1.9573019425077807
  - ratio: 7.0
    amplitude: 8.298001749769816e-05
    phase: 0.7345562732425364
  - ratio: 8.0
    amplitude: 1.1178638107766934e-05
    phase: -2.622027505903468
  - ratio: 9.0
    amplitude: 2.649867547997569e-05
    phase: -3.0144522438756653
- name: turn:RShoulderPitch
  offset: 0.0004044748229061224
  neurons:
  - ratio: 1.0
    amplitude: 2.5600418032144117e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0004983259467771221
    phase: -1.6404006420940127
  - ratio: 3.0
    amplitude: 1.7579366153683984e-05
    phase: 1.8677273284842943
  - ratio: 4.0
    amplitude: 8.016804932741689e-05
    phase: -2.8080227505361366
  - ratio: 5.0
    amplitude: 8.427240115499955e-06
    phase: -0.42470491221003287
  - ratio: 6.0
    amplitude: 2.5147403464742706e-05
    phase: -2.1712883368340536
  - ratio: 7.0
    amplitude: 1.8299150290554733e-07
    phase: 1.1653257816966058
  - ratio: 8.0
    amplitude: 9.43298853018523e-06
    phase: -1.5035648764290663
  - ratio: 9.0
    amplitude: 9.402935800440374e-08
    phase: 2.24196753404507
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
  offset: 1.1874480015777823e-18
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
  offset: -0.006470754255569225
  neurons:
  - ratio: 1.0
    amplitude: 0.9911345152008911
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.014335451140460932
    phase: 0.6455954240203552
  - ratio: 3.0
    amplitude: 0.33971355099552186
    phase: -0.9455733758459919
  - ratio: 4.0
    amplitude: 0.016025975898257883
    phase: -2.0999731756070013
  - ratio: 5.0
    amplitude: 0.569404751148914
    phase: 2.093727326335355
  - ratio: 6.0
    amplitude: 0.013014276331643848
    phase: 1.2922369950865726
  - ratio: 7.0
    amplitude: 0.4113222653655058
    phase: -1.4152515245225419
  - ratio: 8.0
    amplitude: 0.006532027922123474
    phase: -1.0687663684454622
  - ratio: 9.0
    amplitude: 0.14357992352491106
    phase: 0.9723454694592925
couplings:
- source: 0
  target: 1
  phase_offset: -1.4845934789331177
  weight: 1.0
- source: 0
  target: 2
  phase_offset: 3.018018704241764
  weight: 1.0
- source: 0
  target: 3
  phase_offset: -1.0749205973599931
  weight: 1.0
- source: 0
  target: 4
  phase_offset: 0.12480498394037359
  weight: 1.0
- source: 0
  target: 5
  phase_offset: 1.6569991746566757
  weight: 1.0
- source: 0
  target: 6
  phase_offset: -1.4845955651306575
  weight: 1.0
- source: 0
  target: 7
  phase_offset: -0.12357108827879196
  weight: 1.0
- source: 0
  target: 8
  phase_offset: 2.0667312900406434
  weight: 1.0
- source: 0
  target: 9
  phase_offset: -3.0168630532834233
  weight: 1.0
- source: 0
  target: 10
  phase_offset: 1.6569970884591356
  weight: 1.0
- source: 0
  target: 11
  phase_offset: -3.141592655089836
  weight: 1.0
- source: 0
  target: 12
  phase_offset: 2.64499936195601
  weight: 1.0
- source: 0
  target: 13
  phase_offset: -3.056734335350516
  weight: 1.0
- source: 0
  target: 14
  phase_offset: -1.1208278499733195
  weight: 1.0
- source: 0
  target: 15
  phase_offset: 0.09424194932123953
  weight: 1.0
- source: 0
  target: 16
  phase_offset: -2.3818274707739535
  weight: 1.0
- source: 0
  target: 17
  phase_offset: 2.766872596652413
  weight: 1.0
- source: 0
  target: 18
  phase_offset: 2.02582251012388
  weight: 1.0
- source: 0
  target: 19
  phase_offset: 1.9251651714279485
  weight: 1.0
- source: 0
  target: 20
  phase_offset: 0.09239408676077968
  weight: 1.0
- source: 0
  target: 21
  phase_offset: -2.3988848243657843
  weight: 1.0
- source: 0
  target: 22
  phase_offset: 2.7627223426779564
  weight: 1.0
- source: 0
  target: 23
  phase_offset: -1.2191490893431665
  weight: 1.0
- source: 0
  target: 24
  phase_offset: -0.49659329163378324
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
  phase_offset: 1.642067361982782
  weight: 1.0
metrics:
  cpg_speed_mps: 0.1601611328161572
  flow_batch_max_diff: 2.6283019869749935e-07
  gait_period_s: 0.84
  planned_speed_mps: 0.16666666666666669
  relative_rms_error: 0.009945908937273358
  replaced_fraction: 0.0
  requested_turn_radius_m: 1.0
  taught_curvature: 0.9821190996946924
  teaching_periods: 6.999968389516635
  trend_ratio: 0.0002394209388225287
