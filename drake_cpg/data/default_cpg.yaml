# drake_cpg learned LCPGNN set (docs/cpg.md)
schema_version: 1
method: two-stage
frequency: 8.267431959913417
oscillator:
  gamma: 8.0
  mu: 1.0
  coupling: 5.0
networks:
- name: LShoulderPitch
  offset: 1.4499984967385104
  neurons:
  - ratio: 1.0
    amplitude: 0.17066133371504436
    phase: 0.0
  - ratio: 2.0
    amplitude: 1.8800936389812877e-06
    phase: 0.0007787751028200396
  - ratio: 3.0
    amplitude: 0.020185169141537826
    phase: 3.14159203247936
  - ratio: 4.0
    amplitude: 2.4871474770298596e-07
    phase: 3.13670668596213
  - ratio: 5.0
    amplitude: 0.0009937648177468811
    phase: 3.141565047878868
  - ratio: 6.0
    amplitude: 1.0816797424469888e-07
    phase: -3.1146325229593668
  - ratio: 7.0
    amplitude: 0.0002234032794333452
    phase: 0.00019105116464523952
  - ratio: 8.0
    amplitude: 3.590469936282771e-08
    phase: -3.079830213532176
  - ratio: 9.0
    amplitude: 0.00019551512659023466
    phase: 0.0002062607188578758
- name: LHipRoll
  offset: 0.0019069928224273785
  neurons:
  - ratio: 1.0
    amplitude: 0.11205157119041878
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0023399635257659547
    phase: 0.002317809822315109
  - ratio: 3.0
    amplitude: 0.003973394850875902
    phase: 3.1398499352994023
  - ratio: 4.0
    amplitude: 0.0003394720812402771
    phase: 0.018503538413764817
  - ratio: 5.0
    amplitude: 0.0008019879162746024
    phase: 0.00339967528124927
  - ratio: 6.0
    amplitude: 6.41778990230049e-05
    phase: 3.0886500472062752
  - ratio: 7.0
    amplitude: 0.0001665476477791463
    phase: 3.1394662905828237
  - ratio: 8.0
    amplitude: 2.0319285765160724e-05
    phase: -0.01833722807002274
  - ratio: 9.0
    amplitude: 4.1468833367160345e-05
    phase: -0.02009550608264781
- name: LHipPitch
  offset: -0.40301906965756734
  neurons:
  - ratio: 1.0
    amplitude: 0.22898965364809556
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.16692549396492914
    phase: 1.4693294955108336
  - ratio: 3.0
    amplitude: 0.05607662082177477
    phase: 2.8021387349292124
  - ratio: 4.0
    amplitude: 0.016282550912479796
    phase: -1.8834660982223652
  - ratio: 5.0
    amplitude: 0.005464057281240109
    phase: -2.427329200288472
  - ratio: 6.0
    amplitude: 0.0040528004443475905
    phase: -1.1177692958040695
  - ratio: 7.0
    amplitude: 0.0016415493997249942
    phase: -1.4694158175145795
  - ratio: 8.0
    amplitude: 0.002255226550753981
    phase: -0.19317503895457735
  - ratio: 9.0
    amplitude: 0.0002681838342312356
    phase: 0.17091902011708723
- name: LKneePitch
  offset: 0.7888236540340635
  neurons:
  - ratio: 1.0
    amplitude: 0.07648524829852471
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.15222490405752825
    phase: -0.2920062489883262
  - ratio: 3.0
    amplitude: 0.0870543337310317
    phase: -0.8937810366119401
  - ratio: 4.0
    amplitude: 0.02432111932735081
    phase: -1.3930888202343852
  - ratio: 5.0
    amplitude: 0.011835543562771536
    phase: 2.908345691681531
  - ratio: 6.0
    amplitude: 0.0055547803427984065
    phase: 1.8920706480962755
  - ratio: 7.0
    amplitude: 0.003563907429972814
    phase: -0.40810783758556846
  - ratio: 8.0
    amplitude: 0.003304804510926938
    phase: -1.2328602591686324
  - ratio: 9.0
    amplitude: 0.0007662953324445524
    phase: 2.585766850813764
