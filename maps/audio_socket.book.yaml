# Opening book of map `audio_socket`, written by `touch_locator book` (do not edit: it is checked
# against the map, and rebuilt with that command whenever the map changes).
format: touch_locator book 1
map: audio_socket
map_fingerprint: 8040a76fb3846602
built:
  candidates: 256
  min_cells: 1
  informed_touches: 8.48809375
  book_touches: 8.0473875
moves:
- face: housing
  set: 00bc0a93f9c1e76a
  delta:
  - -26
  - 68
- face: housing
  set: 06c417d98515e973
  delta:
  - -49
  - -44
- face: housing
  set: 07a0ecde10faf8f9
  delta:
  - 16
  - 74
- face: housing
  set: 11f8a5578ab23cbd
  delta:
  - 68
  - -23
- face: housing
  set: 15270c3c3784a18d
  delta:
  - -27
  - 35
- face: housing
  set: 195e1c3811a9ee06
  delta:
  - 59
  - 61
- face: housing
  set: 1bf30d57499c177a
  delta:
  - -10
  - -62
- face: housing
  set: 2071d0b8e10068ca
  delta:
  - 4
  - 83
- face: housing
  set: 20bb08acdb2fe599
  delta:
  - 60
  - -7
- face: housing
  set: 2b4912bf6c666809
  delta:
  - 31
  - -23
- face: housing
  set: 3180cca43594ec41
  delta:
  - 11
  - 29
- face: housing
  set: 32e47dc6137474c4
  delta:
  - 83
  - 25
- face: housing
  set: 38979b6d7e99981c
  delta:
  - 63
  - -55
- face: housing
  set: 38f554c523c86141
  delta:
  - -31
  - 53
- face: housing
  set: 3b15ea4ac86e81ed
  delta:
  - -34
  - -56
- face: housing
  set: 41d5bb1873cc8831
  delta:
  - 65
  - 27
- face: housing
  set: 460b4216d4d424f3
  delta:
  - 80
  - 45
- face: housing
  set: 494c7c152aa6bb2e
  delta:
  - 69
  - 9
- face: housing
  set: 49d5baa85e514d5c
  delta:
  - -75
  - 59
- face: housing
  set: 4a590fb6f1e15045
  delta:
  - 42
  - 45
- face: housing
  set: 4de58b59df97df5c
  delta:
  - -57
  - 42
- face: housing
  set: 51a41afe64a6ab2e
  delta:
  - -68
  - -68
- face: housing
  set: 5441a6803d489ac9
  delta:
  - 56
  - -72
- face: housing
  set: 54cd4bb95f538f43
  delta:
  - -49
  - 12
- face: housing
  set: 575df29b32b23e45
  delta:
  - 96
  - -10
- face: housing
  set: 58df7eb51cb28205
  delta:
  - -42
  - -5
- face: housing
  set: 5cc46662b34878d7
  delta:
  - 60
  - -79
- face: housing
  set: 61c3e42a08ba66a5
  delta:
  - -62
  - -28
- face: housing
  set: 6796efbc64d8544e
  delta:
  - -77
  - -10
- face: housing
  set: 6e8e444262503f23
  delta:
  - 16
  - -83
- face: housing
  set: 6fef4216b0d64e56
  delta:
  - -73
  - -56
- face: housing
  set: 7332d34645e9a391
  delta:
  - -16
  - -30
- face: housing
  set: 786a029f1d56ee94
  delta:
  - 29
  - -95
- face: housing
  set: 79cafea2af9883a8
  delta:
  - -24
  - -14
- face: housing
  set: 79e28ed934d4cd4b
  delta:
  - -13
  - -91
- face: housing
  set: 7a26eef2e232418d
  delta:
  - -35
  - -55
- face: housing
  set: 81cea7bdb0dc3c2a
  delta:
  - 12
  - -50
- face: housing
  set: 821264660ec6af45
  delta:
  - -14
  - 88
- face: housing
  set: 834b244c62c5a774
  delta:
  - 16
  - 97
- face: housing
  set: 83a05a6fa36cc3bd
  delta:
  - -60
  - -18
- face: housing
  set: 84ee124f931d4171
  delta:
  - -9
  - 70
- face: housing
  set: 86b75d7b893653c5
  delta:
  - -56
  - -82
- face: housing
  set: 884dbd78cdb03a0f
  delta:
  - -6
  - -44
- face: housing
  set: 885f7a6485217731
  delta:
  - -98
  - -16
- face: housing
  set: 8a9b192aa75c6a85
  delta:
  - -28
  - -28
- face: housing
  set: 8c281d62b129763a
  delta:
  - -32
  - 6
- face: housing
  set: 9427acabb3236c2c
  delta:
  - 54
  - 79
- face: housing
  set: 983475c26f595a4e
  delta:
  - 40
  - -7
- face: housing
  set: 9ab2d9875a5a3a25
  delta:
  - 98
  - 18
- face: housing
  set: 9b81002daeaf5c6e
  delta:
  - -90
  - 42
- face: housing
  set: 9ba1a563b5610097
  delta:
  - -83
  - -54
- face: housing
  set: 9e83afe00b2442b8
  delta:
  - 16
  - -63
- face: housing
  set: 9ef3e29fd80344ca
  delta:
  - -96
  - 3
- face: housing
  set: a12bc7b0578ff96d
  delta:
  - 54
  - -35
- face: housing
  set: a447600da5331e59
  delta:
  - 77
  - 63
- face: housing
  set: a45b9ad67b6a6510
  delta:
  - 30
  - -57
