# Opening book of map `taskboard_connector`, written by `touch_locator book` (do not edit: it is checked
# against the map, and rebuilt with that command whenever the map changes).
format: touch_locator book 1
map: taskboard_connector
map_fingerprint: f77966fa21c4a7e2
built:
  candidates: 256
  min_cells: 1
  informed_touches: 4.77493125
  book_touches: 4.682899999999999
  deep:
    cells: 20000
    candidates: 24
    inner: 24
moves:
- face: board
  set: 0175f585aaa19829
  delta:
  - -160
  - -134
- face: board
  set: 0180747035bf2f05
  delta:
  - -42
  - 178
- face: board
  set: 0262ee671d3efc1d
  delta:
  - -108
  - 179
- face: board
  set: 02b462841ebb5ad9
  delta:
  - 190
  - 80
- face: board
  set: 04f7813019be0df3
  delta:
  - -146
  - -199
- face: board
  set: 05bc7ab94a396eed
  delta:
  - -163
  - -17
- face: board
  set: 05fc479c91ce7555
  delta:
  - 180
  - -30
- face: board
  set: 08316d264c479c77
  delta:
  - 161
  - 96
- face: board
  set: 09218773ea4ab135
  delta:
  - 98
  - 163
- face: board
  set: 09440c9be4187a73
  delta:
  - 119
  - 200
- face: board
  set: 1172ef8f4c7528b9
  delta:
  - -39
  - -199
- face: board
  set: 12e6a2c39b7208e4
  delta:
  - 200
  - 185
- face: board
  set: 1322f881547d4565
  delta:
  - -199
  - -69
- face: board
  set: 17e8241d8fb092a0
  delta:
  - 169
  - 192
- face: board
  set: 199600784e017115
  delta:
  - -55
  - 162
- face: board
  set: 1b54cb401f159725
  delta:
  - 118
  - 199
- face: board
  set: 1ceb19912085b4cc
  delta:
  - -177
  - 1
- face: board
  set: 1cf0a7cf14224ba5
  delta:
  - -191
  - 166
- face: board
  set: 1d4b4a536e95c4fd
  delta:
  - -139
  - 200
- face: board
  set: 1ec76e07bdc8e37b
  delta:
  - -55
  - -180
- face: board
  set: 1efef897a63e5aec
  delta:
  - -39
  - -160
- face: board
  set: 1f5d8b8bcca0c82e
  delta:
  - 161
  - -18
- face: board
  set: 20612f4d92dec251
  delta:
  - -199
  - 199
- face: board
  set: 22cf49295e6b59f5
  delta:
  - -179
  - -126
- face: board
  set: 23cc1b7bee269fb3
  delta:
  - -181
  - 101
- face: board
  set: 24e0002a2e79945b
  delta:
  - 8
  - -199
- face: board
  set: 2585391076fe0acd
  delta:
  - -108
  - -192
- face: board
  set: 27a6e0a27e443425
  delta:
  - 103
  - 182
- face: board
  set: 27bd4803b4eb33c0
  delta:
  - -160
  - -39
- face: board
  set: 2ae0bce108eac768
  delta:
  - 15
  - 200
- face: board
  set: 2c4a63747200a838
  delta:
  - 36
  - 199
- face: board
  set: 2ed1e41973b46859
  delta:
  - 179
  - -95
- face: board
  set: 2fa5697dc666ccee
  delta:
  - 198
  - -11
- face: board
  set: 2fbad3c52daffd11
  delta:
  - 146
  - 171
- face: board
  set: 313f3a657a39e7df
  delta:
  - 161
  - 116
- face: board
  set: 31429178197c8be5
  delta:
  - 51
  - -179
- face: board
  set: 33016eff1b63a37e
  delta:
  - 199
  - -137
- face: board
  set: 332e7e5c4429c492
  delta:
  - -141
  - -191
- face: board
  set: 340696686cf98cce
  delta:
  - -178
  - 54
- face: board
  set: 34e59a1625d65ee9
  delta:
  - 165
  - 163
- face: board
  set: 388be78fca84fd05
  delta:
  - 161
  - 11
- face: board
  set: 3c5b1c89257cf5be
  delta:
  - -199
  - 182
- face: board
  set: 3ea3dd51778d4321
  delta:
  - 102
  - -160
- face: board
  set: 3f26b873bf33da6d
  delta:
  - 161
  - 75
- face: board
  set: 40042cd22dd64845
  delta:
  - 151
  - -181
- face: board
  set: 41b9078a534de8be
  delta:
  - 101
  - -197
- face: board
  set: 428dbb40f8533312
  delta:
  - 72
  - -182
- face: board
  set: 43e66dbd54929dc5
  delta:
  - 161
  - -10
- face: board
  set: 445f1103e7527946
  delta:
  - 17
  - 162
- face: board
  set: 45ebb21fdd4880c5
  delta:
  - 135
  - -163
- face: board
  set: 4608f9d74ab0e47e
  delta:
  - -199
  - 110
- face: board
  set: 46839e8c308a2291
  delta:
  - -192
  - 67
- face: board
  set: 46a19a6e47b47691
  delta:
  - 86
  - -197
- face: board
  set: 472db4fc97fc995e
  delta:
  - -179
  - -31
- face: board
  set: 47a6ef3f6072528a
  delta:
  - -106
  - -161
- face: board
  set: 4a30a762bd5cf089
  delta:
  - 119
  - 171
- face: board
  set: 4a7f33b2cc6314c5
  delta:
  - 15
  - -161
- face: board
  set: 4b16ff3a56f4ff6c
  delta:
  - 109
  - -161
- face: board
  set: 4b40bd8faac7a0e8
  delta:
  - 198
  - 140
- face: board
  set: 4c3e08f41be2edb1
  delta:
  - 174
  - -68
- face: board
  set: 4cf4927ae66c0de3
  delta:
  - 50
  - 191