- name: LAnklePitch
  offset: -0.38580458437649595
  neurons:
  - ratio: 1.0
    amplitude: 0.20169908968402075
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.11152572245224063
    phase: -1.247571354487692
  - ratio: 3.0
    amplitude: 0.04874930630460673
    phase: -2.5265014652486606
  - ratio: 4.0
    amplitude: 0.013392894922680627
    phase: 1.8366978745529927
  - ratio: 5.0
    amplitude: 0.0064375300477436375
    phase: -0.7443134623098125
  - ratio: 6.0
    amplitude: 0.0015963962839658328
    phase: 2.754155865132865
  - ratio: 7.0
    amplitude: 0.001924195254898645
    phase: -0.6015313138251366
  - ratio: 8.0
    amplitude: 0.001053008158045285
    phase: -2.7675338840004726
  - ratio: 9.0
    amplitude: 0.0005872148523668797
    phase: -0.692545084908675
- name: LAnkleRoll
  offset: -0.00190699282242738
  neurons:
  - ratio: 1.0
    amplitude: 0.11205157119041878
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0023399635257659664
    phase: -3.1392748437674745
  - ratio: 3.0
    amplitude: 0.003973394850875902
    phase: 3.1398499352994027
  - ratio: 4.0
    amplitude: 0.0003394720812402759
    phase: -3.1230891151760285
  - ratio: 5.0
    amplitude: 0.0008019879162746071
    phase: 0.003399675281242654
  - ratio: 6.0
    amplitude: 6.417789902300627e-05
    phase: -0.052942606383577354
  - ratio: 7.0
    amplitude: 0.00016654764777914414
    phase: 3.1394662905828357
  - ratio: 8.0
    amplitude: 2.031928576516171e-05
    phase: 3.123255425519802
  - ratio: 9.0
    amplitude: 4.146883336715932e-05
    phase: -0.020095506082703427
- name: RHipRoll
  offset: -0.0019072427039052804
  neurons:
  - ratio: 1.0
    amplitude: 0.11205157113596945
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0023394602781461543
    phase: -3.1404445514002615
  - ratio: 3.0
    amplitude: 0.003973394724836667
    phase: 3.139880746548306
  - ratio: 4.0
    amplitude: 0.00033998699554833455
    phase: -3.119277382864379
  - ratio: 5.0
    amplitude: 0.0008019888964519805
    phase: 0.0034088758436838554
  - ratio: 6.0
    amplitude: 6.46201435056382e-05
    phase: -0.040090751706008086
  - ratio: 7.0
    amplitude: 0.0001665476983406204
    phase: 3.1394625940669907
  - ratio: 8.0
    amplitude: 2.0772861122766606e-05
    phase: -3.135048189097969
  - ratio: 9.0
    amplitude: 4.1468499876084383e-05
    phase: -0.020140179834097927
- name: RHipPitch
  offset: -0.40302287105478357
  neurons:
  - ratio: 1.0
    amplitude: 0.2289865459901312
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.1669251296210386
    phase: 1.4693301980527331
  - ratio: 3.0
    amplitude: 0.056080600861228055
    phase: 2.802064637335268
  - ratio: 4.0
    amplitude: 0.016282011073310117
    phase: -1.8835427254848314
  - ratio: 5.0
    amplitude: 0.005465213383833172
    phase: -2.427654664121211
  - ratio: 6.0
    amplitude: 0.004052422743973842
    phase: -1.1179521646537052
  - ratio: 7.0
    amplitude: 0.0016417324336502992
    phase: -1.4702650515759212
  - ratio: 8.0
    amplitude: 0.0022548078550306315
    phase: -0.1933431974047316
  - ratio: 9.0
    amplitude: 0.0002674051322682531
    phase: 0.16888484859739195