- face: housing
  set: a4ecc50e408910f8
  delta:
  - -41
  - -73
- face: housing
  set: a96c232cd511f351
  delta:
  - 74
  - 9
- face: housing
  set: b0c7aad57293c481
  delta:
  - 2
  - 42
- face: housing
  set: b3f6c73256773547
  delta:
  - -53
  - -60
- face: housing
  set: b67dd2465feb8eeb
  delta:
  - 18
  - -1
- face: housing
  set: baeaab683c67b015
  delta:
  - -80
  - 27
- face: housing
  set: bc04eb6e085534f7
  delta:
  - -77
  - -39
- face: housing
  set: bc38425f3f12c084
  delta:
  - -9
  - 33
- face: housing
  set: bda5a20f8cb35b7f
  delta:
  - -30
  - 3
- face: housing
  set: bda6e22cead5eb57
  delta:
  - -27
  - 93
- face: housing
  set: be7feb586ca61d04
  delta:
  - 44
  - -82
- face: housing
  set: c01f0a764785dbfa
  delta:
  - -59
  - 80
- face: housing
  set: c22c6b9ac2097021
  delta:
  - 83
  - -23
- face: housing
  set: ce18c42786981b8b
  delta:
  - 4
  - 52
- face: housing
  set: ce9a5a24fa9bf20e
  delta:
  - -24
  - -41
- face: housing
  set: d314504dc96a13fe
  delta:
  - 36
  - 79
- face: housing
  set: d6c7d0e75f3c89a2
  delta:
  - -14
  - 52
- face: housing
  set: db6e6b2584fcf967
  delta:
  - -36
  - 41
- face: housing
  set: df33bd6b64d72dfb
  delta:
  - -31
  - -89
- face: housing
  set: e01bb5f23c047fb5
  delta:
  - -43
  - -18
- face: housing
  set: e0bd177568a56b76
  delta:
  - 76
  - -42
- face: housing
  set: e1083e3e94d1b01c
  delta:
  - -9
  - 99
- face: housing
  set: e1deebd75596f77c
  delta:
  - 4
  - -33
- face: housing
  set: e2284f6f54075f25
  delta:
  - -96
  - -14
- face: housing
  set: e2fca1bf057ceff2
  delta:
  - 24
  - 58
- face: housing
  set: e38caad9310e5d40
  delta:
  - 3
  - -99
- face: housing
  set: e45540ffdd8ced9f
  delta:
  - 89
  - 7
- face: housing
  set: eb3d2c02fd021a59
  delta:
  - -71
  - 11
- face: housing
  set: eca87bfaa7499b10
  delta:
  - 37
  - 35
- face: housing
  set: ed3e15982864e055
  delta:
  - 35
  - 10
- face: housing
  set: f32f28e9bb735eeb
  delta:
  - -22
  - 20
- face: housing
  set: f91c9c783e659a45
  delta:
  - -9
  - 95
- face: housing
  set: fbeff6d4d912587a
  delta:
  - -97
  - 21
- face: housing
  set: fe29abe334be9d35
  delta:
  - 75
  - -7
- face: housing
  set: ffd5af899a71385a
  delta:
  - -44
  - 70
- face: table
  set: 00dd413ba1b5b412
  delta:
  - -124
  - -95
- face: table
  set: 014b036b314094f2
  delta:
  - -69
  - -144
- face: table
  set: 0243df477e306c5d
  delta:
  - -146
  - 78
- face: table
  set: 0270bb1054ae241a
  delta:
  - -172
  - 84
- face: table
  set: 032b5636614fe547
  delta:
  - 197
  - 139
- face: table
  set: 03397b97df1c0ad2
  delta:
  - -122
  - -24
- face: table
  set: 0384da6052e2c87f
  delta:
  - -112
  - 122
- face: table
  set: 03d45ac0e6776fe5
  delta:
  - -199
  - 146
- face: table
  set: 04c0ab3587a28b67
  delta:
  - 28
  - 108
- face: table
  set: 0559963bfe86bcf7
  delta:
  - 42
  - -120
- face: table
  set: 056005f6da1ed2f5
  delta:
  - -173
  - 97
- face: table
  set: 05c8e8bf3ed27bd3
  delta:
  - 59
  - 96
- face: table
  set: 0651ab77dad9464e
  delta:
  - -72
  - 185
- face: table
  set: 06a4b45bb49b47a7
  delta:
  - 138
  - -57
- face: table
  set: 072606cc76ea1493
  delta:
  - -195
  - 2
- face: table
  set: 084be4be80186818
  delta:
  - 193
  - -4
- face: table
  set: 09b9eba4bf21c6e5
  delta:
  - -97
  - 184
- face: table
  set: 0af031d2a4109e9b
  delta:
  - 194
  - -45
- face: table
  set: 0bc635ff857e3e24
  delta:
  - -115
  - 16
- face: table
  set: 0c0fb6e9eacea255
  delta:
  - -197
  - -92
- face: table
  set: 0c6600f2540ff6cf
  delta:
  - 99
  - -168
- face: table
  set: 0ced23b455f4a089
  delta:
  - 148
  - 171
- face: table
  set: 0e2e1b81ea626fc7
  delta:
  - -133
  - -185
- face: table
  set: 0ea6af58f6677a1d
  delta:
  - -5
  - -199
- face: table
  set: 0f01d5430fab3e45
  delta:
  - -190
  - -96
- face: table
  set: 0f200f92a269cc6e
  delta:
  - 188
  - -187
- face: table
  set: 0fe5919812e312c7
  delta:
  - 96
  - 32
