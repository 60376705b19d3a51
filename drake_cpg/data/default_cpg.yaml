# drake_cpg learned LCPGNN set (docs/cpg.md)
schema_version: 1
method: two-stage
frequency: 8.26720446767684
oscillator:
  gamma: 8.0
  mu: 1.0
  coupling: 5.0
networks:
- name: LShoulderPitch
  offset: 1.4498651418548263
  neurons:
  - ratio: 1.0
    amplitude: 0.17063795771091098
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0001437840295291638
    phase: -1.515463224327581
  - ratio: 3.0
    amplitude: 0.020169690128614526
    phase: -3.1318277805593415
  - ratio: 4.0
    amplitude: 7.194208344474284e-05
    phase: -1.2853810243422843
  - ratio: 5.0
    amplitude: 0.0009747718274820217
    phase: -3.077936062354048
  - ratio: 6.0
    amplitude: 4.7947708745778185e-05
    phase: -1.1135383878359288
  - ratio: 7.0
    amplitude: 0.00024672179739326517
    phase: -0.13225239166135427
  - ratio: 8.0
    amplitude: 3.592836867458093e-05
    phase: -0.9487280530520886
  - ratio: 9.0
    amplitude: 0.00021722815255454745
    phase: -0.09821293017937183
- name: LHipRoll
  offset: 0.0018913159718941224
  neurons:
  - ratio: 1.0
    amplitude: 0.11229558995351745
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0023980102609052643
    phase: 0.056664653420406275
  - ratio: 3.0
    amplitude: 0.004055636912993486
    phase: 3.134530428085232
  - ratio: 4.0
    amplitude: 0.00031255434617946323
    phase: -0.16618417726120985
  - ratio: 5.0
    amplitude: 0.0008481693538715743
    phase: -0.023867415627336432
  - ratio: 6.0
    amplitude: 5.4476537612128695e-05
    phase: 2.33754424079734
  - ratio: 7.0
    amplitude: 0.0001972374437211308
    phase: 3.020311091300719
  - ratio: 8.0
    amplitude: 2.409565346022101e-05
    phase: -1.7215916995608596
  - ratio: 9.0
    amplitude: 6.497048216480663e-05
    phase: -0.3676970509116911
- name: LHipPitch
  offset: -0.40289983837022614
  neurons:
  - ratio: 1.0
    amplitude: 0.22895201410822252
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.16713704756658312
    phase: 1.4740645799517387
  - ratio: 3.0
    amplitude: 0.05595342644776316
    phase: 2.8098489156285535
  - ratio: 4.0
    amplitude: 0.01624618520074403
    phase: -1.881845791947812
  - ratio: 5.0
    amplitude: 0.0054230283089727795
    phase: -2.4015864326573975
  - ratio: 6.0
    amplitude: 0.00401097848839548
    phase: -1.121349166813178
  - ratio: 7.0
    amplitude: 0.0016413073029932863
    phase: -1.4143587463096268
  - ratio: 8.0
    amplitude: 0.00220674168039398
    phase: -0.19076159412934401
  - ratio: 9.0
    amplitude: 0.0003153606837836418
    phase: 0.262951771870907
- name: LKneePitch
  offset: 0.7889326426663588
  neurons:
  - ratio: 1.0
    amplitude: 0.07638617012058317
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.15222027642926206
    phase: -0.2919410357440029
  - ratio: 3.0
    amplitude: 0.0870839832026352
    phase: -0.893225371505894
  - ratio: 4.0
    amplitude: 0.02431625416901801
    phase: -1.3917027359649803
  - ratio: 5.0
    amplitude: 0.011842930552892612
    phase: 2.9082619929179874
  - ratio: 6.0
    amplitude: 0.005559478329839354
    phase: 1.8951606350037158
  - ratio: 7.0
    amplitude: 0.0035646694782261123
    phase: -0.4096043196919352
  - ratio: 8.0
    amplitude: 0.003312332028744801
    phase: -1.2298888906846845
  - ratio: 9.0
    amplitude: 0.0007635229901298193
    phase: 2.5780923153729276
