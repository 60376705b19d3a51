# drake_cpg learned LCPGNN set (docs/cpg.md)
schema_version: 1
method: two-stage
frequency: 6.28336133106188
oscillator:
  gamma: 8.0
  mu: 1.0
  coupling: 5.0
networks:
- name: LShoulderPitch
  offset: 1.4499946558254613
  neurons:
  - ratio: 1.0
    amplitude: 0.1703574655248935
    phase: 0.0
  - ratio: 2.0
    amplitude: 4.8401219526700205e-06
    phase: -0.2117697455179352
  - ratio: 3.0
    amplitude: 0.019747798708460364
    phase: -3.141523774892701
  - ratio: 4.0
    amplitude: 1.0986035139724248e-06
    phase: -2.7368466380746033
  - ratio: 5.0
    amplitude: 0.0010831829307382842
    phase: -3.141250932725002
  - ratio: 6.0
    amplitude: 6.516566123508721e-07
    phase: -2.795961846681252
  - ratio: 7.0
    amplitude: 0.00017735602366107396
    phase: -0.0006877303622175869
  - ratio: 8.0
    amplitude: 4.108469543329223e-07
    phase: -2.7612857422767974
  - ratio: 9.0
    amplitude: 0.00018339467920505315
    phase: -7.047655661307495e-05
  - ratio: 10.0
    amplitude: 2.3895917337436996e-07
    phase: 2.8259759249191463
- name: LHipRoll
  offset: -0.011592373845380685
  neurons:
  - ratio: 1.0
    amplitude: 0.14084518923089712
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002118882020613654
    phase: -0.02126133979443967
  - ratio: 3.0
    amplitude: 0.006868019941928734
    phase: 3.136261974057861
  - ratio: 4.0
    amplitude: 0.00036502521729038897
    phase: -0.02011407276510393
  - ratio: 5.0
    amplitude: 0.0014436940847144854
    phase: -0.0024089729611598506
  - ratio: 6.0
    amplitude: 6.092131850251677e-05
    phase: 3.1081558918132806
  - ratio: 7.0
    amplitude: 0.00034237294579840576
    phase: 3.1292353182881025
  - ratio: 8.0
    amplitude: 1.1526307923385684e-05
    phase: 0.03778625073473792
  - ratio: 9.0
    amplitude: 8.131405039316276e-05
    phase: -0.033054199174153136
  - ratio: 10.0
    amplitude: 9.055378352018527e-07
    phase: -1.5984204551911039
- name: LHipPitch
  offset: -0.38177341371383633
  neurons:
  - ratio: 1.0
    amplitude: 0.16852136095809564
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.12251907413061632
    phase: 1.6731816276481422
  - ratio: 3.0
    amplitude: 0.03868807895278355
    phase: 2.9978333049215693
  - ratio: 4.0
    amplitude: 0.012594706461726125
    phase: -1.6588853990771315
  - ratio: 5.0
    amplitude: 0.0031782509065952317
    phase: -2.53120048654533
  - ratio: 6.0
    amplitude: 0.004192867752445726
    phase: -1.0062200396592715
  - ratio: 7.0
    amplitude: 0.000314208098729441
    phase: -0.8167261667183531
  - ratio: 8.0
    amplitude: 0.0017480010912737452
    phase: -0.2316885745801106
  - ratio: 9.0
    amplitude: 0.00043003428351933804
    phase: 1.6187273719530189
  - ratio: 10.0
    amplitude: 0.0006047250537876834
    phase: 0.39490853148552796
- name: LKneePitch
  offset: 0.7833682376129957
  neurons:
  - ratio: 1.0
    amplitude: 0.08665310003647222
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.1031776782219634
    phase: -0.14751097889862796
  - ratio: 3.0
    amplitude: 0.06257506117333247
    phase: -0.6993317157752552
  - ratio: 4.0
    amplitude: 0.020124436836033842
    phase: -0.9513864479268517
  - ratio: 5.0
    amplitude: 0.00618629050870167
    phase: 2.7746677478962627
  - ratio: 6.0
    amplitude: 0.006718946572201715
    phase: 2.0071827489591954
  - ratio: 7.0
    amplitude: 0.001034525437403696
    phase: 0.11461320728231492
  - ratio: 8.0
    amplitude: 0.002811360685800186
    phase: -1.377877063658215
  - ratio: 9.0
    amplitude: 0.0006774493897806991
    phase: -2.030905756207656
  - ratio: 10.0
    amplitude: 0.001069144190184788
    phase: 1.4265190193811779