- face: table
  set: 10718d676006a1ad
  delta:
  - -159
  - 144
- face: table
  set: 12a41d9c49c08c6e
  delta:
  - 6
  - -117
- face: table
  set: 14186f27a221c9b9
  delta:
  - 192
  - 34
- face: table
  set: 1459d382c7a23d4b
  delta:
  - -171
  - 169
- face: table
  set: 147dd226175e1e80
  delta:
  - -59
  - 105
- face: table
  set: 151cfb24dfee6bd4
  delta:
  - -148
  - 19
- face: table
  set: 158b516428789e36
  delta:
  - 166
  - 13
- face: table
  set: 15b333972b0aea41
  delta:
  - 156
  - -113
- face: table
  set: 1628a29da2751789
  delta:
  - 186
  - 12
- face: table
  set: 16cfdef821c7414a
  delta:
  - 141
  - 21
- face: table
  set: 16d1adf4c9cabf45
  delta:
  - 122
  - 164
- face: table
  set: 182722ed07bcc42c
  delta:
  - -143
  - 2
- face: table
  set: 18d536518505ee6e
  delta:
  - -42
  - -146
- face: table
  set: 18fb0765b900928b
  delta:
  - 92
  - 180
- face: table
  set: 194404e68c6db15a
  delta:
  - -42
  - -184
- face: table
  set: 198ed241c834d9a7
  delta:
  - 117
  - -98
- face: table
  set: 1b4f02cfbee09586
  delta:
  - -114
  - 49
- face: table
  set: 1d673c01db0c546d
  delta:
  - 108
  - 44
- face: table
  set: 1da2e8dc8500138d
  delta:
  - -167
  - 60
- face: table
  set: 1dc4004b974a677b
  delta:
  - 11
  - 104
- face: table
  set: 1dfc0c76faaf2335
  delta:
  - 171
  - -156
- face: table
  set: 1e1040f1c40b444d
  delta:
  - -27
  - -171
- face: table
  set: 1e3e654f7eb03591
  delta:
  - 83
  - 141
- face: table
  set: 1e9a64c5190856f3
  delta:
  - 135
  - 110
- face: table
  set: 1eaba7b92eeb3d95
  delta:
  - -134
  - 173
- face: table
  set: 1f50e07c44fc5382
  delta:
  - 161
  - 175
- face: table
  set: 205123bf57583a4d
  delta:
  - 62
  - 176
- face: table
  set: 20cc95807ef093e9
  delta:
  - -75
  - 152
- face: table
  set: 21b6a656434a9894
  delta:
  - -106
  - -15
- face: table
  set: 221eb71f0fbce549
  delta:
  - 178
  - -94
- face: table
  set: 22e5e5796353a44f
  delta:
  - 43
  - 169
- face: table
  set: 232fe44e74b03edf
  delta:
  - -139
  - 158
- face: table
  set: 248b750306d8753a
  delta:
  - -115
  - -136
- face: table
  set: 254e953474f16678
  delta:
  - -94
  - 122
- face: table
  set: 257f0c73478bd9b5
  delta:
  - 79
  - 199
- face: table
  set: 25b423c76818eeed
  delta:
  - -175
  - 163
- face: table
  set: 25dc1f180521748c
  delta:
  - 188
  - -161
- face: table
  set: 26e2ac2e422e2cc7
  delta:
  - 29
  - 125
- face: table
  set: 2704cfc05d023778
  delta:
  - -169
  - -2
- face: table
  set: 27d270162470c284
  delta:
  - 94
  - -53
- face: table
  set: 27d730fc65f4d4bc
  delta:
  - -74
  - -109
- face: table
  set: 28328498c532861e
  delta:
  - 23
  - 109
- face: table
  set: 2990d03fb1a29e5f
  delta:
  - -172
  - -79
- face: table
  set: 29dd648f30eb0e3d
  delta:
  - 45
  - 200
- face: table
  set: 2a1a6cf587fe166b
  delta:
  - 47
  - -101
- face: table
  set: 2a768e084faf7155
  delta:
  - -141
  - -166
- face: table
  set: 2b467668e3922d74
  delta:
  - -147
  - 200
- face: table
  set: 2bb61e93afcaf7c8
  delta:
  - 194
  - -131
- face: table
  set: 2d696bc7699b706c
  delta:
  - 130
  - 39
- face: table
  set: 2e382a4852b2ad08
  delta:
  - 166
  - 60
- face: table
  set: 2fa697807727eaa7
  delta:
  - 164
  - -80
- face: table
  set: 2fd7233012b1ecdd
  delta:
  - -184
  - 28
- face: table
  set: 2ff47a9222611568
  delta:
  - -128
  - 103
- face: table
  set: 3028c5dbf0b7d4c5
  delta:
  - -104
  - 106
- face: table
  set: 311d3b92dbb79b9d
  delta:
  - -89
  - 134
- face: table
  set: 323d4ae1f55b10a5
  delta:
  - 116
  - -199
- face: table
  set: 32d63b7654930cdd
  delta:
  - -15
  - -115
- face: table
  set: 332d79dee3595040
  delta:
  - 197
  - 161
- face: table
  set: 3398c9c6bbab5f1d
  delta:
  - -121
  - 133
- face: table
  set: 344c96278b9c1856
  delta:
  - -19
  - 200
- face: table
  set: 34f2256d15fd7c85
  delta:
  - -40
  - -166
- face: table
  set: 35218176c4b8ab05
  delta:
  - 130
  - 5