- name: LAnklePitch
  offset: -0.38603280429613174
  neurons:
  - ratio: 1.0
    amplitude: 0.20154015125065394
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.11175134927113876
    phase: -1.2437093102503949
  - ratio: 3.0
    amplitude: 0.048895102715619226
    phase: -2.51649889644949
  - ratio: 4.0
    amplitude: 0.013289106004733773
    phase: 1.8533308268913473
  - ratio: 5.0
    amplitude: 0.006467826652094168
    phase: -0.7469554603586805
  - ratio: 6.0
    amplitude: 0.0016134304840533912
    phase: 2.824527001682677
  - ratio: 7.0
    amplitude: 0.0019234720958377805
    phase: -0.6227197525740833
  - ratio: 8.0
    amplitude: 0.0011128244313644443
    phase: -2.718530071112415
  - ratio: 9.0
    amplitude: 0.0005839681898915045
    phase: -0.7701179110437286
- name: LAnkleRoll
  offset: -0.0018913159718941229
  neurons:
  - ratio: 1.0
    amplitude: 0.11229558995351749
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0023980102609052678
    phase: -3.0849280001693855
  - ratio: 3.0
    amplitude: 0.004055636912993485
    phase: 3.134530428085233
  - ratio: 4.0
    amplitude: 0.00031255434617946394
    phase: 2.975408476328575
  - ratio: 5.0
    amplitude: 0.0008481693538715721
    phase: -0.023867415627334167
  - ratio: 6.0
    amplitude: 5.4476537612132626e-05
    phase: -0.8040484127924893
  - ratio: 7.0
    amplitude: 0.0001972374437211324
    phase: 3.020311091300724
  - ratio: 8.0
    amplitude: 2.409565346022117e-05
    phase: 1.4200009540288725
  - ratio: 9.0
    amplitude: 6.497048216480652e-05
    phase: -0.3676970509117716
- name: RHipRoll
  offset: -0.0019263558273035098
  neurons:
  - ratio: 1.0
    amplitude: 0.11230160431942321
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0022876035925684128
    phase: 3.0897720360903063
  - ratio: 3.0
    amplitude: 0.004057554789747168
    phase: 3.13436206192773
  - ratio: 4.0
    amplitude: 0.00037829350668561976
    phase: -2.954168595123046
  - ratio: 5.0
    amplitude: 0.0008492471471033802
    phase: -0.024453493887007374
  - ratio: 6.0
    amplitude: 9.795097105333303e-05
    phase: 0.3664142198053246
  - ratio: 7.0
    amplitude: 0.00019797592643210058
    phase: 3.018174246843381
  - ratio: 8.0
    amplitude: 5.145800928362761e-05
    phase: -2.6438990609107216
  - ratio: 9.0
    amplitude: 6.556586887729702e-05
    phase: -0.37217824142647027
- name: RHipPitch
  offset: -0.403217440033257
  neurons:
  - ratio: 1.0
    amplitude: 0.2290670942770565
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.16679569590252302
    phase: 1.4714815502761456
  - ratio: 3.0
    amplitude: 0.05598632650570508
    phase: 2.807074005581274
  - ratio: 4.0
    amplitude: 0.016306901606886685
    phase: -1.8732742110840381
  - ratio: 5.0
    amplitude: 0.0054320663453830895
    phase: -2.4104484728981808
  - ratio: 6.0
    amplitude: 0.004080889748848536
    phase: -1.0983444143258028
  - ratio: 7.0
    amplitude: 0.0016388018656320013
    phase: -1.4323205171817763
  - ratio: 8.0
    amplitude: 0.002288368866020336
    phase: -0.17235098653420444
  - ratio: 9.0
    amplitude: 0.00029951277713725314
    phase: 0.23995968830991904
