# drake_cpg learned LCPGNN set (docs/cpg.md)
schema_version: 1
method: two-stage
frequency: 14.96048120525551
oscillator:
  gamma: 8.0
  mu: 1.0
  coupling: 5.0
networks:
- name: HeadPitch
  offset: -9.616539536713744e-05
  neurons:
  - ratio: 1.0
    amplitude: 1.4433268514392346e-06
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.001120634323879595
    phase: 0.05847975316744274
  - ratio: 3.0
    amplitude: 3.6942807211260063e-07
    phase: -1.0645631770271244
  - ratio: 4.0
    amplitude: 0.0008992066214442587
    phase: 1.6111234866993143
  - ratio: 5.0
    amplitude: 2.1922996248684964e-07
    phase: 0.070407956184517
  - ratio: 6.0
    amplitude: 0.00032275364016693574
    phase: 3.013587524854787
  - ratio: 7.0
    amplitude: 3.041022495069763e-08
    phase: -0.34714062949741176
  - ratio: 8.0
    amplitude: 7.95657656564248e-05
    phase: -0.3757825437616396
  - ratio: 9.0
    amplitude: 1.0730381254010022e-07
    phase: -0.15364082685390068
- name: LShoulderPitch
  offset: 1.4502858439115034
  neurons:
  - ratio: 1.0
    amplitude: 0.28348440319960916
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0016453266961384751
    phase: 2.175530157314359
  - ratio: 3.0
    amplitude: 0.008733478494625852
    phase: -0.3334123115809007
  - ratio: 4.0
    amplitude: 0.0013420431915301242
    phase: 3.085430447981303
  - ratio: 5.0
    amplitude: 0.005989000874880168
    phase: 2.6438603850551483
  - ratio: 6.0
    amplitude: 0.0004729208628004836
    phase: -2.5667281599858622
  - ratio: 7.0
    amplitude: 0.005004429037369238
    phase: 2.6656767402346846
  - ratio: 8.0
    amplitude: 0.00011599686036515995
    phase: -0.16687493505245296
  - ratio: 9.0
    amplitude: 0.001690469336177184
    phase: 2.7696082567862597
- name: LShoulderRoll
  offset: 0.1502974881113764
  neurons:
  - ratio: 1.0
    amplitude: 0.002365976742807708
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00038702299338791413
    phase: -0.6211657708740472
  - ratio: 3.0
    amplitude: 0.0006734405202066343
    phase: 1.905471825835318
  - ratio: 4.0
    amplitude: 8.170543953594008e-05
    phase: 1.1536407285980483
  - ratio: 5.0
    amplitude: 0.00017221354862925894
    phase: 2.9153028338742737
  - ratio: 6.0
    amplitude: 2.3203607745434132e-05
    phase: 2.5502030426165243
  - ratio: 7.0
    amplitude: 7.837587073512596e-05
    phase: -2.415189767372464
  - ratio: 8.0
    amplitude: 4.569366910930039e-06
    phase: 3.0605679886028843
  - ratio: 9.0
    amplitude: 2.4539505395599956e-05
    phase: -1.2388332569095657
- name: LElbowYaw
  offset: -1.2000092162236975
  neurons:
  - ratio: 1.0
    amplitude: 0.0009926024014131466
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00010498122204211429
    phase: 1.5536609146690687
  - ratio: 3.0
    amplitude: 0.00022202420343236945
    phase: 0.27577139037491327
  - ratio: 4.0
    amplitude: 7.044440374096884e-05
    phase: 2.231244873373271
  - ratio: 5.0
    amplitude: 0.00018031987895209253
    phase: -2.2300231744269134
  - ratio: 6.0
    amplitude: 2.3759115113849006e-05
    phase: 2.5061044398903785
  - ratio: 7.0
    amplitude: 0.00016345205866435554
    phase: -2.377447678509882
  - ratio: 8.0
    amplitude: 6.1679354724468884e-06
    phase: -1.645803152443105
  - ratio: 9.0
    amplitude: 5.7216933864133615e-05
    phase: -2.4986431612373297
- name: LElbowRoll
  offset: -0.500075116783348
  neurons:
  - ratio: 1.0
    amplitude: 0.00509188065076759
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0006248780512159895
    phase: 0.6846090153553133
  - ratio: 3.0
    amplitude: 0.0010764352246289714
    phase: -0.49279617745883925
  - ratio: 4.0
    amplitude: 0.00040807381169538046
    phase: 0.5374700854672525
  - ratio: 5.0
    amplitude: 0.0010231765857282426
    phase: 1.8597185906022184
  - ratio: 6.0
    amplitude: 0.00013690515715072892
    phase: -0.02196152003323575
  - ratio: 7.0
    amplitude: 0.0009352190425142823
    phase: 0.9470789980187795
  - ratio: 8.0
    amplitude: 3.5890122644333474e-05
    phase: 1.2753908499248392
  - ratio: 9.0
    amplitude: 0.0003271758074211058
    phase: -0.010296783797348066
- name: LWristYaw
  offset: 1.6120301763442083e-06
  neurons:
  - ratio: 1.0
    amplitude: 0.0001448704005421359
    phase: 0.0
  - ratio: 2.0
    amplitude: 1.655748902373179e-05
    phase: -2.5392534115822167
  - ratio: 3.0
    amplitude: 3.018225218185447e-05
    phase: -0.5744249567364343
  - ratio: 4.0
    amplitude: 1.0847842888269994e-05
    phase: -2.7864099238305324
  - ratio: 5.0
    amplitude: 2.875818532952016e-05
    phase: 1.6123692007262396
  - ratio: 6.0
    amplitude: 3.630056747221206e-06
    phase: 2.8298632238371693
  - ratio: 7.0
    amplitude: 2.6292408145935172e-05
    phase: 0.6136225349604368
  - ratio: 8.0
    amplitude: 9.424124421600183e-07
    phase: -2.2195967167898267
  - ratio: 9.0
    amplitude: 9.196565719901938e-06
    phase: -0.4377810611437254