- face: table
  set: 3523f6b8c3345073
  delta:
  - 23
  - -104
- face: table
  set: 3584ebff771d0c27
  delta:
  - -176
  - -190
- face: table
  set: 35f31b3dccf1a80d
  delta:
  - -25
  - -129
- face: table
  set: 361f0e0314970412
  delta:
  - 121
  - 200
- face: table
  set: 37eef805e154e4fe
  delta:
  - 107
  - -143
- face: table
  set: 3a10416380516d48
  delta:
  - 112
  - -32
- face: table
  set: 3cc18795e1fd23e5
  delta:
  - 69
  - 74
- face: table
  set: 3d36691677ff75f5
  delta:
  - -199
  - 70
- face: table
  set: 3e1d650ba897e890
  delta:
  - 36
  - 169
- face: table
  set: 3ec14e8cf4b8c64a
  delta:
  - 168
  - 183
- face: table
  set: 3f60990ab66e8687
  delta:
  - -187
  - 46
- face: table
  set: 3fff6e51eb437f20
  delta:
  - -140
  - 88
- face: table
  set: 403784967dbfa90d
  delta:
  - -63
  - -94
- face: table
  set: 4054513b98656008
  delta:
  - 150
  - -70
- face: table
  set: 410c925862c0c476
  delta:
  - -49
  - -162
- face: table
  set: 4149dfa019610c75
  delta:
  - 17
  - 159
- face: table
  set: 4201984affd1179a
  delta:
  - 181
  - 86
- face: table
  set: 4233fa92ba3d798e
  delta:
  - 95
  - -94
- face: table
  set: 428a3dcae1519b7c
  delta:
  - 139
  - 93
- face: table
  set: 4396946c878b15b2
  delta:
  - 25
  - 145
- face: table
  set: 43b27ebc99066992
  delta:
  - -195
  - -92
- face: table
  set: 44138ad98b2309a2
  delta:
  - -37
  - -121
- face: table
  set: 44c694f0f2f5a3d9
  delta:
  - 130
  - -45
- face: table
  set: 4938562b1801013d
  delta:
  - -123
  - -59
- face: table
  set: 4991c6d603ae4220
  delta:
  - -112
  - 67
- face: table
  set: 4a41211ec21b0932
  delta:
  - -149
  - -183
- face: table
  set: 4b71574b94f82c48
  delta:
  - 148
  - -183
- face: table
  set: 4c774826ee2c97b2
  delta:
  - 56
  - -185
- face: table
  set: 4e03fd366f1c8c83
  delta:
  - -34
  - 108
- face: table
  set: 4e6857e29991754c
  delta:
  - -127
  - -157
- face: table
  set: 4f42841441c212e5
  delta:
  - -199
  - 49
- face: table
  set: 4f447f5a1a1a7abb
  delta:
  - -85
  - -145
- face: table
  set: 50b544c88b81f34e
  delta:
  - -25
  - -147
- face: table
  set: 52dd9805797dd56d
  delta:
  - -171
  - -39
- face: table
  set: 542e56f8ea7547ef
  delta:
  - 109
  - 130
- face: table
  set: 54968a1d345c085a
  delta:
  - 60
  - 115
- face: table
  set: 54da34572c562a97
  delta:
  - 142
  - -25
- face: table
  set: 5606ed3277f271f0
  delta:
  - 42
  - 103
- face: table
  set: 561dcd98699605ee
  delta:
  - 2
  - -139
- face: table
  set: 57b4798ad904bd71
  delta:
  - -136
  - -44
- face: table
  set: 58a6ff8d9a5de6a5
  delta:
  - 25
  - 98
- face: table
  set: '5980476863516483'
  delta:
  - 166
  - -22
- face: table
  set: 59b18baeb9f20b58
  delta:
  - 83
  - 93
- face: table
  set: 5a195b6cf35cb57b
  delta:
  - 113
  - 11
- face: table
  set: 5acbf990e53523a6
  delta:
  - 53
  - -168
- face: table
  set: 5b5ba01ae5d408ca
  delta:
  - 194
  - -102
- face: table
  set: 5b7916e8ddc08c43
  delta:
  - -141
  - 42
- face: table
  set: 5ba72c292128f751
  delta:
  - 90
  - -167
- face: table
  set: 5c28e6935da5b9f7
  delta:
  - 67
  - -75
- face: table
  set: 5c8ae5cb0799d049
  delta:
  - -172
  - 127
- face: table
  set: 5d60cd14d39695e2
  delta:
  - 75
  - 104
- face: table
  set: 5d8ff05f242fc305
  delta:
  - -105
  - 124
- face: table
  set: 5e30cde970b0b86f
  delta:
  - -16
  - -185
- face: table
  set: 5eb0353cc6b8687f
  delta:
  - -107
  - 0
- face: table
  set: 5f8f22d2821fa41b
  delta:
  - 194
  - 97
- face: table
  set: 5fbab6a4643559cd
  delta:
  - 116
  - -191
- face: table
  set: 60bb9a793ae0f7f9
  delta:
  - -187
  - 160
- face: table
  set: 6279d4eba05af605
  delta:
  - 76
  - -179
- face: table
  set: 63826191a8763af8
  delta:
  - 116
  - -51
- face: table
  set: 642bcaa29ec7b405
  delta:
  - 139
  - -103
- face: table
  set: 64c3a5af7a513784
  delta:
  - -84
  - -76
- face: table
  set: 6512dd4104e005ec
  delta:
  - 174
  - 103
- face: table
  set: 6662d9e3559e529f
  delta:
  - -37
  - -122