- name: RKneePitch
  offset: 0.7889066970599485
  neurons:
  - ratio: 1.0
    amplitude: 0.07666784137706749
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.1521918606897678
    phase: -0.2905253974968536
  - ratio: 3.0
    amplitude: 0.08698733209146886
    phase: -0.890609285114955
  - ratio: 4.0
    amplitude: 0.02431228517238768
    phase: -1.386719036801695
  - ratio: 5.0
    amplitude: 0.011819666375422568
    phase: 2.9170727228146682
  - ratio: 6.0
    amplitude: 0.0055704479254305534
    phase: 1.9041260664716941
  - ratio: 7.0
    amplitude: 0.0035631910734129726
    phase: -0.392021007661325
  - ratio: 8.0
    amplitude: 0.0033270623941607917
    phase: -1.2201922918076966
  - ratio: 9.0
    amplitude: 0.0007750806282410427
    phase: 2.6240294858422297
- name: RAnklePitch
  offset: -0.38568925702668966
  neurons:
  - ratio: 1.0
    amplitude: 0.20171583535528131
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.1114731522881341
    phase: -1.2461884539836519
  - ratio: 3.0
    amplitude: 0.048776485260974355
    phase: -2.524191804801886
  - ratio: 4.0
    amplitude: 0.013419023024499693
    phase: 1.8380289765936513
  - ratio: 5.0
    amplitude: 0.006445588909408239
    phase: -0.7442113995421705
  - ratio: 6.0
    amplitude: 0.0015950387958562837
    phase: 2.7460773021290765
  - ratio: 7.0
    amplitude: 0.0019247656226739555
    phase: -0.6048726766623751
  - ratio: 8.0
    amplitude: 0.0010410259652220291
    phase: -2.769666333482829
  - ratio: 9.0
    amplitude: 0.0005865014826775144
    phase: -0.7065337734404703
- name: RAnkleRoll
  offset: 0.001926355827303506
  neurons:
  - ratio: 1.0
    amplitude: 0.11230160431942317
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002287603592568406
    phase: -0.05182061749948528
  - ratio: 3.0
    amplitude: 0.004057554789747165
    phase: 3.134362061927732
  - ratio: 4.0
    amplitude: 0.0003782935066856208
    phase: 0.18742405846673485
  - ratio: 5.0
    amplitude: 0.0008492471471033815
    phase: -0.02445349388700333
  - ratio: 6.0
    amplitude: 9.795097105332851e-05
    phase: -2.7751784337844647
  - ratio: 7.0
    amplitude: 0.00019797592643210063
    phase: 3.0181742468434125
  - ratio: 8.0
    amplitude: 5.1458009283622917e-05
    phase: 0.49769359267901914
  - ratio: 9.0
    amplitude: 6.556586887729344e-05
    phase: -0.37217824142648864
- name: RShoulderPitch
  offset: 1.4501348578423265
  neurons:
  - ratio: 1.0
    amplitude: 0.1706379582218147
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00014378435931384812
    phase: 1.6261316842735452
  - ratio: 3.0
    amplitude: 0.02016968992132608
    phase: -3.1318277613173486
  - ratio: 4.0
    amplitude: 7.194237997698565e-05
    phase: 1.8562122480189305
  - ratio: 5.0
    amplitude: 0.0009747717706572112
    phase: -3.0779358120155456
  - ratio: 6.0
    amplitude: 4.794790082692622e-05
    phase: 2.028053135237914
  - ratio: 7.0
    amplitude: 0.0002467218299128357
    phase: -0.13225302430161606
  - ratio: 8.0
    amplitude: 3.592846986272342e-05
    phase: 2.1928624628324647
  - ratio: 9.0
    amplitude: 0.0002172281528638023
    phase: -0.09821335893454829