- name: RKneePitch
  offset: 0.788823888900288
  neurons:
  - ratio: 1.0
    amplitude: 0.07648449419089859
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.15222381430813037
    phase: -0.2918740636637966
  - ratio: 3.0
    amplitude: 0.08705630650886743
    phase: -0.893604039167738
  - ratio: 4.0
    amplitude: 0.024320766873386766
    phase: -1.3929529351650929
  - ratio: 5.0
    amplitude: 0.011836008785955685
    phase: 2.9086331255065816
  - ratio: 6.0
    amplitude: 0.005554135856112537
    phase: 1.8921759953265878
  - ratio: 7.0
    amplitude: 0.0035640670882871634
    phase: -0.4077562995283474
  - ratio: 8.0
    amplitude: 0.003303923518023224
    phase: -1.2325483349367938
  - ratio: 9.0
    amplitude: 0.0007663843361872866
    phase: 2.586084829309077
- name: RAnklePitch
  offset: -0.385801017845504
  neurons:
  - ratio: 1.0
    amplitude: 0.20170130171372747
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.11152557596062071
    phase: -1.2475902650076132
  - ratio: 3.0
    amplitude: 0.04874673438602283
    phase: -2.526572424338396
  - ratio: 4.0
    amplitude: 0.013393632478434383
    phase: 1.8365414815578176
  - ratio: 5.0
    amplitude: 0.006437184011171962
    phase: -0.7441275506749504
  - ratio: 6.0
    amplitude: 0.001596305435101342
    phase: 2.753540693077507
  - ratio: 7.0
    amplitude: 0.0019242505928562053
    phase: -0.6010610881519164
  - ratio: 8.0
    amplitude: 0.0010525341320133563
    phase: -2.7679012503179807
  - ratio: 9.0
    amplitude: 0.0005873283195041017
    phase: -0.6912910776272138
- name: RAnkleRoll
  offset: 0.0019072427039052734
  neurons:
  - ratio: 1.0
    amplitude: 0.11205157113596945
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0023394602781461535
    phase: 0.0011481021895350058
  - ratio: 3.0
    amplitude: 0.003973394724836667
    phase: 3.1398807465483056
  - ratio: 4.0
    amplitude: 0.00033998699554833135
    phase: 0.022315270725416413
  - ratio: 5.0
    amplitude: 0.0008019888964519827
    phase: 0.0034088758436807923
  - ratio: 6.0
    amplitude: 6.46201435056379e-05
    phase: 3.1015019018838292
  - ratio: 7.0
    amplitude: 0.0001665476983406204
    phase: 3.1394625940669867
  - ratio: 8.0
    amplitude: 2.0772861122769385e-05
    phase: 0.006544464491714798
  - ratio: 9.0
    amplitude: 4.146849987608046e-05
    phase: -0.02014017983409315
- name: RShoulderPitch
  offset: 1.4500015029586355
  neurons:
  - ratio: 1.0
    amplitude: 0.17066133422489305
    phase: 0.0
  - ratio: 2.0
    amplitude: 1.880432070323603e-06
    phase: -3.1409813139731835
  - ratio: 3.0
    amplitude: 0.02018516893560439
    phase: 3.1415920517970437
  - ratio: 4.0
    amplitude: 2.48592877365035e-07
    phase: -0.0037843653014034044
  - ratio: 5.0
    amplitude: 0.000993764751446022
    phase: 3.1415652911501346
  - ratio: 6.0
    amplitude: 1.081432398645474e-07
    phase: 0.028792241985662034
  - ratio: 7.0
    amplitude: 0.00022340328542105913
    phase: 0.0001903373197464233
  - ratio: 8.0
    amplitude: 3.59213039436672e-08
    phase: 0.06527591645020338
  - ratio: 9.0
    amplitude: 0.00019551511345410722
    phase: 0.00020578777717518984
