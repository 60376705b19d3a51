# drake_cpg learned LCPGNN set (docs/cpg.md)
schema_version: 1
method: two-stage
frequency: 7.480241428907325
oscillator:
  gamma: 8.0
  mu: 1.0
  coupling: 5.0
networks:
- name: LShoulderPitch
  offset: 1.4499935855127943
  neurons:
  - ratio: 1.0
    amplitude: 0.1679646550596168
    phase: 0.0
  - ratio: 2.0
    amplitude: 5.782332246186074e-06
    phase: -0.22806133340196483
  - ratio: 3.0
    amplitude: 0.016600634582888282
    phase: -3.1414942396032113
  - ratio: 4.0
    amplitude: 8.70616264816764e-07
    phase: -2.3440103531894616
  - ratio: 5.0
    amplitude: 0.0014517289386790197
    phase: -3.1411722381463747
  - ratio: 6.0
    amplitude: 6.902225994611634e-07
    phase: -2.4930678309361203
  - ratio: 7.0
    amplitude: 0.00010078722589055265
    phase: -3.138090277331908
  - ratio: 8.0
    amplitude: 5.004389833396665e-07
    phase: -2.517699476465391
  - ratio: 9.0
    amplitude: 6.269406338931307e-05
    phase: -0.003928221832289913
- name: LHipRoll
  offset: -0.011533106124185167
  neurons:
  - ratio: 1.0
    amplitude: 0.1174678065449374
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002150201856921294
    phase: -0.026591025357519005
  - ratio: 3.0
    amplitude: 0.004776146802082437
    phase: 3.1335069349973033
  - ratio: 4.0
    amplitude: 0.0003291716919573992
    phase: -0.03727464704917718
  - ratio: 5.0
    amplitude: 0.0010264598498842196
    phase: -0.002438437033973418
  - ratio: 6.0
    amplitude: 5.781047070387363e-05
    phase: 3.0798333813797547
  - ratio: 7.0
    amplitude: 0.00023465981705390483
    phase: 3.1313737997221565
  - ratio: 8.0
    amplitude: 1.4955126031626224e-05
    phase: -0.03762238332266193
  - ratio: 9.0
    amplitude: 5.99601487999232e-05
    phase: -0.03092027653106526
- name: LHipPitch
  offset: -0.3875472708174863
  neurons:
  - ratio: 1.0
    amplitude: 0.22787512510335461
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.160970380534792
    phase: 1.4692146082142312
  - ratio: 3.0
    amplitude: 0.051705461374248717
    phase: 2.7278742668084583
  - ratio: 4.0
    amplitude: 0.012618717480142172
    phase: -2.019040692095435
  - ratio: 5.0
    amplitude: 0.005687993072879947
    phase: -2.941081832827224
  - ratio: 6.0
    amplitude: 0.004185239814418029
    phase: -1.5368792687298758
  - ratio: 7.0
    amplitude: 0.0014592745000734694
    phase: -1.9289518625469164
  - ratio: 8.0
    amplitude: 0.002126486365316002
    phase: -0.6762455074532941
  - ratio: 9.0
    amplitude: 0.0002417656539400551
    phase: -0.5322360208593889
- name: LKneePitch
  offset: 0.7855208487207528
  neurons:
  - ratio: 1.0
    amplitude: 0.08944103736310649
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.15290524682596496
    phase: -0.34103402674668937
  - ratio: 3.0
    amplitude: 0.08838003712550217
    phase: -0.946199313537534
  - ratio: 4.0
    amplitude: 0.021192555248884037
    phase: -1.369714137046951
  - ratio: 5.0
    amplitude: 0.01071272376097985
    phase: 2.2922427467879274
  - ratio: 6.0
    amplitude: 0.006944388659362816
    phase: 1.4574432806830735
  - ratio: 7.0
    amplitude: 0.002647778499840174
    phase: -0.8996843612563803
  - ratio: 8.0
    amplitude: 0.003267253914231827
    phase: -1.9140876866807646
  - ratio: 9.0
    amplitude: 0.0007447370599907124
    phase: 2.3661970556997076