- face: table
  set: 6677cf52c48afb12
  delta:
  - -153
  - -153
- face: table
  set: 66d5bc0edf843d09
  delta:
  - -126
  - -113
- face: table
  set: 6758be1732950170
  delta:
  - -46
  - -127
- face: table
  set: 68c293d9ec513f3b
  delta:
  - 91
  - -152
- face: table
  set: 694edf8062f4df9a
  delta:
  - 34
  - -135
- face: table
  set: 695975d928045bb7
  delta:
  - 96
  - 66
- face: table
  set: 6a4115cda46d86f7
  delta:
  - -30
  - -199
- face: table
  set: 6ac27c1ab2811b87
  delta:
  - -92
  - -105
- face: table
  set: 6b444cb23295e503
  delta:
  - 33
  - 186
- face: table
  set: 6b63d0e2b5656c11
  delta:
  - -116
  - -33
- face: table
  set: 6ba90104282dad98
  delta:
  - 134
  - -1
- face: table
  set: 6c799faf43a820bc
  delta:
  - 150
  - -43
- face: table
  set: 6d3442f8a968ed8e
  delta:
  - 87
  - 51
- face: table
  set: 6fd202e767eceaf8
  delta:
  - -133
  - -61
- face: table
  set: 706a840b810cc96d
  delta:
  - 155
  - 195
- face: table
  set: 70ba1692ddc901b4
  delta:
  - -193
  - -197
- face: table
  set: 70d23d36aa81f9ae
  delta:
  - -131
  - 148
- face: table
  set: 70e637fe25ff3415
  delta:
  - -199
  - 100
- face: table
  set: 715faec1c9d7b943
  delta:
  - 87
  - -193
- face: table
  set: 723b9a97288b42ee
  delta:
  - 92
  - 109
- face: table
  set: 725954785d21f8f9
  delta:
  - -157
  - -135
- face: table
  set: 732a6994dce20af4
  delta:
  - -53
  - -109
- face: table
  set: 74274b678a45a5ec
  delta:
  - -173
  - -97
- face: table
  set: 752d629bc9808df9
  delta:
  - -6
  - -156
- face: table
  set: 75a4aa99a1ba4269
  delta:
  - -67
  - -193
- face: table
  set: 764965fdcddaf9ec
  delta:
  - 152
  - 158
- face: table
  set: 771a503b993f5bc3
  delta:
  - 158
  - 28
- face: table
  set: 780d0b4992f4817c
  delta:
  - 12
  - 185
- face: table
  set: 7867d5728f277112
  delta:
  - 126
  - -65
- face: table
  set: 79090c1f6874093e
  delta:
  - -94
  - 69
- face: table
  set: 794ca8ce0a855672
  delta:
  - -155
  - -33
- face: table
  set: 7975f237e7dbe0af
  delta:
  - -199
  - -44
- face: table
  set: 7a663b2834c827e8
  delta:
  - 20
  - -127
- face: table
  set: 7abbbb0515bdf4d4
  delta:
  - 88
  - 195
- face: table
  set: 7adc82b99b7d3f41
  delta:
  - -142
  - -140
- face: table
  set: 7bd9c1a4d138694d
  delta:
  - -187
  - 200
- face: table
  set: 7c17a7c3e5e9426b
  delta:
  - -85
  - -190
- face: table
  set: 7e76a1d2d55ff8c3
  delta:
  - -95
  - -130
- face: table
  set: 7f351c10cfaf59a6
  delta:
  - -193
  - -79
- face: table
  set: 7f4a1cd292b3411e
  delta:
  - -163
  - 29
- face: table
  set: 81368ed9428b8a48
  delta:
  - -1
  - 197
- face: table
  set: 815f5738ff31963b
  delta:
  - -3
  - 115
- face: table
  set: 81d84b39b33e5da4
  delta:
  - 58
  - 137
- face: table
  set: 837173d25a9ad5e5
  delta:
  - 102
  - -41
- face: table
  set: 83761a9c19a04cac
  delta:
  - -99
  - -31
- face: table
  set: 83d475d3f98c5533
  delta:
  - 150
  - 65
- face: table
  set: 841c04723eb420f9
  delta:
  - -161
  - -196
- face: table
  set: 8488aeb4014d24c5
  delta:
  - -168
  - -21
- face: table
  set: 84ddb9ff8be490b6
  delta:
  - -158
  - 14
- face: table
  set: 85bce2f7f95ac8fa
  delta:
  - -157
  - 63
- face: table
  set: 85ffd76f492cc4b7
  delta:
  - 106
  - -121
- face: table
  set: 8660a34d1cb03379
  delta:
  - 181
  - -44
- face: table
  set: 86eff2e4cc235921
  delta:
  - 101
  - 5
- face: table
  set: 871feac4fa2a512d
  delta:
  - 99
  - -20
- face: table
  set: 88962a3f697304f8
  delta:
  - -49
  - 167
- face: table
  set: 88d9353aee6a5d7a
  delta:
  - -185
  - 182
- face: table
  set: 89016a55843f1d96
  delta:
  - -171
  - -123
- face: table
  set: 89c29c2089549169
  delta:
  - -147
  - 183
- face: table
  set: 8bf40ec412f6a82b
  delta:
  - 194
  - 80
- face: table
  set: 8c3e2f9060418294
  delta:
  - 141
  - 139
- face: table
  set: 8c8fc9d31a72e334
  delta:
  - -116
  - -184
- face: table
  set: 8ca9bf83d0e4c7c1
  delta:
  - 71
  - -161
