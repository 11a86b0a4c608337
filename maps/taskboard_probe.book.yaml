# Opening book of map `taskboard_probe`, written by `touch_locator book` (do not edit: it is checked
# against the map, and rebuilt with that command whenever the map changes).
format: touch_locator book 1
map: taskboard_probe
map_fingerprint: 25c276c5a49581db
built:
  candidates: 256
  min_cells: 1
  informed_touches: 4.780325000000001
  book_touches: 4.6689875
  deep:
    cells: 20000
    candidates: 24
    inner: 24
moves:
- face: board
  set: 001e06db671336d6
  delta:
  - -150
  - -186
- face: board
  set: 02ab313422ac1789
  delta:
  - 14
  - 131
- face: board
  set: 02cf7c272c346e67
  delta:
  - -133
  - 73
- face: board
  set: 02d445c84abe00a2
  delta:
  - -137
  - -11
- face: board
  set: 02fbca821fe6f277
  delta:
  - -179
  - -105
- face: board
  set: 0388c240b32d32fc
  delta:
  - 171
  - -99
- face: board
  set: 071a116832d62882
  delta:
  - 206
  - -100
- face: board
  set: 09696d98c386f26d
  delta:
  - -142
  - 55
- face: board
  set: 09cb7735715ae107
  delta:
  - 27
  - -186
- face: board
  set: 0c0e1b50c5ed1edf
  delta:
  - -179
  - -57
- face: board
  set: 0ca730683df53a91
  delta:
  - 212
  - -130
- face: board
  set: 0d0fef172463e921
  delta:
  - 25
  - -187
- face: board
  set: 0d1bf9479c05e005
  delta:
  - 23
  - -189
- face: board
  set: 0d1d6c2422b4a5ae
  delta:
  - -73
  - -130
- face: board
  set: 0e6a399cd09054d1
  delta:
  - 90
  - 152
- face: board
  set: 0fbbd02c84eaa795
  delta:
  - 36
  - -111
- face: board
  set: 1209de9af1785195
  delta:
  - 213
  - -170
- face: board
  set: 12791325b0520e8e
  delta:
  - -21
  - 178
- face: board
  set: 16fd4a1b90c0f1dd
  delta:
  - -105
  - -165
- face: board
  set: 195bd02f370a870f
  delta:
  - 97
  - -143
- face: board
  set: 1a10431e0b28ff33
  delta:
  - -179
  - -42
- face: board
  set: 1a31246ba96ccf8d
  delta:
  - 78
  - 131
- face: board
  set: 1ae1eee543da27b9
  delta:
  - -60
  - 198
- face: board
  set: 1baadadd918b1b97
  delta:
  - -82
  - -110
- face: board
  set: 1c97a2cd1d75fdff
  delta:
  - 87
  - -125
- face: board
  set: 1d4f5c45a4099ba0
  delta:
  - -158
  - -5
- face: board
  set: 1da1615cf344fa9c
  delta:
  - 171
  - 49
- face: board
  set: 1e6f4b06cbdf4ef0
  delta:
  - 72
  - -186
- face: board
  set: 1ecb4280b15130bd
  delta:
  - -78
  - -189
- face: board
  set: 21281406620d6485
  delta:
  - -146
  - -44
- face: board
  set: 214bfc9315bead4c
  delta:
  - 66
  - 186
- face: board
  set: 2250b6b5a5581ed9
  delta:
  - 188
  - -43
- face: board
  set: 2259de330bdd957e
  delta:
  - 206
  - -110
- face: board
  set: 225ccafd4f5f5fbc
  delta:
  - -143
  - 112
- face: board
  set: 23e541cea2765615
  delta:
  - 182
  - 210
- face: board
  set: 245f02020091669f
  delta:
  - 125
  - -141
- face: board
  set: 247bf7dd61b6084d
  delta:
  - 185
  - 206
- face: board
  set: 2500da1479f35687
  delta:
  - 36
  - 189
- face: board
  set: 25af2be089af09e8
  delta:
  - -167
  - 92
- face: board
  set: 25e91bf82da15a31
  delta:
  - -128
  - -112
- face: board
  set: 26acfa2cd28d2a0c
  delta:
  - -78
  - 207
- face: board
  set: 26afcb957b9bebac
  delta:
  - 203
  - 15
- face: board
  set: 279667badea68f15
  delta:
  - 102
  - -112
- face: board
  set: 281cf65e26fc3cda
  delta:
  - -147
  - 13
- face: board
  set: 28403d6a3c6d2c65
  delta:
  - 27
  - -141
- face: board
  set: 286a35314a306b39
  delta:
  - 188
  - 62
- face: board
  set: 2883c3d144480525
  delta:
  - -93
  - 147
- face: board
  set: 28c9b878fa831184
  delta:
  - -16
  - -167
- face: board
  set: 2a9d7198a3dbf088
  delta:
  - 80
  - 135
- face: board
  set: 2b19b29f63bc52df
  delta:
  - 99
  - -175
- face: board
  set: 2ba51d5aada61fd5
  delta:
  - 133
  - 131
- face: board
  set: 2cd08426257c908c
  delta:
  - -123
  - -143
- face: board
  set: 2d3ddb3fe3cd148d
  delta:
  - -179
  - -149
- face: board
  set: 2f5917817909741c
  delta:
  - -148
  - 124
- face: board
  set: 3178f80de171c404
  delta:
  - -143
  - 116
- face: board
  set: 31d21a18b0e470e3
  delta:
  - -112
  - 152
- face: board
  set: 32d305023de1cfa5
  delta:
  - 128
  - 194
- face: board
  set: 351c86792a1542be
  delta:
  - 185
  - -150
- face: board
  set: 35721d0fb4ca809b
  delta:
  - 186
  - -143
- face: board
  set: 361a82fb7f63cd99
  delta:
  - 29
  - 210
- face: board
  set: 36262a3cabd759c5
  delta:
  - -179
  - -102
- face: board
  set: 3631aa0e1a574d61
  delta:
  - -179
  - 73
- face: board
  set: 37cee36cf97a5839
  delta:
  - 175
  - -189
- face: board
  set: 385b363ff8e53988
  delta:
  - -138
  - 130
- face: board
  set: 38a03d5039072038
  delta:
  - -56
  - 168