- face: board
  set: 4cffd0fe84df2cba
  delta:
  - -160
  - 99
- face: board
  set: 4f3d90b29e2ec6a5
  delta:
  - 73
  - -199
- face: board
  set: 50dd88972d6b40ac
  delta:
  - -180
  - -82
- face: board
  set: 50e76dbfb119ad88
  delta:
  - -138
  - -162
- face: board
  set: 54b4d05ba5804270
  delta:
  - -166
  - -16
- face: board
  set: 563f804c8894db48
  delta:
  - 161
  - 32
- face: board
  set: 5740e3bdecf24b4c
  delta:
  - 194
  - 11
- face: board
  set: 5979544d35bd5565
  delta:
  - 192
  - 93
- face: board
  set: 5b8bebb31e58099e
  delta:
  - 160
  - -199
- face: board
  set: 5c45ed87a37982d6
  delta:
  - -93
  - -177
- face: board
  set: 5ddd3c0e38d9ad25
  delta:
  - -119
  - 161
- face: board
  set: 5fddb62cd7a52d25
  delta:
  - -3
  - -182
- face: board
  set: 610c4d84a1013958
  delta:
  - -75
  - 161
- face: board
  set: 61896fee7636a506
  delta:
  - -128
  - -175
- face: board
  set: 62fdb39ce9d8865e
  delta:
  - -44
  - -160
- face: board
  set: 63e05b36210f2f37
  delta:
  - -196
  - 154
- face: board
  set: 6605b68d3d0f5ff6
  delta:
  - 35
  - -197
- face: board
  set: 672d81cd3bcbe639
  delta:
  - -107
  - -162
- face: board
  set: 696c75fcd9d9be3a
  delta:
  - 189
  - 194
- face: board
  set: 6a617e363b28d5e3
  delta:
  - 60
  - -160
- face: board
  set: 6a8ef0892b98420a
  delta:
  - 199
  - -38
- face: board
  set: 6a9f130f2a7ea2c5
  delta:
  - 23
  - 181
- face: board
  set: 6aa0d90c279954f9
  delta:
  - 161
  - 186
- face: board
  set: 6ae8cdf7f5585a80
  delta:
  - -37
  - 198
- face: board
  set: 6eadc1ca6966602b
  delta:
  - 120
  - 161
- face: board
  set: 6f748c1ab9af7f06
  delta:
  - -99
  - 161
- face: board
  set: 6ff698c841b21f2e
  delta:
  - 79
  - -199
- face: board
  set: 73f5e5c47744c1ef
  delta:
  - -30
  - -179
- face: board
  set: 7415438ff713eec4
  delta:
  - 200
  - 78
- face: board
  set: 75bd100e2a1dc905
  delta:
  - 161
  - 12
- face: board
  set: 75db8943cc8e9941
  delta:
  - -184
  - -164
- face: board
  set: 75f3e986ee2e7a97
  delta:
  - 199
  - -176
- face: board
  set: 776b59bb2f4be926
  delta:
  - -57
  - 193
- face: board
  set: 795d0bf710de2246
  delta:
  - -57
  - 192
- face: board
  set: 79ec51e5d73ccc8f
  delta:
  - -199
  - -132
- face: board
  set: 7a48c77fd96e6b84
  delta:
  - -4
  - 180
- face: board
  set: 7acc4dd12e067a3d
  delta:
  - 91
  - -178
- face: board
  set: 7cb2874091782c45
  delta:
  - -93
  - 161
- face: board
  set: 7d5ff82b2482fd48
  delta:
  - -168
  - 133
- face: board
  set: 7eb7c132da101fd0
  delta:
  - 15
  - -199
- face: board
  set: 7eda13673221a8e1
  delta:
  - -87
  - -196
- face: board
  set: 826b0b1dda5071f9
  delta:
  - 152
  - -160
- face: board
  set: 826db7551058a35b
  delta:
  - 104
  - -197
- face: board
  set: 8579824a745834f8
  delta:
  - -199
  - 87
- face: board
  set: 868d78ee11708284
  delta:
  - 180
  - -113
- face: board
  set: 8729cd19901bd764
  delta:
  - -167
  - 105
- face: board
  set: 882b919046c6de4f
  delta:
  - -199
  - -36
- face: board
  set: 887d6d9e6ad96b36
  delta:
  - 39
  - -162
- face: board
  set: 8b7563271cd91107
  delta:
  - 121
  - -199
- face: board
  set: 8e1b46efa7d84311
  delta:
  - 52
  - -199
- face: board
  set: 90b78e088a7361b8
  delta:
  - -179
  - 32
- face: board
  set: 91bb086d1a6b81d9
  delta:
  - -196
  - -197
- face: board
  set: 9571283b274d2465
  delta:
  - 161
  - -103
- face: board
  set: 95ca40c98f3f71ed
  delta:
  - 35
  - -167
- face: board
  set: 97647337c4a91925
  delta:
  - -199
  - -77
- face: board
  set: 97a1b05a154d2cc5
  delta:
  - -198
  - -48
- face: board
  set: 9906ad244f5f6845
  delta:
  - -182
  - -181
- face: board
  set: 9a744b1f7247e442
  delta:
  - -124
  - 161
- face: board
  set: 9b30027e1e4c4f84
  delta:
  - 182
  - -163
- face: board
  set: 9c508a16448540b9
  delta:
  - -138
  - 178
- face: board
  set: 9cb1ad2c17819ea5
  delta:
  - -199
  - -105
- face: board
  set: 9cfe464545c192ef
  delta:
  - 194
  - -63
- face: board
  set: a00a172ea21fb23d
  delta:
  - -169
  - 153
- face: board
  set: a0f4d70f073a95a1
  delta:
  - -181
  - -97
- face: board
  set: a2d83cbc9aa6687f
  delta:
  - -9
  - 200