- name: LHipYawPitch
  offset: 4.688869514944435e-05
  neurons:
  - ratio: 1.0
    amplitude: 4.729563566610056e-06
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0019901829676112156
    phase: 0.9081228599521316
  - ratio: 3.0
    amplitude: 1.145968643100097e-06
    phase: 0.36773592167623753
  - ratio: 4.0
    amplitude: 0.0013580461907805328
    phase: 0.5924798087707066
  - ratio: 5.0
    amplitude: 1.1005092611859795e-06
    phase: 1.0901782172707313
  - ratio: 6.0
    amplitude: 0.0004852382765056384
    phase: 0.06568839242752779
  - ratio: 7.0
    amplitude: 9.586356091599163e-07
    phase: 0.3445678960095313
  - ratio: 8.0
    amplitude: 0.00016155549543969108
    phase: 0.5839979949171146
  - ratio: 9.0
    amplitude: 4.4440626676214807e-07
    phase: -0.6257676713874941
- name: LHipRoll
  offset: -0.009944065492755842
  neurons:
  - ratio: 1.0
    amplitude: 0.03137739318204308
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0005277768091487044
    phase: 1.2898313417004479
  - ratio: 3.0
    amplitude: 0.0017712374385995613
    phase: 2.843529406513417
  - ratio: 4.0
    amplitude: 0.0003448597316214963
    phase: -0.2685363499913198
  - ratio: 5.0
    amplitude: 0.0004360582084995198
    phase: -0.6732461177851763
  - ratio: 6.0
    amplitude: 0.0002381236662374552
    phase: 2.964964539827148
  - ratio: 7.0
    amplitude: 0.00016365621216730402
    phase: 2.4988671336829498
  - ratio: 8.0
    amplitude: 0.00017973786750739344
    phase: -0.04766636400948456
  - ratio: 9.0
    amplitude: 5.3133506941929984e-05
    phase: -0.12827913783649209
- name: LHipPitch
  offset: -0.5645707002513505
  neurons:
  - ratio: 1.0
    amplitude: 0.20241496689356347
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.07038613184371105
    phase: 1.333343759011077
  - ratio: 3.0
    amplitude: 0.014477094375663318
    phase: 1.826280577896499
  - ratio: 4.0
    amplitude: 0.013466040638005152
    phase: 2.415097039240038
  - ratio: 5.0
    amplitude: 0.007031455461028884
    phase: 3.016326353950013
  - ratio: 6.0
    amplitude: 0.002865967270830512
    phase: -2.785115163317376
  - ratio: 7.0
    amplitude: 0.003467641939509258
    phase: -2.492848563699444
  - ratio: 8.0
    amplitude: 0.0008442212335541304
    phase: -0.9134229204290749
  - ratio: 9.0
    amplitude: 0.0008901202226342963
    phase: -1.7790343897127707
- name: LKneePitch
  offset: 1.1353524244626474
  neurons:
  - ratio: 1.0
    amplitude: 0.06861064339387508
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.08380845829207932
    phase: -0.5231353888178087
  - ratio: 3.0
    amplitude: 0.03551544856875389
    phase: -1.0622393457097972
  - ratio: 4.0
    amplitude: 0.00439104866849938
    phase: 2.4437582556535666
  - ratio: 5.0
    amplitude: 0.008907039822398148
    phase: 1.4892385872938967
  - ratio: 6.0
    amplitude: 0.0021470047328062147
    phase: 0.8354417341399203
  - ratio: 7.0
    amplitude: 0.001108129879454166
    phase: -2.5754186744795406
  - ratio: 8.0
    amplitude: 0.0016387976761682776
    phase: -2.5470936931754764
  - ratio: 9.0
    amplitude: 0.00018426858071431468
    phase: -1.8727142684111941
- name: LAnklePitch
  offset: -0.5705075579614508
  neurons:
  - ratio: 1.0
    amplitude: 0.19964673322345927
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.058304444271384315
    phase: -1.1952441592820435
  - ratio: 3.0
    amplitude: 0.015114340180094402
    phase: -1.9377347043874704
  - ratio: 4.0
    amplitude: 0.010985469208681296
    phase: -2.356826254097479
  - ratio: 5.0
    amplitude: 0.006518744081467697
    phase: -2.985591287710825
  - ratio: 6.0
    amplitude: 0.0028419707397160134
    phase: 3.0429815513254614
  - ratio: 7.0
    amplitude: 0.002385067214439226
    phase: 2.80069531556673
  - ratio: 8.0
    amplitude: 0.00047968884164285267
    phase: 0.9848593402094983
  - ratio: 9.0
    amplitude: 0.00037549725377012625
    phase: 2.23293642534377
- name: LAnkleRoll
  offset: 0.016751060228696796
  neurons:
  - ratio: 1.0
    amplitude: 0.03963555216902294
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0002964192682675527
    phase: 2.4782761116411507
  - ratio: 3.0
    amplitude: 0.0016669372611635785
    phase: 2.984263172893906
  - ratio: 4.0
    amplitude: 3.8658630233907876e-05
    phase: -0.2686154927724276
  - ratio: 5.0
    amplitude: 0.0003230021216460093
    phase: 0.18250992037093688
  - ratio: 6.0
    amplitude: 0.00010460766369303035
    phase: 1.1650948834077366
  - ratio: 7.0
    amplitude: 0.00014401593472631078
    phase: -2.9355499522695996
  - ratio: 8.0
    amplitude: 0.00011856946825392509
    phase: -2.472627614226808
  - ratio: 9.0
    amplitude: 5.163781139938224e-05
    phase: 0.19181727701606452