- face: board
  set: 3c212ab381d73d76
  delta:
  - 53
  - -189
- face: board
  set: 3d7a5d462fc64da2
  delta:
  - -140
  - 150
- face: board
  set: 3e8d6e83b7cff608
  delta:
  - 208
  - 117
- face: board
  set: 3f42cc21c3d61689
  delta:
  - -59
  - 177
- face: board
  set: 405af7cea3619212
  delta:
  - 170
  - 163
- face: board
  set: 40f94f9d5f5d1de2
  delta:
  - 122
  - 176
- face: board
  set: 4159d8010a9a0037
  delta:
  - 75
  - 131
- face: board
  set: 4162efd403440fed
  delta:
  - -107
  - 201
- face: board
  set: 41a20e210735f114
  delta:
  - -173
  - 73
- face: board
  set: 42470060bc164e7a
  delta:
  - -12
  - 134
- face: board
  set: 4288b3b637d32ba4
  delta:
  - 169
  - -149
- face: board
  set: 439dfad1382d04da
  delta:
  - -19
  - -186
- face: board
  set: 43eaaa222096d32d
  delta:
  - -3
  - 209
- face: board
  set: 44afa5a1bc25764f
  delta:
  - 63
  - 208
- face: board
  set: 44c11e84b3a35bc1
  delta:
  - 136
  - -158
- face: board
  set: 460d5465cc94a74d
  delta:
  - -15
  - 207
- face: board
  set: 463f60ea1e05ce4f
  delta:
  - -119
  - -142
- face: board
  set: 46b66cc070a04e64
  delta:
  - -42
  - -177
- face: board
  set: 47462933d12fc1f9
  delta:
  - 114
  - -189
- face: board
  set: 47b877a6bdadf0dd
  delta:
  - -179
  - 208
- face: board
  set: 498913dbf925123b
  delta:
  - 192
  - -3
- face: board
  set: 4a84a098564794a9
  delta:
  - 25
  - -149
- face: board
  set: 4a89b19ffe3a088b
  delta:
  - -163
  - 54
- face: board
  set: 4bc9c01be782a1f6
  delta:
  - 214
  - 210
- face: board
  set: 4c1fb56472b218ac
  delta:
  - 204
  - -101
- face: board
  set: 4ceee447377ca2b0
  delta:
  - -81
  - 131
- face: board
  set: 4e16e30130e058f2
  delta:
  - -103
  - -172
- face: board
  set: 5003c019e0b6f954
  delta:
  - -36
  - -110
- face: board
  set: 5045533e82533001
  delta:
  - -47
  - 149
- face: board
  set: 508e09847bc097d6
  delta:
  - 190
  - 127
- face: board
  set: 50c1899f33315d31
  delta:
  - -114
  - -114
- face: board
  set: 50c33b1cd9394963
  delta:
  - -56
  - -172
- face: board
  set: 52d684a87ea7e9da
  delta:
  - 186
  - -12
- face: board
  set: 537e7ca767b2d62f
  delta:
  - -19
  - -110
- face: board
  set: 53aed82f7f238104
  delta:
  - 206
  - -20
- face: board
  set: 550a9f1ecee32e34
  delta:
  - -163
  - 182
- face: board
  set: 555c88a743bb95f8
  delta:
  - 8
  - -175
- face: board
  set: 5779ac60750e6c27
  delta:
  - 36
  - 139
- face: board
  set: 57a77a620b276a8f
  delta:
  - -63
  - 177
- face: board
  set: 598e02bf8d9b169c
  delta:
  - -32
  - 132
- face: board
  set: 5a722045d8e09b61
  delta:
  - -142
  - 181
- face: board
  set: 5b1a8275a89a02a0
  delta:
  - 201
  - -153
- face: board
  set: 5b2c2b75cec0a2e0
  delta:
  - -10
  - -129
- face: board
  set: 5d7265aeb27855ac
  delta:
  - -72
  - 150
- face: board
  set: 60c1965cd12817ba
  delta:
  - -179
  - -63
- face: board
  set: 614402721ed21b5f
  delta:
  - 188
  - -63
- face: board
  set: 6199ad4b26c1c21b
  delta:
  - -179
  - 66
- face: board
  set: 64287351f1aece92
  delta:
  - -103
  - 207
- face: board
  set: 64e25dd222331439
  delta:
  - -168
  - 37
- face: board
  set: 65174cfe727371f9
  delta:
  - -148
  - 87
- face: board
  set: 6816292a0b9225bc
  delta:
  - 181
  - -155
- face: board
  set: 682d938e6f777bb5
  delta:
  - 206
  - -189
- face: board
  set: 686f7ff2ef8c04b0
  delta:
  - -166
  - -131
- face: board
  set: 6893f99a67b40049
  delta:
  - 207
  - 115
- face: board
  set: 68af805f65bd8575
  delta:
  - 142
  - 210
- face: board
  set: 68c621955066b26d
  delta:
  - 127
  - -171
- face: board
  set: 68f511851c7181dd
  delta:
  - -104
  - 172
- face: board
  set: 6965bec76c7191ae
  delta:
  - 26
  - 150
- face: board
  set: 6b62be9974db21f8
  delta:
  - 75
  - 160
- face: board
  set: 6b728763d2022fb1
  delta:
  - 42
  - 166
- face: board
  set: 6ca3f1f3b8211aee
  delta:
  - 161
  - -189
- face: board
  set: 6cb43736d4964c1b
  delta:
  - -146
  - 36
- face: board
  set: 6cf03d84527bdee4
  delta:
  - -177
  - 18
- face: board
  set: 6dc9e4c410ecfde5
  delta:
  - -131
  - -72
- face: board
  set: 6ef0329d278cefeb
  delta:
  - -55
  - 131
- face: board
  set: 7004474a0dceaa5e
  delta:
  - 192
  - -172
- face: board
  set: 70d1dd5652d4e41b
  delta:
  - -96
  - 178
- face: board
  set: 72013d461943b394
  delta:
  - -74
  - -157
- face: board
  set: 737c1fa245e671ae
  delta:
  - 134
  - 133
- face: board
  set: 74ab5a218800b8f3
  delta:
  - 105
  - -134
- face: board
  set: 75d5e05b5aa10af5
  delta:
  - 75
  - -131