- name: LAnklePitch
  offset: -0.3979735779032653
  neurons:
  - ratio: 1.0
    amplitude: 0.19802469981982726
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.11436547244792653
    phase: -1.3385429550070973
  - ratio: 3.0
    amplitude: 0.04982400230717703
    phase: -2.641794579987999
  - ratio: 4.0
    amplitude: 0.010384249159661726
    phase: 1.8631168165494827
  - ratio: 5.0
    amplitude: 0.00503668522198635
    phase: -1.702656119429716
  - ratio: 6.0
    amplitude: 0.002802163975726118
    phase: 2.122431594133909
  - ratio: 7.0
    amplitude: 0.0011922431980875732
    phase: -1.4774835767524592
  - ratio: 8.0
    amplitude: 0.0011805078314956572
    phase: 2.0864659732544126
  - ratio: 9.0
    amplitude: 0.0005074324257484976
    phase: -1.2202581001860109
- name: LAnkleRoll
  offset: 0.011533106124185163
  neurons:
  - ratio: 1.0
    amplitude: 0.1174678065449374
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002150201856921302
    phase: 3.1150016282322732
  - ratio: 3.0
    amplitude: 0.004776146802082429
    phase: 3.133506934997303
  - ratio: 4.0
    amplitude: 0.0003291716919573984
    phase: 3.104318006540613
  - ratio: 5.0
    amplitude: 0.0010264598498842168
    phase: -0.00243843703397204
  - ratio: 6.0
    amplitude: 5.7810470703870694e-05
    phase: -0.061759272210064116
  - ratio: 7.0
    amplitude: 0.0002346598170539034
    phase: 3.1313737997221733
  - ratio: 8.0
    amplitude: 1.4955126031627802e-05
    phase: 3.103970270267106
  - ratio: 9.0
    amplitude: 5.996014879992391e-05
    phase: -0.030920276531026733
- name: RHipRoll
  offset: 0.011531187856818212
  neurons:
  - ratio: 1.0
    amplitude: 0.11746781542384385
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002147114881826707
    phase: 3.110213370310353
  - ratio: 3.0
    amplitude: 0.004776163670464295
    phase: 3.1335907585971974
  - ratio: 4.0
    amplitude: 0.0003321580100210573
    phase: 3.118300351768063
  - ratio: 5.0
    amplitude: 0.001026461722133947
    phase: -0.0024269010262998555
  - ratio: 6.0
    amplitude: 6.0587725460538946e-05
    phase: -0.018879260450972234
  - ratio: 7.0
    amplitude: 0.00023466160249323946
    phase: 3.131348372983593
  - ratio: 8.0
    amplitude: 1.7402831664923768e-05
    phase: -3.123043243368278
  - ratio: 9.0
    amplitude: 5.995867356704384e-05
    phase: -0.03119433230693551
- name: RHipPitch
  offset: -0.3875747846149155
  neurons:
  - ratio: 1.0
    amplitude: 0.2278749805390006
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.16095177171926095
    phase: 1.469036322707243
  - ratio: 3.0
    amplitude: 0.05172115172244868
    phase: 2.7272360256598334
  - ratio: 4.0
    amplitude: 0.012621936345758696
    phase: -2.019141302137281
  - ratio: 5.0
    amplitude: 0.0056933496182277775
    phase: -2.943254526741916
  - ratio: 6.0
    amplitude: 0.004188353569716064
    phase: -1.5370441063505167
  - ratio: 7.0
    amplitude: 0.0014574034945272097
    phase: -1.9345482151609512
  - ratio: 8.0
    amplitude: 0.0021292337227232223
    phase: -0.6771659771399126
  - ratio: 9.0
    amplitude: 0.0002370693462596888
    phase: -0.5355059043147123