- name: RHipRoll
  offset: 0.009169043567124046
  neurons:
  - ratio: 1.0
    amplitude: 0.03197318279180086
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0004885326577295152
    phase: -1.8777092506794058
  - ratio: 3.0
    amplitude: 0.001964101727856306
    phase: 2.860414268128049
  - ratio: 4.0
    amplitude: 0.0003435945999858841
    phase: 2.9345588157050897
  - ratio: 5.0
    amplitude: 0.0005436954615916479
    phase: -0.5811934274281294
  - ratio: 6.0
    amplitude: 0.00023984505846897777
    phase: -0.11873500269492722
  - ratio: 7.0
    amplitude: 0.0002425183810732591
    phase: 2.603763636290587
  - ratio: 8.0
    amplitude: 0.00018292386967818354
    phase: -3.134457720081532
  - ratio: 9.0
    amplitude: 0.00011363625032309509
    phase: -0.2881880932177557
- name: RHipPitch
  offset: -0.5645263489517747
  neurons:
  - ratio: 1.0
    amplitude: 0.20241607169482212
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.07040397930534319
    phase: 1.331547540678705
  - ratio: 3.0
    amplitude: 0.014545205900576067
    phase: 1.8228166347949981
  - ratio: 4.0
    amplitude: 0.01347305782645928
    phase: 2.4106279672237987
  - ratio: 5.0
    amplitude: 0.007049999321447987
    phase: 3.006624701252372
  - ratio: 6.0
    amplitude: 0.00286423674973948
    phase: -2.793464363962797
  - ratio: 7.0
    amplitude: 0.0034639075959612925
    phase: -2.5070782124876514
  - ratio: 8.0
    amplitude: 0.0008393772748532869
    phase: -0.9195500027142867
  - ratio: 9.0
    amplitude: 0.0008763578128215568
    phase: -1.8049662006101332
- name: RKneePitch
  offset: 1.134839476682238
  neurons:
  - ratio: 1.0
    amplitude: 0.0685839446016658
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.08383665902321352
    phase: -0.5232322928224808
  - ratio: 3.0
    amplitude: 0.03552745268517892
    phase: -1.0635645036364145
  - ratio: 4.0
    amplitude: 0.004425181565595942
    phase: 2.4458679907760037
  - ratio: 5.0
    amplitude: 0.008916263102553787
    phase: 1.4870729431363476
  - ratio: 6.0
    amplitude: 0.002136977167982068
    phase: 0.8228952739887994
  - ratio: 7.0
    amplitude: 0.0011151034219157997
    phase: -2.5775584052095044
  - ratio: 8.0
    amplitude: 0.0016228458502724086
    phase: -2.553961450672662
  - ratio: 9.0
    amplitude: 0.00018360893162767532
    phase: -1.8515460737655252
- name: RAnklePitch
  offset: -0.5701745189177522
  neurons:
  - ratio: 1.0
    amplitude: 0.1996850393621167
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.05828423178213695
    phase: -1.1959598889492586
  - ratio: 3.0
    amplitude: 0.015076889089947778
    phase: -1.937475235686229
  - ratio: 4.0
    amplitude: 0.010968310763795296
    phase: -2.3584732305985505
  - ratio: 5.0
    amplitude: 0.006485950962954525
    phase: -2.987271513476071
  - ratio: 6.0
    amplitude: 0.002828970439025084
    phase: 3.040276804561086
  - ratio: 7.0
    amplitude: 0.002361802018855155
    phase: 2.7999668931610553
  - ratio: 8.0
    amplitude: 0.00047694962014813516
    phase: 0.9614947150393995
  - ratio: 9.0
    amplitude: 0.0003593739652978611
    phase: 2.2476821833266767
- name: RAnkleRoll
  offset: -0.016926107480340177
  neurons:
  - ratio: 1.0
    amplitude: 0.03934124711061028
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00030191059624222645
    phase: -0.7132180402266399
  - ratio: 3.0
    amplitude: 0.0016007188442391529
    phase: 3.0250478829762693
  - ratio: 4.0
    amplitude: 3.234754643887403e-05
    phase: 2.7406385309710157
  - ratio: 5.0
    amplitude: 0.0003455875445486642
    phase: 0.3405947852430331
  - ratio: 6.0
    amplitude: 0.00010571382294785797
    phase: -2.039819603526469
  - ratio: 7.0
    amplitude: 0.0001812077626966944
    phase: -2.8216711382381408
  - ratio: 8.0
    amplitude: 0.0001191373847616575
    phase: 0.6187049265775862
  - ratio: 9.0
    amplitude: 8.401697404516793e-05
    phase: 0.1412395895978776
- name: RShoulderPitch
  offset: 1.4500806087688822
  neurons:
  - ratio: 1.0
    amplitude: 0.2835150939480727
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0016455763418088368
    phase: 2.1880584199285336
  - ratio: 3.0
    amplitude: 0.008732534655403835
    phase: -0.3332301015302239
  - ratio: 4.0
    amplitude: 0.0013517328306727723
    phase: 3.0884473308009563
  - ratio: 5.0
    amplitude: 0.005985742764345631
    phase: 2.644769741628911
  - ratio: 6.0
    amplitude: 0.00047857736188630786
    phase: -2.5670465541292566
  - ratio: 7.0
    amplitude: 0.005000813906811681
    phase: 2.6662256445759165
  - ratio: 8.0
    amplitude: 0.00011520137308373715
    phase: -0.19687326265546265
  - ratio: 9.0
    amplitude: 0.0016897291509579266
    phase: 2.770074009536894
- name: RShoulderRoll
  offset: -0.15029492227262597
  neurons:
  - ratio: 1.0
    amplitude: 0.0023845685998945053
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00039409327963088646
    phase: 2.52060347771608
  - ratio: 3.0
    amplitude: 0.0006715121446739364
    phase: 1.905229281811092
  - ratio: 4.0
    amplitude: 8.331908490318483e-05
    phase: -1.9826380770575114
  - ratio: 5.0
    amplitude: 0.0001722953350116199
    phase: 2.8869619437268605
  - ratio: 6.0
    amplitude: 2.3074112995028668e-05
    phase: -0.5802247504065654
  - ratio: 7.0
    amplitude: 8.007433063978101e-05
    phase: -2.45113721933673
  - ratio: 8.0
    amplitude: 4.444864815894469e-06
    phase: -0.14389696302590255
  - ratio: 9.0
    amplitude: 2.466975283569732e-05
    phase: -1.313931430346512