- face: board
  set: 75da30b3949ce0a5
  delta:
  - 44
  - -130
- face: board
  set: 763c8196baf7e417
  delta:
  - 183
  - 15
- face: board
  set: 79aff8f101ae46ca
  delta:
  - 148
  - 186
- face: board
  set: 7a6d63e1be7c76a5
  delta:
  - -179
  - -9
- face: board
  set: 7abfa2aad96ee097
  delta:
  - -80
  - 192
- face: board
  set: 7c7a5b220a47bc79
  delta:
  - 201
  - 148
- face: board
  set: 7d175648c88b70dd
  delta:
  - 205
  - 43
- face: board
  set: 7fa000500fac311b
  delta:
  - 211
  - -10
- face: board
  set: 7fa706e884c83098
  delta:
  - -138
  - -5
- face: board
  set: 7ff663fe6b53c50d
  delta:
  - 196
  - 88
- face: board
  set: 801a64bbea0ef5b5
  delta:
  - 193
  - -119
- face: board
  set: 80202e3510808a1c
  delta:
  - -179
  - 87
- face: board
  set: 818b7c95e02d73bd
  delta:
  - -179
  - 152
- face: board
  set: 818e8410efe17d89
  delta:
  - -128
  - 207
- face: board
  set: 81abdc7a38a10a7c
  delta:
  - -167
  - -122
- face: board
  set: 82dce745f3ec9ff3
  delta:
  - -150
  - 210
- face: board
  set: 83fd0ee9f9934d1f
  delta:
  - -147
  - -117
- face: board
  set: 842b32c64f1aa3af
  delta:
  - 7
  - -113
- face: board
  set: 84ff45540fb91c93
  delta:
  - -94
  - 177
- face: board
  set: 8507095e9efd7bfc
  delta:
  - 58
  - 177
- face: board
  set: 85f3b4cd6af71dad
  delta:
  - -135
  - -26
- face: board
  set: 86c062d6fe5cb4ea
  delta:
  - -118
  - 132
- face: board
  set: 880f494222cf2cac
  delta:
  - -149
  - -65
- face: board
  set: 89823999318c04f3
  delta:
  - -169
  - 161
- face: board
  set: 89aa25f4b8bedd6a
  delta:
  - -151
  - 200
- face: board
  set: 89f7013d75b26f25
  delta:
  - -154
  - -180
- face: board
  set: 8a18b84a90e60425
  delta:
  - 63
  - -121
- face: board
  set: 8a44c35c09ae2e53
  delta:
  - 159
  - 145
- face: board
  set: 8a6ccd5f93a86114
  delta:
  - -174
  - -62
- face: board
  set: 8a8e71924b098f6b
  delta:
  - 201
  - -70
- face: board
  set: 8ba6614125c7076e
  delta:
  - 156
  - -111
- face: board
  set: 8be9a99da6f3c673
  delta:
  - 147
  - 186
- face: board
  set: 8bec5ea350cafae5
  delta:
  - 179
  - 177
- face: board
  set: 8c2ed62d2905b82a
  delta:
  - -132
  - 54
- face: board
  set: 8d55b1acadfe174a
  delta:
  - 167
  - -128
- face: board
  set: 8df29f2844aed81f
  delta:
  - -97
  - -114
- face: board
  set: 8e3f092aa14addce
  delta:
  - -22
  - -170
- face: board
  set: 8f851c95c02ac727
  delta:
  - -147
  - -86
- face: board
  set: 90a087acb85f6845
  delta:
  - -98
  - -189
- face: board
  set: 91414a7e458e75b3
  delta:
  - -165
  - -24
- face: board
  set: 91edc21feaea1a27
  delta:
  - -112
  - 204
- face: board
  set: 96b577a95d08fa2e
  delta:
  - 214
  - 33
- face: board
  set: 97aecfa8312235b4
  delta:
  - -133
  - -27
- face: board
  set: 97d040865bfaa6ae
  delta:
  - -147
  - -139
- face: board
  set: 98a405f381a4e8c6
  delta:
  - 171
  - 39
- face: board
  set: 9a671dd01e734f56
  delta:
  - 210
  - -84
- face: board
  set: 9a9d5196c0367cfa
  delta:
  - 96
  - 173
- face: board
  set: 9b60c2618531b437
  delta:
  - -164
  - 138
- face: board
  set: 9f21015a956992dd
  delta:
  - -80
  - -149
- face: board
  set: a28dff8ec0522bbd
  delta:
  - 189
  - 207
- face: board
  set: a3f44a0bc4adac00
  delta:
  - -12
  - 154
- face: board
  set: a4ee1dfaf5ba8ea5
  delta:
  - 101
  - 210
- face: board
  set: a620542884d697eb
  delta:
  - 144
  - 165
- face: board
  set: a77d7c3087dc4fc3
  delta:
  - 81
  - 156
- face: board
  set: aa5cf1bf5ace9580
  delta:
  - 45
  - -175
- face: board
  set: aa81eb4564c582c3
  delta:
  - -149
  - -10
- face: board
  set: abd0814a3ca14a3b
  delta:
  - 114
  - -160
- face: board
  set: ad625894683bb1e9
  delta:
  - -62
  - 149
- face: board
  set: ae2d57be695862ca
  delta:
  - 153
  - -189
- face: board
  set: af8c2dce93d7336f
  delta:
  - -163
  - -33
- face: board
  set: b0355789f1924fa7
  delta:
  - 24
  - 199
- face: board
  set: b080218e9e5d285c
  delta:
  - -165
  - 34
- face: board
  set: b1d66a720571af1f
  delta:
  - 35
  - 196
- face: board
  set: b1ee58a84afd81ab
  delta:
  - -17
  - 210
- face: board
  set: b2573dfd12dd1f55
  delta:
  - 117
  - -169
- face: board
  set: b54ebc841f298301
  delta:
  - -116
  - 184
- face: board
  set: b71ac1bf76258f90
  delta:
  - 171
  - -78
- face: board
  set: b729982631957a35
  delta:
  - 212
  - -3
- face: board
  set: b7cbb5bae67f9159
  delta:
  - 155
  - -172
- face: board
  set: b86ba36df06f19d1
  delta:
  - 90
  - 192