- face: board
  set: a310a7d3d9544a05
  delta:
  - -172
  - 79
- face: board
  set: a3e2ad358f756349
  delta:
  - -162
  - -188
- face: board
  set: a468259bc7a6e439
  delta:
  - -155
  - 189
- face: board
  set: a4aa7450d0f75c9d
  delta:
  - 199
  - 100
- face: board
  set: a4e1ebe34a556ede
  delta:
  - -113
  - 199
- face: board
  set: a62bb561266be2de
  delta:
  - 161
  - -34
- face: board
  set: a699091092330637
  delta:
  - 4
  - 161
- face: board
  set: ac00fe7dda3b7e75
  delta:
  - 161
  - -141
- face: board
  set: acea4312b0b42045
  delta:
  - 180
  - 109
- face: board
  set: ae51ba813fbd634f
  delta:
  - -163
  - -107
- face: board
  set: b06fe0bf1d359d05
  delta:
  - 161
  - 158
- face: board
  set: b1889b4359c0658a
  delta:
  - -199
  - 31
- face: board
  set: b1eaf9a9b8983e23
  delta:
  - 200
  - 19
- face: board
  set: b234fc5a70ca24cd
  delta:
  - -161
  - -66
- face: board
  set: b47f041a1291d8dd
  delta:
  - -89
  - 180
- face: board
  set: b5de6e4030491584
  delta:
  - 192
  - 163
- face: board
  set: b63b9b111c939719
  delta:
  - -189
  - 197
- face: board
  set: ba80979aefbae490
  delta:
  - -179
  - 121
- face: board
  set: bcc4bfba7c64af05
  delta:
  - -62
  - -160
- face: board
  set: bceb5af7996e3c14
  delta:
  - 199
  - -101
- face: board
  set: bd4de3bd877278d0
  delta:
  - 178
  - 147
- face: board
  set: bdd5a56ff5aa6081
  delta:
  - -84
  - 200
- face: board
  set: bebeaeeaac63eb1c
  delta:
  - 180
  - 86
- face: board
  set: c067402eb60991e5
  delta:
  - 44
  - 179
- face: board
  set: c3e6a61dfa542a75
  delta:
  - -127
  - 161
- face: board
  set: c438bbe5a5c6a3ce
  delta:
  - 195
  - -146
- face: board
  set: c485537756c74e61
  delta:
  - 40
  - -196
- face: board
  set: c53c3fbfa3045a0c
  delta:
  - 119
  - 161
- face: board
  set: c551d976193999a3
  delta:
  - -61
  - -199
- face: board
  set: c6393953e399e954
  delta:
  - -159
  - -160
- face: board
  set: c75b0f35413d3316
  delta:
  - -18
  - -199
- face: board
  set: c866e629e7631744
  delta:
  - 161
  - 78
- face: board
  set: c9d6659669c53413
  delta:
  - -12
  - 161
- face: board
  set: ca594d1d3e1ff827
  delta:
  - 58
  - 161
- face: board
  set: cbafbdf6024a2aec
  delta:
  - -181
  - -61
- face: board
  set: cfa13b68818b6b77
  delta:
  - 73
  - 200
- face: board
  set: d07713d809c2a675
  delta:
  - -150
  - 162
- face: board
  set: d087b4c6cf87eb20
  delta:
  - 180
  - 26
- face: board
  set: d0bfb4b4c314eae3
  delta:
  - 100
  - -199
- face: board
  set: d0e19c3c2b191c64
  delta:
  - 161
  - -120
- face: board
  set: d1bc49e8e43e8761
  delta:
  - -143
  - -198
- face: board
  set: d25a8ac8055fbcc8
  delta:
  - 197
  - 59
- face: board
  set: d2e8c1c8973aa4dd
  delta:
  - 114
  - 200
- face: board
  set: d33dc0984f1a9caa
  delta:
  - 128
  - -197
- face: board
  set: d4129d95859675b8
  delta:
  - -176
  - 181
- face: board
  set: d6916051cd929d26
  delta:
  - -180
  - 98
- face: board
  set: d6f1463969c779f8
  delta:
  - 66
  - 179
- face: board
  set: d7752b6ce4e25d69
  delta:
  - -165
  - 18
- face: board
  set: d7baf55129c8d19f
  delta:
  - 134
  - 186
- face: board
  set: d848d59156d8fa7d
  delta:
  - -198
  - 0
- face: board
  set: dd1d732a58b753f5
  delta:
  - 24
  - -180
- face: board
  set: de52c9386d06b045
  delta:
  - -160
  - -87
- face: board
  set: deabe4eaf110bca5
  delta:
  - -160
  - 41
- face: board
  set: dfbf0b4d88e2bcf9
  delta:
  - 177
  - 63
- face: board
  set: e3a9361f03605306
  delta:
  - -199
  - -122
- face: board
  set: e44185e2caf02121
  delta:
  - 179
  - -2
- face: board
  set: e56ae5f1ded32cf9
  delta:
  - 200
  - 167
- face: board
  set: e66e1d6c82b26f54
  delta:
  - 183
  - -190
- face: board
  set: e73e288c55456666
  delta:
  - -2
  - -161
- face: board
  set: e7f3be0c6824c61c
  delta:
  - -172
  - -180
- face: board
  set: eb131ec7e61166d5
  delta:
  - -71
  - 181
- face: board
  set: ed89c7d815eaa587
  delta:
  - 179
  - -133
- face: board
  set: f01c36ed5f321ce0
  delta:
  - -163
  - 19
- face: board
  set: f1259af905443519
  delta:
  - 181
  - 176
- face: board
  set: f61224db21601e82
  delta:
  - -198
  - 134
- face: board
  set: f637f8a4d3c055a5
  delta:
  - 132
  - -180
- face: board
  set: f7c507dd8d8dafff
  delta:
  - -113
  - -160