- name: RElbowYaw
  offset: 1.2000201723213888
  neurons:
  - ratio: 1.0
    amplitude: 0.0009788421149874388
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00010426220091310908
    phase: -1.5701456230033035
  - ratio: 3.0
    amplitude: 0.00021939787912625958
    phase: 0.28964710502330937
  - ratio: 4.0
    amplitude: 7.053556648631661e-05
    phase: -0.8789307657519587
  - ratio: 5.0
    amplitude: 0.0001781865822646001
    phase: -2.196891718704983
  - ratio: 6.0
    amplitude: 2.399975891352378e-05
    phase: -0.5906256495914542
  - ratio: 7.0
    amplitude: 0.00016137490268884955
    phase: -2.332379019087523
  - ratio: 8.0
    amplitude: 6.099397844315827e-06
    phase: 1.5096556612278207
  - ratio: 9.0
    amplitude: 5.643115822128628e-05
    phase: -2.44204648856227
- name: RElbowRoll
  offset: 0.5001391206375229
  neurons:
  - ratio: 1.0
    amplitude: 0.00507918443622857
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0006207367925353641
    phase: -2.449507974050909
  - ratio: 3.0
    amplitude: 0.0010722543667548365
    phase: -0.4882688115659442
  - ratio: 4.0
    amplitude: 0.00040872311572665785
    phase: -2.594398126568628
  - ratio: 5.0
    amplitude: 0.0010236302721166376
    phase: 1.865237105928461
  - ratio: 6.0
    amplitude: 0.00013828079393456014
    phase: 3.132350391498384
  - ratio: 7.0
    amplitude: 0.0009347232809787212
    phase: 0.9552564102563124
  - ratio: 8.0
    amplitude: 3.547830325497272e-05
    phase: -1.8918788466963512
  - ratio: 9.0
    amplitude: 0.0003265973335283501
    phase: -0.0009815606393289286
- name: RWristYaw
  offset: -4.238392973416817e-06
  neurons:
  - ratio: 1.0
    amplitude: 0.00015350757571547323
    phase: 0.0
  - ratio: 2.0
    amplitude: 1.6910988329594193e-05
    phase: 0.5854717191354175
  - ratio: 3.0
    amplitude: 3.1636010293869564e-05
    phase: -0.5566649247058606
  - ratio: 4.0
    amplitude: 1.0900240641959742e-05
    phase: 0.3690868864584627
  - ratio: 5.0
    amplitude: 3.024975740567239e-05
    phase: 1.6461140724941326
  - ratio: 6.0
    amplitude: 3.6746183931976256e-06
    phase: -0.26340391997966406
  - ratio: 7.0
    amplitude: 2.7631300466601148e-05
    phase: 0.6619842736616791
  - ratio: 8.0
    amplitude: 9.513410100369384e-07
    phase: 0.9112023212309439
  - ratio: 9.0
    amplitude: 9.655078562759696e-06
    phase: -0.3757641018629551
- name: turn:HeadYaw
  offset: -5.683978735759752e-06
  neurons:
  - ratio: 1.0
    amplitude: 8.28361587558437e-06
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00025853064700542583
    phase: 1.2082035844900925
  - ratio: 3.0
    amplitude: 2.072352386206056e-06
    phase: -0.6079525196238065
  - ratio: 4.0
    amplitude: 8.833222178094914e-06
    phase: 0.18639656146388248
  - ratio: 5.0
    amplitude: 1.902862852529841e-06
    phase: 1.1823980739634032
  - ratio: 6.0
    amplitude: 1.660456321031824e-06
    phase: 1.8297331681852123
  - ratio: 7.0
    amplitude: 9.979668183941991e-07
    phase: -0.08977899375287683
  - ratio: 8.0
    amplitude: 1.9133434485038195e-06
    phase: 0.6827833466698752
  - ratio: 9.0
    amplitude: 3.8777716471245945e-07
    phase: -1.367089951790274
- name: turn:HeadPitch
  offset: 6.676818084306259e-07
  neurons:
  - ratio: 1.0
    amplitude: 8.043929938202634e-06
    phase: 0.0
  - ratio: 2.0
    amplitude: 9.080096159585106e-06
    phase: -1.0256337672275697
  - ratio: 3.0
    amplitude: 6.190805978040633e-06
    phase: -1.749529051202412
  - ratio: 4.0
    amplitude: 1.6330145354983766e-06
    phase: 1.534293831390656
  - ratio: 5.0
    amplitude: 1.9910206090851142e-05
    phase: 0.45827373729934734
  - ratio: 6.0
    amplitude: 5.657377727780459e-07
    phase: 2.0942678896371136
  - ratio: 7.0
    amplitude: 1.7224217671266614e-05
    phase: 0.7966384927633332
  - ratio: 8.0
    amplitude: 1.809904758601623e-07
    phase: 0.8485156903456057
  - ratio: 9.0
    amplitude: 6.244583406685015e-06
    phase: 1.0193463562842704
- name: turn:LShoulderPitch
  offset: -1.3066238491878742e-05
  neurons:
  - ratio: 1.0
    amplitude: 9.114272854037449e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0015726735799579817
    phase: -1.4723233606219301
  - ratio: 3.0
    amplitude: 0.0001233681229972787
    phase: 1.4769116649122338
  - ratio: 4.0
    amplitude: 0.000745019853594402
    phase: -2.7760579002880186
  - ratio: 5.0
    amplitude: 2.525963081947485e-05
    phase: -1.8667117896526306
  - ratio: 6.0
    amplitude: 0.00022551887482323492
    phase: -1.7411124964910385
  - ratio: 7.0
    amplitude: 2.7300535469398154e-05
    phase: -0.025238129350861296
  - ratio: 8.0
    amplitude: 1.0648855317358672e-05
    phase: -3.0152330458651315
  - ratio: 9.0
    amplitude: 1.0078841423536072e-05
    phase: 1.6803367094786372