- face: board
  set: ba919f30b7069a69
  delta:
  - -164
  - -152
- face: board
  set: bad07c6b0c26064a
  delta:
  - -34
  - -131
- face: board
  set: bbb9db5b69c12139
  delta:
  - -24
  - 153
- face: board
  set: bbe90d3355f96f32
  delta:
  - 171
  - -101
- face: board
  set: bcf3f4833a696ad2
  delta:
  - -149
  - -106
- face: board
  set: bd2985c07d4e23c3
  delta:
  - -151
  - -66
- face: board
  set: bd9e18ecc53f35d9
  delta:
  - -12
  - -150
- face: board
  set: bde670b386a0d4b7
  delta:
  - 203
  - -189
- face: board
  set: beae8d6021ffecbb
  delta:
  - -169
  - -171
- face: board
  set: bfa6cf3f62aa6fbe
  delta:
  - 6
  - 170
- face: board
  set: c04b61b748a59201
  delta:
  - -179
  - 38
- face: board
  set: c0fb738bac3e7967
  delta:
  - 113
  - 173
- face: board
  set: c2f5fa11af63372a
  delta:
  - 27
  - -189
- face: board
  set: c37d8903d35ebaa1
  delta:
  - -39
  - -121
- face: board
  set: c387a557e0b87652
  delta:
  - -165
  - -177
- face: board
  set: c4d00e248e7b7c4e
  delta:
  - 25
  - 180
- face: board
  set: c61d22bf287f5a5a
  delta:
  - 169
  - 164
- face: board
  set: c6c19a740158b045
  delta:
  - -12
  - 131
- face: board
  set: c792516559106542
  delta:
  - 218
  - 104
- face: board
  set: c79db1559db99f72
  delta:
  - 171
  - 82
- face: board
  set: c807da57e83f183e
  delta:
  - -45
  - -154
- face: board
  set: c8d75666ce8a5d8a
  delta:
  - -124
  - -173
- face: board
  set: ca53d8cadf81ff35
  delta:
  - 6
  - 145
- face: board
  set: cb1a89c647558da5
  delta:
  - -54
  - -136
- face: board
  set: cb3571b67c201b4c
  delta:
  - -64
  - -111
- face: board
  set: cbc668e17d6a26e6
  delta:
  - 81
  - -154
- face: board
  set: cd57052ddccff6b0
  delta:
  - -67
  - 131
- face: board
  set: cd842fa695c088be
  delta:
  - -179
  - -5
- face: board
  set: ce2ed2c0e090df43
  delta:
  - -90
  - 174
- face: board
  set: ce4c997b56fc6cdc
  delta:
  - 206
  - -68
- face: board
  set: cec30a3a8b240dce
  delta:
  - -160
  - 112
- face: board
  set: ceeba9b0ed87edba
  delta:
  - 206
  - -149
- face: board
  set: d00ca3522a077247
  delta:
  - -12
  - 201
- face: board
  set: d02ba03e72c28aa1
  delta:
  - -165
  - 112
- face: board
  set: d0fe631b1e7950c7
  delta:
  - 33
  - 134
- face: board
  set: d106b72e506c3b63
  delta:
  - 65
  - -170
- face: board
  set: d17d5137ad0c5dcf
  delta:
  - 187
  - 106
- face: board
  set: d19bf87340e31a85
  delta:
  - -102
  - -134
- face: board
  set: d1bd3ef8d29ed1e5
  delta:
  - 171
  - 118
- face: board
  set: d3c0284ad275a845
  delta:
  - -178
  - -8
- face: board
  set: d43d3014ba871546
  delta:
  - 209
  - 163
- face: board
  set: d63ccb2816b4d31d
  delta:
  - 144
  - 132
- face: board
  set: d6c0749a002a7ac1
  delta:
  - -114
  - -137
- face: board
  set: d6fbf454496abcd6
  delta:
  - 217
  - 72
- face: board
  set: d7a61c25763bae45
  delta:
  - -170
  - -104
- face: board
  set: d7c4725f973ae34b
  delta:
  - -179
  - 198
- face: board
  set: d960f07603254ffe
  delta:
  - 139
  - 142
- face: board
  set: da3526fc153c10be
  delta:
  - 168
  - 194
- face: board
  set: ddfe8b4755f3858a
  delta:
  - -143
  - -167
- face: board
  set: de3514d331609dcc
  delta:
  - 27
  - -119
- face: board
  set: de6cafd8015ba51e
  delta:
  - 48
  - 195
- face: board
  set: de7350f0a90fcac6
  delta:
  - 189
  - -87
- face: board
  set: dedaff5b1a637886
  delta:
  - 75
  - -181
- face: board
  set: dfa5a1d0ac60f907
  delta:
  - -119
  - -147
- face: board
  set: dfd0906c907ac66d
  delta:
  - 172
  - -160
- face: board
  set: e05f2e1919c4624c
  delta:
  - 190
  - -8
- face: board
  set: e0ae40d3a04c2521
  delta:
  - -26
  - -189
- face: board
  set: e0bfbaa01181c57b
  delta:
  - 145
  - -134
- face: board
  set: e1038047c28c1157
  delta:
  - 203
  - 172
- face: board
  set: e348d14df2efeb66
  delta:
  - 60
  - 145
- face: board
  set: e550cd5f55d3e42c
  delta:
  - 128
  - 150
- face: board
  set: e57909191758b604
  delta:
  - 171
  - 14
- face: board
  set: e5dca405b77e8372
  delta:
  - 27
  - -166
- face: board
  set: e6212d9cff7d4705
  delta:
  - -12
  - 179
- face: board
  set: e6d6383d0e0c8439
  delta:
  - 187
  - -22
- face: board
  set: e971c83a8fdb51bf
  delta:
  - 148
  - 191
- face: board
  set: ea6c5c913dfb2891
  delta:
  - 176
  - 154
- face: board
  set: ee19159ef800b9ca
  delta:
  - 206
  - -150
- face: board
  set: ee5a4b3b484a53e6
  delta:
  - 45
  - -150
- face: board
  set: ef37f5b1e176a0e5
  delta:
  - -167
  - 13
- face: board
  set: ef81f22c35f90739
  delta:
  - 108
  - 143
- face: board
  set: efff6232a4396ea5
  delta:
  - 5
  - 190