- name: turn:LShoulderPitch
  offset: -0.000802779506818789
  neurons:
  - ratio: 1.0
    amplitude: 4.780774950649179e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0010252090769107085
    phase: 1.8258868260331307
  - ratio: 3.0
    amplitude: 1.6902349457852526e-05
    phase: 2.0300408639601746
  - ratio: 4.0
    amplitude: 0.00019610083464540942
    phase: 0.9022517520211496
  - ratio: 5.0
    amplitude: 1.8360625366454358e-05
    phase: 1.0217601814046113
  - ratio: 6.0
    amplitude: 6.154075651124663e-05
    phase: 1.8059403781247958
  - ratio: 7.0
    amplitude: 1.1005447056404625e-05
    phase: 1.9607677488529525
  - ratio: 8.0
    amplitude: 2.500036253680377e-05
    phase: 2.522279109012275
  - ratio: 9.0
    amplitude: 1.040714127529189e-05
    phase: 2.486529017791157
- name: turn:LHipYawPitch
  offset: 6.575939065269404e-06
  neurons:
  - ratio: 1.0
    amplitude: 0.054414271406289
    phase: 0.0
  - ratio: 2.0
    amplitude: 6.540400376891584e-05
    phase: 0.9249485562768898
  - ratio: 3.0
    amplitude: 0.004315778655440808
    phase: 3.1413432918182482
  - ratio: 4.0
    amplitude: 0.00010566003942567063
    phase: 1.3632198559512534
  - ratio: 5.0
    amplitude: 0.0005204481768802378
    phase: -3.1392945492252897
  - ratio: 6.0
    amplitude: 2.768839240482874e-05
    phase: -2.0743757003132837
  - ratio: 7.0
    amplitude: 9.841197855822152e-05
    phase: 3.1382781281058376
  - ratio: 8.0
    amplitude: 2.325144685905431e-06
    phase: -2.496364671531521
  - ratio: 9.0
    amplitude: 1.9321618873343573e-05
    phase: 3.141198605510648
- name: turn:LHipRoll
  offset: -0.006152163542229035
  neurons:
  - ratio: 1.0
    amplitude: 0.002000935235996305
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.005512339284575707
    phase: -0.3283431818668414
  - ratio: 3.0
    amplitude: 0.0042051199957724395
    phase: -0.8360580003622834
  - ratio: 4.0
    amplitude: 0.00187024202298223
    phase: -1.1142868401592951
  - ratio: 5.0
    amplitude: 0.0005925653121146677
    phase: -1.5094679602299463
  - ratio: 6.0
    amplitude: 5.338941380809492e-05
    phase: -1.7404894779196687
  - ratio: 7.0
    amplitude: 8.351216073487369e-05
    phase: 0.8554063775833967
  - ratio: 8.0
    amplitude: 3.726175987380526e-05
    phase: 0.5963438550772773
  - ratio: 9.0
    amplitude: 1.5812677131256143e-05
    phase: -2.647049892189188
- name: turn:LHipPitch
  offset: -0.0009098123488665133
  neurons:
  - ratio: 1.0
    amplitude: 0.04789994831530232
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.004357002528726918
    phase: 2.6004021536188997
  - ratio: 3.0
    amplitude: 0.004323292274846221
    phase: 2.415763611499763
  - ratio: 4.0
    amplitude: 0.0010761571933638986
    phase: -0.7705319006614515
  - ratio: 5.0
    amplitude: 0.0006806563838187686
    phase: -3.049798315188803
  - ratio: 6.0
    amplitude: 0.0001872451409252294
    phase: -0.4363487660972978
  - ratio: 7.0
    amplitude: 0.0002303149917174366
    phase: 3.0937010688077478
  - ratio: 8.0
    amplitude: 9.333000490951865e-05
    phase: 0.43263767118909646
  - ratio: 9.0
    amplitude: 6.209517195899886e-05
    phase: -2.5627304851660884