- face: board
  set: fa8fad96bdaa5b65
  delta:
  - -183
  - 49
- face: board
  set: fb84028478301025
  delta:
  - 117
  - -180
- face: board
  set: fba5ccfbc9b92d84
  delta:
  - 186
  - -84
- face: board
  set: fd215e30e9938842
  delta:
  - -62
  - 200
- face: board
  set: fd3ca001c0db7ac9
  delta:
  - -123
  - 198
- face: board
  set: fdb0bc537332f732
  delta:
  - 161
  - 93
- face: board
  set: fee344c2749267b2
  delta:
  - -120
  - -187
- face: collar
  set: 011b3c9b8833dd2d
  delta:
  - 11
  - 69
- face: collar
  set: 0605dd88d75b8a20
  delta:
  - 32
  - -61
- face: collar
  set: 06c6e1a53e543b03
  delta:
  - 30
  - 59
- face: collar
  set: 09d0d0d7b86cfdd9
  delta:
  - 13
  - -78
- face: collar
  set: 0eb5352825264d59
  delta:
  - 78
  - -10
- face: collar
  set: 1b4b27095d55c616
  delta:
  - 68
  - 3
- face: collar
  set: 1bb2e1e390cce175
  delta:
  - -34
  - 71
- face: collar
  set: 2bb065e8f83bb786
  delta:
  - 51
  - -46
- face: collar
  set: 383b80ed47461b6f
  delta:
  - -64
  - -15
- face: collar
  set: 399d92b3ac3164f8
  delta:
  - -68
  - -40
- face: collar
  set: 4740c782d52d94a7
  delta:
  - -24
  - -70
- face: collar
  set: 47b05ea45f7cc583
  delta:
  - -4
  - -66
- face: collar
  set: 4963f13bb4bbeda9
  delta:
  - -75
  - 2
- face: collar
  set: 5396dadbfb13dfe6
  delta:
  - 6
  - 80
- face: collar
  set: 58d63b8435561761
  delta:
  - -62
  - 24
- face: collar
  set: 5921c4d3e212ad95
  delta:
  - 15
  - -78
- face: collar
  set: 62f22ff6b86d1c68
  delta:
  - -45
  - 36
- face: collar
  set: 692cd86bfc30746f
  delta:
  - -68
  - 41
- face: collar
  set: 9d35a95c3e32bd4c
  delta:
  - -49
  - -29
- face: collar
  set: a63537ccac2e6185
  delta:
  - 33
  - 45
- face: collar
  set: aaddb84dcd46cb65
  delta:
  - -24
  - 50
- face: collar
  set: ac0faff786766ad4
  delta:
  - 8
  - 55
- face: collar
  set: b00a09543617f306
  delta:
  - 40
  - -38
- face: collar
  set: c06d779d3e96dcd7
  delta:
  - 54
  - -14
- face: collar
  set: c4cecbf6119b6921
  delta:
  - 13
  - -54
- face: collar
  set: c5baa4cbbfa8e266
  delta:
  - -45
  - 50
- face: collar
  set: c5dba2fcad2e2df5
  delta:
  - -8
  - 64
- face: collar
  set: d2ee135a2dc70717
  delta:
  - -39
  - -56
- face: collar
  set: db26e48b1e1c6b8b
  delta:
  - -58
  - -39
- face: collar
  set: ed74832f655e1262
  delta:
  - 62
  - -24
- face: collar
  set: ef166b09048caff5
  delta:
  - 51
  - 61
- face: collar
  set: f5c3abf2fd021171
  delta:
  - 54
  - 40
- face: collar
  set: f7bc6611eb0ba7c3
  delta:
  - 66
  - 24
- face: housing
  set: 00f89cdfb263695b
  delta:
  - -134
  - 116
- face: housing
  set: 014531070d70800c
  delta:
  - 107
  - -81
- face: housing
  set: 03520024e54ce7bd
  delta:
  - -145
  - 6
- face: housing
  set: 037e9944264a1925
  delta:
  - -71
  - 87
- face: housing
  set: 044c17245c763ae2
  delta:
  - -144
  - -96
- face: housing
  set: 04f56f675c3cd715
  delta:
  - 54
  - -159
- face: housing
  set: 04fa4795ed4a9825
  delta:
  - -70
  - 87
- face: housing
  set: 05a285e34e0b6b8c
  delta:
  - 27
  - -159
- face: housing
  set: 068c9e0d5f0afe48
  delta:
  - -79
  - -10
- face: housing
  set: 083122211e769b49
  delta:
  - -10
  - 99
- face: housing
  set: 09a1c53667f9fbee
  delta:
  - -157
  - 148
- face: housing
  set: 0aeb54064e692f21
  delta:
  - 117
  - 21
- face: housing
  set: 0b16f2cd6eb31297
  delta:
  - -37
  - 142
- face: housing
  set: 0b30aa76cacb6ab0
  delta:
  - 38
  - 91
- face: housing
  set: 0b741929a75d4dde
  delta:
  - 85
  - 47
- face: housing
  set: 0b96339e37a5b745
  delta:
  - 88
  - 117
- face: housing
  set: 0be4213443b11f04
  delta:
  - -148
  - 44
- face: housing
  set: 0bf6e5a713c5506f
  delta:
  - 149
  - 124
- face: housing
  set: 0c8488de908c13a1
  delta:
  - 74
  - 104
- face: housing
  set: 0cb1e3dc5b5085b7
  delta:
  - -145
  - 64
- face: housing
  set: 0f67739ab0df2ab7
  delta:
  - -136
  - 157
- face: housing
  set: 0f937ebd0c971ecc
  delta:
  - 80
  - -141
- face: housing
  set: 119ef5f3191d7c5a
  delta:
  - -148
  - -76
- face: housing
  set: 1328abae68ab3521
  delta:
  - 92
  - 32