- face: board
  set: f00fab957d8d8ec0
  delta:
  - -23
  - -134
- face: board
  set: f09f5d4c6168472d
  delta:
  - 153
  - -132
- face: board
  set: f1548d844e33405d
  delta:
  - -135
  - -147
- face: board
  set: f2331be9146ee105
  delta:
  - 203
  - 192
- face: board
  set: f2cb52c0bd63acfc
  delta:
  - 64
  - -140
- face: board
  set: f3d4793fcd1e8ba5
  delta:
  - -179
  - -162
- face: board
  set: f471531b9fdfd405
  delta:
  - 134
  - -180
- face: board
  set: f4a6136185e52645
  delta:
  - 78
  - 209
- face: board
  set: f4f39217c7a5c4ec
  delta:
  - 102
  - 169
- face: board
  set: f65f5eea627945de
  delta:
  - 12
  - -133
- face: board
  set: f676a851b275c8e5
  delta:
  - -84
  - -189
- face: board
  set: f692e314b9a1f032
  delta:
  - -70
  - -185
- face: board
  set: f6e1d6a4767cbd1a
  delta:
  - 68
  - -110
- face: board
  set: f723c9d68e8da1d7
  delta:
  - 171
  - 73
- face: board
  set: f72d2ec84bb5ee5e
  delta:
  - -132
  - 172
- face: board
  set: f7bdc4ef615efb5e
  delta:
  - 123
  - -110
- face: board
  set: f7ea3e4b0d2c54bb
  delta:
  - 21
  - -158
- face: board
  set: f7fc5e69f9e50c95
  delta:
  - -172
  - -83
- face: board
  set: f95eca1cb847301e
  delta:
  - 134
  - -122
- face: board
  set: f9c4c85f06a59ad1
  delta:
  - -131
  - -126
- face: board
  set: fa4bed967a95d97b
  delta:
  - -32
  - 195
- face: board
  set: fa94419f1de0819d
  delta:
  - -96
  - -153
- face: board
  set: fae20b74bfcbcc57
  delta:
  - 212
  - -40
- face: board
  set: fbc625caa38313fd
  delta:
  - -77
  - -170
- face: board
  set: fc573a4cb7f5756f
  delta:
  - 105
  - 192
- face: board
  set: fcac717a082b44c0
  delta:
  - 209
  - 66
- face: board
  set: ff9aed113571bca1
  delta:
  - 74
  - -124
- face: board
  set: ffb90e50b7e8ff43
  delta:
  - 210
  - 127
- face: body
  set: 028d1782a3420fdd
  delta:
  - 0
  - 79
- face: body
  set: 044c2e9a50834545
  delta:
  - 31
  - -98
- face: body
  set: 04d917ce7fc974d5
  delta:
  - -91
  - -28
- face: body
  set: 0764536de6b156e5
  delta:
  - -72
  - 67
- face: body
  set: 07f81f803c823395
  delta:
  - 79
  - -35
- face: body
  set: 09b8668e79728da5
  delta:
  - -83
  - 130
- face: body
  set: 0bb001e2025913bb
  delta:
  - 31
  - -70
- face: body
  set: 0bcef404580bfd76
  delta:
  - -129
  - 60
- face: body
  set: 0e8ca2dee8b9d5a5
  delta:
  - 1
  - 80
- face: body
  set: 0fa9624fc2bdfa89
  delta:
  - -66
  - -78
- face: body
  set: 1038c596efc111e9
  delta:
  - -23
  - 98
- face: body
  set: 12f859acad524b00
  delta:
  - 70
  - 57
- face: body
  set: 1767da7b093bf840
  delta:
  - -123
  - -63
- face: body
  set: 1782adb837267621
  delta:
  - 14
  - 64
- face: body
  set: 17ca54c54c8b14dc
  delta:
  - 31
  - 109
- face: body
  set: 18a0216e3b74802b
  delta:
  - -91
  - -7
- face: body
  set: 1bc4f8df3d52e6e6
  delta:
  - -66
  - 3
- face: body
  set: 1e1f718b2f0d7e25
  delta:
  - -106
  - 37
- face: body
  set: 22d53fe08fdd061f
  delta:
  - -93
  - 57
- face: body
  set: 23ffc29a36941907
  delta:
  - -10
  - 66
- face: body
  set: 261838651cb9790e
  delta:
  - 14
  - -65
- face: body
  set: 26792353db993962
  delta:
  - -21
  - 78
- face: body
  set: 27e337a0f682f3f6
  delta:
  - -46
  - -107
- face: body
  set: 2a7b1501bc3b0354
  delta:
  - -126
  - 36
- face: body
  set: 2c3f7821a0b8729a
  delta:
  - -76
  - -109
- face: body
  set: 2dcfbd9e3147fc7a
  delta:
  - -54
  - 26
- face: body
  set: 3017ce5f8d45dd99
  delta:
  - -96
  - -50
- face: body
  set: 30a81d7881bb06c0
  delta:
  - -26
  - -109
- face: body
  set: 30c4709c9e3ec8a5
  delta:
  - -8
  - 125
- face: body
  set: 314d610437f82825
  delta:
  - -75
  - -16
- face: body
  set: 363742d55a25a1c1
  delta:
  - 47
  - 40
- face: body
  set: 38f0bcd98035037c
  delta:
  - 11
  - 130
- face: body
  set: 39b3ea02806fc255
  delta:
  - 77
  - -33
- face: body
  set: 3bf4ebdabe22b75c
  delta:
  - 76
  - 130
- face: body
  set: 3db2c19d0b772938
  delta:
  - 38
  - 87
- face: body
  set: 411e3fd8d44e0b65
  delta:
  - -129
  - 129
- face: body
  set: 41f06364b39e8703
  delta:
  - -97
  - 56
- face: body
  set: 468769a00ca0a8d0
  delta:
  - 70
  - -109
- face: body
  set: 4890466e8bcc415e
  delta:
  - 80
  - 57
- face: body
  set: 4b5a5b29c83f8d41
  delta:
  - 71
  - 90
- face: body
  set: 4cdf38bcc0533381
  delta:
  - -32
  - -90
- face: body
  set: 4e916a743545e67b
  delta:
  - -75
  - 1
- face: body
  set: 51b2d603754227ad
  delta:
  - -69
  - -48
