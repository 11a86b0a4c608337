# Opening book of map `audio_socket`, written by `touch_locator book` (do not edit: it is checked
# against the map, and rebuilt with that command whenever the map changes).
format: touch_locator book 1
map: audio_socket
map_fingerprint: 8040a76fb3846602
built:
  candidates: 256
  min_cells: 1
  informed_touches: 8.48809375
  book_touches: 7.98245625
  deep:
    cells: 20000
    candidates: 24
    inner: 24
moves:
- face: housing
  set: 009900e39c8ab049
  delta:
  - 49
  - -80
- face: housing
  set: 00f6218d7753f444
  delta:
  - -88
  - -46
- face: housing
  set: 01ec7ff0e8e5fa4c
  delta:
  - -76
  - 44
- face: housing
  set: 03fb3d317a7a48c3
  delta:
  - -56
  - 83
- face: housing
  set: 069e6e21378ec6a5
  delta:
  - 9
  - 96
- face: housing
  set: 0844c6f49255bb4e
  delta:
  - 11
  - 43
- face: housing
  set: 0a8090fdd7ea77f2
  delta:
  - 33
  - -71
- face: housing
  set: 0cf93c9e480c014e
  delta:
  - -47
  - -75
- face: housing
  set: 0e0d3087af869d58
  delta:
  - -32
  - 49
- face: housing
  set: 13455575c4a91375
  delta:
  - -54
  - 30
- face: housing
  set: 1482fdc41e16728d
  delta:
  - 15
  - 60
- face: housing
  set: 14a985a3789cff75
  delta:
  - -6
  - 85
- face: housing
  set: 17676a14e91a93ab
  delta:
  - 82
  - -57
- face: housing
  set: 1a598aeaf9abac09
  delta:
  - -29
  - 2
- face: housing
  set: 1acd612714c18bbb
  delta:
  - -96
  - -25
- face: housing
  set: 1adca3ad559c2911
  delta:
  - 9
  - 98
- face: housing
  set: 1cda3697e5a75560
  delta:
  - -8
  - -34
- face: housing
  set: 24465846a76ddcf9
  delta:
  - 68
  - 29
- face: housing
  set: 277194198194cebd
  delta:
  - -76
  - -62
- face: housing
  set: 29d59a9ea69fd20d
  delta:
  - 66
  - -73
- face: housing
  set: 2a059ecb3be5dbb6
  delta:
  - -42
  - 5
- face: housing
  set: 30177b5d063fdfdf
  delta:
  - 35
  - 22
- face: housing
  set: 3abb2aaf7518c762
  delta:
  - 54
  - -8
- face: housing
  set: 3c4f839fad4efede
  delta:
  - 53
  - 76
- face: housing
  set: 3cb7bec451edc891
  delta:
  - -20
  - 36
- face: housing
  set: 3d3da4df444f95d6
  delta:
  - -58
  - -4
- face: housing
  set: 41317a5a16ed728b
  delta:
  - -9
  - 100
- face: housing
  set: 4169f8613a58ab8c
  delta:
  - -37
  - -56
- face: housing
  set: 4197b498a14f2b64
  delta:
  - 59
  - 9
- face: housing
  set: 41d5bb1873cc8831
  delta:
  - -13
  - 66
- face: housing
  set: 454f52fd41ad0fee
  delta:
  - -39
  - -91
- face: housing
  set: 47245f7c90121cb5
  delta:
  - 98
  - 10
- face: housing
  set: 48f73ad1a48098e5
  delta:
  - -76
  - 27
- face: housing
  set: 4cac304c97758a48
  delta:
  - -93
  - -6
- face: housing
  set: 4ccda60f91e2ffc1
  delta:
  - 33
  - -94
- face: housing
  set: 4fa466563cce5b71
  delta:
  - -16
  - -82
- face: housing
  set: 5064e61f98da0eae
  delta:
  - -83
  - 19
- face: housing
  set: 56528555ab43c26d
  delta:
  - -26
  - -33
- face: housing
  set: 579c34387337d548
  delta:
  - -22
  - -14
- face: housing
  set: 601ec48c0dc93347
  delta:
  - -5
  - -66
- face: housing
  set: 641bd4f929b88051
  delta:
  - 45
  - -53
- face: housing
  set: 6740918beac95988
  delta:
  - 29
  - -8
- face: housing
  set: 69f067cd147fea43
  delta:
  - 38
  - -20
- face: housing
  set: 6c8d9cb570188502
  delta:
  - -18
  - 84
- face: housing
  set: 6dc241c203c398ea
  delta:
  - -26
  - 20
- face: housing
  set: 71dee525828885ac
  delta:
  - -70
  - 71
- face: housing
  set: 74d78ae4f9e97ac5
  delta:
  - -8
  - -36
- face: housing
  set: 7a167402236e3a42
  delta:
  - 26
  - 92
- face: housing
  set: 7b11643ddbe06d29
  delta:
  - -29
  - -31
- face: housing
  set: 7c4bb52f52940ae9
  delta:
  - 34
  - -38
- face: housing
  set: 7d29bccc614dccd8
  delta:
  - -44
  - -19
- face: housing
  set: 7f4343217423c72b
  delta:
  - -79
  - -31
- face: housing
  set: 821f87c97d8c0213
  delta:
  - 17
  - -63
- face: housing
  set: 896b2e2347d96160
  delta:
  - 59
  - -22
- face: housing
  set: 8b67671c00c57585
  delta:
  - 15
  - -89
- face: housing
  set: 8c246518c5aaf3f5
  delta:
  - 31
  - 77
- face: housing
  set: 8d285b5108ea07a1
  delta:
  - 13
  - 77
- face: housing
  set: 8d6e70067238d1b5
  delta:
  - 69
  - 49