- face: table
  set: 8db3e4258010e58e
  delta:
  - -23
  - 111
- face: table
  set: 8deedb736f40e6e7
  delta:
  - 184
  - -125
- face: table
  set: 8f107fbcf1ddc652
  delta:
  - 53
  - 90
- face: table
  set: 90e9aca72e08ba24
  delta:
  - -64
  - -124
- face: table
  set: 913a0009f7692cb9
  delta:
  - -106
  - -48
- face: table
  set: 91b2d3c6400ca61b
  delta:
  - -96
  - -63
- face: table
  set: 92c63d3501cbe8f6
  delta:
  - 38
  - -189
- face: table
  set: 93bafb72387211ef
  delta:
  - 126
  - 143
- face: table
  set: 93cf9ac123a46819
  delta:
  - -177
  - 145
- face: table
  set: 959ce9235ab67f64
  delta:
  - 115
  - -6
- face: table
  set: 95fe1825eedee7b7
  delta:
  - 130
  - -88
- face: table
  set: 96a8c3493b511595
  delta:
  - -199
  - -144
- face: table
  set: 9822ed68d3616908
  delta:
  - -148
  - -15
- face: table
  set: 98db9e502e140e92
  delta:
  - 121
  - -181
- face: table
  set: 9a81fb49ab64398e
  delta:
  - 64
  - 134
- face: table
  set: 9ac748738bf41e29
  delta:
  - 186
  - 37
- face: table
  set: 9b3829a248a2ec3b
  delta:
  - -128
  - 187
- face: table
  set: 9b92e35fbf469b1c
  delta:
  - 69
  - -195
- face: table
  set: 9c69e0b563160c7a
  delta:
  - 144
  - 138
- face: table
  set: 9cc21f5b5eacad94
  delta:
  - 188
  - 123
- face: table
  set: 9cd42f78e55fbc19
  delta:
  - 108
  - 192
- face: table
  set: 9e3206b0b523f73d
  delta:
  - -194
  - -110
- face: table
  set: 9ee88e321940f664
  delta:
  - -105
  - 200
- face: table
  set: 9f3d3e950f087927
  delta:
  - -152
  - 168
- face: table
  set: 9f9ea35aa6ade888
  delta:
  - -183
  - 112
- face: table
  set: 9f9fdeca881eb565
  delta:
  - 135
  - -137
- face: table
  set: 9fb3c20dd480e5b4
  delta:
  - 104
  - 113
- face: table
  set: 9fda0306074addce
  delta:
  - -33
  - 105
- face: table
  set: a0296b7e06e04d82
  delta:
  - 153
  - 118
- face: table
  set: a0a1c77dc9c7f7a3
  delta:
  - -98
  - -177
- face: table
  set: a0a9242ecf46760e
  delta:
  - 165
  - -186
- face: table
  set: a295a84f5438dcc9
  delta:
  - -87
  - 200
- face: table
  set: a2c7f63b76655742
  delta:
  - 185
  - 54
- face: table
  set: a2f61423cdef968c
  delta:
  - 5
  - -136
- face: table
  set: a34e3a6ef67616e8
  delta:
  - 141
  - -102
- face: table
  set: a4dadd210dd36a64
  delta:
  - 13
  - 100
- face: table
  set: a4de1f4a604269c2
  delta:
  - -183
  - -166
- face: table
  set: a58f20c171ef0a02
  delta:
  - -116
  - 174
- face: table
  set: a60852542d023b15
  delta:
  - 178
  - 169
- face: table
  set: a628c3820b30b111
  delta:
  - -190
  - 133
- face: table
  set: a6735afc08e15842
  delta:
  - -188
  - 86
- face: table
  set: a6817d8542f5e10e
  delta:
  - 131
  - 179
- face: table
  set: a6c921873d133c48
  delta:
  - 124
  - -152
- face: table
  set: a71a8b9f8e9ab148
  delta:
  - -114
  - -81
- face: table
  set: a822d8d486639b8f
  delta:
  - 86
  - -134
- face: table
  set: a949ff07ef8ade30
  delta:
  - 97
  - -36
- face: table
  set: aa2175472035e9f7
  delta:
  - -61
  - 126
- face: table
  set: aa4b267dd8f2d499
  delta:
  - 185
  - -21
- face: table
  set: aad0f697f4a24c7d
  delta:
  - -163
  - -145
- face: table
  set: ab35d9e2b483479e
  delta:
  - 143
  - -171
- face: table
  set: abcb1eeb2d7cebf9
  delta:
  - -61
  - 200
- face: table
  set: ac73547134fa55d5
  delta:
  - -167
  - -174
- face: table
  set: ac746ef56acdf3fe
  delta:
  - -131
  - 28
- face: table
  set: adb488e47e25aae5
  delta:
  - 112
  - 76
- face: table
  set: add28ab02b5f2e1b
  delta:
  - -129
  - 174
- face: table
  set: aee059f9897fba07
  delta:
  - -162
  - -109
- face: table
  set: af416221734b8bfc
  delta:
  - 157
  - -142
- face: table
  set: afd3c6747781e098
  delta:
  - -140
  - 142
- face: table
  set: afd4bfde2e3e7e42
  delta:
  - 189
  - -68
- face: table
  set: aff454d9d41118b8
  delta:
  - 114
  - 157
- face: table
  set: b0c3fdb713613471
  delta:
  - -49
  - 147
- face: table
  set: b10d38d3071dcf0d
  delta:
  - 13
  - -166