- name: RKneePitch
  offset: 0.7855427869630667
  neurons:
  - ratio: 1.0
    amplitude: 0.08942065639962544
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.15288753532564697
    phase: -0.3413426393979166
  - ratio: 3.0
    amplitude: 0.08839542283466625
    phase: -0.9465623044453115
  - ratio: 4.0
    amplitude: 0.021192905426878537
    phase: -1.3699326991481537
  - ratio: 5.0
    amplitude: 0.010715879938941781
    phase: 2.2912219767044086
  - ratio: 6.0
    amplitude: 0.006947508876209625
    phase: 1.4571092421071943
  - ratio: 7.0
    amplitude: 0.00264646244246209
    phase: -0.902123396002716
  - ratio: 8.0
    amplitude: 0.0032701523933832484
    phase: -1.9149465327653874
  - ratio: 9.0
    amplitude: 0.0007421291035310813
    phase: 2.363585952452728
- name: RAnklePitch
  offset: -0.39796800234815205
  neurons:
  - ratio: 1.0
    amplitude: 0.19802750597203914
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.11437198255441974
    phase: -1.3385730113488015
  - ratio: 3.0
    amplitude: 0.04981736899028395
    phase: -2.6418324034327108
  - ratio: 4.0
    amplitude: 0.010383493682079817
    phase: 1.8629775468950664
  - ratio: 5.0
    amplitude: 0.0050351258390242135
    phase: -1.7018305148088124
  - ratio: 6.0
    amplitude: 0.00280239511552626
    phase: 2.1223240681571016
  - ratio: 7.0
    amplitude: 0.0011932927107019236
    phase: -1.4755200113826497
  - ratio: 8.0
    amplitude: 0.0011807110965499131
    phase: 2.0862375214674733
  - ratio: 9.0
    amplitude: 0.0005093668019157675
    phase: -1.2199406512439745
- name: RAnkleRoll
  offset: -0.011531187856818214
  neurons:
  - ratio: 1.0
    amplitude: 0.11746781542384384
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0021471148818267235
    phase: -0.0313792832794346
  - ratio: 3.0
    amplitude: 0.004776163670464283
    phase: 3.1335907585971996
  - ratio: 4.0
    amplitude: 0.00033215801002105694
    phase: -0.023292301821752768
  - ratio: 5.0
    amplitude: 0.0010264617221339466
    phase: -0.002426901026307359
  - ratio: 6.0
    amplitude: 6.0587725460537185e-05
    phase: 3.122713393138803
  - ratio: 7.0
    amplitude: 0.00023466160249323718
    phase: 3.131348372983615
  - ratio: 8.0
    amplitude: 1.740283166491564e-05
    phase: 0.018549410221404154
  - ratio: 9.0
    amplitude: 5.995867356704684e-05
    phase: -0.03119433230685968
- name: RShoulderPitch
  offset: 1.450006414222869
  neurons:
  - ratio: 1.0
    amplitude: 0.1679646554843153
    phase: 0.0
  - ratio: 2.0
    amplitude: 5.782632510487976e-06
    phase: 2.9134808887043238
  - ratio: 3.0
    amplitude: 0.016600634518599222
    phase: -3.1414942148386875
  - ratio: 4.0
    amplitude: 8.708408889823098e-07
    phase: 0.7977728068894616
  - ratio: 5.0
    amplitude: 0.001451729033798469
    phase: -3.141172087539368
  - ratio: 6.0
    amplitude: 6.904048963100934e-07
    phase: 0.6485839919898375
  - ratio: 7.0
    amplitude: 0.0001007873500962136
    phase: -3.138089415620777
  - ratio: 8.0
    amplitude: 5.005537019366486e-07
    phase: 0.6238319999315028
  - ratio: 9.0
    amplitude: 6.269397462241691e-05
    phase: -0.003928437448128632