- face: housing
  set: 92caebe9144128ca
  delta:
  - -54
  - 64
- face: housing
  set: 9328ddbdc38b9ed7
  delta:
  - 69
  - 67
- face: housing
  set: 94651fafa2138413
  delta:
  - -94
  - 33
- face: housing
  set: 95d1c7ef69d3bf8c
  delta:
  - -20
  - -50
- face: housing
  set: 9636984a531f8d18
  delta:
  - 8
  - -48
- face: housing
  set: 96833704e70aede7
  delta:
  - -49
  - -28
- face: housing
  set: 972f6a61bc0d8a65
  delta:
  - 33
  - -88
- face: housing
  set: 9859bdce5d8e2be5
  delta:
  - 67
  - 5
- face: housing
  set: a35297e3216ff4c9
  delta:
  - 87
  - -5
- face: housing
  set: af5965292d51154d
  delta:
  - 1
  - -22
- face: housing
  set: afef93618dd9edbd
  delta:
  - 85
  - 44
- face: housing
  set: b370833a2563d869
  delta:
  - 18
  - -28
- face: housing
  set: bd8ca2a0aa4cbfb9
  delta:
  - -98
  - 12
- face: housing
  set: bdf7a93417b419ac
  delta:
  - 64
  - -55
- face: housing
  set: bf35a9f96c21a195
  delta:
  - -64
  - -75
- face: housing
  set: c2b8a9ec95e12af7
  delta:
  - 42
  - 5
- face: housing
  set: c30babe3385cf57c
  delta:
  - -56
  - 13
- face: housing
  set: c5dfa261a19163cd
  delta:
  - -41
  - 50
- face: housing
  set: c9db9c9917bd60dd
  delta:
  - 7
  - 17
- face: housing
  set: ce01e944529f7d73
  delta:
  - -52
  - -46
- face: housing
  set: d2bc0219cdb2139e
  delta:
  - 84
  - -35
- face: housing
  set: d966311d3a1769e4
  delta:
  - 56
  - 37
- face: housing
  set: d9f8b9464d97bc99
  delta:
  - -36
  - 81
- face: housing
  set: e03c7273dc4e6a5d
  delta:
  - 91
  - 27
- face: housing
  set: e044f029972cf7bc
  delta:
  - -9
  - -99
- face: housing
  set: e04a7014fd81ba03
  delta:
  - 38
  - 60
- face: housing
  set: e0986ecac96f0671
  delta:
  - 29
  - 39
- face: housing
  set: e3e42ae04a2c28d5
  delta:
  - 96
  - -21
- face: housing
  set: e61b1a1b7989ed74
  delta:
  - -76
  - -13
- face: housing
  set: e8b8c9238fb8c523
  delta:
  - 4
  - 60
- face: housing
  set: ec249bbf319252f7
  delta:
  - 53
  - 26
- face: housing
  set: ed754164162c42be
  delta:
  - 11
  - -31
- face: housing
  set: f48a561c1d511f82
  delta:
  - -74
  - 3
- face: housing
  set: ff440be8bc085644
  delta:
  - -35
  - -63
- face: table
  set: 005175ded54534d3
  delta:
  - -175
  - -168
- face: table
  set: 005699c67914cd42
  delta:
  - 74
  - 100
- face: table
  set: 00807f8133dd0c0c
  delta:
  - 8
  - -100
- face: table
  set: 00f20a60c6887f61
  delta:
  - 58
  - -199
- face: table
  set: 01005e8b961a4480
  delta:
  - -27
  - -97
- face: table
  set: 0106adee8941deaa
  delta:
  - -78
  - 68
- face: table
  set: 012e8463bee441f5
  delta:
  - -173
  - 200
- face: table
  set: 018d95b53346084c
  delta:
  - 197
  - -83
- face: table
  set: 02757ba50067d1b2
  delta:
  - 132
  - 155
- face: table
  set: 02fcb567e68e9986
  delta:
  - 193
  - 57
- face: table
  set: 038eb592a415a4cd
  delta:
  - 69
  - -108
- face: table
  set: 043e7131c44a5bd2
  delta:
  - -138
  - -40
- face: table
  set: 056ad532c60cdcca
  delta:
  - -102
  - -106
- face: table
  set: 0698a304423984c5
  delta:
  - -115
  - 134
- face: table
  set: 06c7ff12fef8485d
  delta:
  - -167
  - 172
- face: table
  set: 075084a91b922f57
  delta:
  - -177
  - -123
- face: table
  set: 07f5417b64587c52
  delta:
  - -59
  - 100
- face: table
  set: 08f8a34a146683cc
  delta:
  - -165
  - 102
- face: table
  set: 090aa9440438f915
  delta:
  - -129
  - 5
- face: table
  set: 09a0713ccbf05285
  delta:
  - -199
  - 132
- face: table
  set: 0a66078061091dc9
  delta:
  - 9
  - -105
- face: table
  set: 0aa7e6e40e0ec7f5
  delta:
  - -58
  - -108
- face: table
  set: 0ad9d715717a06b9
  delta:
  - 185
  - 188
- face: table
  set: 0add4b2a3ce2869b
  delta:
  - -18
  - -183
- face: table
  set: 0b1a2c8657c0a3cf
  delta:
  - -111
  - 148
- face: table
  set: 0bc9a96bdeab48d5
  delta:
  - 114
  - -199
- face: table
  set: 0c35409a0b3e4b6c
  delta:
  - 6
  - 157
- face: table
  set: 0d3bcad341129cdd
  delta:
  - 147
  - 110
- face: table
  set: 0d98f00a038e6de1
  delta:
  - -155
  - -83
- face: table
  set: 0dbf8ab1956167b3
  delta:
  - 141
  - -80
