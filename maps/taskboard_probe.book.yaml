# Opening book of map `taskboard_probe`, written by `touch_locator book` (do not edit: it is checked
# against the map, and rebuilt with that command whenever the map changes).
format: touch_locator book 1
map: taskboard_probe
map_fingerprint: 25c276c5a49581db
built:
  candidates: 256
  min_cells: 1
  informed_touches: 4.780325000000001
  book_touches: 4.671306250000001
moves:
- face: board
  set: 0080ca0474ae4b74
  delta:
  - 209
  - -87
- face: board
  set: 015edf6146cf92e1
  delta:
  - -166
  - 171
- face: board
  set: 0207f5b6d62bbc2a
  delta:
  - -33
  - 141
- face: board
  set: 02b71a61a7e98ea3
  delta:
  - -179
  - 104
- face: board
  set: 0397a6c70d263ad3
  delta:
  - -30
  - -131
- face: board
  set: 048a0e00b36cee95
  delta:
  - -92
  - -153
- face: board
  set: 04f96bd76eb70cdd
  delta:
  - 9
  - 131
- face: board
  set: 052572e05dd2d3c3
  delta:
  - -164
  - 127
- face: board
  set: 058cb7c8cb8a6b55
  delta:
  - -50
  - -136
- face: board
  set: 074d901308e194ec
  delta:
  - 174
  - 122
- face: board
  set: 09801efd77d8f4b1
  delta:
  - 68
  - -140
- face: board
  set: 0a8b33da9566c13f
  delta:
  - 0
  - 210
- face: board
  set: 0d317b42eb2ce434
  delta:
  - 77
  - 189
- face: board
  set: 0d634a40ba4bffba
  delta:
  - -66
  - -185
- face: board
  set: 0e54db2c3429c3c7
  delta:
  - 149
  - -173
- face: board
  set: 0e98726085c54607
  delta:
  - -136
  - -105
- face: board
  set: 0f367cdf09c4f294
  delta:
  - 107
  - 186
- face: board
  set: 0f8326519fc38377
  delta:
  - 171
  - 117
- face: board
  set: 104a4586a41c3bb1
  delta:
  - -160
  - -172
- face: board
  set: 1187bda926f652c6
  delta:
  - 219
  - 168
- face: board
  set: 1202cadfe317e3c8
  delta:
  - -15
  - -110
- face: board
  set: 132a0e1a931539d4
  delta:
  - 164
  - 144
- face: board
  set: 146169a20e3fa78d
  delta:
  - 8
  - 172
- face: board
  set: 14abd75adf27cb58
  delta:
  - 210
  - -80
- face: board
  set: 167a8feb8b6559ba
  delta:
  - -93
  - -114
- face: board
  set: 170353334b580025
  delta:
  - -111
  - 205
- face: board
  set: 1756466ccf71cbea
  delta:
  - -15
  - -186
- face: board
  set: 175cebcf4dac01d7
  delta:
  - 67
  - 150
- face: board
  set: 179637320e80ac79
  delta:
  - -43
  - 162
- face: board
  set: 17dffa42e0951798
  delta:
  - -123
  - 183
- face: board
  set: 1a6ccc00c5598765
  delta:
  - 29
  - 134
- face: board
  set: 1b353e77c097535a
  delta:
  - -136
  - -133
- face: board
  set: 1d238670d15fe709
  delta:
  - 38
  - 209
- face: board
  set: 1e1e183249f45f53
  delta:
  - -81
  - 131
- face: board
  set: 22d070676057a1e5
  delta:
  - 157
  - -171
- face: board
  set: 2380559d8ae07984
  delta:
  - 11
  - -113
- face: board
  set: 23a0eb04770cd7c3
  delta:
  - -161
  - 100
- face: board
  set: 24a6fd70fa83edad
  delta:
  - 55
  - 131
- face: board
  set: 250cb8f9bb8b393b
  delta:
  - 25
  - -158
- face: board
  set: 2617a6ad415139e2
  delta:
  - -146
  - 116
- face: board
  set: 277f40e961962958
  delta:
  - -143
  - -173
- face: board
  set: 28574e89001400dd
  delta:
  - -161
  - 9
- face: board
  set: 28857b5884727ad9
  delta:
  - -84
  - 198
- face: board
  set: 2893224e2c1caf60
  delta:
  - -179
  - -62
- face: board
  set: 28b6337d32da4d04
  delta:
  - 198
  - 210
- face: board
  set: 2979ece1f7af6fb7
  delta:
  - 70
  - 210