- name: turn:LKneePitch
  offset: 0.0038198483801921887
  neurons:
  - ratio: 1.0
    amplitude: 0.005036090315265785
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.004987309745285704
    phase: -2.1135458566876837
  - ratio: 3.0
    amplitude: 0.004047365807134637
    phase: -1.5196514525405818
  - ratio: 4.0
    amplitude: 0.0020471506478633287
    phase: -1.47855995504661
  - ratio: 5.0
    amplitude: 0.0005662927129401563
    phase: -1.2696604599584185
  - ratio: 6.0
    amplitude: 0.0003471387514803056
    phase: -2.8025553138201436
  - ratio: 7.0
    amplitude: 0.00028697149739655007
    phase: 3.076238715859851
  - ratio: 8.0
    amplitude: 0.00014483702901118146
    phase: 2.8117366652903235
  - ratio: 9.0
    amplitude: 7.98065097482958e-05
    phase: 1.6966346248256052
- name: turn:LAnklePitch
  offset: -0.0029144902843529588
  neurons:
  - ratio: 1.0
    amplitude: 0.00751762942241029
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0012851338534049014
    phase: -1.334494095689523
  - ratio: 3.0
    amplitude: 0.0018250540726631732
    phase: -0.8978601802793482
  - ratio: 4.0
    amplitude: 0.0010923356749749122
    phase: 1.0737026508585061
  - ratio: 5.0
    amplitude: 0.00024869336833635217
    phase: 2.98761779952068
  - ratio: 6.0
    amplitude: 0.00016042546222741794
    phase: 3.012377151950564
  - ratio: 7.0
    amplitude: 0.00012757111877309942
    phase: -2.111450337175664
  - ratio: 8.0
    amplitude: 5.6982834862533534e-05
    phase: -0.6589048773890155
  - ratio: 9.0
    amplitude: 3.561623615888011e-05
    phase: -1.037144352115198
- name: turn:LAnkleRoll
  offset: 0.006522178865868284
  neurons:
  - ratio: 1.0
    amplitude: 0.0019760526157955776
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0058196367186542424
    phase: 2.805377310054171
  - ratio: 3.0
    amplitude: 0.004228180229481305
    phase: -0.8422475591774432
  - ratio: 4.0
    amplitude: 0.0019319643474213434
    phase: 2.0290575171933054
  - ratio: 5.0
    amplitude: 0.0005941485286236829
    phase: -1.5203524426290762
  - ratio: 6.0
    amplitude: 4.8965014413858897e-05
    phase: 1.3213373198034994
  - ratio: 7.0
    amplitude: 8.3870874137476e-05
    phase: 0.8412946761668968
  - ratio: 8.0
    amplitude: 3.66921749811545e-05
    phase: -2.5894686741749005
  - ratio: 9.0
    amplitude: 1.5846924601015638e-05
    phase: -2.6676519415469033
- name: turn:RHipRoll
  offset: -0.006741530770750984
  neurons:
  - ratio: 1.0
    amplitude: 0.002401241549057414
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.006560244706022843
    phase: -0.18069174698305157
  - ratio: 3.0
    amplitude: 0.0044406352318109065
    phase: -0.5880561799636304
  - ratio: 4.0
    amplitude: 0.002131961251921557
    phase: -0.7622575957175488
  - ratio: 5.0
    amplitude: 0.0006430490560031599
    phase: -1.0725897071972195
  - ratio: 6.0
    amplitude: 4.863342937819322e-05
    phase: -1.3476832860566783
  - ratio: 7.0
    amplitude: 8.6731749538769e-05
    phase: 1.4322455749345715
  - ratio: 8.0
    amplitude: 3.7387251019651496e-05
    phase: 1.1769751091288192
  - ratio: 9.0
    amplitude: 1.6504541013998483e-05
    phase: -1.9238438769111315
- name: turn:RHipPitch
  offset: 0.000884401257094746
  neurons:
  - ratio: 1.0
    amplitude: 0.04745088289990744
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.004502340397068121
    phase: -0.5830708280301622
  - ratio: 3.0
    amplitude: 0.004335269445964607
    phase: 2.429224074258178
  - ratio: 4.0
    amplitude: 0.0009597129329997715
    phase: 2.6182747658479784
  - ratio: 5.0
    amplitude: 0.0006248057833791878
    phase: -3.052833449799484
  - ratio: 6.0
    amplitude: 0.0002222248522566809
    phase: 2.29957799584444
  - ratio: 7.0
    amplitude: 0.00024665066361575914
    phase: 3.077650829552971
  - ratio: 8.0
    amplitude: 9.349846890457048e-05
    phase: -2.7602774756923694
  - ratio: 9.0
    amplitude: 6.776668395947135e-05
    phase: -2.6088773805574594