- name: turn:LShoulderPitch
  offset: -0.0008034374971171614
  neurons:
  - ratio: 1.0
    amplitude: 4.714308798373484e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0010250428337246844
    phase: 1.799145344315413
  - ratio: 3.0
    amplitude: 1.6920398100109692e-05
    phase: 2.0106990688879702
  - ratio: 4.0
    amplitude: 0.00019632560973633053
    phase: 0.8499432690223991
  - ratio: 5.0
    amplitude: 1.8255964088681782e-05
    phase: 0.9486654836536066
  - ratio: 6.0
    amplitude: 6.16362746562961e-05
    phase: 1.728703183070089
  - ratio: 7.0
    amplitude: 1.0990547057815592e-05
    phase: 1.858024103367197
  - ratio: 8.0
    amplitude: 2.499928123955172e-05
    phase: 2.4212279320535837
  - ratio: 9.0
    amplitude: 1.0473875509207386e-05
    phase: 2.3618322729274945
- name: turn:LHipYawPitch
  offset: 5.168436107046096e-05
  neurons:
  - ratio: 1.0
    amplitude: 0.054399352602638285
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00010393112731379321
    phase: 1.0711694059957944
  - ratio: 3.0
    amplitude: 0.00432436586985589
    phase: -3.1316040199125497
  - ratio: 4.0
    amplitude: 0.0001252627562962522
    phase: 1.340367298919467
  - ratio: 5.0
    amplitude: 0.0005279695952925937
    phase: -3.1052677161816478
  - ratio: 6.0
    amplitude: 1.450697779415991e-05
    phase: -2.012530325162836
  - ratio: 7.0
    amplitude: 0.00010565189681685824
    phase: -3.0489242226008892
  - ratio: 8.0
    amplitude: 7.647118911903492e-06
    phase: 0.897909267641725
  - ratio: 9.0
    amplitude: 2.651182512346933e-05
    phase: -2.9025712485130994
- name: turn:LHipRoll
  offset: -0.0061484831725451975
  neurons:
  - ratio: 1.0
    amplitude: 0.00199606372930547
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.005511621217559008
    phase: -0.330083758010169
  - ratio: 3.0
    amplitude: 0.0042067624401092955
    phase: -0.8380530266018166
  - ratio: 4.0
    amplitude: 0.001870364923715159
    phase: -1.1163618036870864
  - ratio: 5.0
    amplitude: 0.000591780333509214
    phase: -1.5129731906077295
  - ratio: 6.0
    amplitude: 5.348015196843939e-05
    phase: -1.7585219596317876
  - ratio: 7.0
    amplitude: 8.289986267460239e-05
    phase: 0.8483323531191524
  - ratio: 8.0
    amplitude: 3.744387942278299e-05
    phase: 0.5764693298219468
  - ratio: 9.0
    amplitude: 1.5295376025644336e-05
    phase: -2.655924473465055
- name: turn:LHipPitch
  offset: -0.000945348980209662
  neurons:
  - ratio: 1.0
    amplitude: 0.047891095695970616
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.004348553668702703
    phase: 2.6093518523060526
  - ratio: 3.0
    amplitude: 0.004314875354508951
    phase: 2.4236012427390152
  - ratio: 4.0
    amplitude: 0.001082341545261403
    phase: -0.7781950733394664
  - ratio: 5.0
    amplitude: 0.0006867350816505345
    phase: -3.028827616628279
  - ratio: 6.0
    amplitude: 0.00018669438880928118
    phase: -0.48129765503973787
  - ratio: 7.0
    amplitude: 0.0002348568324667075
    phase: 3.1326715163619343
  - ratio: 8.0
    amplitude: 8.679631101601134e-05
    phase: 0.4053834202796063
  - ratio: 9.0
    amplitude: 6.848231689492568e-05
    phase: -2.530730666040458