- face: housing
  set: 15b256b41c829e3d
  delta:
  - 49
  - -97
- face: housing
  set: 160e8238a2e02429
  delta:
  - -158
  - 62
- face: housing
  set: 18551133fca30a96
  delta:
  - 82
  - -102
- face: housing
  set: 18717d57f0c2d44b
  delta:
  - -44
  - 86
- face: housing
  set: 1954eba67b2a1978
  delta:
  - 3
  - -159
- face: housing
  set: 1a6f30f2a20a6ec7
  delta:
  - -125
  - -1
- face: housing
  set: 1af1b2b04e6dca84
  delta:
  - -51
  - 123
- face: housing
  set: 1b7e507aca262082
  delta:
  - 137
  - -88
- face: housing
  set: 1be328efde3feb58
  delta:
  - 120
  - -83
- face: housing
  set: 1d486a39e71e8b65
  delta:
  - 33
  - 111
- face: housing
  set: 1d5e02b04d45f5ed
  delta:
  - 154
  - -159
- face: housing
  set: 205e9f8994f0f5c4
  delta:
  - 93
  - -156
- face: housing
  set: 206dda2d794ebcf2
  delta:
  - 79
  - 16
- face: housing
  set: 21064a0aa8fef485
  delta:
  - 64
  - -112
- face: housing
  set: 2133bb54e837cea5
  delta:
  - -126
  - 6
- face: housing
  set: 21fa95a3433a76ea
  delta:
  - 64
  - 50
- face: housing
  set: 2224a71aea8a6b05
  delta:
  - 160
  - 57
- face: housing
  set: 2231d056ddf05dbe
  delta:
  - 145
  - -141
- face: housing
  set: 22975ac68d5fdbb0
  delta:
  - 34
  - 113
- face: housing
  set: 2327bf57b346b86d
  delta:
  - 15
  - 124
- face: housing
  set: 2388a87835b00720
  delta:
  - 68
  - 69
- face: housing
  set: 24711555f8718ca9
  delta:
  - 101
  - -111
- face: housing
  set: 258ba2e882937b7d
  delta:
  - -143
  - -6
- face: housing
  set: 25f7d953f9b8a70e
  delta:
  - -86
  - -66
- face: housing
  set: 27688ed9832a803e
  delta:
  - 45
  - -84
- face: housing
  set: 27df54450af49ca9
  delta:
  - -30
  - -77
- face: housing
  set: 29b005f8d91b65b7
  delta:
  - 82
  - 85
- face: housing
  set: 2a5cc58bc76f84e3
  delta:
  - 94
  - 19
- face: housing
  set: 2c1580e11d718bf9
  delta:
  - -128
  - 135
- face: housing
  set: 2c9b921fcf556892
  delta:
  - -51
  - -75
- face: housing
  set: 2d8f04a11fb7e285
  delta:
  - -118
  - -144
- face: housing
  set: 2db8123d0ffd7e63
  delta:
  - 1
  - -119
- face: housing
  set: 2e9855409fb9da09
  delta:
  - -114
  - 99
- face: housing
  set: 305815d4aa6988e6
  delta:
  - 107
  - -141
- face: housing
  set: 3195d30ad1054939
  delta:
  - 97
  - 124
- face: housing
  set: 31a9f33c06ca5034
  delta:
  - 103
  - -115
- face: housing
  set: 33b765bb407359f5
  delta:
  - -159
  - -21
- face: housing
  set: 3496a861da7e6215
  delta:
  - 113
  - 121
- face: housing
  set: 353967ff3d78e867
  delta:
  - -25
  - -97
- face: housing
  set: 354a036ab6e980ab
  delta:
  - 108
  - 84
- face: housing
  set: 376882d8847a9272
  delta:
  - 96
  - -10
- face: housing
  set: 39b5cb1dcf023b12
  delta:
  - 80
  - 12
- face: housing
  set: 3e03b12bbbd13845
  delta:
  - -50
  - -131
- face: housing
  set: 3f67e4db967f7461
  delta:
  - 6
  - -139
- face: housing
  set: 4250401ab428e156
  delta:
  - 72
  - -159
- face: housing
  set: 42a58ab9a01e2e67
  delta:
  - 64
  - 160
- face: housing
  set: 433899ce4b983e9c
  delta:
  - 123
  - 55
- face: housing
  set: 436d90ec9bf7ddcc
  delta:
  - -104
  - 141
- face: housing
  set: 440f4049ad9fa063
  delta:
  - -70
  - 39
- face: housing
  set: 44d7cd858c858759
  delta:
  - -106
  - 67
- face: housing
  set: 4588b3a0d6461528
  delta:
  - -46
  - 124
- face: housing
  set: 45c2142219855125
  delta:
  - -70
  - 118
- face: housing
  set: 469bf971518c3864
  delta:
  - 7
  - 104
- face: housing
  set: 47af270888e05662
  delta:
  - -158
  - -111
- face: housing
  set: 4804795f5e5c913c
  delta:
  - -61
  - -67
- face: housing
  set: 494d8ea81bed7047
  delta:
  - 119
  - 124
- face: housing
  set: 49548fc6e076be51
  delta:
  - 153
  - -106
- face: housing
  set: 4a5e7ff0c2e60075
  delta:
  - 75
  - 140
- face: housing
  set: 4b1d9430a9fd896d
  delta:
  - -97
  - -67
- face: housing
  set: 4b26cb7aa4c35947
  delta:
  - 17
  - 151
- face: housing
  set: 4b53361ce34b156f
  delta:
  - 116
  - 112
- face: housing
  set: 4bc10256ccc82360
  delta:
  - -64
  - 143
- face: housing
  set: 4c1e9cca369b505c
  delta:
  - -104
  - -79
- face: housing
  set: 4c621362dbdad165
  delta:
  - -159
  - 14
- face: housing
  set: 4d12a49e542b171a
  delta:
  - 160
  - -159