- name: turn:LShoulderPitch
  offset: -0.00038428512935234903
  neurons:
  - ratio: 1.0
    amplitude: 2.552469855343729e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0004733802039832987
    phase: 1.5023068192306284
  - ratio: 3.0
    amplitude: 1.7555261410638352e-05
    phase: 1.8734353851325598
  - ratio: 4.0
    amplitude: 7.609956927122648e-05
    phase: 0.3351704280866082
  - ratio: 5.0
    amplitude: 8.415780083514023e-06
    phase: -0.4312685444081405
  - ratio: 6.0
    amplitude: 2.382690180390005e-05
    phase: 0.9726599907311317
  - ratio: 7.0
    amplitude: 1.106810909221399e-07
    phase: 1.0061364109012103
  - ratio: 8.0
    amplitude: 8.896640815078082e-06
    phase: 1.6422421699504754
  - ratio: 9.0
    amplitude: 4.0600061559193744e-08
    phase: 3.140973870590064
- name: turn:LHipYawPitch
  offset: 2.0163777182984892e-05
  neurons:
  - ratio: 1.0
    amplitude: 0.05515781459818091
    phase: 0.0
  - ratio: 2.0
    amplitude: 6.328495975197657e-05
    phase: 1.0335360908218687
  - ratio: 3.0
    amplitude: 0.004385382466665791
    phase: -3.1412983391400577
  - ratio: 4.0
    amplitude: 0.00011151884031623742
    phase: 1.4763950700786093
  - ratio: 5.0
    amplitude: 0.0005284064446647622
    phase: -3.141151507809055
  - ratio: 6.0
    amplitude: 2.4434828683865577e-05
    phase: -1.833590550995315
  - ratio: 7.0
    amplitude: 0.00010000009464381537
    phase: 3.1409881310538053
  - ratio: 8.0
    amplitude: 2.871598417750085e-06
    phase: -2.0803904348142597
  - ratio: 9.0
    amplitude: 1.9638160959497254e-05
    phase: -3.1408504760702747
- name: turn:LHipRoll
  offset: -0.004910110888322257
  neurons:
  - ratio: 1.0
    amplitude: 0.0021377382757098874
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.005775026177616772
    phase: -0.5527929913334275
  - ratio: 3.0
    amplitude: 0.0041932294562830675
    phase: -1.1951134963206071
  - ratio: 4.0
    amplitude: 0.0017404161187078938
    phase: -1.571275702148162
  - ratio: 5.0
    amplitude: 0.0004538631404415752
    phase: -2.0722682369970915
  - ratio: 6.0
    amplitude: 1.2518359206759441e-05
    phase: 0.7731230060113867
  - ratio: 7.0
    amplitude: 7.916525153499336e-05
    phase: 0.10746489084820052
  - ratio: 8.0
    amplitude: 1.5143732898639715e-05
    phase: -0.1040252028612543
  - ratio: 9.0
    amplitude: 2.4960498034032487e-05
    phase: 2.462902559670356
- name: turn:LHipPitch
  offset: -0.0010232596423624116
  neurons:
  - ratio: 1.0
    amplitude: 0.048484447488743816
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.003585960573624482
    phase: 2.5330012933238675
  - ratio: 3.0
    amplitude: 0.004397584179405553
    phase: 2.5502552332043917
  - ratio: 4.0
    amplitude: 0.0007704624385680964
    phase: -0.7146954368335564
  - ratio: 5.0
    amplitude: 0.0005627068499774277
    phase: 2.9949498486999078
  - ratio: 6.0
    amplitude: 0.00020557112042543881
    phase: -0.4387628099082588
  - ratio: 7.0
    amplitude: 0.0001997679895884163
    phase: 3.1204951623012644
  - ratio: 8.0
    amplitude: 7.41818173181593e-05
    phase: 0.21201391464342945
  - ratio: 9.0
    amplitude: 5.8756532797278435e-05
    phase: -2.661113915359236