- name: LAnklePitch
  offset: -0.40159482389915807
  neurons:
  - ratio: 1.0
    amplitude: 0.1454598843101535
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.08581122856613009
    phase: -1.5694199464335148
  - ratio: 3.0
    amplitude: 0.03542472629565336
    phase: -2.8960980667589795
  - ratio: 4.0
    amplitude: 0.00904810312657894
    phase: 1.6996807388005089
  - ratio: 5.0
    amplitude: 0.0030398354144886655
    phase: -1.8873988387717724
  - ratio: 6.0
    amplitude: 0.0025741502755616116
    phase: 1.7910448877576501
  - ratio: 7.0
    amplitude: 0.0007215909194008743
    phase: -1.5632825941052333
  - ratio: 8.0
    amplitude: 0.0010697086289770232
    phase: 1.5928413910771522
  - ratio: 9.0
    amplitude: 0.0003473938890002604
    phase: -1.1319350432061062
  - ratio: 10.0
    amplitude: 0.00046567594300418155
    phase: 1.3754832653871543
- name: LAnkleRoll
  offset: 0.011592373845380671
  neurons:
  - ratio: 1.0
    amplitude: 0.14084518923089717
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0021188820206136613
    phase: 3.1203313137953583
  - ratio: 3.0
    amplitude: 0.006868019941928741
    phase: 3.1362619740578626
  - ratio: 4.0
    amplitude: 0.0003650252172903947
    phase: 3.121478580824672
  - ratio: 5.0
    amplitude: 0.0014436940847144819
    phase: -0.002408972961156696
  - ratio: 6.0
    amplitude: 6.0921318502509673e-05
    phase: -0.0334367617765063
  - ratio: 7.0
    amplitude: 0.00034237294579840614
    phase: 3.129235318288075
  - ratio: 8.0
    amplitude: 1.1526307923381188e-05
    phase: -3.1038064028550347
  - ratio: 9.0
    amplitude: 8.131405039316321e-05
    phase: -0.03305419917422296
  - ratio: 10.0
    amplitude: 9.055378352018489e-07
    phase: 1.5431721984038702
- name: RHipRoll
  offset: 0.011589518833389411
  neurons:
  - ratio: 1.0
    amplitude: 0.14084500828676919
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002113663121656356
    phase: 3.1155564703368746
  - ratio: 3.0
    amplitude: 0.0068679788884211295
    phase: 3.136315430368346
  - ratio: 4.0
    amplitude: 0.0003696077563668106
    phase: 3.1316869936818614
  - ratio: 5.0
    amplitude: 0.00144368436208685
    phase: -0.002378921963232439
  - ratio: 6.0
    amplitude: 6.46486551176247e-05
    phase: -0.017002048733814303
  - ratio: 7.0
    amplitude: 0.0003423809300425422
    phase: 3.129281059146265
  - ratio: 8.0
    amplitude: 1.4247258907856742e-05
    phase: 3.1263103119991267
  - ratio: 9.0
    amplitude: 8.132504733503257e-05
    phase: -0.032846501788761404
  - ratio: 10.0
    amplitude: 1.812173458942686e-06
    phase: -0.3464425628043207
- name: RHipPitch
  offset: -0.38179478299026
  neurons:
  - ratio: 1.0
    amplitude: 0.16852824185979096
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.12249971028807857
    phase: 1.6729079293847977
  - ratio: 3.0
    amplitude: 0.03869659766612172
    phase: 2.9969079727392205
  - ratio: 4.0
    amplitude: 0.012601578011434465
    phase: -1.6592694202383877
  - ratio: 5.0
    amplitude: 0.003177991269926836
    phase: -2.5347733590321315
  - ratio: 6.0
    amplitude: 0.004197846091538354
    phase: -1.007144188955373
  - ratio: 7.0
    amplitude: 0.000308475424141645
    phase: -0.8183827914474806
  - ratio: 8.0
    amplitude: 0.0017511368746959005
    phase: -0.2338554313257557
  - ratio: 9.0
    amplitude: 0.00043298524797420035
    phase: 1.6260003674941879
  - ratio: 10.0
    amplitude: 0.0006062493861180991
    phase: 0.3892773140262513