- face: board
  set: 298db0bb6ef25a6a
  delta:
  - 137
  - -121
- face: board
  set: 29fb780a0ed83e99
  delta:
  - 190
  - 190
- face: board
  set: 2a4a84acb739332a
  delta:
  - 145
  - 136
- face: board
  set: 2aa3d6014a5eaa3f
  delta:
  - 190
  - -73
- face: board
  set: 2ac5a950d0533a9d
  delta:
  - 219
  - 88
- face: board
  set: 2aeb617802ce1f35
  delta:
  - 214
  - 190
- face: board
  set: 2b02ab34c64126de
  delta:
  - 137
  - 196
- face: board
  set: 2bf9fd292e649e4e
  delta:
  - 65
  - 199
- face: board
  set: 2c8419f1eabff345
  delta:
  - 31
  - -186
- face: board
  set: 2d0c22e3e8cae88c
  delta:
  - -35
  - -121
- face: board
  set: 2d683be7bde69f61
  delta:
  - 187
  - 170
- face: board
  set: 2d6bd60a274deb6a
  delta:
  - -136
  - 61
- face: board
  set: 2e361633182d74f5
  delta:
  - -135
  - -11
- face: board
  set: 2fa62ab584c8c925
  delta:
  - -179
  - 90
- face: board
  set: 3005901100a0e3ec
  delta:
  - -52
  - -172
- face: board
  set: 3144615ffdb44e37
  delta:
  - -142
  - 84
- face: board
  set: 31ff0fcf01ef0334
  delta:
  - 129
  - -163
- face: board
  set: 3281e543d0ba10e8
  delta:
  - -78
  - -110
- face: board
  set: 329f5d0fba9e3d62
  delta:
  - 31
  - -189
- face: board
  set: 32da66857795e315
  delta:
  - 209
  - 171
- face: board
  set: 32f1664d25b3f5c1
  delta:
  - 180
  - 152
- face: board
  set: 331a1bbbcc482053
  delta:
  - -164
  - -141
- face: board
  set: 3331a3215c541b4b
  delta:
  - 139
  - -182
- face: board
  set: 338bf55e68c4e34c
  delta:
  - -172
  - 108
- face: board
  set: 3391854ac6f50c22
  delta:
  - 69
  - -170
- face: board
  set: 348d60fc8bbfc9bf
  delta:
  - 140
  - -145
- face: board
  set: 353479c63d1d3b31
  delta:
  - 161
  - 196
- face: board
  set: 354364fc65ee253e
  delta:
  - -179
  - -143
- face: board
  set: 3554fa2fbfedb601
  delta:
  - 49
  - -175
- face: board
  set: 35604da6b26edb8d
  delta:
  - -179
  - 1
- face: board
  set: 393b83284f5bc97c
  delta:
  - -84
  - 131
- face: board
  set: 3962dae61a08c3dd
  delta:
  - -35
  - 172
- face: board
  set: 3aa781e5e4030232
  delta:
  - -164
  - 141
- face: board
  set: 3b75d0a53af99fed
  delta:
  - 177
  - 206
- face: board
  set: 3c3b3c279fc79ca9
  delta:
  - -60
  - 174
- face: board
  set: 3f73243e85a58fcb
  delta:
  - 203
  - 154
- face: board
  set: 406c8e24666b0b85
  delta:
  - 219
  - -18
- face: board
  set: 406e3eac69543ca5
  delta:
  - 209
  - -64
- face: board
  set: 4088da9a76fee529
  delta:
  - -122
  - 161
- face: board
  set: 40a15e614c8a5565
  delta:
  - -179
  - -7
- face: board
  set: 41589da8bf344f75
  delta:
  - 49
  - -150
- face: board
  set: 428e85299b2f1123
  delta:
  - -79
  - -189
- face: board
  set: 42d4bd20013b93fb
  delta:
  - -162
  - 79
- face: board
  set: 4451d892e7d4a525
  delta:
  - -131
  - -65
- face: board
  set: 44a58d21b98887ae
  delta:
  - 171
  - 57
- face: board
  set: 44e5822ab0a71bd7
  delta:
  - -145
  - -11
- face: board
  set: 4554c3cfd56fe1e9
  delta:
  - 126
  - 146
- face: board
  set: 479fc9d5ffd36089
  delta:
  - 160
  - 173
- face: board
  set: 47e04fa50b1932cc
  delta:
  - 187
  - 18
- face: board
  set: 481bc84e26a25425
  delta:
  - -142
  - 206