- face: table
  set: 0ddb9a06483aa0f5
  delta:
  - 113
  - 91
- face: table
  set: 0f65c02dc4f3e638
  delta:
  - 91
  - -146
- face: table
  set: 100976484a716f9f
  delta:
  - -154
  - 160
- face: table
  set: 10f320e32714ac78
  delta:
  - -159
  - 29
- face: table
  set: 11373fedbb9cd213
  delta:
  - -146
  - 127
- face: table
  set: 1187f47a7e748daf
  delta:
  - -113
  - -92
- face: table
  set: 12e755ae802cfab4
  delta:
  - -167
  - 45
- face: table
  set: 143fd355cbcd85de
  delta:
  - -190
  - -72
- face: table
  set: 14f8f81dbedcc4b7
  delta:
  - -30
  - 180
- face: table
  set: 16692f2900ceaa67
  delta:
  - -194
  - -160
- face: table
  set: 170c89eb9e738800
  delta:
  - -142
  - -196
- face: table
  set: 1765189d338df987
  delta:
  - -112
  - -122
- face: table
  set: 181dfc41d06d4b2a
  delta:
  - 200
  - -19
- face: table
  set: 182c1a27e704af9c
  delta:
  - -199
  - -17
- face: table
  set: 19942058434e0893
  delta:
  - -99
  - -174
- face: table
  set: 1b1a69807ee8fe7d
  delta:
  - 92
  - 41
- face: table
  set: 1b1e87bd5b3985f5
  delta:
  - -199
  - 90
- face: table
  set: 1bd2358ebcecdc2b
  delta:
  - 7
  - -141
- face: table
  set: 1cda66e88079ab3c
  delta:
  - -93
  - 154
- face: table
  set: 1d6f11a11b209157
  delta:
  - -18
  - 115
- face: table
  set: 1f18f8d3b941ebdd
  delta:
  - 110
  - 36
- face: table
  set: 1fe694bb6322d860
  delta:
  - -139
  - 88
- face: table
  set: 20681c97a355c58a
  delta:
  - -197
  - -40
- face: table
  set: 208df8b83ce5c353
  delta:
  - 43
  - -113
- face: table
  set: 20e60964b0f02d7e
  delta:
  - 116
  - 16
- face: table
  set: 221402c57846e6eb
  delta:
  - -44
  - -183
- face: table
  set: 221f0b9151ceaafc
  delta:
  - 173
  - 32
- face: table
  set: 22597bb9f1d4a13f
  delta:
  - -81
  - -153
- face: table
  set: 2279be6c2d8e1a7e
  delta:
  - 56
  - 85
- face: table
  set: 229fbd122caea665
  delta:
  - -11
  - -198
- face: table
  set: 22c71324d821c905
  delta:
  - 18
  - 130
- face: table
  set: 22e0ca6dbefcffb4
  delta:
  - 71
  - 173
- face: table
  set: 239f9eb30aaf11c8
  delta:
  - -79
  - 143
- face: table
  set: 243a17cdab522926
  delta:
  - 199
  - -29
- face: table
  set: 26d1f04c951b19e5
  delta:
  - 106
  - -54
- face: table
  set: 26dcafdf1447bfb4
  delta:
  - 168
  - -3
- face: table
  set: 2716bf112af69f62
  delta:
  - -56
  - 136
- face: table
  set: 2767f90e01b6c556
  delta:
  - -197
  - 68
- face: table
  set: 2796b6437108b4b3
  delta:
  - 110
  - 136
- face: table
  set: 282a6f0e8682ef88
  delta:
  - -166
  - 62
- face: table
  set: 28c9bdc211d2c601
  delta:
  - -72
  - -119
- face: table
  set: 294d2ffa9c768347
  delta:
  - 112
  - -138
- face: table
  set: 297b124b63c8abb2
  delta:
  - -162
  - -120
- face: table
  set: 2b99d298a9a2ff93
  delta:
  - 125
  - -184
- face: table
  set: 2d6ff0048546ed44
  delta:
  - 145
  - 172
- face: table
  set: 2df9d5473f0dfaed
  delta:
  - 99
  - 177
- face: table
  set: 2dfb5faf7d9e6b70
  delta:
  - -43
  - -165
- face: table
  set: 2f16cfd67343c7ac
  delta:
  - -126
  - 119
- face: table
  set: 2f78ddfb4fd04f4d
  delta:
  - -124
  - -35
- face: table
  set: 2fc88aa8b2d52b9a
  delta:
  - 120
  - -23
- face: table
  set: 3080f33e5cc849cf
  delta:
  - -5
  - -170
- face: table
  set: 31712388921f5f3b
  delta:
  - -142
  - -113
- face: table
  set: 31f1f0768f14c635
  delta:
  - -199
  - 130
- face: table
  set: 326f50619ee98189
  delta:
  - 59
  - -167
- face: table
  set: 33b5c9ac9b59c87d
  delta:
  - -161
  - -13
- face: table
  set: 34eafbe73e529370
  delta:
  - -183
  - 123
- face: table
  set: 35c152ba70945935
  delta:
  - -158
  - -173
- face: table
  set: 377f42588774df5f
  delta:
  - -172
  - -45
- face: table
  set: 378b4d2e40ac67bb
  delta:
  - 186
  - -42
- face: table
  set: 37d32e636f792d88
  delta:
  - -78
  - 161
- face: table
  set: 37e5cefa8b5f8438
  delta:
  - 140
  - 199
- face: table
  set: 38d51a80567c1ac7
  delta:
  - 115
  - 154
- face: table
  set: 391e4b9acd623f7b
  delta:
  - -150
  - 109
- face: table
  set: 3afe7b81c4ba61bf
  delta:
  - 9
  - -183