- name: RKneePitch
  offset: 0.7833911531519946
  neurons:
  - ratio: 1.0
    amplitude: 0.08663085296485203
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.10315272359532326
    phase: -0.14814588314063723
  - ratio: 3.0
    amplitude: 0.06258759117109547
    phase: -0.7001599914791832
  - ratio: 4.0
    amplitude: 0.020132156151995283
    phase: -0.9519198662341999
  - ratio: 5.0
    amplitude: 0.006185276811682348
    phase: 2.7724707974788214
  - ratio: 6.0
    amplitude: 0.006726818593441211
    phase: 2.005916961712496
  - ratio: 7.0
    amplitude: 0.0010302857726852425
    phase: 0.11269283618782437
  - ratio: 8.0
    amplitude: 0.0028163108969257162
    phase: -1.380590290513362
  - ratio: 9.0
    amplitude: 0.0006779832885121183
    phase: -2.0278651284622664
  - ratio: 10.0
    amplitude: 0.0010716451483234316
    phase: 1.4203872614871116
- name: RAnklePitch
  offset: -0.4015963701617345
  neurons:
  - ratio: 1.0
    amplitude: 0.145459625389453
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.08581901347110038
    phase: -1.569485000060679
  - ratio: 3.0
    amplitude: 0.03542090210159057
    phase: -2.896070064786708
  - ratio: 4.0
    amplitude: 0.009049017321790915
    phase: 1.700097105588467
  - ratio: 5.0
    amplitude: 0.003040188352598731
    phase: -1.8865934233556065
  - ratio: 6.0
    amplitude: 0.0025770319831939577
    phase: 1.7913531014699422
  - ratio: 7.0
    amplitude: 0.0007230459289963822
    phase: -1.5627330368527914
  - ratio: 8.0
    amplitude: 0.001071534561384866
    phase: 1.5920841568754327
  - ratio: 9.0
    amplitude: 0.0003476860525483783
    phase: -1.1354396861192244
  - ratio: 10.0
    amplitude: 0.00046666692264776534
    phase: 1.3720642388335262
- name: RAnkleRoll
  offset: -0.011589518833389406
  neurons:
  - ratio: 1.0
    amplitude: 0.14084500828676919
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.002113663121656351
    phase: -0.026036183252917875
  - ratio: 3.0
    amplitude: 0.0068679788884211425
    phase: 3.136315430368346
  - ratio: 4.0
    amplitude: 0.00036960775636682224
    phase: -0.009905659907914565
  - ratio: 5.0
    amplitude: 0.0014436843620868477
    phase: -0.0023789219632310613
  - ratio: 6.0
    amplitude: 6.464865511763043e-05
    phase: 3.1245906048559786
  - ratio: 7.0
    amplitude: 0.0003423809300425453
    phase: 3.1292810591462374
  - ratio: 8.0
    amplitude: 1.4247258907858563e-05
    phase: -0.015282341590928403
  - ratio: 9.0
    amplitude: 8.132504733503227e-05
    phase: -0.032846501788763735
  - ratio: 10.0
    amplitude: 1.8121734589443395e-06
    phase: 2.7951500907861915
- name: RShoulderPitch
  offset: 1.450005343960884
  neurons:
  - ratio: 1.0
    amplitude: 0.17035746586962455
    phase: 0.0
  - ratio: 2.0
    amplitude: 4.840355810103155e-06
    phase: 2.9297669262076265
  - ratio: 3.0
    amplitude: 0.019747798693992492
    phase: -3.1415237557563462
  - ratio: 4.0
    amplitude: 1.098778638247615e-06
    phase: 0.404913442755173
  - ratio: 5.0
    amplitude: 0.0010831830718126786
    phase: -3.141250779950318
  - ratio: 6.0
    amplitude: 6.51831826337685e-07
    phase: 0.3456712477062168
  - ratio: 7.0
    amplitude: 0.00017735587861936444
    phase: -0.0006878537234136915
  - ratio: 8.0
    amplitude: 4.1094969023277524e-07
    phase: 0.3801559057231704
  - ratio: 9.0
    amplitude: 0.00018339459371351173
    phase: -7.023077981314346e-05
  - ratio: 10.0
    amplitude: 2.390271669064608e-07
    phase: -0.3157419649484912