- face: board
  set: 4913d42e4ac32149
  delta:
  - -91
  - 210
- face: board
  set: 494a3ed6030bb076
  delta:
  - -53
  - 199
- face: board
  set: 499e610fa10ab3d6
  delta:
  - -134
  - 121
- face: board
  set: 4a6477b5c3666e8b
  delta:
  - -172
  - 42
- face: board
  set: 4b1ee0e28def19fb
  delta:
  - -80
  - 161
- face: board
  set: 4b92f2656c495f27
  delta:
  - -66
  - 147
- face: board
  set: 4bc1e74177157fca
  delta:
  - -106
  - 163
- face: board
  set: 4c7c3e9e9da7f0ec
  delta:
  - 74
  - 134
- face: board
  set: 4c94046568867762
  delta:
  - 31
  - -166
- face: board
  set: 4ce2fdcc4f6ac717
  delta:
  - -101
  - -165
- face: board
  set: 4d5dbe5905bb9e19
  delta:
  - 171
  - 112
- face: board
  set: 4d5ea8fab736ded3
  delta:
  - -150
  - 198
- face: board
  set: 518021187ee94225
  delta:
  - -121
  - 203
- face: board
  set: 52e041f9358cf7b9
  delta:
  - 137
  - 164
- face: board
  set: 54a3a16fffd875e5
  delta:
  - 31
  - -141
- face: board
  set: 54d47c6a489947dc
  delta:
  - 172
  - 120
- face: board
  set: 55e6a8bb94073da5
  delta:
  - 121
  - -133
- face: board
  set: 58655c19fa91f209
  delta:
  - -105
  - 131
- face: board
  set: 58a478b757e584d8
  delta:
  - -19
  - -134
- face: board
  set: 58df362206fa771a
  delta:
  - 116
  - 131
- face: board
  set: 58ebb279aa2c5a0c
  delta:
  - -179
  - -104
- face: board
  set: 5908750738aa5219
  delta:
  - -179
  - -38
- face: board
  set: 5908b987d1007114
  delta:
  - 157
  - 192
- face: board
  set: 5972fa1574547f93
  delta:
  - 150
  - -186
- face: board
  set: 5b624fa0f37d0031
  delta:
  - -178
  - -49
- face: board
  set: 5b9d21e8b25d57b0
  delta:
  - -32
  - -110
- face: board
  set: 5cab1c27aaddfbc0
  delta:
  - 190
  - -162
- face: board
  set: 5d432ca7ea88c95c
  delta:
  - 172
  - 164
- face: board
  set: 5de27a44aed27f8b
  delta:
  - -137
  - -187
- face: board
  set: 5ea2f38769394b7b
  delta:
  - -179
  - -189
- face: board
  set: 5f44ba4ac30fe3b5
  delta:
  - 218
  - 18
- face: board
  set: 60aae6879778d412
  delta:
  - -151
  - -101
- face: board
  set: 60d86390bbe8dfe5
  delta:
  - -179
  - 114
- face: board
  set: 61a702f31c55cfc4
  delta:
  - -160
  - 137
- face: board
  set: 61f3b9d0ea15533c
  delta:
  - 171
  - 60
- face: board
  set: 63756b591250d4c0
  delta:
  - 47
  - 145
- face: board
  set: 63990a4a29c0fda5
  delta:
  - 185
  - -142
- face: board
  set: 6399ab73d01e2f9b
  delta:
  - -179
  - 23
- face: board
  set: 64f1b2c886fa8bca
  delta:
  - -171
  - -58
- face: board
  set: 65c8af4c094b3899
  delta:
  - -140
  - 7
- face: board
  set: 66e29263cc9a856d
  delta:
  - 188
  - -17
- face: board
  set: 674bb93a07b181d5
  delta:
  - 200
  - 111
- face: board
  set: 676b2f8dc0267e2d
  delta:
  - 189
  - 95
- face: board
  set: 67a45e5281d99927
  delta:
  - 79
  - -181
- face: board
  set: 68e5571e6edd0f9d
  delta:
  - -153
  - -67
- face: board
  set: 6959f4c566b130c2
  delta:
  - -108
  - -188
- face: board
  set: 6a020a81c0924856
  delta:
  - 188
  - 46
- face: board
  set: 6a4116bb700763ca
  delta:
  - 0
  - 164
- face: board
  set: 6a6861790938a93c
  delta:
  - -149
  - -26
- face: board
  set: 6b5ccadc8f182ccf
  delta:
  - -6
  - 172