- name: turn:LShoulderRoll
  offset: 9.015639022309605e-05
  neurons:
  - ratio: 1.0
    amplitude: 0.0006221840328911267
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00047657749899337565
    phase: -1.8347453441516135
  - ratio: 3.0
    amplitude: 0.0003858135569369299
    phase: -0.473941598151512
  - ratio: 4.0
    amplitude: 2.4992330399178517e-05
    phase: 0.7912388232259482
  - ratio: 5.0
    amplitude: 4.2319885675907884e-05
    phase: 2.078909481270011
  - ratio: 6.0
    amplitude: 1.7194474893457283e-05
    phase: 1.6532363697646069
  - ratio: 7.0
    amplitude: 2.610642653581123e-06
    phase: -0.3831223837775567
  - ratio: 8.0
    amplitude: 1.1291936288711271e-05
    phase: -2.6903451836109253
  - ratio: 9.0
    amplitude: 6.714004723496342e-06
    phase: -3.0595652328279668
- name: turn:LElbowYaw
  offset: -1.4599626721715637e-05
  neurons:
  - ratio: 1.0
    amplitude: 0.00011954369808629021
    phase: 0.0
  - ratio: 2.0
    amplitude: 3.50668964013486e-05
    phase: 1.2103267091623306
  - ratio: 3.0
    amplitude: 7.14298200243602e-05
    phase: -0.44372515458785666
  - ratio: 4.0
    amplitude: 2.1841902473102606e-05
    phase: -2.3008482297303385
  - ratio: 5.0
    amplitude: 8.807909554632104e-06
    phase: 2.30435602870576
  - ratio: 6.0
    amplitude: 7.3921803950161235e-06
    phase: -0.32363806517609284
  - ratio: 7.0
    amplitude: 1.911196202892936e-06
    phase: -0.4196374931197533
  - ratio: 8.0
    amplitude: 1.8784909386915652e-06
    phase: 0.40450321742508777
  - ratio: 9.0
    amplitude: 1.453321604720952e-06
    phase: 3.024279393866145
- name: turn:LElbowRoll
  offset: 8.736728126324946e-06
  neurons:
  - ratio: 1.0
    amplitude: 0.00016540425675476176
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0005879109024516293
    phase: -1.7764120733052662
  - ratio: 3.0
    amplitude: 3.093628714797637e-05
    phase: -0.28975189296165094
  - ratio: 4.0
    amplitude: 0.00010410893430168668
    phase: -2.42825590971281
  - ratio: 5.0
    amplitude: 7.066177396452823e-06
    phase: 0.473386333270764
  - ratio: 6.0
    amplitude: 4.2539690392986e-05
    phase: -0.085759602268822
  - ratio: 7.0
    amplitude: 7.248884254945383e-06
    phase: 2.5047031733007623
  - ratio: 8.0
    amplitude: 6.51462952396724e-07
    phase: -2.4533480794728737
  - ratio: 9.0
    amplitude: 2.3747140247710053e-06
    phase: -1.5221547999845262
- name: turn:LHipYawPitch
  offset: 1.3413423797931722e-05
  neurons:
  - ratio: 1.0
    amplitude: 0.05243039959798873
    phase: 0.0
  - ratio: 2.0
    amplitude: 5.504908427694753e-05
    phase: -0.8815606787499546
  - ratio: 3.0
    amplitude: 0.003317061097794929
    phase: 3.0579485527265216
  - ratio: 4.0
    amplitude: 9.34130721937006e-05
    phase: 1.5117732629442366
  - ratio: 5.0
    amplitude: 0.00045684397419501504
    phase: 2.8199531962712565
  - ratio: 6.0
    amplitude: 7.659091990821301e-06
    phase: 1.3872432318004289
  - ratio: 7.0
    amplitude: 0.00016214341469147122
    phase: 2.6830960464085485
  - ratio: 8.0
    amplitude: 3.2189717511600966e-06
    phase: -1.4602817642090222
  - ratio: 9.0
    amplitude: 6.738312819604685e-05
    phase: 2.907662020569446
- name: turn:LHipRoll
  offset: -0.020327622279376036
  neurons:
  - ratio: 1.0
    amplitude: 0.004269427652379267
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.005123128607691474
    phase: -0.022047395926355184
  - ratio: 3.0
    amplitude: 0.002845765895284274
    phase: -0.21850571950802553
  - ratio: 4.0
    amplitude: 0.0003614758301714723
    phase: -0.21382199985235695
  - ratio: 5.0
    amplitude: 0.00044140398633412634
    phase: 2.7822382529590284
  - ratio: 6.0
    amplitude: 0.0002909380421257094
    phase: 2.6575623132440693
  - ratio: 7.0
    amplitude: 2.8789524292951158e-05
    phase: -0.28266259560513896
  - ratio: 8.0
    amplitude: 0.00012407967274299193
    phase: -0.6587231025137446
  - ratio: 9.0
    amplitude: 4.041299583411676e-05
    phase: -0.6542608530637593
- name: turn:LHipPitch
  offset: -0.0006575379662600397
  neurons:
  - ratio: 1.0
    amplitude: 0.04836421955280445
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0024728026189690376
    phase: 2.2446325656262323
  - ratio: 3.0
    amplitude: 0.0021373208385220485
    phase: 2.8607355429719057
  - ratio: 4.0
    amplitude: 0.000661468760149643
    phase: -2.0840416374993698
  - ratio: 5.0
    amplitude: 0.0006141552707826964
    phase: 2.6518677232412142
  - ratio: 6.0
    amplitude: 0.00015568134158847668
    phase: -1.3482621145406388
  - ratio: 7.0
    amplitude: 0.0002149261751048954
    phase: 2.8128143316411887
  - ratio: 8.0
    amplitude: 8.440545066169283e-05
    phase: -0.171487223086755
  - ratio: 9.0
    amplitude: 5.9407729678180205e-05
    phase: 3.0408920344761485