- name: turn:LShoulderPitch
  offset: -0.0003629218092481675
  neurons:
  - ratio: 1.0
    amplitude: 1.408875466692161e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0004726020458052105
    phase: 1.3695102689057077
  - ratio: 3.0
    amplitude: 8.373082242811056e-06
    phase: 1.7096567764429804
  - ratio: 4.0
    amplitude: 9.769906207716413e-05
    phase: -0.06566047093018441
  - ratio: 5.0
    amplitude: 5.154829015949996e-06
    phase: -0.5961650391295019
  - ratio: 6.0
    amplitude: 2.692498417393831e-05
    phase: 0.37959044659138
  - ratio: 7.0
    amplitude: 2.4283095589501015e-07
    phase: 1.4891458792523273
  - ratio: 8.0
    amplitude: 9.018742993090462e-06
    phase: 0.6963935482380573
  - ratio: 9.0
    amplitude: 3.1878471838213713e-07
    phase: 0.8895572076796984
  - ratio: 10.0
    amplitude: 4.306780335772341e-06
    phase: 0.8642437270340805
- name: turn:LHipYawPitch
  offset: 1.2526244018103414e-05
  neurons:
  - ratio: 1.0
    amplitude: 0.040045529646730346
    phase: 0.0
  - ratio: 2.0
    amplitude: 3.303713866236077e-05
    phase: 1.1066462519929716
  - ratio: 3.0
    amplitude: 0.003872176306001585
    phase: -3.1413494684151098
  - ratio: 4.0
    amplitude: 4.2285770484480036e-05
    phase: 1.526704296808132
  - ratio: 5.0
    amplitude: 0.0003632317680393225
    phase: -3.1414642526642718
  - ratio: 6.0
    amplitude: 1.2455632172559e-05
    phase: -1.8128869698673682
  - ratio: 7.0
    amplitude: 3.0046570848621e-05
    phase: 3.1399471384930626
  - ratio: 8.0
    amplitude: 8.078919462451369e-07
    phase: -2.062529255002919
  - ratio: 9.0
    amplitude: 1.2585780526667969e-05
    phase: 0.0004508318888757551
  - ratio: 10.0
    amplitude: 6.101555697140978e-08
    phase: -2.1199167701585693
- name: turn:LHipRoll
  offset: -0.0018713990873410547
  neurons:
  - ratio: 1.0
    amplitude: 0.0009560670877433051
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.003106105615241172
    phase: -1.065185423918674
  - ratio: 3.0
    amplitude: 0.0022876343703790783
    phase: -2.1576032607466598
  - ratio: 4.0
    amplitude: 0.00101706129996121
    phase: -2.874557333518034
  - ratio: 5.0
    amplitude: 0.0003318682193988319
    phase: 2.5683100740360767
  - ratio: 6.0
    amplitude: 3.330897255391722e-05
    phase: 1.828835675897846
  - ratio: 7.0
    amplitude: 4.508297861833811e-05
    phase: -2.1619895014172474
  - ratio: 8.0
    amplitude: 2.169907167518287e-05
    phase: -2.787018494156034
  - ratio: 9.0
    amplitude: 8.314933579481678e-06
    phase: -0.48582662690257933
  - ratio: 10.0
    amplitude: 1.0299917369469687e-05
    phase: -1.1170278054698424
- name: turn:LHipPitch
  offset: -0.00031684614487157467
  neurons:
  - ratio: 1.0
    amplitude: 0.03462977649685985
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0023024821079536788
    phase: 2.3142270127885762
  - ratio: 3.0
    amplitude: 0.0037226692975157807
    phase: 2.801134718618713
  - ratio: 4.0
    amplitude: 0.00047712862408943015
    phase: -0.44644129940384975
  - ratio: 5.0
    amplitude: 0.0004158376017305717
    phase: -2.937300594213405
  - ratio: 6.0
    amplitude: 7.587727729478948e-05
    phase: 0.031741783842291316
  - ratio: 7.0
    amplitude: 7.338586130202306e-05
    phase: -2.692659246503461
  - ratio: 8.0
    amplitude: 2.2941431638762428e-05
    phase: 0.9457563922650518
  - ratio: 9.0
    amplitude: 1.9509921220579335e-05
    phase: -1.0328587372105684
  - ratio: 10.0
    amplitude: 7.243887871755051e-06
    phase: 1.8307763860218673
