# Opening book of map `taskboard_connector`, written by `touch_locator book` (do not edit: it is checked
# against the map, and rebuilt with that command whenever the map changes).
format: touch_locator book 1
map: taskboard_connector
map_fingerprint: f77966fa21c4a7e2
built:
  candidates: 256
  min_cells: 1
  informed_touches: 4.77493125
  book_touches: 4.686937499999999
moves:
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
  set: 05fc479c91ce7555
  delta:
  - 180
  - -30
- face: board
  set: 08ec1804b7b4ab0c
  delta:
  - 177
  - 108
- face: board
  set: 09218773ea4ab135
  delta:
  - 98
  - 163
- face: board
  set: 0aec5a44d8cafa2c
  delta:
  - -180
  - 0
- face: board
  set: 0e9ee2da8312e7bf
  delta:
  - 161
  - 152
- face: board
  set: 116462af3940f246
  delta:
  - -185
  - -167
- face: board
  set: 182159db144e9e43
  delta:
  - -160
  - -95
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
  set: 1e00fe8f65502c49
  delta:
  - 9
  - -160
- face: board
  set: 1f173bc263f72be3
  delta:
  - -180
  - -100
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
  set: 21bf0c48a07ac828
  delta:
  - -113
  - -199
- face: board
  set: 22cf49295e6b59f5
  delta:
  - -133
  - -183
- face: board
  set: 23cc1b7bee269fb3
  delta:
  - -181
  - 101
- face: board
  set: 246f33b605737f71
  delta:
  - -171
  - -182
- face: board
  set: 25317ad5c8071745
  delta:
  - -199
  - -43
- face: board
  set: 2687cfe897fc8daf
  delta:
  - -154
  - -193
- face: board
  set: 27a6e0a27e443425
  delta:
  - 103
  - 182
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
  set: 2f7b956ab17fb3a8
  delta:
  - -176
  - -63
- face: board
  set: 2fa5697dc666ccee
  delta:
  - 198
  - -11
- face: board
  set: 2fdc362eb98f24b1
  delta:
  - -67
  - -181
- face: board
  set: 31429178197c8be5
  delta:
  - 51
  - -179
- face: board
  set: 31a1681f8d03e523
  delta:
  - -166
  - -110
- face: board
  set: 33016eff1b63a37e
  delta:
  - 199
  - -137
- face: board
  set: 340696686cf98cce
  delta:
  - -178
  - 54
- face: board
  set: 356fd0296ce3c5c3
  delta:
  - -75
  - -162
- face: board
  set: 363b6ce2405e3466
  delta:
  - -199
  - -191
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
  set: 3ccac18d253cf1c2
  delta:
  - -186
  - -195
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
  set: 4144ad7bad546b8e
  delta:
  - -113
  - -162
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
  set: 4377d959975415a3
  delta:
  - 146
  - 170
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
  set: 4a7f33b2cc6314c5
  delta:
  - 15
  - -161
- face: board
  set: 4ab9dc4898ff1c98
  delta:
  - -136
  - -162
- face: board
  set: 4b16ff3a56f4ff6c
  delta:
  - 109
  - -161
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
  set: 50203a61bff32bef
  delta:
  - -181
  - -35
- face: board
  set: 535bc79b336f456a
  delta:
  - 160
  - 186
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
  set: 59f9001d2517f5ab
  delta:
  - 188
  - 200
- face: board
  set: 5b8bebb31e58099e
  delta:
  - 160
  - -199
- face: board
  set: 5ddd3c0e38d9ad25
  delta:
  - -119
  - 161
- face: board
  set: 5e06d8611f572ea1
  delta:
  - 150
  - 200
- face: board
  set: 5ea0304cd6297905
  delta:
  - -191
  - -181
- face: board
  set: 5f21bde19b9328c9
  delta:
  - -192
  - -161
- face: board
  set: 610c4d84a1013958
  delta:
  - -75
  - 161