- name: turn:LKneePitch
  offset: 0.003818666120997869
  neurons:
  - ratio: 1.0
    amplitude: 0.005050682737749632
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.004986727214948463
    phase: -2.1159616277061284
  - ratio: 3.0
    amplitude: 0.00405191156364859
    phase: -1.5212005023073403
  - ratio: 4.0
    amplitude: 0.0020455279273651934
    phase: -1.4791564527435492
  - ratio: 5.0
    amplitude: 0.0005647888931265321
    phase: -1.2761353970421419
  - ratio: 6.0
    amplitude: 0.0003472363553711898
    phase: -2.7987562272514386
  - ratio: 7.0
    amplitude: 0.0002858475214715589
    phase: 3.0670863936857837
  - ratio: 8.0
    amplitude: 0.00014655010283623542
    phase: 2.810628002575976
  - ratio: 9.0
    amplitude: 7.836487172486887e-05
    phase: 1.68517411744823
- name: turn:LAnklePitch
  offset: -0.00290966855436123
  neurons:
  - ratio: 1.0
    amplitude: 0.007521516924258246
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0012783560915529636
    phase: -1.3338713107999867
  - ratio: 3.0
    amplitude: 0.0018291121357923588
    phase: -0.8894485135002783
  - ratio: 4.0
    amplitude: 0.0010892028075466628
    phase: 1.0845791954599062
  - ratio: 5.0
    amplitude: 0.0002471518257502934
    phase: 2.9864525489661036
  - ratio: 6.0
    amplitude: 0.00016046419564045073
    phase: 3.042503497662678
  - ratio: 7.0
    amplitude: 0.00012615509040546743
    phase: -2.1114626898330817
  - ratio: 8.0
    amplitude: 5.9062850631380395e-05
    phase: -0.6426936029312983
  - ratio: 9.0
    amplitude: 3.4443551644184165e-05
    phase: -1.0584108486809027
- name: turn:LAnkleRoll
  offset: 0.006518267263541126
  neurons:
  - ratio: 1.0
    amplitude: 0.0019707390111593504
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.005818849825454271
    phase: 2.8033942335486888
  - ratio: 3.0
    amplitude: 0.004229988421073966
    phase: -0.8445917678843633
  - ratio: 4.0
    amplitude: 0.001932112422350674
    phase: 2.0265746329689898
  - ratio: 5.0
    amplitude: 0.0005932689207895928
    phase: -1.5244369299164207
  - ratio: 6.0
    amplitude: 4.911375682227169e-05
    phase: 1.2998835012493122
  - ratio: 7.0
    amplitude: 8.319275863529107e-05
    phase: 0.833220992743446
  - ratio: 8.0
    amplitude: 3.690621539204512e-05
    phase: -2.611901753238166
  - ratio: 9.0
    amplitude: 1.5276560204057992e-05
    phase: -2.6778127467574424
- name: turn:RHipRoll
  offset: -0.006738663656411597
  neurons:
  - ratio: 1.0
    amplitude: 0.0024069283215548466
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.006559527867048708
    phase: -0.18008596693973697
  - ratio: 3.0
    amplitude: 0.0044385396244431665
    phase: -0.5864411677831523
  - ratio: 4.0
    amplitude: 0.002132179170260942
    phase: -0.7593565037824603
  - ratio: 5.0
    amplitude: 0.0006444320647160708
    phase: -1.0697100062875504
  - ratio: 6.0
    amplitude: 4.887355270863846e-05
    phase: -1.3659352266026246
  - ratio: 7.0
    amplitude: 8.758888610774155e-05
    phase: 1.4394159426233721
  - ratio: 8.0
    amplitude: 3.77186513850799e-05
    phase: 1.161691427331452
  - ratio: 9.0
    amplitude: 1.7196326482286514e-05
    phase: -1.9121274226772278
- name: turn:RHipPitch
  offset: 0.0008429470565827288
  neurons:
  - ratio: 1.0
    amplitude: 0.0474373399433905
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.004514405199483548
    phase: -0.5877630606295818
  - ratio: 3.0
    amplitude: 0.004325837307593529
    phase: 2.4391931441269192
  - ratio: 4.0
    amplitude: 0.0009570068019626744
    phase: 2.6438731757606515
  - ratio: 5.0
    amplitude: 0.0006325016032726782
    phase: -3.024666519130345
  - ratio: 6.0
    amplitude: 0.0002186170251243055
    phase: 2.3628219940164747
  - ratio: 7.0
    amplitude: 0.00025224963443232017
    phase: 3.124925620933715
  - ratio: 8.0
    amplitude: 0.00010170551542811046
    phase: -2.7031297599739834
  - ratio: 9.0
    amplitude: 7.572539938898621e-05
    phase: -2.565184026365447