- name: turn:LKneePitch
  offset: 0.0012893380215702782
  neurons:
  - ratio: 1.0
    amplitude: 0.002954384828747839
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0022551735851273416
    phase: -0.9174210694598124
  - ratio: 3.0
    amplitude: 0.0018944850388269317
    phase: 0.5260098313127777
  - ratio: 4.0
    amplitude: 0.0009026171144996126
    phase: 1.0404312092992567
  - ratio: 5.0
    amplitude: 0.00027577900988762265
    phase: 1.8796118595914595
  - ratio: 6.0
    amplitude: 0.00011938922357519572
    phase: 0.8548941731162532
  - ratio: 7.0
    amplitude: 9.587085890544909e-05
    phase: 1.1181077812063436
  - ratio: 8.0
    amplitude: 3.708198694238356e-05
    phase: 1.4214095825376305
  - ratio: 9.0
    amplitude: 2.2767120295746025e-05
    phase: 0.8541104211055693
  - ratio: 10.0
    amplitude: 2.0881227096563697e-05
    phase: 1.2654839568496525
- name: turn:LAnklePitch
  offset: -0.0009805441543865165
  neurons:
  - ratio: 1.0
    amplitude: 0.003702625460359521
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0014739297398341856
    phase: -1.3523078021662502
  - ratio: 3.0
    amplitude: 0.0007968046688556843
    phase: -1.2640210733307649
  - ratio: 4.0
    amplitude: 0.00045391612106077085
    phase: 0.5809476477172244
  - ratio: 5.0
    amplitude: 0.00011104489686557003
    phase: 2.583115708750211
  - ratio: 6.0
    amplitude: 4.525608460581675e-05
    phase: 2.096449985991762
  - ratio: 7.0
    amplitude: 4.2235116348243124e-05
    phase: 3.0232852848502327
  - ratio: 8.0
    amplitude: 1.7716357508056133e-05
    phase: -1.7814983231700756
  - ratio: 9.0
    amplitude: 1.2163416698941893e-05
    phase: -2.911041185144213
  - ratio: 10.0
    amplitude: 1.3688990907256822e-05
    phase: -0.9069009659118509
- name: turn:LAnkleRoll
  offset: 0.002070708091403055
  neurons:
  - ratio: 1.0
    amplitude: 0.0009422957980745195
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.003257924729634385
    phase: 2.037352113723145
  - ratio: 3.0
    amplitude: 0.002303821544995243
    phase: -2.193430721471902
  - ratio: 4.0
    amplitude: 0.0010585637968627945
    phase: 0.22371455096302612
  - ratio: 5.0
    amplitude: 0.00033364232828651813
    phase: 2.5089942245991783
  - ratio: 6.0
    amplitude: 3.156365106039825e-05
    phase: -1.4052215815003026
  - ratio: 7.0
    amplitude: 4.526393453013751e-05
    phase: -2.2454622666568276
  - ratio: 8.0
    amplitude: 2.1827052212010956e-05
    phase: 0.2602670487611193
  - ratio: 9.0
    amplitude: 8.317246278695373e-06
    phase: -0.5953047796706975
  - ratio: 10.0
    amplitude: 1.0548335720435274e-05
    phase: 1.9173679456584987
- name: turn:RHipRoll
  offset: -0.0021848654769947404
  neurons:
  - ratio: 1.0
    amplitude: 0.0011095146503200567
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.003588710270691051
    phase: -0.8261494684249635
  - ratio: 3.0
    amplitude: 0.00239544119389494
    phase: -1.731130663161515
  - ratio: 4.0
    amplitude: 0.0011624209903161292
    phase: -2.2971705010751116
  - ratio: 5.0
    amplitude: 0.00035441491506076316
    phase: -2.987419618035435
  - ratio: 6.0
    amplitude: 3.093559713062298e-05
    phase: 2.6624992334437367
  - ratio: 7.0
    amplitude: 4.695497832063791e-05
    phase: -1.1677908942043653
  - ratio: 8.0
    amplitude: 2.2762130580494276e-05
    phase: -1.6514341976240232
  - ratio: 9.0
    amplitude: 8.822474189587869e-06
    phase: 0.7907473447403256
  - ratio: 10.0
    amplitude: 1.1628093509179923e-05
    phase: 0.33438961490181024