- name: turn:LKneePitch
  offset: 0.0009202311870274676
  neurons:
  - ratio: 1.0
    amplitude: 0.0039900693931495
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0029116877614898807
    phase: -1.5797603632053543
  - ratio: 3.0
    amplitude: 0.0008142060576244094
    phase: -0.8142281018887954
  - ratio: 4.0
    amplitude: 0.00014806184015443233
    phase: -2.1255962239647044
  - ratio: 5.0
    amplitude: 0.0004271393706718212
    phase: -2.350018902651732
  - ratio: 6.0
    amplitude: 0.0002091264410429188
    phase: -1.8141463145372811
  - ratio: 7.0
    amplitude: 9.170310431803735e-05
    phase: 2.6167901960801085
  - ratio: 8.0
    amplitude: 9.088717022464188e-05
    phase: 2.866941454682624
  - ratio: 9.0
    amplitude: 2.4084283285175132e-05
    phase: -2.996968704288503
- name: turn:LAnklePitch
  offset: -0.0002901589573822908
  neurons:
  - ratio: 1.0
    amplitude: 0.007614662190091359
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0021997240271737282
    phase: -1.9662692432586877
  - ratio: 3.0
    amplitude: 0.0005927324074608053
    phase: -0.23281231028062013
  - ratio: 4.0
    amplitude: 0.0004773732675398938
    phase: 2.658678136095126
  - ratio: 5.0
    amplitude: 0.00022423798153560037
    phase: -1.430502989139296
  - ratio: 6.0
    amplitude: 9.931721980871668e-05
    phase: 1.6801836100825738
  - ratio: 7.0
    amplitude: 0.00011070922298577455
    phase: -1.7651715345320624
  - ratio: 8.0
    amplitude: 8.011244475832784e-05
    phase: 1.4006231495461556
  - ratio: 9.0
    amplitude: 3.239002288892588e-05
    phase: -1.6933914706880318
- name: turn:LAnkleRoll
  offset: 0.020862496766695868
  neurons:
  - ratio: 1.0
    amplitude: 0.0040261304208828045
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.005510131971332789
    phase: 3.032166780904662
  - ratio: 3.0
    amplitude: 0.00272727217860987
    phase: -0.35150541588229056
  - ratio: 4.0
    amplitude: 0.00043019161351125066
    phase: 2.742733771281616
  - ratio: 5.0
    amplitude: 0.000408169667378408
    phase: 2.5531031312956167
  - ratio: 6.0
    amplitude: 0.0002908813984820777
    phase: -0.622941264447785
  - ratio: 7.0
    amplitude: 2.3658222842702962e-05
    phase: -0.7198758170885671
  - ratio: 8.0
    amplitude: 0.000113690076093505
    phase: 2.308585329554089
  - ratio: 9.0
    amplitude: 3.58252501444249e-05
    phase: -1.058547555852971
- name: turn:RHipRoll
  offset: -0.02078979264736772
  neurons:
  - ratio: 1.0
    amplitude: 0.00492130740849246
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.006248970901707946
    phase: 0.026603345931574898
  - ratio: 3.0
    amplitude: 0.0029421309720874984
    phase: -0.10348344016186115
  - ratio: 4.0
    amplitude: 0.00047330807209275324
    phase: -0.10859402054450372
  - ratio: 5.0
    amplitude: 0.00048061692019740326
    phase: 2.974453797487881
  - ratio: 6.0
    amplitude: 0.0003313496240191617
    phase: 2.8631690758859376
  - ratio: 7.0
    amplitude: 3.281558583274647e-05
    phase: 0.30420117209142533
  - ratio: 8.0
    amplitude: 0.00013920745237613316
    phase: -0.37790166089561267
  - ratio: 9.0
    amplitude: 4.674343069204359e-05
    phase: -0.5627394468142938
- name: turn:RHipPitch
  offset: 0.000793934794829758
  neurons:
  - ratio: 1.0
    amplitude: 0.04707053896834725
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0027139323205081422
    phase: -0.8710887328585657
  - ratio: 3.0
    amplitude: 0.0022366781903969996
    phase: 2.8776258598584934
  - ratio: 4.0
    amplitude: 0.0003847607006313548
    phase: 0.6824311616381655
  - ratio: 5.0
    amplitude: 0.000585389403297878
    phase: 2.6280313706312697
  - ratio: 6.0
    amplitude: 0.00012444232501736092
    phase: 2.024932955193477
  - ratio: 7.0
    amplitude: 0.0001938834985163823
    phase: 2.840093672177508
  - ratio: 8.0
    amplitude: 9.064497664690864e-05
    phase: 2.977764032540746
  - ratio: 9.0
    amplitude: 5.30873165000227e-05
    phase: -3.1280074000276135
- name: turn:RKneePitch
  offset: -0.0020535476369980005
  neurons:
  - ratio: 1.0
    amplitude: 0.0033871641309662468
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.003414202293259159
    phase: 1.743250125333585
  - ratio: 3.0
    amplitude: 0.0008288681862688946
    phase: -0.49732748071954563
  - ratio: 4.0
    amplitude: 0.00014905627188740685
    phase: 0.9830058078727608
  - ratio: 5.0
    amplitude: 0.0004700808716858204
    phase: -1.848068131785125
  - ratio: 6.0
    amplitude: 0.0002264462315964751
    phase: 1.9765383944518538
  - ratio: 7.0
    amplitude: 0.00010705302100357227
    phase: -3.0096514125992155
  - ratio: 8.0
    amplitude: 0.00010419647976716776
    phase: 0.5426217927769996
  - ratio: 9.0
    amplitude: 2.1648039426110485e-05
    phase: -2.147264316478034