- face: housing
  set: 4eb5ee1b88858614
  delta:
  - -58
  - 70
- face: housing
  set: 50143e250a496226
  delta:
  - -114
  - 82
- face: housing
  set: 515d19ca21859bf8
  delta:
  - -144
  - 85
- face: housing
  set: 51f20eb4d3a30caf
  delta:
  - -111
  - 14
- face: housing
  set: 53922a47b6b806d9
  delta:
  - -86
  - 61
- face: housing
  set: 56e5960082b54692
  delta:
  - -50
  - -152
- face: housing
  set: 572af7d1f2946d39
  delta:
  - 30
  - -89
- face: housing
  set: 599a3501cd56bc39
  delta:
  - 135
  - -52
- face: housing
  set: 5b7775f500b5668c
  delta:
  - -8
  - 120
- face: housing
  set: 5c28c7de3e026442
  delta:
  - -25
  - 104
- face: housing
  set: 5c2b832c8655b54d
  delta:
  - 93
  - -159
- face: housing
  set: 5c4146a0d4d5b290
  delta:
  - 152
  - 123
- face: housing
  set: 5cc459b3efbae358
  delta:
  - 37
  - -110
- face: housing
  set: 5ce80e1a26a737e5
  delta:
  - -70
  - -79
- face: housing
  set: 609dff36a7c99f20
  delta:
  - 153
  - -86
- face: housing
  set: 6137c02efce8e3d5
  delta:
  - -131
  - -31
- face: housing
  set: 61909c2b9976427d
  delta:
  - -71
  - -137
- face: housing
  set: 62e3319947f96454
  delta:
  - -20
  - -121
- face: housing
  set: 63e7221b08cabf35
  delta:
  - 101
  - -117
- face: housing
  set: 683d5ac19cd0a25f
  delta:
  - 103
  - 103
- face: housing
  set: 689f3634e9cc43f3
  delta:
  - 141
  - -71
- face: housing
  set: 6b11f763250e26f2
  delta:
  - -94
  - 20
- face: housing
  set: 6cd31d7f417af450
  delta:
  - 130
  - -8
- face: housing
  set: 6e309ffbabdfd4e6
  delta:
  - -6
  - 124
- face: housing
  set: 6e6bf989df3773ee
  delta:
  - -41
  - 123
- face: housing
  set: 6fed7b480aafbcbe
  delta:
  - 116
  - -159
- face: housing
  set: 7116ee53c7bfdda5
  delta:
  - -159
  - -59
- face: housing
  set: 7147c35093933624
  delta:
  - 5
  - 82
- face: housing
  set: 73b8d8834337b474
  delta:
  - -116
  - 158
- face: housing
  set: 7522adfcbf3c3ea5
  delta:
  - -159
  - 6
- face: housing
  set: 756c53501e276ae3
  delta:
  - 158
  - 56
- face: housing
  set: 76930994f25a092f
  delta:
  - -87
  - -17
- face: housing
  set: 7854fb37a53542f8
  delta:
  - 75
  - -120
- face: housing
  set: 786e45f24032433c
  delta:
  - 33
  - -140
- face: housing
  set: 7875ab94d4eb429e
  delta:
  - -145
  - -49
- face: housing
  set: 78e8580de8fc253d
  delta:
  - -159
  - 138
- face: housing
  set: 7ac53d78dbd027fd
  delta:
  - 136
  - 13
- face: housing
  set: 7b8482949cdce50f
  delta:
  - -144
  - 65
- face: housing
  set: 7bda7e5ff3049245
  delta:
  - -122
  - 31
- face: housing
  set: 7cc090fcbfc8bc6d
  delta:
  - 138
  - 141
- face: housing
  set: 7d64ebe4cd0c140d
  delta:
  - -123
  - -61
- face: housing
  set: 7f01596226f8c5b9
  delta:
  - 34
  - 140
- face: housing
  set: 7f3f0d2e55925346
  delta:
  - -111
  - -26
- face: housing
  set: 830b2b20e49ce477
  delta:
  - 92
  - 141
- face: housing
  set: 844b2c9fa210379f
  delta:
  - 133
  - -50
- face: housing
  set: 854d17988d85f45e
  delta:
  - 27
  - 160
- face: housing
  set: 86346aabe0fc2552
  delta:
  - 59
  - -68
- face: housing
  set: 8994c64e297ada78
  delta:
  - 118
  - -59
- face: housing
  set: 8ae3a904cfd67176
  delta:
  - 86
  - -80
- face: housing
  set: 8b481599c9dd1756
  delta:
  - 120
  - -100
- face: housing
  set: 8bfe76acec04e946
  delta:
  - -120
  - 53
- face: housing
  set: 8c15e77e13f15dc4
  delta:
  - -79
  - 91
- face: housing
  set: 8ca8005531cde157
  delta:
  - 122
  - 75
- face: housing
  set: 8e1d5853cb444df3
  delta:
  - -114
  - -79
- face: housing
  set: 8fae00008dfad59f
  delta:
  - -2
  - -116
- face: housing
  set: 8fc0118c12cdb1ac
  delta:
  - 78
  - -59
- face: housing
  set: 916f5be4ae516d35
  delta:
  - 47
  - 72
- face: housing
  set: 9243a1d8cef134b8
  delta:
  - 149
  - 17
- face: housing
  set: 9287772f197677af
  delta:
  - 143
  - 69
- face: housing
  set: 936d6623ddfe6ac1
  delta:
  - -70
  - 51
- face: housing
  set: 93da90b6e522bb9c
  delta:
  - -81
  - 92
- face: housing
  set: 997a06d3ad81a094
  delta:
  - -29
  - -116
- face: housing
  set: 99ed0610b0ba31b8
  delta:
  - -125
  - 75
- face: housing
  set: 9a02afb2a6b10f05
  delta:
  - 160
  - -18