- name: turn:RKneePitch
  offset: -0.004075471320268178
  neurons:
  - ratio: 1.0
    amplitude: 0.004807004870177413
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.005295955444154962
    phase: 1.0231195131822268
  - ratio: 3.0
    amplitude: 0.004110083825859588
    phase: -1.541446820857373
  - ratio: 4.0
    amplitude: 0.002075182847892908
    phase: 1.660107039450567
  - ratio: 5.0
    amplitude: 0.0005703572786552518
    phase: -1.3717390429012526
  - ratio: 6.0
    amplitude: 0.00039277808552914663
    phase: 0.2904438186515281
  - ratio: 7.0
    amplitude: 0.00031278980258431715
    phase: 3.0673666223773846
  - ratio: 8.0
    amplitude: 0.00015612125949549202
    phase: -0.3800753086687728
  - ratio: 9.0
    amplitude: 9.138093444041461e-05
    phase: 1.6851363629141425
- name: turn:RAnklePitch
  offset: 0.003196244079413541
  neurons:
  - ratio: 1.0
    amplitude: 0.007185230069580211
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0015115624710121578
    phase: 1.7921667264367207
  - ratio: 3.0
    amplitude: 0.0019892874511125594
    phase: -0.8770995207604827
  - ratio: 4.0
    amplitude: 0.0012474208493754137
    phase: -2.0819877384063226
  - ratio: 5.0
    amplitude: 0.00032303573035259703
    phase: 2.8612405734966737
  - ratio: 6.0
    amplitude: 0.00018433008208926723
    phase: 0.09513964939277104
  - ratio: 7.0
    amplitude: 0.00013412653196230242
    phase: -2.038170013872711
  - ratio: 8.0
    amplitude: 6.225423323859454e-05
    phase: 2.474412776369719
  - ratio: 9.0
    amplitude: 3.855788925104942e-05
    phase: -0.8903649280720519
- name: turn:RAnkleRoll
  offset: 0.006362100372902662
  neurons:
  - ratio: 1.0
    amplitude: 0.002431259613229185
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00624460231181447
    phase: 2.964557343261059
  - ratio: 3.0
    amplitude: 0.004417959720263588
    phase: -0.5853442343027135
  - ratio: 4.0
    amplitude: 0.0020700871721595466
    phase: 2.374912339040873
  - ratio: 5.0
    amplitude: 0.0006418859672447209
    phase: -1.067838949501468
  - ratio: 6.0
    amplitude: 5.3766911231508875e-05
    phase: 1.861184444462319
  - ratio: 7.0
    amplitude: 8.765379106495171e-05
    phase: 1.4445398110782468
  - ratio: 8.0
    amplitude: 3.809726031808274e-05
    phase: -1.9480579493896415
  - ratio: 9.0
    amplitude: 1.715172981548231e-05
    phase: -1.906915838681512
- name: turn:RShoulderPitch
  offset: 0.0008034374971171614
  neurons:
  - ratio: 1.0
    amplitude: 4.714308798373484e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0010250428337246844
    phase: -1.3424473092743803
  - ratio: 3.0
    amplitude: 1.6920398100109692e-05
    phase: 2.0106990688879716
  - ratio: 4.0
    amplitude: 0.00019632560973633053
    phase: -2.2916493845673944
  - ratio: 5.0
    amplitude: 1.8255964088681782e-05
    phase: 0.948665483653607
  - ratio: 6.0
    amplitude: 6.16362746562961e-05
    phase: -1.4128894705197024
  - ratio: 7.0
    amplitude: 1.0990547057815592e-05
    phase: 1.8580241033671963
  - ratio: 8.0
    amplitude: 2.499928123955172e-05
    phase: -0.720364721536207
  - ratio: 9.0
    amplitude: 1.0473875509207386e-05
    phase: 2.3618322729274954