- name: turn:RAnklePitch
  offset: 0.001243157205708523
  neurons:
  - ratio: 1.0
    amplitude: 0.006584815442527112
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0025321661454665413
    phase: 1.1592102565093858
  - ratio: 3.0
    amplitude: 0.0005379122310708457
    phase: -0.5717086883411986
  - ratio: 4.0
    amplitude: 0.00035753076671390206
    phase: -0.3612448356510556
  - ratio: 5.0
    amplitude: 0.00020974252105308453
    phase: -1.3460317998317994
  - ratio: 6.0
    amplitude: 9.695475095390298e-05
    phase: -1.7458162577288128
  - ratio: 7.0
    amplitude: 9.351808940652536e-05
    phase: -1.8823623302212027
  - ratio: 8.0
    amplitude: 8.483862530305986e-05
    phase: -1.8608741802341173
  - ratio: 9.0
    amplitude: 2.750116082057812e-05
    phase: -1.9761740806886232
- name: turn:RAnkleRoll
  offset: 0.020662115178906298
  neurons:
  - ratio: 1.0
    amplitude: 0.004681075424672769
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00601378596135696
    phase: 3.1002734497844218
  - ratio: 3.0
    amplitude: 0.0028170714495189034
    phase: -0.22940373762337796
  - ratio: 4.0
    amplitude: 0.0004362603440226276
    phase: 2.895606308698556
  - ratio: 5.0
    amplitude: 0.0004496619469178818
    phase: 2.761859802645444
  - ratio: 6.0
    amplitude: 0.0003158012120986826
    phase: -0.3999920726430075
  - ratio: 7.0
    amplitude: 2.533975127958556e-05
    phase: -0.18885792532067683
  - ratio: 8.0
    amplitude: 0.0001236133111894601
    phase: 2.61281778558093
  - ratio: 9.0
    amplitude: 4.042954639139687e-05
    phase: -0.8586268109416475
- name: turn:RShoulderPitch
  offset: 2.7747699271332713e-05
  neurons:
  - ratio: 1.0
    amplitude: 9.543053766964866e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0015571250658805327
    phase: -2.680380858715263
  - ratio: 3.0
    amplitude: 1.5062988720779685e-05
    phase: 2.054280317954386
  - ratio: 4.0
    amplitude: 0.000742193967188337
    phase: -2.0258255620873022
  - ratio: 5.0
    amplitude: 3.856925371086299e-05
    phase: 2.590275008989361
  - ratio: 6.0
    amplitude: 0.00022361820690294782
    phase: 0.9470936518637162
  - ratio: 7.0
    amplitude: 2.6223675871510372e-05
    phase: 0.16326402209328397
  - ratio: 8.0
    amplitude: 1.0605736613931528e-05
    phase: 1.6418268515306351
  - ratio: 9.0
    amplitude: 8.96408771812259e-06
    phase: -2.3456080112546394
- name: turn:RShoulderRoll
  offset: 0.00013982435648919616
  neurons:
  - ratio: 1.0
    amplitude: 0.0006099279648677523
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0004786906525379048
    phase: -1.511530663997025
  - ratio: 3.0
    amplitude: 0.0003854473560509084
    phase: -0.33771531348426875
  - ratio: 4.0
    amplitude: 2.6397028508523075e-05
    phase: 0.35128845448846174
  - ratio: 5.0
    amplitude: 4.095036141862749e-05
    phase: 2.0370994594322447
  - ratio: 6.0
    amplitude: 2.4630443486180515e-05
    phase: 1.856192220320255
  - ratio: 7.0
    amplitude: 2.536442547969964e-06
    phase: 2.362405416901626
  - ratio: 8.0
    amplitude: 1.5088175809739824e-05
    phase: -2.3154713085952734
  - ratio: 9.0
    amplitude: 7.427327153382199e-06
    phase: -2.5108668909398117
- name: turn:RElbowYaw
  offset: -2.3956638918415325e-05
  neurons:
  - ratio: 1.0
    amplitude: 0.00011761704709701735
    phase: 0.0
  - ratio: 2.0
    amplitude: 3.514217953724949e-05
    phase: 1.8626479066288282
  - ratio: 3.0
    amplitude: 7.116631725056167e-05
    phase: -0.3392695827090148
  - ratio: 4.0
    amplitude: 2.1010394446264944e-05
    phase: -2.3500140964750678
  - ratio: 5.0
    amplitude: 8.181324005489271e-06
    phase: 2.1824475229196283
  - ratio: 6.0
    amplitude: 7.823256326835897e-06
    phase: -0.369689774889607
  - ratio: 7.0
    amplitude: 8.993454485225497e-07
    phase: -0.12058618875285203
  - ratio: 8.0
    amplitude: 2.4912592901629764e-06
    phase: 0.668107975856704
  - ratio: 9.0
    amplitude: 1.4623748549333905e-06
    phase: -2.8739082987844133
- name: turn:RElbowRoll
  offset: 1.108004013547553e-05
  neurons:
  - ratio: 1.0
    amplitude: 0.00016570054514153393
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0005886296572620212
    phase: -1.4293450238827405
  - ratio: 3.0
    amplitude: 2.953951259548824e-05
    phase: -0.16563431061019582
  - ratio: 4.0
    amplitude: 0.00010209446296155017
    phase: -1.7465478013388422
  - ratio: 5.0
    amplitude: 1.0604219445080279e-05
    phase: 1.2875433419850115
  - ratio: 6.0
    amplitude: 4.192636405203874e-05
    phase: 0.9201228635937673
  - ratio: 7.0
    amplitude: 8.30312083839809e-06
    phase: -2.6058737472062417
  - ratio: 8.0
    amplitude: 8.942199171909944e-07
    phase: -1.2732215555008841
  - ratio: 9.0
    amplitude: 2.7803357528627966e-06
    phase: -0.03015620553050915