- name: turn:LKneePitch
  offset: 0.002965681932888926
  neurons:
  - ratio: 1.0
    amplitude: 0.0049005479909996295
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.004788225968659941
    phase: -1.482106852074334
  - ratio: 3.0
    amplitude: 0.0036405810792796926
    phase: -0.5777540427721564
  - ratio: 4.0
    amplitude: 0.0015112750844091815
    phase: -0.3467697251897986
  - ratio: 5.0
    amplitude: 0.0002786013153423871
    phase: -0.49001054363996893
  - ratio: 6.0
    amplitude: 0.00039827345426091647
    phase: -1.3612049895696114
  - ratio: 7.0
    amplitude: 0.00020230727259614868
    phase: -1.38533398094986
  - ratio: 8.0
    amplitude: 0.0001171220434476642
    phase: -2.062686555954664
  - ratio: 9.0
    amplitude: 8.851386663143825e-05
    phase: -2.3305372047434227
- name: turn:LAnklePitch
  offset: -0.0019560448480130227
  neurons:
  - ratio: 1.0
    amplitude: 0.006144261312353732
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0022557571861628266
    phase: -1.625092233952669
  - ratio: 3.0
    amplitude: 0.0016040203878087203
    phase: -0.9274711881354454
  - ratio: 4.0
    amplitude: 0.0008002901736490752
    phase: 0.7714195847596188
  - ratio: 5.0
    amplitude: 8.096185988952493e-05
    phase: 1.9840298555984865
  - ratio: 6.0
    amplitude: 0.0001910836644202594
    phase: 2.1549002762363516
  - ratio: 7.0
    amplitude: 7.745857153699053e-05
    phase: -2.8336852424693744
  - ratio: 8.0
    amplitude: 4.4786706643447425e-05
    phase: -2.7195133698543783
  - ratio: 9.0
    amplitude: 4.153001618779856e-05
    phase: -1.9090246135695947
- name: turn:LAnkleRoll
  offset: 0.0052855473665383455
  neurons:
  - ratio: 1.0
    amplitude: 0.0021121244467072775
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.006083580532622011
    phase: 2.57141644622073
  - ratio: 3.0
    amplitude: 0.004218925824364402
    phase: -1.208322268407653
  - ratio: 4.0
    amplitude: 0.0018065079181784464
    phase: 1.5574430760762348
  - ratio: 5.0
    amplitude: 0.0004556300092170685
    phase: -2.094283373253063
  - ratio: 6.0
    amplitude: 1.8005798724573597e-05
    phase: -2.3221096625791335
  - ratio: 7.0
    amplitude: 7.957435403346832e-05
    phase: 0.07715485895069968
  - ratio: 8.0
    amplitude: 1.416919550155703e-05
    phase: 2.971226554376428
  - ratio: 9.0
    amplitude: 2.5009587924304073e-05
    phase: 2.4220159039429356
- name: turn:RHipRoll
  offset: -0.00550842654021566
  neurons:
  - ratio: 1.0
    amplitude: 0.002515162917236481
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.006800632974775864
    phase: -0.40280331147265236
  - ratio: 3.0
    amplitude: 0.004402372124196701
    phase: -0.9282073744730519
  - ratio: 4.0
    amplitude: 0.001984651819731207
    phase: -1.2079027507136624
  - ratio: 5.0
    amplitude: 0.0004884118221879188
    phase: -1.6053794467631188
  - ratio: 6.0
    amplitude: 2.5556450267656382e-05
    phase: 1.3402122089183082
  - ratio: 7.0
    amplitude: 8.179668549319404e-05
    phase: 0.7375331136076224
  - ratio: 8.0
    amplitude: 1.207600897242209e-05
    phase: 0.4830455568506132
  - ratio: 9.0
    amplitude: 2.6547849250112123e-05
    phase: -3.0152373304121833
- name: turn:RHipPitch
  offset: 0.0009333504261169398
  neurons:
  - ratio: 1.0
    amplitude: 0.048120426164873886
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0037195773508596377
    phase: -0.6404772502709671
  - ratio: 3.0
    amplitude: 0.004443582937344166
    phase: 2.569952302633526
  - ratio: 4.0
    amplitude: 0.0006541567537167129
    phase: 2.828145494888215
  - ratio: 5.0
    amplitude: 0.0005117358239487183
    phase: 2.952854012959763
  - ratio: 6.0
    amplitude: 0.00024295562493822735
    phase: 2.411519332360818
  - ratio: 7.0
    amplitude: 0.0002086464583917038
    phase: 3.119693867896295
  - ratio: 8.0
    amplitude: 7.475391324691362e-05
    phase: -3.038152180110041
  - ratio: 9.0
    amplitude: 6.413183158185226e-05
    phase: -2.667149317742822