- face: board
  set: 626f8368bfc9fe2f
  delta:
  - -161
  - -136
- face: board
  set: 63e05b36210f2f37
  delta:
  - -196
  - 154
- face: board
  set: 6405f4b1f43018f7
  delta:
  - -25
  - -199
- face: board
  set: 6605b68d3d0f5ff6
  delta:
  - 35
  - -197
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
  set: 6ae8cdf7f5585a80
  delta:
  - -37
  - 198
- face: board
  set: 6d0f09e6f162bbc5
  delta:
  - 200
  - 184
- face: board
  set: 6d54630b7667ce3f
  delta:
  - -19
  - -167
- face: board
  set: 6ec0f67efc12a0a6
  delta:
  - 119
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
  set: 7124e1e5250d9f8a
  delta:
  - -199
  - -141
- face: board
  set: 7415438ff713eec4
  delta:
  - 200
  - 78
- face: board
  set: 74bf7908e88be045
  delta:
  - -36
  - -182
- face: board
  set: 75bd100e2a1dc905
  delta:
  - 161
  - 12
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
  set: 79b2ab50fffb2d65
  delta:
  - -105
  - -181
- face: board
  set: 79ccd9af0fdd27d0
  delta:
  - -199
  - -130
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
  set: 842d962e352653ac
  delta:
  - 119
  - 164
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
  set: 8ed4418a85e1e5c1
  delta:
  - 198
  - 111
- face: board
  set: 90b78e088a7361b8
  delta:
  - -179
  - 32
- face: board
  set: 932565e5de4b7fed
  delta:
  - -93
  - -160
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
  set: 9805c8ab4ef3bc89
  delta:
  - -199
  - 5
- face: board
  set: 9a5ad6fa88880899
  delta:
  - -54
  - -199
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
  set: 9b435b9b6bf49df1
  delta:
  - -88
  - -180
- face: board
  set: 9c508a16448540b9
  delta:
  - -138
  - 178
- face: board
  set: 9cfe464545c192ef
  delta:
  - 194
  - -63
- face: board
  set: 9f9bccd77c3e35e5
  delta:
  - 180
  - 144
- face: board
  set: a00a172ea21fb23d
  delta:
  - -169
  - 153
- face: board
  set: a0650e73a6703725
  delta:
  - -2
  - -178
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
  set: a468259bc7a6e439
  delta:
  - -155
  - 189
- face: board
  set: a4e1ebe34a556ede
  delta:
  - -113
  - 199
- face: board
  set: a57720bc12147655
  delta:
  - -176
  - -129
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
  set: a88eff2ef4017f4b
  delta:
  - 200
  - 149
- face: board
  set: ab183c9f5d7c896b
  delta:
  - -180
  - -20
- face: board
  set: ac00fe7dda3b7e75
  delta:
  - 161
  - -141
- face: board
  set: ac5dc0e8006f79c3
  delta:
  - 161
  - 131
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
  set: b3f3d720428794c4
  delta:
  - 161
  - 93
- face: board
  set: b45fa72407b338ae
  delta:
  - 169
  - 191
- face: board
  set: b47f041a1291d8dd
  delta:
  - -89
  - 180
- face: board
  set: b49064f52b61a4dc
  delta:
  - 134
  - 186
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
  set: bb64d18989ab3204
  delta:
  - -164
  - -157
- face: board
  set: bc7768ec84ff615a
  delta:
  - -5
  - -199
- face: board
  set: bceb5af7996e3c14
  delta:
  - 199
  - -101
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
  set: c34a9c2de164ac64
  delta:
  - 200
  - 165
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
  set: c4e497dba51618be
  delta:
  - -192
  - -46
- face: board
  set: c84f2a67103a9226
  delta:
  - -121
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
  set: cf143f863c479f8b
  delta:
  - -162
  - -43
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
  set: d25a8ac8055fbcc8
  delta:
  - 197
  - 59