- face: housing
  set: 9a6e44cf34c36ae9
  delta:
  - -51
  - 160
- face: housing
  set: 9be8361d24d6457d
  delta:
  - -94
  - 92
- face: housing
  set: 9cc68d5fcf5ff9c3
  delta:
  - -20
  - 141
- face: housing
  set: 9e4325d5b55f2e16
  delta:
  - -36
  - 80
- face: housing
  set: 9eb8e1063a03d553
  delta:
  - 59
  - -132
- face: housing
  set: 9fa14086a46f3065
  delta:
  - 73
  - 50
- face: housing
  set: 9fd1a7f91e680f4e
  delta:
  - 50
  - -159
- face: housing
  set: a1fefcaa793b3025
  delta:
  - 159
  - -60
- face: housing
  set: a4b0318ddb17f781
  delta:
  - -159
  - -123
- face: housing
  set: a608d6094fb1a48d
  delta:
  - -70
  - -55
- face: housing
  set: a71c5f9ce51a3971
  delta:
  - 130
  - 160
- face: housing
  set: a77e7ee952972318
  delta:
  - -65
  - -133
- face: housing
  set: a87d902f290ca036
  delta:
  - -159
  - -99
- face: housing
  set: a8e3cb4e1fcf6de9
  delta:
  - 159
  - 141
- face: housing
  set: a9ae5eca85a5c0ab
  delta:
  - 157
  - 123
- face: housing
  set: aa5321f80825f334
  delta:
  - 16
  - 123
- face: housing
  set: ab89aeb2eff7b9a1
  delta:
  - 27
  - -77
- face: housing
  set: ad22cf56614a02b7
  delta:
  - 106
  - 47
- face: housing
  set: afbd9c0214fca4cb
  delta:
  - 53
  - 123
- face: housing
  set: b3901132d9dd15e8
  delta:
  - 142
  - 42
- face: housing
  set: b41bb1af861140c0
  delta:
  - 53
  - 107
- face: housing
  set: b47a382d159f5b65
  delta:
  - -119
  - 154
- face: housing
  set: b5f95f972535f379
  delta:
  - 126
  - -30
- face: housing
  set: b7baf9005bde34e1
  delta:
  - -14
  - -87
- face: housing
  set: b7ffcf6aea5bf039
  delta:
  - -84
  - 149
- face: housing
  set: bd94bb96dc3ef315
  delta:
  - 80
  - 54
- face: housing
  set: be3415105c6cc157
  delta:
  - 109
  - -32
- face: housing
  set: be9b45e09521fbbe
  delta:
  - 2
  - 142
- face: housing
  set: bfcbaaefe3e0a75b
  delta:
  - -92
  - -37
- face: housing
  set: bff2eccc7a99d215
  delta:
  - 138
  - 107
- face: housing
  set: c0095814c9e0249f
  delta:
  - 47
  - -159
- face: housing
  set: c0cf3439be430872
  delta:
  - -48
  - -132
- face: housing
  set: c102042316658c40
  delta:
  - 149
  - -36
- face: housing
  set: c125cd1c6270baff
  delta:
  - -147
  - -142
- face: housing
  set: c140d18c77b2b51f
  delta:
  - -86
  - 67
- face: housing
  set: c29b3faa7f6efd15
  delta:
  - 20
  - -159
- face: housing
  set: c30e2b5211150c5a
  delta:
  - 16
  - -79
- face: housing
  set: c33809df3edc02ca
  delta:
  - 70
  - 41
- face: housing
  set: c5d72ac7bf3920c7
  delta:
  - -150
  - 119
- face: housing
  set: c645f6c65bf32731
  delta:
  - 89
  - -37
- face: housing
  set: c64db2b4527278bd
  delta:
  - 13
  - 160
- face: housing
  set: c78f19a0bdab5ceb
  delta:
  - -18
  - -159
- face: housing
  set: c824b1a6aa91914c
  delta:
  - -136
  - -159
- face: housing
  set: cb0970465383e6d9
  delta:
  - 158
  - -124
- face: housing
  set: cc43d6a67d1cd88f
  delta:
  - 117
  - -11
- face: housing
  set: cc819f3dbd5133d0
  delta:
  - 55
  - 141
- face: housing
  set: ce33d4da407bf312
  delta:
  - -72
  - -42
- face: housing
  set: ce3596636bc6c082
  delta:
  - -88
  - 43
- face: housing
  set: ce46cc3509e7bb39
  delta:
  - 138
  - -118
- face: housing
  set: cf6017f0de705ed5
  delta:
  - 58
  - -111
- face: housing
  set: d06a2777c991a46d
  delta:
  - 92
  - 120
- face: housing
  set: d28ce94c3a0179d5
  delta:
  - -135
  - 104
- face: housing
  set: d2fca2d03a9f0236
  delta:
  - 160
  - 100
- face: housing
  set: d3ad9942e3e72950
  delta:
  - 25
  - -121
- face: housing
  set: d494441450d0645d
  delta:
  - 143
  - -56
- face: housing
  set: d88264c739dc5865
  delta:
  - -15
  - 79
- face: housing
  set: da076306ed49de67
  delta:
  - -76
  - 60
- face: housing
  set: dd9a620305c2dc44
  delta:
  - -11
  - 160
- face: housing
  set: dddc03f310103f38
  delta:
  - -68
  - -150
- face: housing
  set: de6b405892f4d169
  delta:
  - -56
  - 103
- face: housing
  set: de961c2960a42986
  delta:
  - 142
  - -7
- face: housing
  set: df4df8790e307b55
  delta:
  - 97
  - 158
- face: housing
  set: e07ffc59a7c0fb81
  delta:
  - 65
  - 48
- face: housing
  set: e1f4db5cebb06cb9
  delta:
  - -16
  - 123
- face: housing
  set: e5d48cc24d4c5598
  delta:
  - -151
  - 14