- face: table
  set: 3b3b60568c594dcc
  delta:
  - -45
  - 112
- face: table
  set: 3cbc4fecc67960ec
  delta:
  - -24
  - 153
- face: table
  set: 3cd6e0d050cfc3c2
  delta:
  - 36
  - -130
- face: table
  set: 3cdd2dd0c1128896
  delta:
  - 94
  - -68
- face: table
  set: 3dbb3f293625d099
  delta:
  - -199
  - 0
- face: table
  set: 3e0614f3ceb8b2a8
  delta:
  - -108
  - -194
- face: table
  set: 3e1a1f5c54b1c537
  delta:
  - -131
  - -98
- face: table
  set: 3e78c3458d6fb326
  delta:
  - -90
  - -47
- face: table
  set: 3ef5ef4f71a8847e
  delta:
  - -148
  - -66
- face: table
  set: 4021802bf4ed49b3
  delta:
  - 150
  - -29
- face: table
  set: 406487a9d09961be
  delta:
  - -66
  - 117
- face: table
  set: 40a96675a2db80e3
  delta:
  - 192
  - -123
- face: table
  set: 4163c8cf6a89ca05
  delta:
  - -139
  - 50
- face: table
  set: 418ae00ee42d7da0
  delta:
  - 176
  - 61
- face: table
  set: 426e0a07d1b1ddd3
  delta:
  - 11
  - 175
- face: table
  set: 4322b75af1144065
  delta:
  - -15
  - 169
- face: table
  set: 438a81d6a9f1ff12
  delta:
  - -35
  - 197
- face: table
  set: 43c2ac3679a5afb2
  delta:
  - -190
  - 152
- face: table
  set: 44fc4e34bbc179f4
  delta:
  - -127
  - -177
- face: table
  set: 45212ae32d908296
  delta:
  - 103
  - 3
- face: table
  set: 4545bf06a5e52bae
  delta:
  - 12
  - -165
- face: table
  set: 4594366d955bf447
  delta:
  - 138
  - -109
- face: table
  set: 45eb6c8a58c62fc4
  delta:
  - 173
  - -126
- face: table
  set: 4692304e53e33d2f
  delta:
  - 49
  - 198
- face: table
  set: 47298e50afefa381
  delta:
  - -69
  - -159
- face: table
  set: 489a799300b41eed
  delta:
  - -199
  - 23
- face: table
  set: 492094b3f51f9164
  delta:
  - 196
  - 0
- face: table
  set: 4a403e9d519d5491
  delta:
  - 166
  - -158
- face: table
  set: 4a7aa8c3d38e87cf
  delta:
  - -141
  - -83
- face: table
  set: 4abef4497d71efd4
  delta:
  - 98
  - 45
- face: table
  set: 4ce9c72e2d9c6cb4
  delta:
  - -143
  - -158
- face: table
  set: 4ded5f8527cd10aa
  delta:
  - -131
  - -31
- face: table
  set: 4ea766e80912c0ba
  delta:
  - 159
  - -50
- face: table
  set: 4ec16601c45557b7
  delta:
  - 56
  - -115
- face: table
  set: 4fbe0bdf6d493854
  delta:
  - 169
  - -78
- face: table
  set: 4fded145ce966bd0
  delta:
  - 134
  - 97
- face: table
  set: 4fdf98b865a2e349
  delta:
  - 29
  - 144
- face: table
  set: 51ad489a60836d52
  delta:
  - -133
  - -135
- face: table
  set: 522bdf28642aac79
  delta:
  - -45
  - -128
- face: table
  set: 5314be365f8404c5
  delta:
  - -25
  - -128
- face: table
  set: 545e83a70db0408c
  delta:
  - -107
  - 163
- face: table
  set: 54be30d5ca4ae4b7
  delta:
  - 179
  - 108
- face: table
  set: 55ae26b7c5730802
  delta:
  - -188
  - -109
- face: table
  set: 5676711e2708953a
  delta:
  - -106
  - -160
- face: table
  set: 57010a014c1281d7
  delta:
  - 73
  - 148
- face: table
  set: 578f483dfbd1ef91
  delta:
  - 137
  - 80
- face: table
  set: 583ca33a3149ba97
  delta:
  - -139
  - 106
- face: table
  set: 58406318ccbc0878
  delta:
  - 49
  - 101
- face: table
  set: 58a1a9eeb1839b4a
  delta:
  - 192
  - 36
- face: table
  set: 58eb2196ed3be9a4
  delta:
  - -150
  - -142
- face: table
  set: 595a8c0467766365
  delta:
  - -154
  - 194
- face: table
  set: 59f137df4512cc83
  delta:
  - 94
  - 148
- face: table
  set: 5ab19172dca2fae4
  delta:
  - -131
  - 197
- face: table
  set: 5c634fce5f5f07ac
  delta:
  - 104
  - 61
- face: table
  set: 5cc9b2bd071703d8
  delta:
  - -183
  - -152
- face: table
  set: 5d497903c2ba4bc5
  delta:
  - 200
  - 84
- face: table
  set: 5dc57c86ba015a0d
  delta:
  - -14
  - -155
- face: table
  set: 5e7fd1455b8dbb52
  delta:
  - -172
  - -76
- face: table
  set: 60381fa47a7401f6
  delta:
  - 38
  - 167
- face: table
  set: 613dec8432693c75
  delta:
  - -82
  - 185
- face: table
  set: 61751f56737e1ab1
  delta:
  - 169
  - -140
- face: table
  set: 6189726815cc1637
  delta:
  - -199
  - 158
- face: table
  set: 61c8158e36eb844f
  delta:
  - -171
  - 144
- face: table
  set: 626371dd67470125
  delta:
  - 8
  - 123