- face: board
  set: d27657732f283742
  delta:
  - -38
  - -161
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
  set: d6e7b1479937bc1a
  delta:
  - -199
  - -15
- face: board
  set: d6f1463969c779f8
  delta:
  - 66
  - 179
- face: board
  set: da84080c4d8df495
  delta:
  - 161
  - 94
- face: board
  set: dd1d732a58b753f5
  delta:
  - 24
  - -180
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
  set: e44185e2caf02121
  delta:
  - 179
  - -2
- face: board
  set: e66e1d6c82b26f54
  delta:
  - 183
  - -190
- face: board
  set: eb131ec7e61166d5
  delta:
  - -71
  - 181
- face: board
  set: eb7875c97f1ac8d5
  delta:
  - 181
  - 174
- face: board
  set: eb90a7b2a333d6f3
  delta:
  - -92
  - -199
- face: board
  set: ed7ac7467187ee04
  delta:
  - -161
  - -48
- face: board
  set: ed89c7d815eaa587
  delta:
  - 179
  - -133
- face: board
  set: ee1bd57903cdcadc
  delta:
  - -195
  - -67
- face: board
  set: f01c36ed5f321ce0
  delta:
  - -163
  - 19
- face: board
  set: f2dcbc2e12a25688
  delta:
  - -75
  - -199
- face: board
  set: f3877cf5d0cec608
  delta:
  - 119
  - 170
- face: board
  set: f590bbafb151354b
  delta:
  - -160
  - 5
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
  set: f8c733b6bce0c9d0
  delta:
  - -199
  - -106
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
  set: 02ae607a1d20cb4e
  delta:
  - -39
  - -76
- face: housing
  set: 032ae55c90906cd6
  delta:
  - 156
  - 74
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
  set: 0951aa40d16959bd
  delta:
  - -15
  - 123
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
  - 72
  - 53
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
  set: 0f7cb5fb4e0216a5
  delta:
  - -39
  - -106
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
  set: 15b7cfb9eb3f79bb
  delta:
  - 16
  - -116
- face: housing
  set: 160e8238a2e02429
  delta:
  - -158
  - 62
- face: housing
  set: 16f1b86459104fff
  delta:
  - 149
  - 18
- face: housing
  set: 17cf43547dd43f0d
  delta:
  - 82
  - -158
- face: housing
  set: 18551133fca30a96
  delta:
  - 82
  - -102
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
  set: 1b75ff7f4450e50c
  delta:
  - 63
  - -118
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
  set: 1cb9e5c43349addc
  delta:
  - -53
  - 60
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
  set: 22418f9fad67998f
  delta:
  - 92
  - 48
- face: housing
  set: 2327bf57b346b86d
  delta:
  - 15
  - 124
- face: housing
  set: 24711555f8718ca9
  delta:
  - 101
  - -111
- face: housing
  set: 2514547f05ebf267
  delta:
  - 91
  - 44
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
  set: 29a80428fac47668
  delta:
  - 107
  - 79
- face: housing
  set: 2a5cc58bc76f84e3
  delta:
  - 94
  - 19
- face: housing
  set: 2b33443c62c519a9
  delta:
  - 144
  - -151
- face: housing
  set: 2c1580e11d718bf9
  delta:
  - -128
  - 135
- face: housing
  set: 2d7686d353df07a0
  delta:
  - -24
  - -107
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
  set: 355aed5634f64cfd
  delta:
  - -36
  - 73
- face: housing
  set: 376882d8847a9272
  delta:
  - 96
  - -10
- face: housing
  set: 377fbda09da23d9c
  delta:
  - 144
  - 108
- face: housing
  set: 397b9cf3e8808601
  delta:
  - 89
  - 84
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
  set: 3f5d7e2f69c49a76
  delta:
  - 118
  - -159
- face: housing
  set: 3f67e4db967f7461
  delta:
  - 6
  - -139
- face: housing
  set: 40389441ffd119cc
  delta:
  - -38
  - -114