- face: table
  set: b3ba6f92d2154a21
  delta:
  - 83
  - 152
- face: table
  set: b474a0373d4ddec4
  delta:
  - 171
  - 121
- face: table
  set: b5eb6767320d7fff
  delta:
  - -158
  - 111
- face: table
  set: b65303a9b4911bdc
  delta:
  - 125
  - -177
- face: table
  set: b8b57f75aee90b36
  delta:
  - 5
  - 136
- face: table
  set: b95074f84a1ea0dd
  delta:
  - -65
  - -171
- face: table
  set: bab40bfa524172ff
  delta:
  - -19
  - 148
- face: table
  set: bb3890de7c01006b
  delta:
  - 117
  - -170
- face: table
  set: bc2480e9c9a2e225
  delta:
  - 192
  - 98
- face: table
  set: bc5405d6a646608b
  delta:
  - 100
  - 145
- face: table
  set: bcf85d82bf442d80
  delta:
  - 194
  - -76
- face: table
  set: bd29b8d8c78ca927
  delta:
  - 75
  - -120
- face: table
  set: bd64b08551da43b3
  delta:
  - 51
  - 153
- face: table
  set: bda8b6ced601343b
  delta:
  - 169
  - -59
- face: table
  set: be31364146971d57
  delta:
  - 75
  - 189
- face: table
  set: be32a51f13622861
  delta:
  - -157
  - 93
- face: table
  set: bfb1df0ccb01f630
  delta:
  - -199
  - -180
- face: table
  set: bfd9322be975a1c4
  delta:
  - -45
  - -91
- face: table
  set: bfe427f1e28fae42
  delta:
  - -67
  - -199
- face: table
  set: c136df1ff7ea3ebc
  delta:
  - -109
  - -106
- face: table
  set: c226ba846f574b98
  delta:
  - -140
  - 117
- face: table
  set: c22c7dfdedc8e9bd
  delta:
  - 146
  - -83
- face: table
  set: c2421813c4cc71ba
  delta:
  - -183
  - -53
- face: table
  set: c2ba5df75c2902a5
  delta:
  - -126
  - 9
- face: table
  set: c2e13f96fb44fc0a
  delta:
  - -105
  - 142
- face: table
  set: c331bba42ef8a9ac
  delta:
  - 103
  - -182
- face: table
  set: c399fdb515e31758
  delta:
  - 197
  - 200
- face: table
  set: c5149684663937e6
  delta:
  - -114
  - -7
- face: table
  set: c5e4ae8c66ffcf97
  delta:
  - 64
  - -144
- face: table
  set: c69bb186eaa9a499
  delta:
  - -199
  - -6
- face: table
  set: c6d0ec5da63d40db
  delta:
  - 144
  - 7
- face: table
  set: c7cb2461afafd28a
  delta:
  - -66
  - -76
- face: table
  set: c8e390c5d929d30c
  delta:
  - -107
  - -199
- face: table
  set: ca2b152367970e35
  delta:
  - -199
  - -92
- face: table
  set: ca94f0ec55d2384d
  delta:
  - 162
  - 129
- face: table
  set: cad32136eb9b7a00
  delta:
  - 166
  - -34
- face: table
  set: cb595e0c5bf99ba5
  delta:
  - -124
  - -45
- face: table
  set: cbfea1701e9533f0
  delta:
  - -31
  - 125
- face: table
  set: cc0243963b9553c7
  delta:
  - 80
  - -135
- face: table
  set: cc3fe69713661efd
  delta:
  - -142
  - -199
- face: table
  set: cc4deb0ced574044
  delta:
  - -33
  - -199
- face: table
  set: ccff094badc2813d
  delta:
  - 181
  - -45
- face: table
  set: cd57a65ae8d79f2f
  delta:
  - 131
  - -72
- face: table
  set: cd8c647627d27b75
  delta:
  - -199
  - -46
- face: table
  set: cda2cdf06c2ea318
  delta:
  - 99
  - -196
- face: table
  set: cf05507df863b801
  delta:
  - 26
  - -144
- face: table
  set: cf61bce46b7fe0a8
  delta:
  - -97
  - 23
- face: table
  set: d0c7d305eef90f4d
  delta:
  - -174
  - 13
- face: table
  set: d14e4b0f7f5d420d
  delta:
  - -166
  - -59
- face: table
  set: d29f3d9d2fadf408
  delta:
  - -164
  - -174
- face: table
  set: d2bc82bb21a670d3
  delta:
  - -192
  - 13
- face: table
  set: d2d20e27a8a870fc
  delta:
  - 125
  - 110
- face: table
  set: d2feb8e718f5901d
  delta:
  - -41
  - 190
- face: table
  set: d4e8295f90ecdfb9
  delta:
  - -141
  - -146
- face: table
  set: d5c3d40f3a54be5a
  delta:
  - 144
  - 192
- face: table
  set: d5e6ecd1715e6db5
  delta:
  - 165
  - 146
- face: table
  set: d61f621d5d288675
  delta:
  - 62
  - 192
- face: table
  set: d7187fa31fe34bce
  delta:
  - -73
  - 93
- face: table
  set: d7b08d78b7860d7d
  delta:
  - -129
  - 74
- face: table
  set: d83b9ef8fbda6c85
  delta:
  - -149
  - -121
- face: table
  set: d96fcfdd82aef275
  delta:
  - 51
  - 178
- face: table
  set: da061084ad5f6ebf
  delta:
  - -42
  - 103
- face: table
  set: dace2e2c26c73cbc
  delta:
  - -31
  - 162