- face: table
  set: 6282858e640d839b
  delta:
  - -109
  - -24
- face: table
  set: 631e02b751ed16c0
  delta:
  - 93
  - -109
- face: table
  set: 6358edd097f5598b
  delta:
  - 63
  - -150
- face: table
  set: 63db5bb2f269cbde
  delta:
  - -50
  - -199
- face: table
  set: 63dd623f804527eb
  delta:
  - -137
  - 179
- face: table
  set: 66b4b6352be8b0b1
  delta:
  - 166
  - 102
- face: table
  set: 66d5bc0edf843d09
  delta:
  - 106
  - 107
- face: table
  set: 670691e79e741dda
  delta:
  - 137
  - -16
- face: table
  set: 67079f191f92baf2
  delta:
  - 119
  - 70
- face: table
  set: 6754cd763ffe8bb4
  delta:
  - 111
  - 200
- face: table
  set: 68684dcf8ac12d5f
  delta:
  - 159
  - 60
- face: table
  set: 6880d7782eaa75d5
  delta:
  - -100
  - 19
- face: table
  set: 68956b9eb38b196c
  delta:
  - -123
  - 94
- face: table
  set: 690e9052d91727e5
  delta:
  - 141
  - 63
- face: table
  set: 69ad7fa8a0be6645
  delta:
  - -73
  - -69
- face: table
  set: 6a339d8dc1cf682c
  delta:
  - 26
  - -177
- face: table
  set: 6af0aa03042091d5
  delta:
  - 130
  - -93
- face: table
  set: 6bc1c3453f5090b5
  delta:
  - -7
  - -117
- face: table
  set: 6c59d603a08a0282
  delta:
  - -169
  - -199
- face: table
  set: 6c5cc89b5d7b9a69
  delta:
  - 74
  - 118
- face: table
  set: 6c69a362d9bdf3ee
  delta:
  - 153
  - -101
- face: table
  set: 6c9ae19c7757a330
  delta:
  - 11
  - 192
- face: table
  set: 6d77c9cc42a62881
  delta:
  - 172
  - -97
- face: table
  set: 6e4741a8d0eb240b
  delta:
  - 70
  - -91
- face: table
  set: 6e6eb90f747560f7
  delta:
  - 151
  - 149
- face: table
  set: 6f0dae5e963c999a
  delta:
  - 22
  - 112
- face: table
  set: 6fcd196cc474f41c
  delta:
  - 18
  - -149
- face: table
  set: 6fe14847309924f2
  delta:
  - 130
  - -140
- face: table
  set: 72a1abbb28e7d197
  delta:
  - 76
  - 148
- face: table
  set: 72c6781d0dc94de4
  delta:
  - -184
  - 14
- face: table
  set: 72e2b55993c87f37
  delta:
  - -54
  - 131
- face: table
  set: 735e13268ba448af
  delta:
  - 190
  - -130
- face: table
  set: 743a2ca60eb2cebe
  delta:
  - 115
  - 149
- face: table
  set: 747f7b673fd93615
  delta:
  - 107
  - -97
- face: table
  set: 7524440bbd76346e
  delta:
  - -179
  - 90
- face: table
  set: 77249c89e8862eb7
  delta:
  - -41
  - 147
- face: table
  set: 781936357d70ba95
  delta:
  - 67
  - 200
- face: table
  set: 7a46beb9969e07dc
  delta:
  - 157
  - -118
- face: table
  set: 7a9b787c0fbdbaeb
  delta:
  - -123
  - -29
- face: table
  set: 7b5372241ea3f68d
  delta:
  - 155
  - -145
- face: table
  set: 7b92f810caf01f66
  delta:
  - -132
  - 132
- face: table
  set: 7ba1ad365aa35735
  delta:
  - 106
  - -121
- face: table
  set: 7c294790edebe737
  delta:
  - -135
  - 17
- face: table
  set: 7c7f56cd9ee7465d
  delta:
  - 144
  - 31
- face: table
  set: 7cb5a3b5e7cf344f
  delta:
  - 166
  - -42
- face: table
  set: 7dd8dd1c408ac2aa
  delta:
  - 123
  - -51
- face: table
  set: 7e15abbb62eda1f4
  delta:
  - 165
  - -160
- face: table
  set: 7e87fb990a513c7a
  delta:
  - -179
  - -14
- face: table
  set: 7e98beb07671c084
  delta:
  - 9
  - -108
- face: table
  set: 7f77b60f4c3b3ce6
  delta:
  - -108
  - 183
- face: table
  set: 8016a2c7a7c9bfff
  delta:
  - -70
  - 84
- face: table
  set: 80896c22f43e91cc
  delta:
  - 166
  - -60
- face: table
  set: 80d6fa1f7383bc3c
  delta:
  - -91
  - -149
- face: table
  set: 812a4dc2711890d4
  delta:
  - -123
  - -12
- face: table
  set: 8173d5e473a9ebfd
  delta:
  - 141
  - 1
- face: table
  set: 82510c01cf688e25
  delta:
  - -2
  - 101
- face: table
  set: 82d734357d74d468
  delta:
  - 123
  - -81
- face: table
  set: 8382d7adb8941a28
  delta:
  - 188
  - 75
- face: table
  set: 83abc6771f985329
  delta:
  - -31
  - -146
- face: table
  set: 8443a4de3ef4b776
  delta:
  - -186
  - 170
- face: table
  set: 8644c795621084cd
  delta:
  - -125
  - -34
- face: table
  set: 88165eff45050684
  delta:
  - 155
  - 197
- face: table
  set: 8839b2fd717c2a0b
  delta:
  - 189
  - 159
- face: table
  set: 89105f25351afc32
  delta:
  - 70
  - 74