- face: housing
  set: e6744988aeead7be
  delta:
  - 100
  - 64
- face: housing
  set: e7cdadc6a21a36dc
  delta:
  - 99
  - 7
- face: housing
  set: e885d742bc947b34
  delta:
  - -99
  - -3
- face: housing
  set: e922c4824d732005
  delta:
  - -159
  - -159
- face: housing
  set: ea9ce19f0b242593
  delta:
  - -153
  - -40
- face: housing
  set: eb881e5919169bd3
  delta:
  - 110
  - 142
- face: housing
  set: ec60531a8e95fc55
  delta:
  - 28
  - -87
- face: housing
  set: ecc2f9106d4e6365
  delta:
  - -90
  - -146
- face: housing
  set: ee900841dffcd77d
  delta:
  - -103
  - 57
- face: housing
  set: efbceefecb2d944a
  delta:
  - -59
  - 124
- face: housing
  set: f0926433786afe55
  delta:
  - -69
  - 124
- face: housing
  set: f75936fd48c6868f
  delta:
  - 4
  - -96
- face: housing
  set: f7f6ef51d9042861
  delta:
  - 102
  - -115
- face: housing
  set: f844b4664f78d67a
  delta:
  - -115
  - 125
- face: housing
  set: f8466ce64013af45
  delta:
  - 83
  - 160
- face: housing
  set: f95dc8486e10409a
  delta:
  - -74
  - -159
- face: housing
  set: f9be546d80dc4625
  delta:
  - -159
  - 99
- face: housing
  set: fa27015ca896a856
  delta:
  - -32
  - -144
- face: housing
  set: fbff180fdf259e7b
  delta:
  - -86
  - 111
- face: housing
  set: fc6ee9e8b26b09af
  delta:
  - 159
  - 31
- face: housing
  set: fd27193a13bef740
  delta:
  - 49
  - -136
- face: housing
  set: fe5ca733d6f75d5e
  delta:
  - -91
  - 82
- face: label
  set: 2421a968c8f41145
  delta:
  - -45
  - -96
- face: label
  set: 27c5d9336eebc8cb
  delta:
  - -123
  - -111
- face: label
  set: 3823bc490fa6fe19
  delta:
  - -139
  - -129
- face: label
  set: 3d77e38911e19fde
  delta:
  - -47
  - -84
- face: label
  set: 4b21e7fd8eed4834
  delta:
  - -43
  - -129
- face: label
  set: 6aa17b9e6559d49a
  delta:
  - -101
  - -88
- face: label
  set: abc96117416706ab
  delta:
  - -65
  - -89
- face: label
  set: ae5f45ca18374acb
  delta:
  - -131
  - -129
- face: label
  set: b4c7462d2eb5d6a6
  delta:
  - -87
  - -129
- face: label
  set: bd7cf402d6660d45
  delta:
  - -46
  - -129
- face: label
  set: d07f5cce3c01f791
  delta:
  - -96
  - -111
- face: label
  set: d3a504a5279a8276
  delta:
  - -111
  - -125
- face: label
  set: d7a8b2e31d435fa0
  delta:
  - -121
  - -86
- face: label
  set: e3e50c84958f3845
  delta:
  - -58
  - -113
- face: label
  set: eddb5886c7a9c3ad
  delta:
  - -139
  - -99
- face: recess
  set: 09b4c7ac1baff9a9
  delta:
  - 14
  - -25
- face: recess
  set: 0b36433bc942e8b3
  delta:
  - -7
  - 54
- face: recess
  set: 0c10dc3e8618b5c1
  delta:
  - 28
  - 39
- face: recess
  set: 2562583109803c41
  delta:
  - 2
  - -23
- face: recess
  set: 2bdb7e979f2a4313
  delta:
  - 22
  - -40
- face: recess
  set: 2f3dd174563d6435
  delta:
  - -7
  - -32
- face: recess
  set: 329293f6c20a6443
  delta:
  - -35
  - 37
- face: recess
  set: 4ce02802651601ed
  delta:
  - 43
  - 25
- face: recess
  set: 5df29777f3a56458
  delta:
  - 19
  - -9
- face: recess
  set: 65fcddda0392b7f7
  delta:
  - -17
  - -15
- face: recess
  set: 73c35246beb05cc1
  delta:
  - -38
  - -4
- face: recess
  set: 7ba87e5cf309eb6d
  delta:
  - -41
  - 36
- face: recess
  set: 83b10533eaf17205
  delta:
  - -14
  - 15
- face: recess
  set: 898f4029d5d910dc
  delta:
  - -28
  - -40
- face: recess
  set: 8cc78e3d0760e93e
  delta:
  - 6
  - 26
- face: recess
  set: 9e155a1b0b804a0d
  delta:
  - -30
  - -45
- face: recess
  set: ab0448085e76ee3f
  delta:
  - 52
  - -11
- face: recess
  set: ab6fc9d948729a44
  delta:
  - -36
  - 16
- face: recess
  set: b17d0822856f4b63
  delta:
  - 39
  - 4
- face: recess
  set: b966c8b18118458d
  delta:
  - -54
  - 3
- face: recess
  set: c469f55f88415354
  delta:
  - -12
  - 34
- face: recess
  set: dbaa9e3a9dc43de9
  delta:
  - 33
  - -16
- face: recess
  set: e12fdbb60625e267
  delta:
  - 16
  - -44
- face: recess
  set: e1d85ce2c56c9703
  delta:
  - -21
  - 16
- face: recess
  set: e2bc79d4a85e5b4c
  delta:
  - 5
  - 47
- face: recess
  set: e5d64d395fb490b5
  delta:
  - -37
  - -22
- face: recess
  set: e693818eeaab857e
  delta:
  - 37
  - -26
- face: recess
  set: fca1b1cfe72f4ad7
  delta:
  - -5
  - -43