- name: turn:RHipPitch
  offset: 0.0002444083241393289
  neurons:
  - ratio: 1.0
    amplitude: 0.03452479380633259
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0023713817783916854
    phase: -0.8438806469762293
  - ratio: 3.0
    amplitude: 0.003740563141993018
    phase: 2.8141709961965287
  - ratio: 4.0
    amplitude: 0.0004519887682872322
    phase: 2.9386626647090552
  - ratio: 5.0
    amplitude: 0.0003958944863564653
    phase: -2.9280218376324205
  - ratio: 6.0
    amplitude: 7.95102695068772e-05
    phase: 2.724335325229516
  - ratio: 7.0
    amplitude: 7.714063205577066e-05
    phase: -2.695688594317807
  - ratio: 8.0
    amplitude: 2.120909033186166e-05
    phase: -2.1937030219962925
  - ratio: 9.0
    amplitude: 1.9243620431652392e-05
    phase: -1.0667745850689803
  - ratio: 10.0
    amplitude: 7.692021371586406e-06
    phase: -1.2551970050497476
- name: turn:RKneePitch
  offset: -0.0013147621930088436
  neurons:
  - ratio: 1.0
    amplitude: 0.0028863735559123663
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0023600186448236443
    phase: 2.265286402551539
  - ratio: 3.0
    amplitude: 0.0018938127969773328
    phase: 0.5831160129045638
  - ratio: 4.0
    amplitude: 0.0009181676128321979
    phase: -1.9990429543207342
  - ratio: 5.0
    amplitude: 0.0002798246361107713
    phase: 1.950213116524155
  - ratio: 6.0
    amplitude: 0.00012715124866736962
    phase: -2.1787165450385624
  - ratio: 7.0
    amplitude: 0.00010030473962061582
    phase: 1.2947399028015376
  - ratio: 8.0
    amplitude: 3.8653366601114426e-05
    phase: -1.5214578894878636
  - ratio: 9.0
    amplitude: 2.3968369299170537e-05
    phase: 1.0825702793980616
  - ratio: 10.0
    amplitude: 2.208823724044852e-05
    phase: -1.6215771882121617
- name: turn:RAnklePitch
  offset: 0.0010625447416613286
  neurons:
  - ratio: 1.0
    amplitude: 0.0036278948235208643
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0015207424385772694
    phase: 1.7497616479089209
  - ratio: 3.0
    amplitude: 0.0008543290879995555
    phase: -1.3006473798054248
  - ratio: 4.0
    amplitude: 0.0005060380293806737
    phase: -2.6459994592166285
  - ratio: 5.0
    amplitude: 0.00013385516532965684
    phase: 2.3377675614864595
  - ratio: 6.0
    amplitude: 5.5122069762451965e-05
    phase: -0.7773459824652945
  - ratio: 7.0
    amplitude: 4.2548049105781785e-05
    phase: 3.077998048269291
  - ratio: 8.0
    amplitude: 1.955545600625422e-05
    phase: 1.2966633262567315
  - ratio: 9.0
    amplitude: 1.1799169946322824e-05
    phase: -2.837651053998523
  - ratio: 10.0
    amplitude: 1.4340683667559705e-05
    phase: 2.2150090289675055
- name: turn:RAnkleRoll
  offset: 0.001984205864368268
  neurons:
  - ratio: 1.0
    amplitude: 0.001124853847577327
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0034336626889973584
    phase: 2.3430108040504343
  - ratio: 3.0
    amplitude: 0.002379998883289308
    phase: -1.708154266583897
  - ratio: 4.0
    amplitude: 0.001120889848860917
    phase: 0.871135304827841
  - ratio: 5.0
    amplitude: 0.00035238798238766786
    phase: -2.9496248014393687
  - ratio: 6.0
    amplitude: 3.2886195181650285e-05
    phase: -0.4079974129136137
  - ratio: 7.0
    amplitude: 4.693984892117887e-05
    phase: -1.1130755167893078
  - ratio: 8.0
    amplitude: 2.2599151379971568e-05
    phase: 1.5500153499559237
  - ratio: 9.0
    amplitude: 8.821407006649569e-06
    phase: 0.8615893878795216
  - ratio: 10.0
    amplitude: 1.1369410012669044e-05
    phase: -2.7416283266577843