- face: table
  set: db66f6b13219661a
  delta:
  - -1
  - 153
- face: table
  set: dc3e1378bb0d2dd4
  delta:
  - -4
  - -102
- face: table
  set: dd787406e1b490c9
  delta:
  - 101
  - -168
- face: table
  set: dfa2677d7117a630
  delta:
  - 195
  - -107
- face: table
  set: dfc59f71bd71ee50
  delta:
  - 171
  - 26
- face: table
  set: dff2abe91c9ee6b9
  delta:
  - 166
  - 77
- face: table
  set: e0af01b0ac3b1b7c
  delta:
  - -139
  - -24
- face: table
  set: e0e6675c5415f89c
  delta:
  - -151
  - 127
- face: table
  set: e0fcecc7e5992390
  delta:
  - -75
  - -199
- face: table
  set: e133d8fa44ce1ae2
  delta:
  - 128
  - 126
- face: table
  set: e1e1aa2d21a2d408
  delta:
  - -80
  - 162
- face: table
  set: e237fa1a167082b6
  delta:
  - -104
  - 84
- face: table
  set: e24b7d60f8763d02
  delta:
  - -186
  - -18
- face: table
  set: e2c696faa5401c81
  delta:
  - 91
  - 125
- face: table
  set: e3290c4a5ec987f3
  delta:
  - 189
  - 155
- face: table
  set: e526a17465832fe5
  delta:
  - 149
  - -41
- face: table
  set: e5ab5f23c91fbe4a
  delta:
  - -159
  - 186
- face: table
  set: e78b0775161b57c9
  delta:
  - -106
  - 157
- face: table
  set: e8573ba8b9ead57f
  delta:
  - -102
  - -195
- face: table
  set: e8d5337586144317
  delta:
  - 83
  - -68
- face: table
  set: eaf3186bdde4325b
  delta:
  - -13
  - 183
- face: table
  set: ebac0c4080c26a6a
  delta:
  - 163
  - -168
- face: table
  set: ebec647d5c58536d
  delta:
  - 153
  - 103
- face: table
  set: ec25a801fefa5a7e
  delta:
  - 145
  - -7
- face: table
  set: ec59dfd827a636a9
  delta:
  - 185
  - 186
- face: table
  set: ed2d7ec3499f7674
  delta:
  - -127
  - 31
- face: table
  set: ee9ef5211840e346
  delta:
  - -159
  - -68
- face: table
  set: ef6b1f26b4091aaf
  delta:
  - -111
  - -165
- face: table
  set: eface0595fdcd2ef
  delta:
  - -64
  - 77
- face: table
  set: f0d0a4c59eaef31b
  delta:
  - -185
  - 59
- face: table
  set: f14f98b1d2abaa53
  delta:
  - -13
  - 130
- face: table
  set: f2128d8bb76ec804
  delta:
  - 16
  - -184
- face: table
  set: f2451a53327899cd
  delta:
  - 182
  - 72
- face: table
  set: f3553973def048c5
  delta:
  - 62
  - -93
- face: table
  set: f45ea75c1f8a8f77
  delta:
  - 140
  - -142
- face: table
  set: f51480259b161c1e
  delta:
  - -183
  - -135
- face: table
  set: f5153ffd313635d9
  delta:
  - -54
  - 130
- face: table
  set: f5eaa23b669a7474
  delta:
  - -26
  - -101
- face: table
  set: f616404667dd8b83
  delta:
  - 30
  - -172
- face: table
  set: f631da3de68a1d9c
  delta:
  - -35
  - -106
- face: table
  set: f73bc1050e561435
  delta:
  - -14
  - 166
- face: table
  set: f7d8dd36083dbcda
  delta:
  - 160
  - -5
- face: table
  set: f88728c8147d506c
  delta:
  - 139
  - 155
- face: table
  set: f8ae7aaab94e1c43
  delta:
  - 132
  - 67
- face: table
  set: f913413ce0e39643
  delta:
  - -37
  - 144
- face: table
  set: fa15a8ab2d7367c6
  delta:
  - -87
  - 51
- face: table
  set: fa20471d41b6b82f
  delta:
  - -94
  - -160
- face: table
  set: fa3654c9e255b4c0
  delta:
  - 36
  - -161
- face: table
  set: fa4166d7b635c912
  delta:
  - 131
  - -120
- face: table
  set: fac3841c9db4feff
  delta:
  - 133
  - -194
- face: table
  set: fb899ce10e2b3868
  delta:
  - 112
  - 97
- face: table
  set: fbdad6ffe7e2f490
  delta:
  - -74
  - 115
- face: table
  set: fc60e17ecf65e5c6
  delta:
  - 108
  - -69
- face: table
  set: fcb1a2dec2947387
  delta:
  - 59
  - -127
- face: table
  set: fd462febc70e7cae
  delta:
  - 155
  - 45
- face: table
  set: fdb64cc9b7fbcf34
  delta:
  - -159
  - 143
- face: table
  set: fddff078f0ef92f2
  delta:
  - -160
  - 46
- face: table
  set: fe6ce8ece302a3c5
  delta:
  - 200
  - 62
- face: table
  set: fecd0c87c15c8b89
  delta:
  - -155
  - -50
- face: table
  set: ff8bba0474734174
  delta:
  - -146
  - -88
- face: table
  set: ffb1124ffcabee23
  delta:
  - -90
  - 166
- face: table
  set: ffd15c406d2757dd
  delta:
  - 78
  - -102
- face: table
  set: ffd955cef1bc3e1f
  delta:
  - 110
  - 175