- face: table
  set: 89e648cf684a0ca3
  delta:
  - 152
  - -67
- face: table
  set: 8a1f6e929cffbf1e
  delta:
  - 183
  - -13
- face: table
  set: 8a86cca7bb991eac
  delta:
  - 184
  - -71
- face: table
  set: 8a98cbbf9cd9bb25
  delta:
  - -199
  - 104
- face: table
  set: 8b44b2d9cbc914bc
  delta:
  - 2
  - 125
- face: table
  set: 8b580b1c284819f4
  delta:
  - 119
  - 57
- face: table
  set: 8b68e9792574cf8d
  delta:
  - 98
  - -38
- face: table
  set: 8bc5f07588c189b1
  delta:
  - -45
  - -95
- face: table
  set: 8c09141e9b26df97
  delta:
  - 95
  - -139
- face: table
  set: 8c175c05b10eb606
  delta:
  - 169
  - -192
- face: table
  set: 8c3353eeb0e49e66
  delta:
  - 147
  - 100
- face: table
  set: 8c4c9ccc43647a22
  delta:
  - -89
  - 91
- face: table
  set: 8cc880d2c40d16dd
  delta:
  - -73
  - -183
- face: table
  set: 8d0143ad15560179
  delta:
  - -111
  - 4
- face: table
  set: 8d06016a6c49490b
  delta:
  - 10
  - -133
- face: table
  set: 8d6f8952193574e7
  delta:
  - 44
  - 185
- face: table
  set: 8db73629759053a8
  delta:
  - -7
  - 169
- face: table
  set: 8e4c1da84533df45
  delta:
  - 26
  - 183
- face: table
  set: 8eea50ed4282f0b0
  delta:
  - 198
  - 144
- face: table
  set: 8f588b9b5473ad0e
  delta:
  - -147
  - -158
- face: table
  set: 8f6bd6b0c37de954
  delta:
  - -157
  - -104
- face: table
  set: 8fc02faf03ffe169
  delta:
  - -27
  - -166
- face: table
  set: 91f9272ae5300245
  delta:
  - -199
  - 29
- face: table
  set: 92b1329f546fea28
  delta:
  - 65
  - 183
- face: table
  set: 93594880f8a26ef6
  delta:
  - -164
  - 133
- face: table
  set: 93800d729ff914cd
  delta:
  - -127
  - -107
- face: table
  set: 945dd1da7e101d91
  delta:
  - 156
  - -186
- face: table
  set: 94ad4117844471d9
  delta:
  - -103
  - 20
- face: table
  set: 959dbbc1b5b831f2
  delta:
  - 100
  - 78
- face: table
  set: 968f222595a55a65
  delta:
  - 121
  - -5
- face: table
  set: 97199533ba975a61
  delta:
  - -128
  - 164
- face: table
  set: 97468972f6e3cd00
  delta:
  - -183
  - -187
- face: table
  set: 97491fef1e1a054f
  delta:
  - -45
  - -146
- face: table
  set: 9832fcd90effbe59
  delta:
  - 147
  - -158
- face: table
  set: 9859785d158b501e
  delta:
  - 196
  - -57
- face: table
  set: 987ba9baf627d25b
  delta:
  - -128
  - 154
- face: table
  set: 989dee88bb9d547c
  delta:
  - 170
  - 39
- face: table
  set: 9a9c1629912a1fc5
  delta:
  - 200
  - 143
- face: table
  set: 9bf670a7aecda4f3
  delta:
  - 146
  - -37
- face: table
  set: 9c802ad4af1b1380
  delta:
  - -53
  - 180
- face: table
  set: 9d01b2f83bd7980d
  delta:
  - -163
  - 96
- face: table
  set: 9d29b974da2e2e15
  delta:
  - -103
  - -137
- face: table
  set: 9d43f8ec17181e8b
  delta:
  - -9
  - 135
- face: table
  set: 9da4fa19d40b4ff7
  delta:
  - -79
  - -199
- face: table
  set: 9e0a76da346378b5
  delta:
  - -177
  - 28
- face: table
  set: 9eb6c801ae0ea2fb
  delta:
  - 197
  - -199
- face: table
  set: 9f3e9e77f33b2c72
  delta:
  - 80
  - -196
- face: table
  set: 9feb69cc3f636ece
  delta:
  - -160
  - -64
- face: table
  set: a02d9abbbf27527c
  delta:
  - -144
  - 145
- face: table
  set: a036cb1826f4bd64
  delta:
  - -164
  - -189
- face: table
  set: a08d94183d1533f6
  delta:
  - 134
  - -199
- face: table
  set: a1dacf8f745d691c
  delta:
  - -121
  - -62
- face: table
  set: a1edac31f6d653ed
  delta:
  - -199
  - -194
- face: table
  set: a2b4bbb004b09934
  delta:
  - 98
  - -121
- face: table
  set: a2e13b40c8e1d532
  delta:
  - -191
  - 77
- face: table
  set: a34de06688fbf492
  delta:
  - -120
  - -149
- face: table
  set: a46a8263e5e83338
  delta:
  - 120
  - 135
- face: table
  set: a509d5fc553ea3a7
  delta:
  - -147
  - 2
- face: table
  set: a51e935eeebaebd2
  delta:
  - 81
  - -128
- face: table
  set: a5a7de042dac4331
  delta:
  - 23
  - -97
- face: table
  set: a69c66ef66501f0a
  delta:
  - 119
  - 120
- face: table
  set: a6b1143da2ca6c15
  delta:
  - -61
  - -198
- face: table
  set: a8ad13cc94f1f931
  delta:
  - 165
  - 145
- face: table
  set: a8ea9d74772f7029
  delta:
  - -170
  - -94