- face: housing
  set: 42a58ab9a01e2e67
  delta:
  - 64
  - 160
- face: housing
  set: 436d90ec9bf7ddcc
  delta:
  - -104
  - 141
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
  set: 47af270888e05662
  delta:
  - -158
  - -111
- face: housing
  set: 494d8ea81bed7047
  delta:
  - 119
  - 124
- face: housing
  set: 4a5e7ff0c2e60075
  delta:
  - 75
  - 140
- face: housing
  set: 4a956f104d2d3712
  delta:
  - 15
  - -96
- face: housing
  set: 4ada882d238c4c05
  delta:
  - 63
  - -144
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
  set: 4b598f34ad9f3a9f
  delta:
  - 131
  - 90
- face: housing
  set: 4bc10256ccc82360
  delta:
  - -64
  - 143
- face: housing
  set: 4bed1bcc39bc92e1
  delta:
  - 115
  - 103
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
  set: 52a977e152a83a5f
  delta:
  - 109
  - 58
- face: housing
  set: 52c3b7984be3f182
  delta:
  - 86
  - 115
- face: housing
  set: 535154c5bf13c4f1
  delta:
  - 119
  - 39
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
  set: 57638b856db6d5b1
  delta:
  - 2
  - -110
- face: housing
  set: 57edf17f395d3e1f
  delta:
  - 76
  - -134
- face: housing
  set: 596e3450795c3104
  delta:
  - 122
  - 117
- face: housing
  set: 599a3501cd56bc39
  delta:
  - 135
  - -52
- face: housing
  set: 59fcf5f56597ec45
  delta:
  - -70
  - -48
- face: housing
  set: 5ba7fe45c2d57f65
  delta:
  - 95
  - 104
- face: housing
  set: 5dcd5eaa349c4e85
  delta:
  - 142
  - -123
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
  set: 64917d4093b640b0
  delta:
  - -70
  - -79
- face: housing
  set: 6510c0f181ba6ec4
  delta:
  - 16
  - 96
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
  set: 7116ee53c7bfdda5
  delta:
  - -159
  - -59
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
  set: 76930994f25a092f
  delta:
  - -87
  - -17
- face: housing
  set: 78670144c9ed4604
  delta:
  - 159
  - 123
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
  set: 7afca821b202e99b
  delta:
  - 48
  - 110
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
  set: 80c52173cf93cde4
  delta:
  - 159
  - -136
- face: housing
  set: 80e75ee73b6922b5
  delta:
  - -37
  - 73
- face: housing
  set: 830a806cee765bf3
  delta:
  - 156
  - -107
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
  set: 849a45fa8fd307bf
  delta:
  - -31
  - 92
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
  set: 892f15c97371fb95
  delta:
  - -70
  - -69
- face: housing
  set: 8994c64e297ada78
  delta:
  - 118
  - -59
- face: housing
  set: 89e23f586477ea65
  delta:
  - 33
  - -106
- face: housing
  set: 89ef2c825aa1e23b
  delta:
  - 106
  - 122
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
  set: 8b9d54c53571df11
  delta:
  - 43
  - -116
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
  set: 8e1d5853cb444df3
  delta:
  - -114
  - -79
- face: housing
  set: 8fc0118c12cdb1ac
  delta:
  - 78
  - -59
- face: housing
  set: 8fdf1674e78ff054
  delta:
  - 18
  - 123
- face: housing
  set: 90aed5488f5a2744
  delta:
  - -57
  - -79
- face: housing
  set: 90e8178852481ef0
  delta:
  - 34
  - -106
- face: housing
  set: 93da90b6e522bb9c
  delta:
  - -81
  - 92
- face: housing
  set: 94abf3f9d6196896
  delta:
  - 152
  - -93
- face: housing
  set: 96cd1a4e9027e213
  delta:
  - -67
  - 57
- face: housing
  set: 991895ea868fca6c
  delta:
  - 109
  - -141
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
  set: 9d209d946adc4d29
  delta:
  - 110
  - -114