- face: board
  set: 6b84e84e82cfb266
  delta:
  - -54
  - 192
- face: board
  set: 6ba50105c5182ef7
  delta:
  - 171
  - -48
- face: board
  set: 6c825ec6f5e3b7ce
  delta:
  - 130
  - -132
- face: board
  set: 6d0f3d2c41532b14
  delta:
  - 140
  - 131
- face: board
  set: 6d947a056bb15dd1
  delta:
  - 175
  - -171
- face: board
  set: 6e6c9e53c5c08801
  delta:
  - -131
  - 2
- face: board
  set: 6ff7ad19c50b4e65
  delta:
  - 29
  - -187
- face: board
  set: 7122c4bc730f164b
  delta:
  - 220
  - 73
- face: board
  set: 7202991eaf502704
  delta:
  - -91
  - -189
- face: board
  set: 7235c62ea069a742
  delta:
  - 57
  - -189
- face: board
  set: 723c727fc8cf2d70
  delta:
  - -179
  - -163
- face: board
  set: 750e843e64691ade
  delta:
  - -8
  - -150
- face: board
  set: 7771f13aac2a183d
  delta:
  - 175
  - 70
- face: board
  set: 79c8fb2ddef98adc
  delta:
  - -161
  - 42
- face: board
  set: 7a40c1dc763a8a5b
  delta:
  - -114
  - -169
- face: board
  set: 7a4403da362f212c
  delta:
  - 76
  - 196
- face: board
  set: 7b746633bd65bc72
  delta:
  - 210
  - -33
- face: board
  set: 7bb39e8d90383bc4
  delta:
  - 180
  - 168
- face: board
  set: 7cd6ad48c0ca4b20
  delta:
  - 29
  - 154
- face: board
  set: 7d3a1396d99039cd
  delta:
  - 207
  - 39
- face: board
  set: 7fc88a3a21066a72
  delta:
  - -179
  - 62
- face: board
  set: 801703ca2b8dae2b
  delta:
  - -167
  - -142
- face: board
  set: 80cf0495bd1e35b8
  delta:
  - 8
  - 210
- face: board
  set: 80f87b76bc6157b7
  delta:
  - 195
  - -175
- face: board
  set: 810819eeac170080
  delta:
  - 190
  - -53
- face: board
  set: 8556430e12aff6bf
  delta:
  - -160
  - 191
- face: board
  set: 8612487c78cd2d07
  delta:
  - -152
  - -65
- face: board
  set: 86ea831d0eb0f109
  delta:
  - -128
  - -154
- face: board
  set: 876c468f266faee7
  delta:
  - 207
  - 85
- face: board
  set: 87926f89b38e934b
  delta:
  - -26
  - 206
- face: board
  set: 888a6cfe2b39e342
  delta:
  - 171
  - -149
- face: board
  set: 889e82b3960d9432
  delta:
  - -76
  - -149
- face: board
  set: 892afe28c596072e
  delta:
  - -12
  - -167
- face: board
  set: 897e0bd073a9adfb
  delta:
  - -134
  - 200
- face: board
  set: 8a946a7bbe7c80fb
  delta:
  - 8
  - 171
- face: board
  set: 8b5e8b648705fe85
  delta:
  - -144
  - -47
- face: board
  set: 8c95bf55067e4b45
  delta:
  - -179
  - 141
- face: board
  set: 8d23b8a21b88a674
  delta:
  - -168
  - -79
- face: board
  set: 8fac4e00c80117e7
  delta:
  - 190
  - -96
- face: board
  set: 9094b7ac18088165
  delta:
  - -179
  - 204
- face: board
  set: 91ed585b892b320c
  delta:
  - 144
  - -189
- face: board
  set: 92084295dae098bd
  delta:
  - 103
  - -175
- face: board
  set: 92820fc8256d19e3
  delta:
  - -69
  - -130
- face: board
  set: 9291fad4cb7f30a0
  delta:
  - 109
  - -134
- face: board
  set: 937a96dde73f7d14
  delta:
  - 85
  - -154
- face: board
  set: 9603a22acee49208
  delta:
  - -167
  - 204
- face: board
  set: 964ce0c9915d4b21
  delta:
  - 156
  - -132
- face: board
  set: 97f283677633f709
  delta:
  - -116
  - -138
- face: board
  set: 987019ac1e61a5ea
  delta:
  - -49
  - 159
- face: board
  set: 9c47ba9b0c58c6a5
  delta:
  - 29
  - 179