- name: turn:RKneePitch
  offset: -0.0031549015691892082
  neurons:
  - ratio: 1.0
    amplitude: 0.0047268858812655155
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.005037175423232097
    phase: 1.6699377679410907
  - ratio: 3.0
    amplitude: 0.0036486784727786216
    phase: -0.5712794275099784
  - ratio: 4.0
    amplitude: 0.0015080976912526737
    phase: 2.8246984344329102
  - ratio: 5.0
    amplitude: 0.0003102813572986034
    phase: -0.6092570406506295
  - ratio: 6.0
    amplitude: 0.00043758858837738375
    phase: 1.8125683348581574
  - ratio: 7.0
    amplitude: 0.00021752035529140544
    phase: -1.3444949157522117
  - ratio: 8.0
    amplitude: 0.0001290402659712898
    phase: 1.1216965605301283
  - ratio: 9.0
    amplitude: 9.800024739617761e-05
    phase: -2.258338693867313
- name: turn:RAnklePitch
  offset: 0.0022084739546885603
  neurons:
  - ratio: 1.0
    amplitude: 0.005884463617774588
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0024194797954056866
    phase: 1.5100702550491552
  - ratio: 3.0
    amplitude: 0.0017283076535826237
    phase: -0.9675598441606119
  - ratio: 4.0
    amplitude: 0.0009280536976764792
    phase: -2.46286454945915
  - ratio: 5.0
    amplitude: 0.00016611445842381914
    phase: 1.8724636836553517
  - ratio: 6.0
    amplitude: 0.00020641901730944926
    phase: -0.8020431628383229
  - ratio: 7.0
    amplitude: 8.259449713972053e-05
    phase: -2.8134113127148224
  - ratio: 8.0
    amplitude: 5.302199642925078e-05
    phase: 0.5233174261101691
  - ratio: 9.0
    amplitude: 4.556159008400301e-05
    phase: -1.8270818317484006
- name: turn:RAnkleRoll
  offset: 0.005126949906017011
  neurons:
  - ratio: 1.0
    amplitude: 0.0025411696141702956
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.006484063492687103
    phase: 2.749889567842556
  - ratio: 3.0
    amplitude: 0.004379035825990863
    phase: -0.9215068821403058
  - ratio: 4.0
    amplitude: 0.00191848857978971
    phase: 1.9385348529929383
  - ratio: 5.0
    amplitude: 0.00048554964093484935
    phase: -1.5946196382060072
  - ratio: 6.0
    amplitude: 1.9270338092272332e-05
    phase: -1.8584231627996657
  - ratio: 7.0
    amplitude: 8.185993255104188e-05
    phase: 0.7546401509918244
  - ratio: 8.0
    amplitude: 1.2960059576680479e-05
    phase: -2.596928090844236
  - ratio: 9.0
    amplitude: 2.6536949955030425e-05
    phase: -2.993533315884456