- face: body
  set: 5319ae02d25f0d4b
  delta:
  - -15
  - -102
- face: body
  set: 5487cdcbc9127740
  delta:
  - -58
  - -93
- face: body
  set: 54b3a6f2aedb36a6
  delta:
  - -29
  - 120
- face: body
  set: 582cc6ed09ae9a70
  delta:
  - 67
  - 22
- face: body
  set: 594e85cb358f1a55
  delta:
  - 78
  - -65
- face: body
  set: 5a14fdb10f8dbc89
  delta:
  - 8
  - -60
- face: body
  set: 5c6185a673ebc4c5
  delta:
  - -49
  - 111
- face: body
  set: 5fda98fa84d808e5
  delta:
  - -24
  - -70
- face: body
  set: 694eec1794b48dbe
  delta:
  - 71
  - 110
- face: body
  set: 6be1b2e74aaab9a5
  delta:
  - -79
  - 111
- face: body
  set: 6d79880fa94320dc
  delta:
  - -42
  - 129
- face: body
  set: 6e9f74336f1285e1
  delta:
  - 61
  - -91
- face: body
  set: 705a5dfe5d7bc2c7
  delta:
  - -38
  - -70
- face: body
  set: 74ce6e5ed38b00c2
  delta:
  - -23
  - -55
- face: body
  set: 770611fdafbabaf9
  delta:
  - 47
  - 39
- face: body
  set: 7b34d14c02488b24
  delta:
  - -64
  - -28
- face: body
  set: 7c091d6a8a4e4635
  delta:
  - 8
  - -73
- face: body
  set: 7c09fec98387275b
  delta:
  - -72
  - -105
- face: body
  set: 7d966a75f850b5ab
  delta:
  - 0
  - -109
- face: body
  set: 82808f87d0f2554c
  delta:
  - -24
  - 56
- face: body
  set: 8359bb0a4449f299
  delta:
  - -72
  - 36
- face: body
  set: 886eba84fcc9d5ec
  delta:
  - 44
  - -69
- face: body
  set: 8887d6f80d5fc232
  delta:
  - -129
  - -2
- face: body
  set: 896bfe99226a0d95
  delta:
  - 79
  - 39
- face: body
  set: 896d54c15f8b0576
  delta:
  - 41
  - -90
- face: body
  set: 8e2820023e7b201e
  delta:
  - -102
  - -93
- face: body
  set: 8f39d25fc189e2b9
  delta:
  - -78
  - -88
- face: body
  set: 9316ed24063b0f12
  delta:
  - 66
  - -19
- face: body
  set: 9450f2e035084293
  delta:
  - 43
  - -50
- face: body
  set: 9865643f0d2bcea4
  delta:
  - 28
  - -109
- face: body
  set: 9930a198819d1dce
  delta:
  - 38
  - 80
- face: body
  set: 9a40997f231b7576
  delta:
  - 49
  - 60
- face: body
  set: 9ca89af10a2317e7
  delta:
  - 59
  - 82
- face: body
  set: 9d484e64127b776b
  delta:
  - -61
  - 120
- face: body
  set: 9e9ba4a55112f27c
  delta:
  - -28
  - 128
- face: body
  set: a034b3308aa04ea2
  delta:
  - -123
  - 67
- face: body
  set: a0a9370e50683dbe
  delta:
  - 9
  - 77
- face: body
  set: a1986399b96ff125
  delta:
  - -102
  - 17
- face: body
  set: a302a07c693de3e8
  delta:
  - -127
  - 14
- face: body
  set: a5a799dd98277761
  delta:
  - -112
  - -75
- face: body
  set: a60e9131fb6c1547
  delta:
  - -88
  - 65
- face: body
  set: a61341084e4649e1
  delta:
  - -101
  - 119
- face: body
  set: a828b47c968698f2
  delta:
  - 46
  - -109
- face: body
  set: a8405ef627b7f43e
  delta:
  - -43
  - 64
- face: body
  set: a97f86e9a3fbe364
  delta:
  - -74
  - -28
- face: body
  set: a984c77aaa4562b5
  delta:
  - -6
  - -76
- face: body
  set: a9efc8d8e55d497e
  delta:
  - -95
  - -71
- face: body
  set: aabf507d4e7709af
  delta:
  - 53
  - 87
- face: body
  set: ac6174d13bdc47f4
  delta:
  - -120
  - 93
- face: body
  set: ac65318542e51e8b
  delta:
  - -129
  - 8
- face: body
  set: ae5bf54828b5746a
  delta:
  - 6
  - 110
- face: body
  set: b048995b974c5f58
  delta:
  - -79
  - 119
- face: body
  set: b18cef2ac4b8d563
  delta:
  - 65
  - -70
- face: body
  set: b277b7cf12acc67f
  delta:
  - 48
  - 84
- face: body
  set: b48afccf7f5c7ea5
  delta:
  - -112
  - 92
- face: body
  set: b84c11ae94721c99
  delta:
  - -60
  - 53
- face: body
  set: bcc6bea0c2db2605
  delta:
  - -42
  - 43
- face: body
  set: bd6c0c81e9ac4ad4
  delta:
  - -108
  - 60
- face: body
  set: be8af34eda0d26a2
  delta:
  - -120
  - -21
- face: body
  set: c0e20ab05a2c12d8
  delta:
  - 31
  - -109
- face: body
  set: c29cb8e85459081e
  delta:
  - 31
  - 69
- face: body
  set: c3b3c73f261c64a5
  delta:
  - -90
  - -109
- face: body
  set: c3bd4f87846b9c7d
  delta:
  - -122
  - -92
- face: body
  set: c5b93d191a2fab00
  delta:
  - -121
  - 17
- face: body
  set: ccb8a20a786ac612
  delta:
  - 25
  - 129
- face: body
  set: cd38e468c516fed0
  delta:
  - -120
  - 111
- face: body
  set: d0f5981194df9b7c
  delta:
  - -20
  - -61
- face: body
  set: d2ec05b21475460f
  delta:
  - 63
  - -49
- face: body
  set: d44fffd392011535
  delta:
  - -56
  - -24
- face: body
  set: d76451e8126ad4dd
  delta:
  - -1
  - 77
- face: body
  set: d90a1f243d819f99
  delta:
  - -50
  - -54