- name: turn:RKneePitch
  offset: -0.004079822710092402
  neurons:
  - ratio: 1.0
    amplitude: 0.004802920956521398
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.005295205917652766
    phase: 1.02165144870854
  - ratio: 3.0
    amplitude: 0.004109201138701099
    phase: -1.5432531446950455
  - ratio: 4.0
    amplitude: 0.0020750236089652732
    phase: 1.6578240520134206
  - ratio: 5.0
    amplitude: 0.0005705417958077645
    phase: -1.3745604814384316
  - ratio: 6.0
    amplitude: 0.00039290472533100296
    phase: 0.2874177738070815
  - ratio: 7.0
    amplitude: 0.0003130213494659267
    phase: 3.0634318111940497
  - ratio: 8.0
    amplitude: 0.0001563586236512875
    phase: -0.3853349881005926
  - ratio: 9.0
    amplitude: 9.162578571195641e-05
    phase: 1.67942338995396
- name: turn:RAnklePitch
  offset: 0.00319103920177715
  neurons:
  - ratio: 1.0
    amplitude: 0.007181124645952472
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0015032677754134804
    phase: 1.7823939540434115
  - ratio: 3.0
    amplitude: 0.001984410380842655
    phase: -0.8880162612769966
  - ratio: 4.0
    amplitude: 0.0012434122208136891
    phase: -2.091135125994187
  - ratio: 5.0
    amplitude: 0.00032432668211041394
    phase: 2.8581607037783305
  - ratio: 6.0
    amplitude: 0.00018499189420634394
    phase: 0.09527904115960767
  - ratio: 7.0
    amplitude: 0.00013592643712029853
    phase: -2.042191682815104
  - ratio: 8.0
    amplitude: 6.47291162113457e-05
    phase: 2.4528496170694227
  - ratio: 9.0
    amplitude: 4.016369625573019e-05
    phase: -0.8773807054250601
- name: turn:RAnkleRoll
  offset: 0.0063647617156355205
  neurons:
  - ratio: 1.0
    amplitude: 0.0024258685427849614
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.006245290372783046
    phase: 2.96399465787081
  - ratio: 3.0
    amplitude: 0.004419952171405488
    phase: -0.5868836984188406
  - ratio: 4.0
    amplitude: 0.0020698975960824206
    phase: 2.3721138416512457
  - ratio: 5.0
    amplitude: 0.0006405615801380835
    phase: -1.070595699939551
  - ratio: 6.0
    amplitude: 5.361490212612175e-05
    phase: 1.8770214141139545
  - ratio: 7.0
    amplitude: 8.683565669678422e-05
    phase: 1.437698059382593
  - ratio: 8.0
    amplitude: 3.7797899547138415e-05
    phase: -1.9334657824916062
  - ratio: 9.0
    amplitude: 1.649217800938802e-05
    phase: -1.9181926039530848
- name: turn:RShoulderPitch
  offset: 0.000802779506818789
  neurons:
  - ratio: 1.0
    amplitude: 4.780774950649179e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0010252090769107085
    phase: -1.3157058275566624
  - ratio: 3.0
    amplitude: 1.6902349457852526e-05
    phase: 2.030040863960175
  - ratio: 4.0
    amplitude: 0.00019610083464540942
    phase: -2.239340901568643
  - ratio: 5.0
    amplitude: 1.8360625366454358e-05
    phase: 1.021760181404611
  - ratio: 6.0
    amplitude: 6.154075651124663e-05
    phase: -1.335652275464999
  - ratio: 7.0
    amplitude: 1.1005447056404625e-05
    phase: 1.9607677488529531
  - ratio: 8.0
    amplitude: 2.5000362536803774e-05
    phase: -0.6193135445775168
  - ratio: 9.0
    amplitude: 1.0407141275291892e-05
    phase: 2.486529017791156