- name: turn:RShoulderPitch
  offset: 0.0003629218092481674
  neurons:
  - ratio: 1.0
    amplitude: 1.4088754666921612e-05
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0004726020458052104
    phase: -1.772082384684087
  - ratio: 3.0
    amplitude: 8.373082242811054e-06
    phase: 1.709656776442981
  - ratio: 4.0
    amplitude: 9.769906207716412e-05
    phase: 3.075932182659608
  - ratio: 5.0
    amplitude: 5.154829015949995e-06
    phase: -0.5961650391295032
  - ratio: 6.0
    amplitude: 2.692498417393831e-05
    phase: -2.762002206998414
  - ratio: 7.0
    amplitude: 2.4283095589501015e-07
    phase: 1.4891458792523227
  - ratio: 8.0
    amplitude: 9.018742993090462e-06
    phase: -2.4451991053517403
  - ratio: 9.0
    amplitude: 3.1878471838213713e-07
    phase: 0.8895572076796969
  - ratio: 10.0
    amplitude: 4.306780335772342e-06
    phase: -2.2773489265557174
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
  offset: -2.7588153021210887e-19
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
  offset: -0.003635963697477948
  neurons:
  - ratio: 1.0
    amplitude: 1.053019223444474
    phase: 0.0
  - ratio: 2.0
    amplitude: 0.0046402405501170235
    phase: -0.7880790258599752
  - ratio: 3.0
    amplitude: 0.17286597907950738
    phase: -0.7782148331572036
  - ratio: 4.0
    amplitude: 0.00424236495699799
    phase: 0.17262210098382294
  - ratio: 5.0
    amplitude: 0.4428631834163345
    phase: 2.521897691702121
  - ratio: 6.0
    amplitude: 0.009107133452519034
    phase: 2.4428318915383884
  - ratio: 7.0
    amplitude: 0.3945960905012532
    phase: -0.8239289252977122
  - ratio: 8.0
    amplitude: 0.009560262220759244
    phase: -1.2472767916472587
  - ratio: 9.0
    amplitude: 0.20163387412014908
    phase: 1.9083874899676059
  - ratio: 10.0
    amplitude: 0.005276116079490174
    phase: 1.2087071127738163
couplings:
- source: 0
  target: 1
  phase_offset: -1.489192966782694
  weight: 1.0
- source: 0
  target: 2
  phase_offset: 2.883008309020844
  weight: 1.0
- source: 0
  target: 3
  phase_offset: -1.299970795379493
  weight: 1.0
- source: 0
  target: 4
  phase_offset: 0.28145239371748604
  weight: 1.0
- source: 0
  target: 5
  phase_offset: 1.6523996868070991
  weight: 1.0
- source: 0
  target: 6
  phase_offset: -1.489193931325315
  weight: 1.0
- source: 0
  target: 7
  phase_offset: -0.25849714716212036
  weight: 1.0
- source: 0
  target: 8
  phase_offset: 1.8417774699763605
  weight: 1.0
- source: 0
  target: 9
  phase_offset: -2.8602298879745254
  weight: 1.0
- source: 0
  target: 10
  phase_offset: 1.652398722264478
  weight: 1.0
- source: 0
  target: 11
  phase_offset: -3.1415926548546462
  weight: 1.0
- source: 0
  target: 12
  phase_offset: 2.694317722194942
  weight: 1.0
- source: 0
  target: 13
  phase_offset: -3.0614850987761275
  weight: 1.0
- source: 0
  target: 14
  phase_offset: -0.8055747707579005
  weight: 1.0
- source: 0
  target: 15
  phase_offset: 0.07382386359367833
  weight: 1.0
- source: 0
  target: 16
  phase_offset: -2.6923459158021896
  weight: 1.0
- source: 0
  target: 17
  phase_offset: 2.8678158543613526
  weight: 1.0
- source: 0
  target: 18
  phase_offset: 2.348193016621058
  weight: 1.0
- source: 0
  target: 19
  phase_offset: 2.1917844796692267
  weight: 1.0
- source: 0
  target: 20
  phase_offset: 0.07218928441801205
  weight: 1.0
- source: 0
  target: 21
  phase_offset: -2.716600288504797
  weight: 1.0
- source: 0
  target: 22
  phase_offset: 2.8701750196414464
  weight: 1.0
- source: 0
  target: 23
  phase_offset: -0.9577131302762677
  weight: 1.0
- source: 0
  target: 24
  phase_offset: -0.4472749313948509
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
  phase_offset: 1.5108165033143133
  weight: 1.0
metrics:
  cpg_speed_mps: 0.09907326072281954
  flow_batch_max_diff: 1.8943792903226527e-07
  gait_period_s: 1.0
  planned_speed_mps: 0.1
  relative_rms_error: 0.009662998979806908
  replaced_fraction: 0.0
  requested_turn_radius_m: 1.0
  taught_curvature: 0.9595303085107286
  teaching_periods: 6.999971457628698
  trend_ratio: 0.00037823967205731425