- face: body
  set: dab0a29fe8cc9269
  delta:
  - 9
  - 89
- face: body
  set: dae301e15056b31d
  delta:
  - 50
  - 113
- face: body
  set: dbf14c613ce7e1e5
  delta:
  - -99
  - -19
- face: body
  set: dc89d2998dced813
  delta:
  - -73
  - -72
- face: body
  set: df71d3d554ce2499
  delta:
  - -118
  - -41
- face: body
  set: e22188b7f64381e4
  delta:
  - 28
  - -74
- face: body
  set: e5b913c77d027313
  delta:
  - -89
  - 50
- face: body
  set: e66f274271bdf335
  delta:
  - -129
  - 17
- face: body
  set: e67ef319ecc32004
  delta:
  - -105
  - 9
- face: body
  set: e68ffeec635e07d0
  delta:
  - 62
  - -2
- face: body
  set: e7931c7280066f45
  delta:
  - -103
  - -80
- face: body
  set: e80bdae9788e9fdb
  delta:
  - 62
  - 130
- face: body
  set: f099773c1eebfe15
  delta:
  - -75
  - 16
- face: body
  set: f0d19a80c14c02ad
  delta:
  - -98
  - -19
- face: body
  set: f19d2aa5f5689449
  delta:
  - -121
  - 56
- face: body
  set: f32724653aeb77e5
  delta:
  - -92
  - 69
- face: body
  set: f9367485d43e8e65
  delta:
  - 45
  - 41
- face: body
  set: ff0760c1ccadfcaf
  delta:
  - 17
  - -92
- face: boss
  set: 001f8ca5dab640d5
  delta:
  - 45
  - 17
- face: boss
  set: 059ea08091bf5817
  delta:
  - 35
  - -48
- face: boss
  set: 08abcdbe5afd52be
  delta:
  - -39
  - 45
- face: boss
  set: 1154f09f7fb8e112
  delta:
  - 20
  - 40
- face: boss
  set: 163028f9232eb43d
  delta:
  - -46
  - 15
- face: boss
  set: 358c9691c6347de7
  delta:
  - -5
  - 60
- face: boss
  set: 4871559d2a9af5e9
  delta:
  - 35
  - 35
- face: boss
  set: 48e6de7d0cb95a9a
  delta:
  - 43
  - -6
- face: boss
  set: 4f22c4421af0ef36
  delta:
  - -23
  - -40
- face: boss
  set: 50c7ec7ea68050ea
  delta:
  - -19
  - 30
- face: boss
  set: 58b615655ed2d50f
  delta:
  - -14
  - 41
- face: boss
  set: 74d70301078d4e69
  delta:
  - 31
  - 6
- face: boss
  set: 79a492ea7d799910
  delta:
  - 46
  - -26
- face: boss
  set: 7b30089f423d732d
  delta:
  - 31
  - 22
- face: boss
  set: 80300431804e8eac
  delta:
  - 17
  - -37
- face: boss
  set: 8f57349b54ee2c67
  delta:
  - -48
  - -7
- face: boss
  set: a1994e8e900f86d1
  delta:
  - -8
  - -31
- face: boss
  set: a365fcf4e3a03e1d
  delta:
  - -3
  - 58
- face: boss
  set: bf2e97c2f1508317
  delta:
  - -35
  - 33
- face: boss
  set: c3ba75fa2f3b12cb
  delta:
  - 25
  - -17
- face: boss
  set: c90f001e3504ec25
  delta:
  - 34
  - -49
- face: boss
  set: d2173930b39a7dc9
  delta:
  - -58
  - -12
- face: boss
  set: d800e1a2a174e732
  delta:
  - 35
  - 46
- face: boss
  set: de134a88db58ca87
  delta:
  - 4
  - 31
- face: boss
  set: e2ae3cc7f6fa3839
  delta:
  - -1
  - -48
- face: boss
  set: ea2451c4dffcd52c
  delta:
  - -21
  - -51
- face: boss
  set: f0f5f27329e0bb17
  delta:
  - -38
  - -26
- face: chamfer
  set: 1afb77adc640c159
  delta:
  - 17
  - -15
- face: chamfer
  set: 1c33c5017cab43f9
  delta:
  - 6
  - 20
- face: chamfer
  set: 27bc704d337e9222
  delta:
  - -23
  - 17
- face: chamfer
  set: 41d341ad79b656da
  delta:
  - -18
  - -8
- face: chamfer
  set: 4a7ad6f197de6fb5
  delta:
  - -9
  - -26
- face: chamfer
  set: 9de151af5dc42145
  delta:
  - -27
  - 11
- face: chamfer
  set: dedd4998f61f1a54
  delta:
  - 21
  - -1
- face: label
  set: 1b58faf1a47b0fd0
  delta:
  - -52
  - 110
- face: label
  set: 2a8abde5c3a901b1
  delta:
  - -77
  - 90
- face: label
  set: 472056ed448fffbd
  delta:
  - -98
  - 89
- face: label
  set: 64b0b4e06781ddc9
  delta:
  - -72
  - 71
- face: label
  set: 7dd2bb23f6845785
  delta:
  - -72
  - 110
- face: label
  set: 8f46f0630e65aa85
  delta:
  - -52
  - 71
- face: label
  set: 909440bd6b2d1882
  delta:
  - -100
  - 110
- face: label
  set: a9d16728ecf2a5ef
  delta:
  - -109
  - 71
- face: label
  set: e2bbfee93db22475
  delta:
  - -89
  - 71
- face: label
  set: ef31a4e3f9c562e5
  delta:
  - -57
  - 90
- face: rib
  set: 00259a4c0419bc48
  delta:
  - 139
  - 76
- face: rib
  set: 01060b928ad7d343
  delta:
  - 154
  - 130
- face: rib
  set: 01a0c45448939540
  delta:
  - 99
  - -52
- face: rib
  set: 09a1eacc354e292d
  delta:
  - 129
  - 76
- face: rib
  set: 0a84f74b28ee7ddb
  delta:
  - 84
  - -80
- face: rib
  set: 0c4739c67dff084c
  delta:
  - 140
  - -100
- face: rib
  set: 110b2a0d12c541b4
  delta:
  - 123
  - -13