- name: load_balance
  offset: -0.002554354124643646
  neurons:
  - ratio: 1.0
    amplitude: 0.9652139698071585
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.004971004072869689
    phase: -1.3519813709754493
  - ratio: 3.0
    amplitude: 0.4425071233872495
    phase: -1.1967635602799687
  - ratio: 4.0
    amplitude: 0.004515599430830758
    phase: 0.423086509028152
  - ratio: 5.0
    amplitude: 0.6351332818371583
    phase: 1.674615393104132
  - ratio: 6.0
    amplitude: 0.003838570250836309
    phase: 2.129443533999471
  - ratio: 7.0
    amplitude: 0.3857996257840298
    phase: -2.053827197078316
  - ratio: 8.0
    amplitude: 0.0032550557650540732
    phase: -2.5585305807695273
  - ratio: 9.0
    amplitude: 0.12711566228653257
    phase: -0.7458410762840969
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
  offset: -2.618678920663916e-19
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
  phase_offset: -1.3993145986042674
  weight: 1.0
- source: 0
  target: 2
  phase_offset: 2.971653841453653
  weight: 1.0
- source: 0
  target: 3
  phase_offset: -1.214186779980575
  weight: 1.0
- source: 0
  target: 4
  phase_offset: 0.16407775971016295
  weight: 1.0
- source: 0
  target: 5
  phase_offset: 1.7422780549855257
  weight: 1.0
- source: 0
  target: 6
  phase_offset: -1.3993155477117198
  weight: 1.0
- source: 0
  target: 7
  phase_offset: -0.1699584831099961
  weight: 1.0
- source: 0
  target: 8
  phase_offset: 1.927319551232067
  weight: 1.0
- source: 0
  target: 9
  phase_offset: -2.977528348183016
  weight: 1.0
- source: 0
  target: 10
  phase_offset: 1.7422771058780733
  weight: 1.0
- source: 0
  target: 11
  phase_offset: -3.1415926549239304
  weight: 1.0
- source: 0
  target: 12
  phase_offset: 2.509864547246059
  weight: 1.0
- source: 0
  target: 13
  phase_offset: -2.971904579988105
  weight: 1.0
- source: 0
  target: 14
  phase_offset: -1.210583449591531
  weight: 1.0
- source: 0
  target: 15
  phase_offset: 0.16342795279184616
  weight: 1.0
- source: 0
  target: 16
  phase_offset: -2.076072823084239
  weight: 1.0
- source: 0
  target: 17
  phase_offset: 2.7132571604181215
  weight: 1.0
- source: 0
  target: 18
  phase_offset: 1.933533544247594
  weight: 1.0
- source: 0
  target: 19
  phase_offset: 1.8446578310033581
  weight: 1.0
- source: 0
  target: 20
  phase_offset: 0.1626071478676163
  weight: 1.0
- source: 0
  target: 21
  phase_offset: -2.0757024256099217
  weight: 1.0
- source: 0
  target: 22
  phase_offset: 2.7060793698346384
  weight: 1.0
- source: 0
  target: 23
  phase_offset: -1.2978011498193789
  weight: 1.0
- source: 0
  target: 24
  phase_offset: -0.6317281063437344
  weight: 1.0
- source: 0
  target: 25
  phase_offset: 1.8193003804796972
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
  phase_offset: 0.0
  weight: 1.0
metrics:
  cpg_speed_mps: 0.17150096927775138
  flow_batch_max_diff: 7.1686840683593545e-06
  gait_period_s: 0.76
  relative_rms_error: 0.2762607927742829
  requested_turn_radius_m: 1.0
  taught_curvature: 0.8760201279491322
  teacher_speed_mps: 0.18178264312835804
  teaching_periods: 7.010006898766421