- name: HeadYaw
  offset: -3.911639032963055e-05
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: LHand
  offset: 0.2500000001008552
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: RHand
  offset: 0.2500000001008552
  neurons:
  - ratio: 1.0
    amplitude: 0.0
    phase: 0.0
- name: load_balance
  offset: -0.0027392651220874563
  neurons:
  - ratio: 1.0
    amplitude: 1.2013343375776369
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.007439961241391728
    phase: 0.9396642992200273
  - ratio: 3.0
    amplitude: 0.22433689648794305
    phase: 3.0284783446216355
  - ratio: 4.0
    amplitude: 0.011215270547461477
    phase: -1.8554630362069202
  - ratio: 5.0
    amplitude: 0.07553605795832777
    phase: -2.0427245423665816
  - ratio: 6.0
    amplitude: 0.012016882710895604
    phase: 1.5458015801523453
  - ratio: 7.0
    amplitude: 0.18005978690082108
    phase: 0.6842876424859061
  - ratio: 8.0
    amplitude: 0.01096712541844389
    phase: -1.4000930147944834
  - ratio: 9.0
    amplitude: 0.21515212259808775
    phase: -2.379857625600527
couplings:
- source: 0
  target: 1
  phase_offset: 0.38120751326356916
  weight: 1.0
- source: 0
  target: 2
  phase_offset: -0.2702110845889968
  weight: 1.0
- source: 0
  target: 3
  phase_offset: -2.570192654745014
  weight: 1.0
- source: 0
  target: 4
  phase_offset: -2.1501002668211884
  weight: 1.0
- source: 0
  target: 5
  phase_offset: 1.0387926106672751
  weight: 1.0
- source: 0
  target: 6
  phase_offset: 1.0381647295529923
  weight: 1.0
- source: 0
  target: 7
  phase_offset: -1.271516054389289
  weight: 1.0
- source: 0
  target: 8
  phase_offset: -2.943907652701921
  weight: 1.0
- source: 0
  target: 9
  phase_offset: -0.8395955711579796
  weight: 1.0
- source: 0
  target: 10
  phase_offset: 0.5832976529919146
  weight: 1.0
- source: 0
  target: 11
  phase_offset: 2.15716237711771
  weight: 1.0
- source: 0
  target: 12
  phase_offset: -1.271986109160869
  weight: 1.0
- source: 0
  target: 13
  phase_offset: 0.1985349772390188
  weight: 1.0
- source: 0
  target: 14
  phase_offset: 2.3023502486148493
  weight: 1.0
- source: 0
  target: 15
  phase_offset: -2.5577261888898266
  weight: 1.0
- source: 0
  target: 16
  phase_offset: 2.159591782410038
  weight: 1.0
- source: 0
  target: 17
  phase_offset: -2.760356636001361
  weight: 1.0
- source: 0
  target: 18
  phase_offset: -0.27249356147635256
  weight: 1.0
- source: 0
  target: 19
  phase_offset: -2.5767682544676163
  weight: 1.0
- source: 0
  target: 20
  phase_offset: -2.1514916315200248
  weight: 1.0
- source: 0
  target: 21
  phase_offset: 1.0316310518517615
  weight: 1.0
- source: 0
  target: 22
  phase_offset: -1.9837482707731697
  weight: 1.0
- source: 0
  target: 23
  phase_offset: 0.5524996710688076
  weight: 1.0
- source: 0
  target: 24
  phase_offset: -3.3448439784982402
  weight: 1.0
- source: 0
  target: 25
  phase_offset: 2.5445811919650194
  weight: 1.0
- source: 0
  target: 26
  phase_offset: -0.6153104652548813
  weight: 1.0
- source: 0
  target: 27
  phase_offset: 2.552315924449451
  weight: 1.0
- source: 0
  target: 28
  phase_offset: -2.7573818371328533
  weight: 1.0
- source: 0
  target: 29
  phase_offset: -1.1003935455198055
  weight: 1.0
- source: 0
  target: 30
  phase_offset: 0.43456356270267504
  weight: 1.0
- source: 0
  target: 31
  phase_offset: -1.9361959608416748
  weight: 1.0
- source: 0
  target: 32
  phase_offset: -2.930101516132091
  weight: 1.0
- source: 0
  target: 33
  phase_offset: 2.0929809722996136
  weight: 1.0
- source: 0
  target: 34
  phase_offset: 2.005908271445887
  weight: 1.0
- source: 0
  target: 35
  phase_offset: 0.42765570638503436
  weight: 1.0
- source: 0
  target: 36
  phase_offset: -2.037202934611261
  weight: 1.0
- source: 0
  target: 37
  phase_offset: -2.9087952371539356
  weight: 1.0
- source: 0
  target: 38
  phase_offset: -1.0876445721250936
  weight: 1.0
- source: 0
  target: 39
  phase_offset: 1.9671566679742747
  weight: 1.0
- source: 0
  target: 40
  phase_offset: -0.6382272263375159
  weight: 1.0
- source: 0
  target: 41
  phase_offset: 2.5068133497890286
  weight: 1.0
- source: 0
  target: 42
  phase_offset: -0.7554407295208362
  weight: 1.0
- source: 0
  target: 43
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 44
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 45
  phase_offset: 0.0
  weight: 1.0
- source: 0
  target: 46
  phase_offset: 1.770281510569773
  weight: 1.0
metrics:
  cpg_speed_mps: 0.3031259061271517
  flow_batch_max_diff: 1.1580324562427899e-07
  gait_period_s: 0.42
  planned_speed_mps: 0.33333333333333337
  relative_rms_error: 0.06388792605654597
  replaced_fraction: 0.0
  requested_turn_radius_m: 1.0
  taught_curvature: 0.9720406304604017
  teaching_periods: 6.9999596448391035
  trend_ratio: 0.003402976891502143