- face: rib
  set: 16677df4b9c28d31
  delta:
  - 152
  - -10
- face: rib
  set: 18a16e885bfb64a4
  delta:
  - 129
  - 19
- face: rib
  set: 195fef40ac809965
  delta:
  - 158
  - -55
- face: rib
  set: 1abf7f349ff96276
  delta:
  - 99
  - -62
- face: rib
  set: 1b199fe121ba6ef9
  delta:
  - 165
  - 75
- face: rib
  set: 213a1a667a9ba7a9
  delta:
  - 120
  - 7
- face: rib
  set: 2a8194a0e4b9286d
  delta:
  - 119
  - 21
- face: rib
  set: 2cb89402e5cd0777
  delta:
  - 88
  - -33
- face: rib
  set: 31a63487d5cf6465
  delta:
  - 155
  - 124
- face: rib
  set: 3633c3b48079515f
  delta:
  - 113
  - -109
- face: rib
  set: 3752cf1a2abb3f96
  delta:
  - 109
  - -23
- face: rib
  set: 3c472cdc75e97c8e
  delta:
  - 99
  - 19
- face: rib
  set: 410e848a503a1685
  delta:
  - 86
  - 84
- face: rib
  set: 4dedbb99566fbca5
  delta:
  - 81
  - 28
- face: rib
  set: 56b01b4e64b09249
  delta:
  - 136
  - -109
- face: rib
  set: 5739c19cba5b7ec2
  delta:
  - 135
  - 90
- face: rib
  set: 58adc885704add77
  delta:
  - 81
  - 126
- face: rib
  set: 58d35728a24736d2
  delta:
  - 151
  - -35
- face: rib
  set: 5999cb49adf923d1
  delta:
  - 148
  - -72
- face: rib
  set: 5d89290c92da02c4
  delta:
  - 150
  - 60
- face: rib
  set: 5e1c63794ff16bcd
  delta:
  - 81
  - 76
- face: rib
  set: 5ebb7fe4ea73d18c
  delta:
  - 137
  - -24
- face: rib
  set: 5fb59db5948121fa
  delta:
  - 100
  - 92
- face: rib
  set: 642a7716a9d567e7
  delta:
  - 81
  - 13
- face: rib
  set: 65c6c46c2b1c8a50
  delta:
  - 114
  - 124
- face: rib
  set: 6b6a72815bdbad61
  delta:
  - 81
  - -109
- face: rib
  set: 6ce552efc0fc126a
  delta:
  - 81
  - 3
- face: rib
  set: 7606476ef7563455
  delta:
  - 167
  - 72
- face: rib
  set: 764f5d6d7ff7c854
  delta:
  - 154
  - -97
- face: rib
  set: 84e06519076a9550
  delta:
  - 81
  - -57
- face: rib
  set: 88beac96bfbc19ac
  delta:
  - 113
  - 55
- face: rib
  set: 892591d6dddceedd
  delta:
  - 132
  - 0
- face: rib
  set: 8baafc31d2f14e15
  delta:
  - 125
  - 75
- face: rib
  set: 8bfa95445e4c6d9e
  delta:
  - 101
  - -2
- face: rib
  set: 90713662e7c0aa4d
  delta:
  - 165
  - -83
- face: rib
  set: 92eb1a54ca9a433c
  delta:
  - 97
  - -96
- face: rib
  set: 973ace695ada7035
  delta:
  - 150
  - 18
- face: rib
  set: 9c9b73c885e7cf13
  delta:
  - 106
  - 67
- face: rib
  set: a14b99a89953d2d5
  delta:
  - 85
  - 56
- face: rib
  set: acc752961e9f106f
  delta:
  - 123
  - -82
- face: rib
  set: acf13ea54a40dbcd
  delta:
  - 168
  - 4
- face: rib
  set: ad021dcffd1c8bd2
  delta:
  - 88
  - -17
- face: rib
  set: af6e7b7da3e5407f
  delta:
  - 130
  - -47
- face: rib
  set: b082034560e2b14a
  delta:
  - 125
  - -109
- face: rib
  set: b6956cf203f23ab3
  delta:
  - 156
  - 121
- face: rib
  set: b83441ecf403d2ef
  delta:
  - 131
  - 55
- face: rib
  set: bdffa0f0b705b328
  delta:
  - 110
  - -61
- face: rib
  set: bf481b370c7a28e1
  delta:
  - 170
  - 23
- face: rib
  set: c3e4c06db18c566b
  delta:
  - 138
  - 35
- face: rib
  set: caad377f94ef74cb
  delta:
  - 81
  - 60
- face: rib
  set: cbc5ffcaf3ea96e5
  delta:
  - 85
  - 129
- face: rib
  set: cd2c9fe8e19e21e5
  delta:
  - 103
  - -31
- face: rib
  set: cf73a7f9e831083b
  delta:
  - 116
  - 106
- face: rib
  set: d134ad8ebd95a033
  delta:
  - 129
  - -59
- face: rib
  set: d4eb1c64c026372a
  delta:
  - 96
  - 112
- face: rib
  set: da9d4f07af1e7c70
  delta:
  - 108
  - 79
- face: rib
  set: db8f51d14b895429
  delta:
  - 166
  - -25
- face: rib
  set: dc84248134afa878
  delta:
  - 135
  - 130
- face: rib
  set: dd8f1c2dc84580ae
  delta:
  - 163
  - 43
- face: rib
  set: e4984f47aa7816a5
  delta:
  - 118
  - 28
- face: rib
  set: e7cd96eb6b7f0dcd
  delta:
  - 81
  - 87
- face: rib
  set: ea6e86f3ec66229a
  delta:
  - 139
  - 110
- face: rib
  set: ec340ebef5e92b6b
  delta:
  - 112
  - 15
- face: rib
  set: ec3d958aa01dcb5d
  delta:
  - 145
  - 76
- face: rib
  set: f272bb530557c725
  delta:
  - 99
  - 39
- face: rib
  set: f5ad0f8b177c889d
  delta:
  - 159
  - 93
- face: rib
  set: f7c733bce1b87134
  delta:
  - 119
  - 50
- face: rib
  set: fe98b491358b06b9
  delta:
  - 120
  - -36
- face: rib
  set: fece8c95322721fd
  delta:
  - 81
  - 48