- face: table
  set: aae0423220b6804c
  delta:
  - 162
  - 114
- face: table
  set: ac289061da7920b8
  delta:
  - -33
  - 131
- face: table
  set: ad78b585730ee577
  delta:
  - 183
  - -153
- face: table
  set: ada003a6e27041e5
  delta:
  - -40
  - -113
- face: table
  set: ae6ce5f285f8a8e5
  delta:
  - -194
  - 59
- face: table
  set: aed6f025d5e6a398
  delta:
  - -105
  - -18
- face: table
  set: afbf3d02602d846b
  delta:
  - 77
  - -66
- face: table
  set: afc854164dffbf1d
  delta:
  - 98
  - 24
- face: table
  set: b1bc8d7dd08a17b4
  delta:
  - 138
  - -16
- face: table
  set: b260c2675c0fd28b
  delta:
  - 188
  - 111
- face: table
  set: b3a9d4fb477fb91f
  delta:
  - -174
  - -63
- face: table
  set: b5aa12b2079bffd5
  delta:
  - 135
  - 79
- face: table
  set: b652f8e55961e33a
  delta:
  - 184
  - 93
- face: table
  set: b6cb555aefb43d4b
  delta:
  - -83
  - 115
- face: table
  set: b7b670a538ca5eac
  delta:
  - 190
  - -100
- face: table
  set: b7e2993ffc4bea5b
  delta:
  - 90
  - 162
- face: table
  set: b8137aa6427fc972
  delta:
  - 96
  - -94
- face: table
  set: b8164e1afe4c1252
  delta:
  - 196
  - 19
- face: table
  set: b81fc2391ac3fc3e
  delta:
  - -28
  - -98
- face: table
  set: b98050867ab29af4
  delta:
  - 175
  - -26
- face: table
  set: ba574bbf1d18e94f
  delta:
  - -186
  - 43
- face: table
  set: bad1e22ba0b540d0
  delta:
  - 153
  - 130
- face: table
  set: badfa6439e6b573e
  delta:
  - -65
  - -139
- face: table
  set: bafea53d2b3b24b5
  delta:
  - -106
  - -38
- face: table
  set: bbd7e6cf246da380
  delta:
  - -95
  - 61
- face: table
  set: bc9d68c4c3d55da4
  delta:
  - -148
  - 59
- face: table
  set: bcdc609e1dafce14
  delta:
  - 173
  - 78
- face: table
  set: bd394a0fe2eb7766
  delta:
  - 145
  - -132
- face: table
  set: befa1db35e9c80c5
  delta:
  - -158
  - 157
- face: table
  set: bfba61213640e660
  delta:
  - 52
  - -136
- face: table
  set: c02257c59a2df292
  delta:
  - -116
  - -162
- face: table
  set: c08c95398de885e7
  delta:
  - -154
  - -46
- face: table
  set: c0f12037bdf4b592
  delta:
  - -54
  - 198
- face: table
  set: c17257780404b27f
  delta:
  - 91
  - 185
- face: table
  set: c18222a8164058b5
  delta:
  - 84
  - 132
- face: table
  set: c207ff7c258ec58e
  delta:
  - -83
  - -89
- face: table
  set: c2a32d2a192ddef5
  delta:
  - 16
  - 143
- face: table
  set: c31d7216002486b5
  delta:
  - -147
  - 41
- face: table
  set: c374caf936e59602
  delta:
  - -198
  - -128
- face: table
  set: c39c92943a4fc943
  delta:
  - 74
  - -153
- face: table
  set: c39d22730a02d835
  delta:
  - -142
  - -15
- face: table
  set: c4097e65112a0404
  delta:
  - 134
  - 173
- face: table
  set: c556aeb17a2de2af
  delta:
  - 112
  - 2
- face: table
  set: c5cd2e2b7d930e65
  delta:
  - -66
  - 166
- face: table
  set: c668b4d717d095b3
  delta:
  - 199
  - -161
- face: table
  set: c6fc71fc21eb6941
  delta:
  - -37
  - 172
- face: table
  set: c7df03c80a1b04e7
  delta:
  - 199
  - 200
- face: table
  set: c82e75c1b482231c
  delta:
  - -164
  - 10
- face: table
  set: c886c35d9bd35869
  delta:
  - 59
  - 159
- face: table
  set: c8b49fed3381cef5
  delta:
  - -29
  - -199
- face: table
  set: c93b3f90f22250a5
  delta:
  - 156
  - -117
- face: table
  set: c9ddccfd6ce0d066
  delta:
  - 162
  - 176
- face: table
  set: ca0a269aaa8e9fde
  delta:
  - 120
  - -110
- face: table
  set: caaf27a281ae4fc0
  delta:
  - 194
  - 161
- face: table
  set: cb474aeaa44a44cb
  delta:
  - 54
  - -199
- face: table
  set: cce1865fa7328e43
  delta:
  - -7
  - 101
- face: table
  set: ce93cfa66fe53bf5
  delta:
  - 25
  - -115
- face: table
  set: ceadf59cdfda761d
  delta:
  - -156
  - -123
- face: table
  set: ced78006cb0a938e
  delta:
  - -108
  - -13
- face: table
  set: cef1c4018fda441d
  delta:
  - 46
  - -89
- face: table
  set: cf0ca58e321b6d33
  delta:
  - 91
  - 194
- face: table
  set: cf1237d8157fe2a8
  delta:
  - -35
  - 109
- face: table
  set: cf68689dce2c8f8d
  delta:
  - 45
  - -157
- face: table
  set: d077421cad32b1cb
  delta:
  - 35
  - -142
- face: table
  set: d085a97aac45f37a
  delta:
  - 160
  - -137
- face: table
  set: d0f42f75726b0159
  delta:
  - -119
  - 29