- name: load_balance
  offset: -0.007098000168236378
  neurons:
  - ratio: 1.0
    amplitude: 1.0609933935266402
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.00715198973083689
    phase: 0.6230944925135768
  - ratio: 3.0
    amplitude: 0.2771707543603818
    phase: -1.603069241216973
  - ratio: 4.0
    amplitude: 0.0028865570781823734
    phase: -2.3932133176889656
  - ratio: 5.0
    amplitude: 0.4987362830211736
    phase: 1.6037855522264608
  - ratio: 6.0
    amplitude: 0.0026431421666141333
    phase: 1.427438338519471
  - ratio: 7.0
    amplitude: 0.43166288161570315
    phase: -1.9706669493660658
  - ratio: 8.0
    amplitude: 0.0026625861247395743
    phase: -1.6822664020784486
  - ratio: 9.0
    amplitude: 0.20189564214012276
    phase: 0.4568641487796164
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
  phase_offset: -1.3989157621835053
  weight: 1.0
- source: 0
  target: 2
  phase_offset: 2.9712520321552063
  weight: 1.0
- source: 0
  target: 3
  phase_offset: -1.212689348026337
  weight: 1.0
- source: 0
  target: 4
  phase_offset: 0.16311624848837986
  weight: 1.0
- source: 0
  target: 5
  phase_offset: 1.7426768914062878
  weight: 1.0
- source: 0
  target: 6
  phase_offset: -1.3989241705121747
  weight: 1.0
- source: 0
  target: 7
  phase_offset: -0.1695746897615027
  weight: 1.0
- source: 0
  target: 8
  phase_offset: 1.928056143729791
  weight: 1.0
- source: 0
  target: 9
  phase_offset: -2.976408983963814
  weight: 1.0
- source: 0
  target: 10
  phase_offset: 1.742668483077619
  weight: 1.0
- source: 0
  target: 11
  phase_offset: -3.1415926549099384
  weight: 1.0
- source: 0
  target: 12
  phase_offset: 2.524722965166458
  weight: 1.0
- source: 0
  target: 13
  phase_offset: -2.9716736580027967
  weight: 1.0
- source: 0
  target: 14
  phase_offset: -1.208261291279905
  weight: 1.0
- source: 0
  target: 15
  phase_offset: 0.16389080264434042
  weight: 1.0
- source: 0
  target: 16
  phase_offset: -2.073900912114723
  weight: 1.0
- source: 0
  target: 17
  phase_offset: 2.7128020494916174
  weight: 1.0
- source: 0
  target: 18
  phase_offset: 1.935969580173603
  weight: 1.0
- source: 0
  target: 19
  phase_offset: 1.8458596723079244
  weight: 1.0
- source: 0
  target: 20
  phase_offset: 0.16273969183950748
  weight: 1.0
- source: 0
  target: 21
  phase_offset: -2.074593720175531
  weight: 1.0
- source: 0
  target: 22
  phase_offset: 2.7049265399855056
  weight: 1.0
- source: 0
  target: 23
  phase_offset: -1.2965757682297387
  weight: 1.0
- source: 0
  target: 24
  phase_offset: -0.6168696884233354
  weight: 1.0
- source: 0
  target: 25
  phase_offset: 1.8256194061401836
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
  cpg_speed_mps: 0.17064428090233924
  flow_batch_max_diff: 1.664310373714062e-05
  gait_period_s: 0.76
  relative_rms_error: 0.2554890304984302
  replaced_fraction: 0.0
  requested_turn_radius_m: 1.0
  taught_curvature: 0.9144384516281964
  teacher_speed_mps: 0.182318587953073
  teaching_periods: 7.010460164198554
  trend_ratio: 0.013366428577199538