- face: board
  set: 9ced69905aa8cf91
  delta:
  - -41
  - -154
- face: board
  set: 9e902724026e2f70
  delta:
  - 119
  - 176
- face: board
  set: 9ef7e3ac41e6b28f
  delta:
  - 208
  - 19
- face: board
  set: 9f164714706b3f5c
  delta:
  - 76
  - -186
- face: board
  set: a0739fca892b009b
  delta:
  - 119
  - 188
- face: board
  set: a075ac93191e36a5
  delta:
  - -179
  - 187
- face: board
  set: a0ec04c9b7e4d5a5
  delta:
  - 46
  - 190
- face: board
  set: a0eccc99fa5b0492
  delta:
  - -6
  - -129
- face: board
  set: a187d0f34c21df57
  delta:
  - 206
  - -39
- face: board
  set: a2c9164acf94b005
  delta:
  - -156
  - 23
- face: board
  set: a3a055b2fb85b96a
  delta:
  - 29
  - 201
- face: board
  set: a42be65ef5c3993f
  delta:
  - 168
  - -111
- face: board
  set: a5286c3d4bf21f03
  delta:
  - -74
  - -189
- face: board
  set: a59626957eac8d35
  delta:
  - 119
  - 173
- face: board
  set: a70f9b0c7e84806e
  delta:
  - 210
  - -162
- face: board
  set: a84169f355b05f40
  delta:
  - 29
  - 131
- face: board
  set: aac0311d146c5aaf
  delta:
  - -23
  - 142
- face: board
  set: ac1b161000c183a6
  delta:
  - 219
  - 120
- face: board
  set: ad22e81d7b8d91b8
  delta:
  - -60
  - -111
- face: board
  set: ad2af8afbd9ec8d8
  delta:
  - -131
  - 141
- face: board
  set: ad53db7fb35e41e5
  delta:
  - 171
  - -91
- face: board
  set: ae4b6fb5b6514533
  delta:
  - -141
  - 41
- face: board
  set: ae569e7383799546
  delta:
  - -136
  - 63
- face: board
  set: ae9d6807a28a5fb4
  delta:
  - -11
  - 192
- face: board
  set: aed3e135e94b8e07
  delta:
  - 31
  - -119
- face: board
  set: aedf4d2b7cc216a5
  delta:
  - -179
  - 145
- face: board
  set: b0119597b9b7bc83
  delta:
  - -38
  - -177
- face: board
  set: b25055ebe1771b9f
  delta:
  - 101
  - 145
- face: board
  set: b350c727a31f10ca
  delta:
  - 175
  - -140
- face: board
  set: b453bbdb74d8580b
  delta:
  - 214
  - -53
- face: board
  set: b45ad14da16d5f86
  delta:
  - 186
  - -33
- face: board
  set: b4a4cf8cd3a0651f
  delta:
  - 89
  - 195
- face: board
  set: b4aea23488e329b2
  delta:
  - 66
  - 180
- face: board
  set: b62b8e7278330a07
  delta:
  - -157
  - -149
- face: board
  set: b686d3995355b589
  delta:
  - -160
  - 152
- face: board
  set: b920215dbfbc87fb
  delta:
  - -18
  - -170
- face: board
  set: b9ea10ea53c79b47
  delta:
  - -22
  - -189
- face: board
  set: b9f3e153d684eea1
  delta:
  - 119
  - 209
- face: board
  set: ba3c52a3092c04cb
  delta:
  - -164
  - -21
- face: board
  set: bb6d3dd258e2bcbc
  delta:
  - -114
  - 153
- face: board
  set: bc0db7e02e2aed38
  delta:
  - -143
  - 70
- face: board
  set: bddd93988f80cd0b
  delta:
  - 121
  - -140
- face: board
  set: bdead45fe3831ab7
  delta:
  - 203
  - -112
- face: board
  set: c06263643ed6d17e
  delta:
  - -149
  - -189
- face: board
  set: c0997e9ad5b013b3
  delta:
  - 161
  - 194
- face: board
  set: c0b52711883cf157
  delta:
  - -85
  - 133
- face: board
  set: c1704054869eaa65
  delta:
  - -140
  - -182
- face: board
  set: c1e41f12af1361ef
  delta:
  - 101
  - -143
- face: board
  set: c28061e62b3d96a5
  delta:
  - 118
  - -189
- face: board
  set: c2bd2b6024946a04
  delta:
  - -121
  - 131
- face: board
  set: c399dca84fecd50e
  delta:
  - 201
  - 132