- face: table
  set: d143d508d00424c0
  delta:
  - -149
  - -26
- face: table
  set: d16288f38b52ba6b
  delta:
  - 136
  - 124
- face: table
  set: d213ad7fff4477e5
  delta:
  - -7
  - 186
- face: table
  set: d264ee4a5f7c4ab7
  delta:
  - 97
  - -165
- face: table
  set: d29f7b83844b69e6
  delta:
  - -152
  - 81
- face: table
  set: d2bc691dd6239b92
  delta:
  - -42
  - -116
- face: table
  set: d3945bbf21ffa29d
  delta:
  - 190
  - 15
- face: table
  set: d65fcc756717a756
  delta:
  - -109
  - 34
- face: table
  set: d73d34cf283ebd69
  delta:
  - -135
  - -50
- face: table
  set: d9816d7c1255a16f
  delta:
  - 52
  - -174
- face: table
  set: da366dde8001ff02
  delta:
  - -90
  - -123
- face: table
  set: da89cb94bfcd69c6
  delta:
  - 14
  - 128
- face: table
  set: db4cffe8c2736c08
  delta:
  - -126
  - 63
- face: table
  set: dba677fd86b30e27
  delta:
  - -164
  - 80
- face: table
  set: ddd0054efac263fa
  delta:
  - 118
  - 183
- face: table
  set: deecac3c992473e4
  delta:
  - -97
  - 137
- face: table
  set: def29d20a75de0e6
  delta:
  - 71
  - 200
- face: table
  set: df75dab56229c365
  delta:
  - 122
  - 51
- face: table
  set: e0a7e4b05b97990c
  delta:
  - -54
  - 153
- face: table
  set: e0b472bcec392146
  delta:
  - -91
  - -65
- face: table
  set: e1094ee4d5d50034
  delta:
  - 159
  - 3
- face: table
  set: e15ccda621914ff4
  delta:
  - 68
  - -183
- face: table
  set: e1706e0b506b08b1
  delta:
  - -108
  - -74
- face: table
  set: e19e848e2fb62d01
  delta:
  - -165
  - -152
- face: table
  set: e1e902077dcdcf89
  delta:
  - 17
  - -199
- face: table
  set: e2237b3937f1687d
  delta:
  - 141
  - -175
- face: table
  set: e28f7583f702398c
  delta:
  - -101
  - 200
- face: table
  set: e2e1aa0f8a95e043
  delta:
  - -101
  - 119
- face: table
  set: e4aa96ef6c349c43
  delta:
  - -40
  - 97
- face: table
  set: e6c24f0ed5296fed
  delta:
  - 97
  - -193
- face: table
  set: e6fa6fe851a5e581
  delta:
  - -28
  - -191
- face: table
  set: e74104aaffe73666
  delta:
  - -90
  - -158
- face: table
  set: e8d7811205c1efa5
  delta:
  - -172
  - 153
- face: table
  set: e91e025d48bb9d3c
  delta:
  - -157
  - 157
- face: table
  set: e93809ea55e252c5
  delta:
  - 41
  - 158
- face: table
  set: e9b76b56030da55d
  delta:
  - 52
  - -97
- face: table
  set: ea1cbbb276e94725
  delta:
  - 117
  - -161
- face: table
  set: ea490b83af10ea55
  delta:
  - 123
  - -123
- face: table
  set: eae3380dddc45141
  delta:
  - -93
  - 43
- face: table
  set: ed8b262f98d3638d
  delta:
  - 37
  - -100
- face: table
  set: eda1b4fec6816bac
  delta:
  - 187
  - 129
- face: table
  set: ee77669263b68f85
  delta:
  - 75
  - -110
- face: table
  set: ee7ffd09b2473dc5
  delta:
  - 7
  - 101
- face: table
  set: eeac174057359ab1
  delta:
  - -167
  - -138
- face: table
  set: efcabdd26fc9d702
  delta:
  - -187
  - 188
- face: table
  set: f17d08a533d1e012
  delta:
  - -125
  - 46
- face: table
  set: f1cd35c6aba855e2
  delta:
  - 30
  - 129
- face: table
  set: f24508f602df46a5
  delta:
  - -199
  - 137
- face: table
  set: f355261685398604
  delta:
  - -199
  - 85
- face: table
  set: f3a64994a5914f81
  delta:
  - -106
  - 87
- face: table
  set: f4a801d86d2af10c
  delta:
  - 157
  - 86
- face: table
  set: f7eef8c664cda653
  delta:
  - 90
  - 49
- face: table
  set: f8bdddaf116cd172
  delta:
  - 52
  - 133
- face: table
  set: f902d18c872a1123
  delta:
  - 105
  - -14
- face: table
  set: f9419e0f32b40ae0
  delta:
  - -195
  - -101
- face: table
  set: f959adae4f5af39e
  delta:
  - 31
  - 96
- face: table
  set: fb705faa46216189
  delta:
  - 172
  - 14
- face: table
  set: fc0d507c12096db6
  delta:
  - 155
  - -16
- face: table
  set: fcad696eb3ab783f
  delta:
  - -60
  - -81
- face: table
  set: fcfedfa6067fcbf2
  delta:
  - 40
  - -188
- face: table
  set: fd1cd993f30bdd35
  delta:
  - -127
  - -135
- face: table
  set: fda3f35b0e075ed2
  delta:
  - 185
  - -186
- face: table
  set: fdb6d9208f190b29
  delta:
  - -90
  - 157
- face: table
  set: fe63ad70393a91a7
  delta:
  - -180
  - -105
- face: table
  set: fedf4d5bc21e3ec6
  delta:
  - 134
  - 12
- face: table
  set: ff7618ceeffa2ad2
  delta:
  - 91
  - 94