- face: housing
  set: 9d4c492bb8602496
  delta:
  - 24
  - 77
- face: housing
  set: a1b05f3d27dc19bb
  delta:
  - -37
  - 112
- face: housing
  set: a1ee7257ddeee470
  delta:
  - -56
  - 80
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
  set: a71c5f9ce51a3971
  delta:
  - 130
  - 160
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
  set: ab89aeb2eff7b9a1
  delta:
  - 27
  - -77
- face: housing
  set: ae017d001312c32a
  delta:
  - -69
  - 110
- face: housing
  set: ae28c4b5c84abcee
  delta:
  - 91
  - 62
- face: housing
  set: ae4b6c407cce2de2
  delta:
  - 74
  - 102
- face: housing
  set: aebe2d718e86b58d
  delta:
  - -65
  - -145
- face: housing
  set: affdf305b5afd846
  delta:
  - -15
  - 79
- face: housing
  set: b3374091a800e634
  delta:
  - 88
  - -128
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
  set: b7ffcf6aea5bf039
  delta:
  - -84
  - 149
- face: housing
  set: baffe45dfc3aa76d
  delta:
  - 116
  - 39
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
  set: beb89b9e629bb879
  delta:
  - -20
  - -92
- face: housing
  set: bfcbaaefe3e0a75b
  delta:
  - -92
  - -37
- face: housing
  set: c0095814c9e0249f
  delta:
  - 47
  - -159
- face: housing
  set: c02410e3b9269717
  delta:
  - 1
  - 111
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
  set: c33809df3edc02ca
  delta:
  - 70
  - 41
- face: housing
  set: c50095cfe045e21f
  delta:
  - -54
  - -62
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
  set: cac296e48c44e42c
  delta:
  - 130
  - -106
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
  set: ce26e1c38a36340b
  delta:
  - 24
  - 116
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
  set: cf74ac23a764c625
  delta:
  - -67
  - -46
- face: housing
  set: d0b8da76dc759be8
  delta:
  - 137
  - 70
- face: housing
  set: d28ce94c3a0179d5
  delta:
  - -135
  - 104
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
  set: d559999e63bf9f4b
  delta:
  - 51
  - 84
- face: housing
  set: d6b5784c8e0e7301
  delta:
  - -5
  - -106
- face: housing
  set: d8b47340ab45b685
  delta:
  - 61
  - 110
- face: housing
  set: da076306ed49de67
  delta:
  - -76
  - 60
- face: housing
  set: da56361727d04b1e
  delta:
  - -3
  - -80
- face: housing
  set: dd9a620305c2dc44
  delta:
  - -11
  - 160
- face: housing
  set: de961c2960a42986
  delta:
  - 142
  - -7
- face: housing
  set: de994020ec2e9d01
  delta:
  - 139
  - 27
- face: housing
  set: df27fae00898f4b1
  delta:
  - 138
  - 47
- face: housing
  set: df4df8790e307b55
  delta:
  - 97
  - 158
- face: housing
  set: e5d48cc24d4c5598
  delta:
  - -151
  - 14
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
  set: ea8b27e5597b01bd
  delta:
  - 113
  - 123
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
  set: ecfbd7b8034ea39e
  delta:
  - -39
  - -96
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
  set: f2458d36067dc775
  delta:
  - 55
  - 64
- face: housing
  set: f6f59ff47833e74a
  delta:
  - 128
  - 50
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
  set: f93b12eb24e0fcde
  delta:
  - 151
  - 37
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
  set: f9df0188a71e5a29
  delta:
  - -52
  - 99
- face: housing
  set: f9fa10d702b18bc6
  delta:
  - -17
  - -116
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
  set: fd27193a13bef740
  delta:
  - 49
  - -136
- face: housing
  set: fe5ca733d6f75d5e
  delta:
  - -91
  - 82
- face: housing
  set: fff28646ad534154
  delta:
  - -2
  - 81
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