- face: board
  set: c48cfdfe6b588dbc
  delta:
  - 16
  - 191
- face: board
  set: c58f31c6fbc124c7
  delta:
  - 27
  - -189
- face: board
  set: c69fd75782c1361b
  delta:
  - -89
  - 179
- face: board
  set: c6e0c9e255605254
  delta:
  - -132
  - -66
- face: board
  set: c719c099cfde7d15
  delta:
  - -121
  - -121
- face: board
  set: c7504460e2835eb3
  delta:
  - -70
  - -157
- face: board
  set: c7d330eda608b0a5
  delta:
  - 78
  - -124
- face: board
  set: c7fb5e25a18a6f5b
  delta:
  - 215
  - 138
- face: board
  set: c860da7f619262d6
  delta:
  - -73
  - -170
- face: board
  set: c8f20fd2eaf5589a
  delta:
  - 118
  - -160
- face: board
  set: c9a986e9fd1aab63
  delta:
  - -98
  - -134
- face: board
  set: c9af902598885bb8
  delta:
  - 210
  - -100
- face: board
  set: ca0edbba24f1489e
  delta:
  - -113
  - -139
- face: board
  set: ca624a23ea780c6e
  delta:
  - 155
  - -110
- face: board
  set: ca6e10d2ff5df265
  delta:
  - 171
  - 105
- face: board
  set: cb0d9fb9078327cf
  delta:
  - 210
  - -181
- face: board
  set: cb1a89c647558da5
  delta:
  - -52
  - 132
- face: board
  set: cb2a1c4c672b8075
  delta:
  - 200
  - 68
- face: board
  set: cd1d665cc5e5e3c5
  delta:
  - -97
  - 190
- face: board
  set: cd30822272dd5bb2
  delta:
  - -97
  - 149
- face: board
  set: cd5ec5a3d6a8cb3a
  delta:
  - 197
  - -142
- face: board
  set: cd7b612f3619a392
  delta:
  - 47
  - 170
- face: board
  set: cd7d1bc20a1cc765
  delta:
  - 171
  - -68
- face: board
  set: cdae6ca79ff30624
  delta:
  - -143
  - 106
- face: board
  set: cdc60648fb6b553a
  delta:
  - 144
  - 131
- face: board
  set: cea35e4c06928985
  delta:
  - 148
  - 132
- face: board
  set: cf4cbefdbfeb75bc
  delta:
  - 171
  - -32
- face: board
  set: cf627bb3ef633272
  delta:
  - 83
  - 166
- face: board
  set: d10cbc1531815371
  delta:
  - -164
  - -118
- face: board
  set: d20a3c7efa62aff4
  delta:
  - -132
  - 85
- face: board
  set: d235fdb215bf9819
  delta:
  - -112
  - 143
- face: board
  set: d567c220cd6881e9
  delta:
  - 171
  - -6
- face: board
  set: d5707856060e38a5
  delta:
  - -88
  - -183
- face: board
  set: d72dc090f2001db1
  delta:
  - 213
  - -133
- face: board
  set: d7bd2afa77eb8735
  delta:
  - 171
  - 2
- face: board
  set: d860879038df8ce5
  delta:
  - 29
  - -149
- face: board
  set: d8c2ff874a777911
  delta:
  - 171
  - 85
- face: board
  set: d9094f9f1da8bf02
  delta:
  - 40
  - -111
- face: board
  set: dab0a5d6832e606b
  delta:
  - 116
  - 160
- face: board
  set: db46a28eb144791c
  delta:
  - 17
  - 152
- face: board
  set: dc8ac1beba86b199
  delta:
  - 209
  - -15
- face: board
  set: dc8b6a4a8cfbc8d1
  delta:
  - 106
  - -112
- face: board
  set: ddb229e2f19e6f26
  delta:
  - 219
  - -162
- face: board
  set: de132f2d8d7358a7
  delta:
  - 79
  - -131
- face: board
  set: de39f06733f30845
  delta:
  - 5
  - 131
- face: board
  set: df1e058ad36f8bae
  delta:
  - 16
  - -133
- face: board
  set: df537e1db1b88b5a
  delta:
  - 104
  - 208
- face: board
  set: dfd65b56694c35e6
  delta:
  - 171
  - 30
- face: board
  set: e0b6519081fc1f92
  delta:
  - 77
  - 139
- face: board
  set: e4c3970b5111ece6
  delta:
  - 190
  - -122
- face: board
  set: e617f85ea679a84e
  delta:
  - 67
  - -121