- name: turn:RShoulderPitch
  offset: 0.000384285129352349
  neurons:
  - ratio: 1.0
    amplitude: 2.552469855343729e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0004733802039832986
    phase: -1.6392858343591654
  - ratio: 3.0
    amplitude: 1.755526141063836e-05
    phase: 1.873435385132559
  - ratio: 4.0
    amplitude: 7.609956927122648e-05
    phase: -2.806422225503185
  - ratio: 5.0
    amplitude: 8.415780083514025e-06
    phase: -0.43126854440814033
  - ratio: 6.0
    amplitude: 2.382690180390005e-05
    phase: -2.168932662858662
  - ratio: 7.0
    amplitude: 1.106810909221399e-07
    phase: 1.0061364109012094
  - ratio: 8.0
    amplitude: 8.896640815078082e-06
    phase: -1.4993504836393179
  - ratio: 9.0
    amplitude: 4.0600061559193744e-08
    phase: 3.140973870590061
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
  offset: 1.5124716611591968e-19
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
  offset: -0.003417842160558081
  neurons:
  - ratio: 1.0
    amplitude: 1.0487257008244348
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.007109868939412324
    phase: -0.6450543319334741
  - ratio: 3.0
    amplitude: 0.18353346451250296
    phase: -0.6218740912646755
  - ratio: 4.0
    amplitude: 0.003814417601960132
    phase: 2.746112980773643
  - ratio: 5.0
    amplitude: 0.49110128406303866
    phase: 2.6474935660422205
  - ratio: 6.0
    amplitude: 0.006434876974508455
    phase: 1.3126385303753811
  - ratio: 7.0
    amplitude: 0.47760187052990205
    phase: -0.6200292092747008
  - ratio: 8.0
    amplitude: 0.010324791234996737
    phase: -1.4284584150088757
  - ratio: 9.0
    amplitude: 0.28927829969316365
    phase: 2.340173296938482
couplings:
- source: 0
  target: 1
  phase_offset: -1.483699725152629
  weight: 1.0
- source: 0
  target: 2
  phase_offset: 2.9459662516827065
  weight: 1.0
- source: 0
  target: 3
  phase_offset: -1.2334047898276004
  weight: 1.0
- source: 0
  target: 4
  phase_offset: 0.2039300941083945
  weight: 1.0
- source: 0
  target: 5
  phase_offset: 1.6578929284371644
  weight: 1.0
- source: 0
  target: 6
  phase_offset: -1.4837027233307987
  weight: 1.0
- source: 0
  target: 7
  phase_offset: -0.1956152203563796
  weight: 1.0
- source: 0
  target: 8
  phase_offset: 1.9081964918334668
  weight: 1.0
- source: 0
  target: 9
  phase_offset: -2.9377529451358373
  weight: 1.0
- source: 0
  target: 10
  phase_offset: 1.6578899302589947
  weight: 1.0
- source: 0
  target: 11
  phase_offset: -3.1415926550898563
  weight: 1.0
- source: 0
  target: 12
  phase_offset: 2.644506328347977
  weight: 1.0
- source: 0
  target: 13
  phase_offset: -3.0567692793791643
  weight: 1.0
- source: 0
  target: 14
  phase_offset: -1.1311748933014099
  weight: 1.0
- source: 0
  target: 15
  phase_offset: 0.09527921657489158
  weight: 1.0
- source: 0
  target: 16
  phase_offset: -2.379282173406567
  weight: 1.0
- source: 0
  target: 17
  phase_offset: 2.7958198417922713
  weight: 1.0
- source: 0
  target: 18
  phase_offset: 2.015069887552541
  weight: 1.0
- source: 0
  target: 19
  phase_offset: 1.9197874619073823
  weight: 1.0
- source: 0
  target: 20
  phase_offset: 0.09393130699119048
  weight: 1.0
- source: 0
  target: 21
  phase_offset: -2.3884265374160867
  weight: 1.0
- source: 0
  target: 22
  phase_offset: 2.7893956318236954
  weight: 1.0
- source: 0
  target: 23
  phase_offset: -1.224303649580145
  weight: 1.0
- source: 0
  target: 24
  phase_offset: -0.4970863252418162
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
  phase_offset: 1.5420213500879056
  weight: 1.0
metrics:
  cpg_speed_mps: 0.15257277981683912
  flow_batch_max_diff: 2.9695555071786867e-07
  gait_period_s: 0.84
  planned_speed_mps: 0.16666666666666669
  relative_rms_error: 0.009749556951038822
  replaced_fraction: 0.0
  requested_turn_radius_m: 1.0
  taught_curvature: 0.9602151052746161
  teaching_periods: 6.99996506633633
  trend_ratio: 0.0002534338931896742