- face: board
  set: e6cb62ea165f9a45
  delta:
  - -179
  - 22
- face: board
  set: e76808b3976b52f4
  delta:
  - -132
  - 23
- face: board
  set: e81d7947e7ca42a5
  delta:
  - 48
  - -130
- face: board
  set: e8a692f66afbba1d
  delta:
  - 205
  - -110
- face: board
  set: e917edd90cb89e7a
  delta:
  - -145
  - 167
- face: board
  set: e91e2abd1cb93a15
  delta:
  - 99
  - 177
- face: board
  set: ea6f6f4309cf2312
  delta:
  - 136
  - 180
- face: board
  set: eb13f8e3f58e43cf
  delta:
  - -16
  - 177
- face: board
  set: ed487539bc360024
  delta:
  - 156
  - 152
- face: board
  set: edbdf8ef2dad39d3
  delta:
  - -179
  - 105
- face: board
  set: edcc9e07c24ca977
  delta:
  - 91
  - -125
- face: board
  set: f0642394030e941c
  delta:
  - -29
  - 153
- face: board
  set: f18c206ac59e6e82
  delta:
  - 218
  - -113
- face: board
  set: f2ccbd364e56168d
  delta:
  - 72
  - -110
- face: board
  set: f5d140ca1475d85f
  delta:
  - -174
  - -98
- face: board
  set: f62210b338705a2b
  delta:
  - -143
  - 178
- face: board
  set: f80a571a0b60be95
  delta:
  - 215
  - 54
- face: board
  set: fa335796201e8e3a
  delta:
  - -6
  - 148
- face: board
  set: fa973a7c264b9690
  delta:
  - 12
  - -175
- face: board
  set: fbae0e1b25c53308
  delta:
  - -16
  - 166
- face: board
  set: fd2f76e96e108fbd
  delta:
  - -141
  - -84
- face: board
  set: fd9ecac227fde3ed
  delta:
  - -88
  - 209
- face: board
  set: fdcad4f59fd34824
  delta:
  - -152
  - 61
- face: board
  set: fe553bbc8b0be61a
  delta:
  - 207
  - 210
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
  set: 00d3713c49de59e0
  delta:
  - 151
  - -84
- face: rib
  set: 00e74ef9173a5f6d
  delta:
  - 148
  - 33
- face: rib
  set: 05409d12088a05fd
  delta:
  - 134
  - 110
- face: rib
  set: 0862a55e0c7a1bf5
  delta:
  - 109
  - -107
- face: rib
  set: 0c74a4e000bcd867
  delta:
  - 170
  - -75
- face: rib
  set: 0e62e83c07792979
  delta:
  - 146
  - 7
- face: rib
  set: 0e81a5dfb1f6204e
  delta:
  - 90
  - -25
- face: rib
  set: 16164c510a00eb68
  delta:
  - 135
  - -102
- face: rib
  set: 16da7dfb74c6ef33
  delta:
  - 159
  - 1
- face: rib
  set: 19168ec55b84021e
  delta:
  - 81
  - -36
- face: rib
  set: 195fef40ac809965
  delta:
  - 146
  - -40
- face: rib
  set: 1b079c212b8e673b
  delta:
  - 117
  - 77
- face: rib
  set: 1b1391f73d2ea2a7
  delta:
  - 112
  - -59
- face: rib
  set: 2406d7f5ce5ae4dd
  delta:
  - 168
  - 27
- face: rib
  set: 2517818f5946a9d6
  delta:
  - 151
  - 85
- face: rib
  set: 25ccf0e5b41a78a9
  delta:
  - 88
  - 109
- face: rib
  set: 270621d7cb2c6c76
  delta:
  - 166
  - -44
- face: rib
  set: 2782684b26aa7b44
  delta:
  - 97
  - 126
- face: rib
  set: 29a8363b52b6b201
  delta:
  - 106
  - 31
- face: rib
  set: 2d58d285794c6612
  delta:
  - 99
  - -56
- face: rib
  set: 2eb427c4a384a57a
  delta:
  - 139
  - 130
- face: rib
  set: 2f18a72ec3ae7629
  delta:
  - 151
  - -59
- face: rib
  set: 34cf64db58c47429
  delta:
  - 109
  - 13
- face: rib
  set: 377d5497af207bef
  delta:
  - 155
  - -108
- face: rib
  set: 3bf53e709221b677
  delta:
  - 134
  - 89
- face: rib
  set: 425b1ba5d097e285
  delta:
  - 149
  - 20
- face: rib
  set: 46fc41ed668c8b26
  delta:
  - 81
  - 129
- face: rib
  set: 47a2ffdd2dd7c025
  delta:
  - 170
  - 64
- face: rib
  set: 4824b1d11a839ddf
  delta:
  - 120
  - -50
- face: rib
  set: 4cb02690e99641c5
  delta:
  - 93
  - 49
- face: rib
  set: 4cb66e761bc9132b
  delta:
  - 107
  - 52
- face: rib
  set: 54da107c1178ffe3
  delta:
  - 81
  - -57
- face: rib
  set: 5803682609c3c639
  delta:
  - 94
  - -12
- face: rib
  set: 605623d4ae9f10ea
  delta:
  - 81
  - 28
- face: rib
  set: 66dc1f7882286586
  delta:
  - 150
  - 73
- face: rib
  set: 6a5ca46c79895b82
  delta:
  - 118
  - -92
- face: rib
  set: 6f5a67d8578bc2cd
  delta:
  - 168
  - -95
- face: rib
  set: 7049bfbbbc45e76e
  delta:
  - 86
  - 88
- face: rib
  set: 7703b1b85304092f
  delta:
  - 120
  - 130
- face: rib
  set: 78048f89560a9c2b
  delta:
  - 97
  - 71
- face: rib
  set: 7e2626be8a850f15
  delta:
  - 158
  - 91
- face: rib
  set: 85e3548ae1436c90
  delta:
  - 110
  - -73
- face: rib
  set: 8b99c2e184a79150
  delta:
  - 134
  - 20
- face: rib
  set: 8f48f1f36136a296
  delta:
  - 86
  - 69
- face: rib
  set: 8f989e163f25c84a
  delta:
  - 103
  - -41
- face: rib
  set: 8fd3b6346e57e0ef
  delta:
  - 91
  - 10
- face: rib
  set: 904e211929fb388a
  delta:
  - 125
  - 58
- face: rib
  set: 90675281e7a75d76
  delta:
  - 81
  - -74
- face: rib
  set: 90e87344e9d07d2f
  delta:
  - 81
  - -65
- face: rib
  set: 9874301f82d6f196
  delta:
  - 125
  - -60
- face: rib
  set: 9f4ad27b481cd0f1
  delta:
  - 97
  - 91
- face: rib
  set: a5cb91afc1764457
  delta:
  - 124
  - -83
- face: rib
  set: b478fbe4b5333f3d
  delta:
  - 127
  - -2
- face: rib
  set: b8b37d4ed42ae2db
  delta:
  - 157
  - -20
- face: rib
  set: bba3cd24c89d391d
  delta:
  - 112
  - 91
- face: rib
  set: bc086c096b60ef4e
  delta:
  - 139
  - 91
- face: rib
  set: bcfac57239e20096
  delta:
  - 88
  - -51
- face: rib
  set: bf5613284b209cea
  delta:
  - 95
  - -92
- face: rib
  set: c08d5e8ed8309359
  delta:
  - 81
  - -109
- face: rib
  set: c0cafce4efc976c5
  delta:
  - 154
  - 111
- face: rib
  set: c15fbbf3abb3d98f
  delta:
  - 147
  - 83
- face: rib
  set: c4feabd6c4141619
  delta:
  - 168
  - -18
- face: rib
  set: cfb85299cdbaf5fe
  delta:
  - 111
  - 111
- face: rib
  set: d11176f0b41dad32
  delta:
  - 85
  - 31
- face: rib
  set: d2a5d0fe2039592c
  delta:
  - 153
  - 21
- face: rib
  set: d64927c4c47f2cbc
  delta:
  - 131
  - 90
- face: rib
  set: dd39185e8d4d781d
  delta:
  - 128
  - -30
- face: rib
  set: de1e1a461d99b978
  delta:
  - 117
  - 31
- face: rib
  set: eb2c2e5e40463075
  delta:
  - 153
  - 52
- face: rib
  set: f2a00fce7453e957
  delta:
  - 81
  - -17
- face: rib
  set: f42d26820146ed24
  delta:
  - 109
  - -12
- face: rib
  set: f53610ddcb5580d8
  delta:
  - 140
  - -13
- face: rib
  set: f558b81422d5c014
  delta:
  - 124
  - 51
- face: rib
  set: faee5c73aad830e4
  delta:
  - 163
  - 130
- face: rib
  set: ffd6663fa8d27230
  delta:
  - 124
  - 48
