generator: wbm-gen
version: 0.1.0
runs:
  tier1:
    command: wbm-gen generate --tier 1 -n 100 --seed 2026
    tier: 1
    seed: 2026
    start: 1
    n: 100
    options:
      layout: release
      initial_yaw: zero
      distractors: 0
      press_model: null
      max_attempts: 2000
    workspace_profile:
      name: workbenchmark-release
      sha256: bafa6e21671172d7dae8c6184db31115ef0df49b5b39c9c3da94725dfca0a5bf
    tier_profile:
      name: released
      sha256: 252f367acaf5df71ab2a05c31b28587031d96dcd3fedea5e468fe37bfe6a6679
    status: complete
    completed: 100
    tasks:
    - index: 1
      seed:
      - 2026
      - 1
      - 1
      benchmark_task: benchmark_tasks/tier1/task_001.yaml
      ground_truth: ground_truth/tier1/task_001.yaml
      plan: plans/tier1/task_001.plan.yaml
      sha256:
        benchmark_task: bfcef03b9cd6cf993a7a0ba8f9adf492dddde996ad8c1a17d4bf02cbe0bd5ce2
        ground_truth: 51301551a85b3a6440d55b4ed5e56b62e33371139feaf9e09bb3ef5d3c357faa
        plan: 2eefa59db827fc9224d12b359bc2444c5f22f5011081412cc85cb22b7d8f5a17
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 2
      seed:
      - 2026
      - 1
      - 2
      benchmark_task: benchmark_tasks/tier1/task_002.yaml
      ground_truth: ground_truth/tier1/task_002.yaml
      plan: plans/tier1/task_002.plan.yaml
      sha256:
        benchmark_task: 17ad39888276979eae5066a63097e0a921a5b380dfae51625f6913e5889182bf
        ground_truth: ee1a6576e34157c74ee2edfbca9bf19b4b092ecc5706c044923c7dce557f9d37
        plan: f46aeb083b091b787cdbc024f25ee10d4e43ff7bd84b67baffeefded1ef98806
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 3
      seed:
      - 2026
      - 1
      - 3
      benchmark_task: benchmark_tasks/tier1/task_003.yaml
      ground_truth: ground_truth/tier1/task_003.yaml
      plan: plans/tier1/task_003.plan.yaml
      sha256:
        benchmark_task: 01c4d11f3a686d8b16f2a382e6d09b0a7de059bcd03a4ffd807005164eecb0b7
        ground_truth: 7eeb3fb2f901118c1f8d5b736e262d02f35e27b66843bb374692d9500e5c810b
        plan: 19488aeec935aafb1f376fe3b02a6c18a46afd34182f23e24e9a92ce4f8bd2c7
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 4
      seed:
      - 2026
      - 1
      - 4
      benchmark_task: benchmark_tasks/tier1/task_004.yaml
      ground_truth: ground_truth/tier1/task_004.yaml
      plan: plans/tier1/task_004.plan.yaml
      sha256:
        benchmark_task: 19044ec43b5818cc9a1941ca159f46f826189be56541ca1c101e944d318fb26f
        ground_truth: f6ba335ee437c120604d1508de05aab61f57c7c35e8aa0052fe5821e71783c0f
        plan: da9e5481217b5f463adb1b349c1f8bb2a3ddc799deca9c2ede83a0e48201a7a5
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 5
      seed:
      - 2026
      - 1
      - 5
      benchmark_task: benchmark_tasks/tier1/task_005.yaml
      ground_truth: ground_truth/tier1/task_005.yaml
      plan: plans/tier1/task_005.plan.yaml
      sha256:
        benchmark_task: b3b054cdf5eb4f37b47194aadfcddfa51247078ead270cdc3aeff8ad4f80c648
        ground_truth: 67e72d47eac161166e17f98efc6c9b6dfe4fa6210ccf2cf5e01756ce7e779586
        plan: a8f3d2cb7f60fed6b4c12e3d71445c9217a1a5444d3f9c1c93075f3f0e380a80
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 6
      seed:
      - 2026
      - 1
      - 6
      benchmark_task: benchmark_tasks/tier1/task_006.yaml
      ground_truth: ground_truth/tier1/task_006.yaml
      plan: plans/tier1/task_006.plan.yaml
      sha256:
        benchmark_task: 1d2f3df9537e95e9c75f463d27ed39c7d7a97d9dd0b8a49172a31fa9d2d6d585
        ground_truth: addae4ed7c5184115c0c19a792874562b8e4310f7a7ae17f93e0fea2bbc1e9fc
        plan: 7f5a35546c8dcb26f58c34c0c94a3aa5c952ba36544219604e3cc8ecbff141d9
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 7
      seed:
      - 2026
      - 1
      - 7
      benchmark_task: benchmark_tasks/tier1/task_007.yaml
      ground_truth: ground_truth/tier1/task_007.yaml
      plan: plans/tier1/task_007.plan.yaml
      sha256:
        benchmark_task: 0eb8a294a684ef7b903abc1f13495fe53e3589134f0a295bcb8ff5d4518e4ea3
        ground_truth: 93bc34f8ab810978136758911857d4acfd4d377d5bfa8ed323f031dde3a3e7f1
        plan: 34abbd5b738b24758e5ee8b77aae0820bc3e6dd164b419bbca02da45b0d13d89
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 8
      seed:
      - 2026
      - 1
      - 8
      benchmark_task: benchmark_tasks/tier1/task_008.yaml
      ground_truth: ground_truth/tier1/task_008.yaml
      plan: plans/tier1/task_008.plan.yaml
      sha256:
        benchmark_task: 6a4032e30ac1ad530b8cfcf375973c3e1d95b2a48db3c62bb2bb5f4c93881d43
        ground_truth: d51b5643d3aed54a674ed474d1be668f25edda4dd79b7b07af22833d4440b748
        plan: 59e92e838492fa7a020bbb7326d6fa44e2168bda06c64fe5a94bb4c4314b5c9c
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 9
      seed:
      - 2026
      - 1
      - 9
      benchmark_task: benchmark_tasks/tier1/task_009.yaml
      ground_truth: ground_truth/tier1/task_009.yaml
      plan: plans/tier1/task_009.plan.yaml
      sha256:
        benchmark_task: 5091f35ff65d1bb5aef8f1915e58c9cb5f018e922c7d60f26ae1e4a459c9fcbb
        ground_truth: c3ea5ff56ead4e19e0aef4ee50e0e6f6a2aeb93d3ff23de7cced4f03d198a16a
        plan: 3b1747609cc833f82c43656701c184873a462a8f3b64a20471ee6cb837ec8b6c
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 10
      seed:
      - 2026
      - 1
      - 10
      benchmark_task: benchmark_tasks/tier1/task_010.yaml
      ground_truth: ground_truth/tier1/task_010.yaml
      plan: plans/tier1/task_010.plan.yaml
      sha256:
        benchmark_task: a7f75c1a7346d32465e35201723e227a76e1cd26aa57c89444b2e0052168368b
        ground_truth: d1b4f6bd262d4aa17a155d8dd8a53c87aa064738952945eca627e1ce616bf97d
        plan: 49dc866097ea389cd4dcf039e143576f1ef1617fd5d3a36f95cb827b3e77a7ed
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 11
      seed:
      - 2026
      - 1
      - 11
      benchmark_task: benchmark_tasks/tier1/task_011.yaml
      ground_truth: ground_truth/tier1/task_011.yaml
      plan: plans/tier1/task_011.plan.yaml
      sha256:
        benchmark_task: 944f142e7d32d6ed9c440ef0c78bbb6bcb73e04dda127cec1c6d83ba8f80b14a
        ground_truth: 9bca697ad775c9a0ff3f5905f211ae2e866e5f879916488301d6981da1027649
        plan: 853dcf7f33a21466cf467d5e9e9dc651e71c8ff8bf5e4a60c37d5ed949b8c9ec
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 12
      seed:
      - 2026
      - 1
      - 12
      benchmark_task: benchmark_tasks/tier1/task_012.yaml
      ground_truth: ground_truth/tier1/task_012.yaml
      plan: plans/tier1/task_012.plan.yaml
      sha256:
        benchmark_task: efc68e7c916c56423f2d23890084d36735d575791af73d098800c2b24b7ca7de
        ground_truth: a60b01fdaf946b22e9b04fd4a23bc0af883320e797a3c8f43b8b4028064a1e56
        plan: 97d1f5ede173a676828be7afe3d389824b71d544ca006c7ffdc0dd2f60c61334
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 13
      seed:
      - 2026
      - 1
      - 13
      benchmark_task: benchmark_tasks/tier1/task_013.yaml
      ground_truth: ground_truth/tier1/task_013.yaml
      plan: plans/tier1/task_013.plan.yaml
      sha256:
        benchmark_task: 579b714b0ebe29fb8097c3563a5887e8c85df499189ce94199c87fdebc65c591
        ground_truth: 88c08217dbfda7a343535a2ba434f6bb916d4680d78a19a14058884c7f8cde76
        plan: b8fa2e493f54b49b0ef798457915638c3bf91161d484c2547d83e107b366dcde
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 14
      seed:
      - 2026
      - 1
      - 14
      benchmark_task: benchmark_tasks/tier1/task_014.yaml
      ground_truth: ground_truth/tier1/task_014.yaml
      plan: plans/tier1/task_014.plan.yaml
      sha256:
        benchmark_task: 17ad39888276979eae5066a63097e0a921a5b380dfae51625f6913e5889182bf
        ground_truth: b0e799b59186b8226f8c3f507d2973bad208f1974bbf009a409e05ec90c61ed7
        plan: 9b4e07b420f4d506fa0a94f01a98e49f58da7469eca9ca2ef5ef1d93e7643b8b
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 15
      seed:
      - 2026
      - 1
      - 15
      benchmark_task: benchmark_tasks/tier1/task_015.yaml
      ground_truth: ground_truth/tier1/task_015.yaml
      plan: plans/tier1/task_015.plan.yaml
      sha256:
        benchmark_task: 8186e63a108eb3da832871b19af06079d9b686e7475d0c41e9ed089b68d08b4a
        ground_truth: a69890889e960a26824f54da8fde8ef8754556d23dec1ac72e3f824f648d7bc7
        plan: f4c2d7f0f13a30dec088006947cc29c7c998a4ccb489d1dc806a7391c039892b
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 16
      seed:
      - 2026
      - 1
      - 16
      benchmark_task: benchmark_tasks/tier1/task_016.yaml
      ground_truth: ground_truth/tier1/task_016.yaml
      plan: plans/tier1/task_016.plan.yaml
      sha256:
        benchmark_task: d8a823baf414369a8ddd40e75791aa130407a6c850603dfcba839e86fc053873
        ground_truth: f5e0c1eae66e2913888be9760342964006f2f3a44493293a9930a3f7ac53ee3e
        plan: ddd3ca430f8a04b95045c388090faec4dfbcc4a3116149a0dfcc849e3f685b79
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 17
      seed:
      - 2026
      - 1
      - 17
      benchmark_task: benchmark_tasks/tier1/task_017.yaml
      ground_truth: ground_truth/tier1/task_017.yaml
      plan: plans/tier1/task_017.plan.yaml
      sha256:
        benchmark_task: 0f2869ef05d0099da29e390803e2fbaf9710a1e82a5c907c73df7d077291bf77
        ground_truth: 4fc6a960e5a0d4c07a6b449badb928b2838f8d18a24fc196a44514b44b0d5421
        plan: d7326d5c545a5563af7eb3013c2284df8505e32680ca98335002ef874e75be47
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 18
      seed:
      - 2026
      - 1
      - 18
      benchmark_task: benchmark_tasks/tier1/task_018.yaml
      ground_truth: ground_truth/tier1/task_018.yaml
      plan: plans/tier1/task_018.plan.yaml
      sha256:
        benchmark_task: d1592f65221c21db06af3bd0aba4eabab498e3f7c82385a4ac9884817437040d
        ground_truth: 7638ddf705b8818c1ee0b51787baa6b8992217ec67ba8d2445b576215a2b0ae5
        plan: 3e731f1614824ad7c1b48db0a6a780c7e6322f7e56c1c9306f05d8fc88a56364
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 19
      seed:
      - 2026
      - 1
      - 19
      benchmark_task: benchmark_tasks/tier1/task_019.yaml
      ground_truth: ground_truth/tier1/task_019.yaml
      plan: plans/tier1/task_019.plan.yaml
      sha256:
        benchmark_task: d7bdf9a1229c35efceba5179b2f8578040930586375ac7592405894040020199
        ground_truth: 5e83f580d3fc4b319f2e49b1f67a038f905f28152c64553401cc37430e9033a3
        plan: 06a7b6d85ae322354b4f6a8bde146514f5985188ea0770db9c968beda4df50fe
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 20
      seed:
      - 2026
      - 1
      - 20
      benchmark_task: benchmark_tasks/tier1/task_020.yaml
      ground_truth: ground_truth/tier1/task_020.yaml
      plan: plans/tier1/task_020.plan.yaml
      sha256:
        benchmark_task: d8955f01625ef972c0e5e3af93a68b244b70ef071937cd3357cdbb860517d3b5
        ground_truth: f8083277384ff23f6ffe8ec373e74b46853e8c46ebccdc660d45930c4cdf89c8
        plan: 40711b568ec5ddb7198520f5e3968d78927f075763ca250922d4576d5627ccca
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 21
      seed:
      - 2026
      - 1
      - 21
      benchmark_task: benchmark_tasks/tier1/task_021.yaml
      ground_truth: ground_truth/tier1/task_021.yaml
      plan: plans/tier1/task_021.plan.yaml
      sha256:
        benchmark_task: d8955f01625ef972c0e5e3af93a68b244b70ef071937cd3357cdbb860517d3b5
        ground_truth: 0145f1867b5698475d651b1b63a9db05996f4523bf1c065a4b3ea00bcdd25dd4
        plan: 89fb86715beff55a8e08efcb9ffc241e77ca7e2b248fb04d65f640fdb023e6d4
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 22
      seed:
      - 2026
      - 1
      - 22
      benchmark_task: benchmark_tasks/tier1/task_022.yaml
      ground_truth: ground_truth/tier1/task_022.yaml
      plan: plans/tier1/task_022.plan.yaml
      sha256:
        benchmark_task: d7988c91919cac204a6886aed69f6714a3b2f69ab69a26688837284ed5222f5b
        ground_truth: ac0908a77a2983056113a473c3d6c7e398907a7f539b9c95abb99c8699ce1f65
        plan: 1522c1fb66a7abc45a2f4a87f482e4b3a5ee3e3584bd555abe8c8f7b9d959420
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 23
      seed:
      - 2026
      - 1
      - 23
      benchmark_task: benchmark_tasks/tier1/task_023.yaml
      ground_truth: ground_truth/tier1/task_023.yaml
      plan: plans/tier1/task_023.plan.yaml
      sha256:
        benchmark_task: fa7a5407e5acf015a3007932dc4543350b3be41456dbeb66ec44e7ebfc6ab8e4
        ground_truth: a09b088799308d0b58791f584ff893fe455513488a904eb8f3b54f4e7ef8b04b
        plan: f7d6d56794448c16697ce8ca5ea0b612386dbb1930832a06f5c0b8ac0d0a8ff6
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 24
      seed:
      - 2026
      - 1
      - 24
      benchmark_task: benchmark_tasks/tier1/task_024.yaml
      ground_truth: ground_truth/tier1/task_024.yaml
      plan: plans/tier1/task_024.plan.yaml
      sha256:
        benchmark_task: 5b3e3956b9317a6997d42ec8ed29d039c420a600846d5d106dfc3fabd1d4b7a5
        ground_truth: a8778f23fa9cdc2b1dadbf14d2e6a67a2280579a7917c3136916f36c2fbf3ee9
        plan: af130dababf94ecfc7a9ddd153e3ab06bd0d708b26ef341a5d622a17b40d84ad
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 25
      seed:
      - 2026
      - 1
      - 25
      benchmark_task: benchmark_tasks/tier1/task_025.yaml
      ground_truth: ground_truth/tier1/task_025.yaml
      plan: plans/tier1/task_025.plan.yaml
      sha256:
        benchmark_task: 68c5ff4da026ddfee9eacbb921bf8111667f5d0948a01bc160441f779a25ec2c
        ground_truth: d27a38257fefa3e163c3d3d47af8d57867671ede0a93d1102b7b683e2cb1f54b
        plan: ace790388966e971f210d0135e2d59f6a5516a3f0819ef8b8c54c629bd3baee7
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 26
      seed:
      - 2026
      - 1
      - 26
      benchmark_task: benchmark_tasks/tier1/task_026.yaml
      ground_truth: ground_truth/tier1/task_026.yaml
      plan: plans/tier1/task_026.plan.yaml
      sha256:
        benchmark_task: 0f2869ef05d0099da29e390803e2fbaf9710a1e82a5c907c73df7d077291bf77
        ground_truth: a465654ca5f951ddad1107000120d2d823dced55f031fe5190761941ebd0185f
        plan: 1d1473726ec4f16a09437ad4a64ce042714df761116f21adc139f83c9db26efd
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 27
      seed:
      - 2026
      - 1
      - 27
      benchmark_task: benchmark_tasks/tier1/task_027.yaml
      ground_truth: ground_truth/tier1/task_027.yaml
      plan: plans/tier1/task_027.plan.yaml
      sha256:
        benchmark_task: e087b8baecf39498c1ff89930d2269665f2964cfc10b5808ab3f38f880467ce2
        ground_truth: 8f919b082cbe296cb8e90d72f62e17ca439053b83f10e832d3d045b99ba8a5c3
        plan: 929ee2fad330a84921660b52d125d353c5f073f91325bd04a00635f0072158b1
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 28
      seed:
      - 2026
      - 1
      - 28
      benchmark_task: benchmark_tasks/tier1/task_028.yaml
      ground_truth: ground_truth/tier1/task_028.yaml
      plan: plans/tier1/task_028.plan.yaml
      sha256:
        benchmark_task: bbb2c6cb219a6bdcd4131108cdecd80e62b1a4d15a6a58ce1dff7045a4de0175
        ground_truth: 5150afa54087b13216b16379c31f44f4d80be6387b7542cc9247c90a8f5a0914
        plan: 2d77dc98ef304ae03c2239b8339a53b8ec1d4d29edb4b4730e73f33b68e06114
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 29
      seed:
      - 2026
      - 1
      - 29
      benchmark_task: benchmark_tasks/tier1/task_029.yaml
      ground_truth: ground_truth/tier1/task_029.yaml
      plan: plans/tier1/task_029.plan.yaml
      sha256:
        benchmark_task: 584495269e424eb91ec67418403fdd6707625d38f5e3bcd415e6ba820f1d3d2a
        ground_truth: 73c082fcbfedb2649d68771a820e1cb8ee589e1841fb65e6603d1affe5a122b9
        plan: 2b77a3fb04c963cb67979fc214c353007910edac43348250c47604ac256ec8fd
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 30
      seed:
      - 2026
      - 1
      - 30
      benchmark_task: benchmark_tasks/tier1/task_030.yaml
      ground_truth: ground_truth/tier1/task_030.yaml
      plan: plans/tier1/task_030.plan.yaml
      sha256:
        benchmark_task: 0f2869ef05d0099da29e390803e2fbaf9710a1e82a5c907c73df7d077291bf77
        ground_truth: 2d8b27ac5ded296f39beaa9dabe9e41bac27c444d6eef6486820900c8b6684b4
        plan: a6c52669dc45bda52e45e80b32a7a286c301be76eff559137f4dd391b0fd8696
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 31
      seed:
      - 2026
      - 1
      - 31
      benchmark_task: benchmark_tasks/tier1/task_031.yaml
      ground_truth: ground_truth/tier1/task_031.yaml
      plan: plans/tier1/task_031.plan.yaml
      sha256:
        benchmark_task: 98acf95a1f82c7e83b300d9736b1e381e7108bfea621e0e4ee24341d23366f90
        ground_truth: 66c40f0a6a9ec54b0ad736b30f32e4ee5fd94b5c278585f5b163d3e1811f7b3e
        plan: 869f77ff81900e874849e0179b0e91a2dfc7fed73b5bed6e252c0e9eaee7b115
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 32
      seed:
      - 2026
      - 1
      - 32
      benchmark_task: benchmark_tasks/tier1/task_032.yaml
      ground_truth: ground_truth/tier1/task_032.yaml
      plan: plans/tier1/task_032.plan.yaml
      sha256:
        benchmark_task: 133e8a3467c0c9effd270e6bd3ac597d7d3d96e60c463ef91c07aab0ac176177
        ground_truth: 23de85340e6dd7fe55af8a9c495ed8baf71a24ce5363680b082aa5755e7d7497
        plan: 77cbb23b9b35a49d0480783f69871f4ee757155a316bb8deb152d1f0a2e53fae
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 33
      seed:
      - 2026
      - 1
      - 33
      benchmark_task: benchmark_tasks/tier1/task_033.yaml
      ground_truth: ground_truth/tier1/task_033.yaml
      plan: plans/tier1/task_033.plan.yaml
      sha256:
        benchmark_task: 579b714b0ebe29fb8097c3563a5887e8c85df499189ce94199c87fdebc65c591
        ground_truth: 3b07b13a85a1f719c6a38acdd08b1ed4e0f210d0b609801f483932c696968b61
        plan: c676c097e0bae7f685a80fc9ab04fd53d0421735fb6efaf960c997d1409481b0
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 34
      seed:
      - 2026
      - 1
      - 34
      benchmark_task: benchmark_tasks/tier1/task_034.yaml
      ground_truth: ground_truth/tier1/task_034.yaml
      plan: plans/tier1/task_034.plan.yaml
      sha256:
        benchmark_task: 17c58a44e3424559c38556d2311cd62ea610bbb0385f31292b7d6ee7b5337d79
        ground_truth: 4b65243883bcc1b13046014d1cdddc83e156947830d5e64b18deabd13d3f7a4c
        plan: 0055bb953a4160a61eeec9c20446cea364fd282e447a34e1b35cbcc038a90294
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 35
      seed:
      - 2026
      - 1
      - 35
      benchmark_task: benchmark_tasks/tier1/task_035.yaml
      ground_truth: ground_truth/tier1/task_035.yaml
      plan: plans/tier1/task_035.plan.yaml
      sha256:
        benchmark_task: beda9fa254e9206c6bafa999a047e3ad8a5ed2d3d47ced3146f0e966e3a2611e
        ground_truth: 56df1524b101fa229465d9986aa91e4003731492ad2853c8149d074b55156ccd
        plan: f84a3ddb5ffba1d643ed00a6746a85f4a656f988efad3fb73cc930405cfd66c6
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 36
      seed:
      - 2026
      - 1
      - 36
      benchmark_task: benchmark_tasks/tier1/task_036.yaml
      ground_truth: ground_truth/tier1/task_036.yaml
      plan: plans/tier1/task_036.plan.yaml
      sha256:
        benchmark_task: bd6e3ec251c0164f228a1f036ec53c336bacd8bf7354139b79a61a62f7ac2341
        ground_truth: bc21ebe3186133be2ead9d969c1058df58c08adec6de15d98c0eb9fe739009ab
        plan: 8ff7e53138e81ad27ceedc8bc30031cc68d2d80a11b49be41ec49c9231485305
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 37
      seed:
      - 2026
      - 1
      - 37
      benchmark_task: benchmark_tasks/tier1/task_037.yaml
      ground_truth: ground_truth/tier1/task_037.yaml
      plan: plans/tier1/task_037.plan.yaml
      sha256:
        benchmark_task: fa7a5407e5acf015a3007932dc4543350b3be41456dbeb66ec44e7ebfc6ab8e4
        ground_truth: 405de1dec149ad7847b7078852cb0294d0f24634d2b586e51df4989abf22e445
        plan: 77c96301bab7ed9b07d659e20706aa5a6201f181e2f722482d428d8072c65dbf
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 38
      seed:
      - 2026
      - 1
      - 38
      benchmark_task: benchmark_tasks/tier1/task_038.yaml
      ground_truth: ground_truth/tier1/task_038.yaml
      plan: plans/tier1/task_038.plan.yaml
      sha256:
        benchmark_task: 68c5ff4da026ddfee9eacbb921bf8111667f5d0948a01bc160441f779a25ec2c
        ground_truth: 7e10d764ce774abbad564ae70f22468a5d8239d9d899764bebb01f7eb28d35c9
        plan: 71cc2892f3435c1d2c9e07fdb5a4c6f13819109a64631e8b3620336e7c38554a
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 39
      seed:
      - 2026
      - 1
      - 39
      benchmark_task: benchmark_tasks/tier1/task_039.yaml
      ground_truth: ground_truth/tier1/task_039.yaml
      plan: plans/tier1/task_039.plan.yaml
      sha256:
        benchmark_task: 68c5ff4da026ddfee9eacbb921bf8111667f5d0948a01bc160441f779a25ec2c
        ground_truth: dc31e2c764fa0ce1be91e1d07fc516d74870c72568574bebe5bc1b130139377e
        plan: 0e543553466c73d6b75e444b75a4d6271e7a8a451788a1a44cf150de00d4fe22
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 40
      seed:
      - 2026
      - 1
      - 40
      benchmark_task: benchmark_tasks/tier1/task_040.yaml
      ground_truth: ground_truth/tier1/task_040.yaml
      plan: plans/tier1/task_040.plan.yaml
      sha256:
        benchmark_task: f7aaae98268e1881ebf960d8d5ad864ca974075787544c004264ce1296b524cc
        ground_truth: f89a5f6309981fe3ca2de57464c68ffd7a92eb820b0fd3e1053a8ff2cbcb5afa
        plan: 5eea73ffe1102ff0c818a18a1d56fe33a4cd7db98098d16d2f0a8e0cbe777667
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 41
      seed:
      - 2026
      - 1
      - 41
      benchmark_task: benchmark_tasks/tier1/task_041.yaml
      ground_truth: ground_truth/tier1/task_041.yaml
      plan: plans/tier1/task_041.plan.yaml
      sha256:
        benchmark_task: d8b39cbfbd496a1e1e651ad7d05d7da74d9d0fea153630149cb1253a4223cee1
        ground_truth: 67d88847265d662c8c93cd5a855654f302bc764c61c3e91906762538a0dbe865
        plan: 02fba403cb6ea32dc125f8572ec9bea73f4de701c0ca980a34fa331eee36bf01
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 42
      seed:
      - 2026
      - 1
      - 42
      benchmark_task: benchmark_tasks/tier1/task_042.yaml
      ground_truth: ground_truth/tier1/task_042.yaml
      plan: plans/tier1/task_042.plan.yaml
      sha256:
        benchmark_task: efc68e7c916c56423f2d23890084d36735d575791af73d098800c2b24b7ca7de
        ground_truth: 9fd8efa8ddd4c69ab3a652bbff005e2434c1684c24054121c46a2da96e323dd5
        plan: d43e62ceadcf4dc8d3ab40d3da83c85304162fa9ebe748c111adb5c8094ce36e
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 43
      seed:
      - 2026
      - 1
      - 43
      benchmark_task: benchmark_tasks/tier1/task_043.yaml
      ground_truth: ground_truth/tier1/task_043.yaml
      plan: plans/tier1/task_043.plan.yaml
      sha256:
        benchmark_task: 19044ec43b5818cc9a1941ca159f46f826189be56541ca1c101e944d318fb26f
        ground_truth: 82c2d19fca9ad3e5da859260a5f368ee7c944a1c8d6a5dfa2da8813192811fe1
        plan: 9d0ff83847dd1672fe46468db5e3bfd5ab4452d4599518b353ade332cebedeaf
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 44
      seed:
      - 2026
      - 1
      - 44
      benchmark_task: benchmark_tasks/tier1/task_044.yaml
      ground_truth: ground_truth/tier1/task_044.yaml
      plan: plans/tier1/task_044.plan.yaml
      sha256:
        benchmark_task: 133e8a3467c0c9effd270e6bd3ac597d7d3d96e60c463ef91c07aab0ac176177
        ground_truth: 6db551c84db3d8da0c1348cc184041cbbbea0815a340edd6cd29b2b8953af776
        plan: 4492e9809963c840a818ed37abb15f17270c8cfd4351ea4531e6205db90b6773
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 45
      seed:
      - 2026
      - 1
      - 45
      benchmark_task: benchmark_tasks/tier1/task_045.yaml
      ground_truth: ground_truth/tier1/task_045.yaml
      plan: plans/tier1/task_045.plan.yaml
      sha256:
        benchmark_task: a7f75c1a7346d32465e35201723e227a76e1cd26aa57c89444b2e0052168368b
        ground_truth: b812d90ab4927d039aea4250ddbb96daa8fc28247909ed95f5757838a147ec3a
        plan: db52ca1c5905f3807c17804384de0012f0a570b75b26ae917ea51b09911c8717
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 46
      seed:
      - 2026
      - 1
      - 46
      benchmark_task: benchmark_tasks/tier1/task_046.yaml
      ground_truth: ground_truth/tier1/task_046.yaml
      plan: plans/tier1/task_046.plan.yaml
      sha256:
        benchmark_task: 19044ec43b5818cc9a1941ca159f46f826189be56541ca1c101e944d318fb26f
        ground_truth: e80ca3b83fa0e9bfbc3eb7bdaceed086ddfe781de9c1433efdd33eaa4446dfd0
        plan: e9b8625cb82bf694615055d586d115ee3e05e63507b50aa6951b32105c3e4657
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 47
      seed:
      - 2026
      - 1
      - 47
      benchmark_task: benchmark_tasks/tier1/task_047.yaml
      ground_truth: ground_truth/tier1/task_047.yaml
      plan: plans/tier1/task_047.plan.yaml
      sha256:
        benchmark_task: beda9fa254e9206c6bafa999a047e3ad8a5ed2d3d47ced3146f0e966e3a2611e
        ground_truth: e3da09ab7ae252ea4a733c4960ab06b739541cc2c588b2cf7c9bf6a54016a477
        plan: bd97d59121d5caff224fe840a54743cb3d79e875aa4a6a8057c44372374c8e51
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 48
      seed:
      - 2026
      - 1
      - 48
      benchmark_task: benchmark_tasks/tier1/task_048.yaml
      ground_truth: ground_truth/tier1/task_048.yaml
      plan: plans/tier1/task_048.plan.yaml
      sha256:
        benchmark_task: da9104f3d249a00c54044251109a78c4ebeae02a8c4f717beee84ed3a69bd855
        ground_truth: ff71c5cfad439c71d544e7dcef94ad41e96ccce75241859bb8b624a1c2cf6ea3
        plan: 1eb9c38f7a8e26eb0a4fe754b283bc3a22ca8fb5b90a6216bd6ebdd3c5dc7b44
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 49
      seed:
      - 2026
      - 1
      - 49
      benchmark_task: benchmark_tasks/tier1/task_049.yaml
      ground_truth: ground_truth/tier1/task_049.yaml
      plan: plans/tier1/task_049.plan.yaml
      sha256:
        benchmark_task: e087b8baecf39498c1ff89930d2269665f2964cfc10b5808ab3f38f880467ce2
        ground_truth: 01d6a05ab119c7a2fe46191cec3bace3e7ef60e85a17799473e3e2f584410c67
        plan: d3b2b35dfcded068b542958441f695eb875a52c4debbe9720b52b8298f8c326f
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 50
      seed:
      - 2026
      - 1
      - 50
      benchmark_task: benchmark_tasks/tier1/task_050.yaml
      ground_truth: ground_truth/tier1/task_050.yaml
      plan: plans/tier1/task_050.plan.yaml
      sha256:
        benchmark_task: 0f2869ef05d0099da29e390803e2fbaf9710a1e82a5c907c73df7d077291bf77
        ground_truth: 82076cc272e06febb83a941f41b123fb846309111051d194ebd73a3c04df5089
        plan: 94aa979518ca62f1523c9a4e45f939d4bedc641d9df4c88e90e41f13610acba0
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 51
      seed:
      - 2026
      - 1
      - 51
      benchmark_task: benchmark_tasks/tier1/task_051.yaml
      ground_truth: ground_truth/tier1/task_051.yaml
      plan: plans/tier1/task_051.plan.yaml
      sha256:
        benchmark_task: dd9f61e34b816df8cb3305e03a0bdc9969c4d3700ba02a41339a2197fc86be91
        ground_truth: 0ef0054bd3ed33338cb2d482d52aa9c2861e9b8475c7d0aa42fbd354ed06d35d
        plan: 5f2d93c2e473ffe0a7086b7e4f8d45029623a0d931db170c786eb1babc2dcc67
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 52
      seed:
      - 2026
      - 1
      - 52
      benchmark_task: benchmark_tasks/tier1/task_052.yaml
      ground_truth: ground_truth/tier1/task_052.yaml
      plan: plans/tier1/task_052.plan.yaml
      sha256:
        benchmark_task: d7988c91919cac204a6886aed69f6714a3b2f69ab69a26688837284ed5222f5b
        ground_truth: 6fe217f3aeec1c7c07301ff2d15874a11761140a85dad5218d54b48d3dfd67e5
        plan: 2e6b9cf21b9ea0038e53a6954ab2ec980d278b17bc327cbbe03a3448aca6ba00
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 53
      seed:
      - 2026
      - 1
      - 53
      benchmark_task: benchmark_tasks/tier1/task_053.yaml
      ground_truth: ground_truth/tier1/task_053.yaml
      plan: plans/tier1/task_053.plan.yaml
      sha256:
        benchmark_task: fa7a5407e5acf015a3007932dc4543350b3be41456dbeb66ec44e7ebfc6ab8e4
        ground_truth: c769961f53ac5a36d96d1639687d7a6473562266bc3072c94e5aefad009f6c47
        plan: 179b259f243e68fe25b1eb864f5d9854d20e433c2169b3a7061d55f91da523db
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 54
      seed:
      - 2026
      - 1
      - 54
      benchmark_task: benchmark_tasks/tier1/task_054.yaml
      ground_truth: ground_truth/tier1/task_054.yaml
      plan: plans/tier1/task_054.plan.yaml
      sha256:
        benchmark_task: efc68e7c916c56423f2d23890084d36735d575791af73d098800c2b24b7ca7de
        ground_truth: f99ba7ce76aebb30de0f5e1c78abcc85981d1bcf479e88b4362a1d3145c4d39a
        plan: b2811de7a612be748b13824b5c4a4c78c2980b2ed295b6bce657916c2d43558b
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 55
      seed:
      - 2026
      - 1
      - 55
      benchmark_task: benchmark_tasks/tier1/task_055.yaml
      ground_truth: ground_truth/tier1/task_055.yaml
      plan: plans/tier1/task_055.plan.yaml
      sha256:
        benchmark_task: 92828d001e5b7af9c0e47993056ca392fa7ca7b64511ce6b55199592fe86dd54
        ground_truth: 9c40e82b5b2edc7cd212430e9e4f27bc33795a1ecb47a7eb7d1188d80e6e8fc4
        plan: c7b666fcd144ef0b24ab58b620c95be4f6409803e1d4bd0dadfc6d2943468887
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 56
      seed:
      - 2026
      - 1
      - 56
      benchmark_task: benchmark_tasks/tier1/task_056.yaml
      ground_truth: ground_truth/tier1/task_056.yaml
      plan: plans/tier1/task_056.plan.yaml
      sha256:
        benchmark_task: d8a823baf414369a8ddd40e75791aa130407a6c850603dfcba839e86fc053873
        ground_truth: 6abc84f8091c68237c514b026ee94c065d662cbbfa2b29665606f2c63d6f0823
        plan: 27f9d30f751204a1a74dac927f1a863a243b4e828e16e4d763ddfb2cb3860a2f
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 57
      seed:
      - 2026
      - 1
      - 57
      benchmark_task: benchmark_tasks/tier1/task_057.yaml
      ground_truth: ground_truth/tier1/task_057.yaml
      plan: plans/tier1/task_057.plan.yaml
      sha256:
        benchmark_task: 645404f661e4ff2aa415136b6b35a25a9b54cff409bb54513dfc7fb6a2e668cc
        ground_truth: 07ac4ce45d7a6be79aa0d8566f0b52e8c9e57c112e336d06a41a74a56b1fdfaf
        plan: f922a8d78db3056101261d4d7ea593e6fd59a964f6bedc3919d56455ff5aeb23
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 58
      seed:
      - 2026
      - 1
      - 58
      benchmark_task: benchmark_tasks/tier1/task_058.yaml
      ground_truth: ground_truth/tier1/task_058.yaml
      plan: plans/tier1/task_058.plan.yaml
      sha256:
        benchmark_task: 8757abdfeddb70b1ee497ac6b341c199caf86332cb8e7ae7af7705c7baf58d4f
        ground_truth: 6fbe0646f0039fa63877bb645b1c7f34bab58bcb511d82d2318c7b531b8ef475
        plan: 9b620c927b1ba62785bf9d6f12f2c66b19fafd8f97126e18cf1ba4e7676cded8
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 59
      seed:
      - 2026
      - 1
      - 59
      benchmark_task: benchmark_tasks/tier1/task_059.yaml
      ground_truth: ground_truth/tier1/task_059.yaml
      plan: plans/tier1/task_059.plan.yaml
      sha256:
        benchmark_task: 68c5ff4da026ddfee9eacbb921bf8111667f5d0948a01bc160441f779a25ec2c
        ground_truth: f5995bdc260e63cc9cf0aa69fa3822d3eff17a245f51bac0349efad6667f5d40
        plan: 84c8ba783448246915118a88ed1937284facc00d615463487dfe2a4bb1f64cac
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 60
      seed:
      - 2026
      - 1
      - 60
      benchmark_task: benchmark_tasks/tier1/task_060.yaml
      ground_truth: ground_truth/tier1/task_060.yaml
      plan: plans/tier1/task_060.plan.yaml
      sha256:
        benchmark_task: b97bdb02c63c298a825b9e3415190d86215bb9e1a4baf5c6acdd61aeae4af205
        ground_truth: 5b6c673b462f51b93667d7ff4d6ed651c744c3cfd607d19ef8f94127ce8ed9f2
        plan: 241157629255df2a7231cdf01865d3055bc2409e97787760d168fc3820b47927
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 61
      seed:
      - 2026
      - 1
      - 61
      benchmark_task: benchmark_tasks/tier1/task_061.yaml
      ground_truth: ground_truth/tier1/task_061.yaml
      plan: plans/tier1/task_061.plan.yaml
      sha256:
        benchmark_task: fa7a5407e5acf015a3007932dc4543350b3be41456dbeb66ec44e7ebfc6ab8e4
        ground_truth: 7c0b8a2f707eccb3e4c2cc6ed573f2a00501db8252bf17b731848e779a6d10e9
        plan: fc1d581ddceffe21c698b9fda95eb17e47f9251efd6294c66ec18665ad41f772
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 62
      seed:
      - 2026
      - 1
      - 62
      benchmark_task: benchmark_tasks/tier1/task_062.yaml
      ground_truth: ground_truth/tier1/task_062.yaml
      plan: plans/tier1/task_062.plan.yaml
      sha256:
        benchmark_task: 17c58a44e3424559c38556d2311cd62ea610bbb0385f31292b7d6ee7b5337d79
        ground_truth: 950b563264135606c823166ffeab4cf192c2ba069dc664737186b44c5be11ffd
        plan: 5b128d968fcb5b909786c875f64e1ec506ff88f521e4d933cf7ba070b7154fb9
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 63
      seed:
      - 2026
      - 1
      - 63
      benchmark_task: benchmark_tasks/tier1/task_063.yaml
      ground_truth: ground_truth/tier1/task_063.yaml
      plan: plans/tier1/task_063.plan.yaml
      sha256:
        benchmark_task: b97bdb02c63c298a825b9e3415190d86215bb9e1a4baf5c6acdd61aeae4af205
        ground_truth: e035555acbc9599a982dc4d6cf39f0be87332affe722cfa9c4724a050573b18b
        plan: d7a366f78c30979e27eda0a5265a2f66f3a2df8c44ff263402f36639b0766bbc
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 64
      seed:
      - 2026
      - 1
      - 64
      benchmark_task: benchmark_tasks/tier1/task_064.yaml
      ground_truth: ground_truth/tier1/task_064.yaml
      plan: plans/tier1/task_064.plan.yaml
      sha256:
        benchmark_task: 1d2f3df9537e95e9c75f463d27ed39c7d7a97d9dd0b8a49172a31fa9d2d6d585
        ground_truth: d84601595f16bcee7793d253b0ca84861437194ce22ff1b867151b234dac3d3d
        plan: 538d742020470744c3ad536ce2f5bf3c81807ea141d7dc104d71e51036a4b6f3
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 65
      seed:
      - 2026
      - 1
      - 65
      benchmark_task: benchmark_tasks/tier1/task_065.yaml
      ground_truth: ground_truth/tier1/task_065.yaml
      plan: plans/tier1/task_065.plan.yaml
      sha256:
        benchmark_task: d7988c91919cac204a6886aed69f6714a3b2f69ab69a26688837284ed5222f5b
        ground_truth: bf2e6b13d7f23385ffd1c0faf32a01528a6f38d0327c437b54c531567b975d1c
        plan: 966520c886dfc7ecf0aca74d24e2e999527e04d8b5038a3e300dd6139288e01a
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 66
      seed:
      - 2026
      - 1
      - 66
      benchmark_task: benchmark_tasks/tier1/task_066.yaml
      ground_truth: ground_truth/tier1/task_066.yaml
      plan: plans/tier1/task_066.plan.yaml
      sha256:
        benchmark_task: e087b8baecf39498c1ff89930d2269665f2964cfc10b5808ab3f38f880467ce2
        ground_truth: aa3f44ca635942dc81bed806c76ed3ac263539c17cb9237a257e8b6e96f06658
        plan: 7504b037050966ecccdfad034641c911eef3331b1a86e51643311ac8768c86fa
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 67
      seed:
      - 2026
      - 1
      - 67
      benchmark_task: benchmark_tasks/tier1/task_067.yaml
      ground_truth: ground_truth/tier1/task_067.yaml
      plan: plans/tier1/task_067.plan.yaml
      sha256:
        benchmark_task: 12d8e8adb08a3675c5a95852f18458c8829ff3f33e02524120da881204d929fb
        ground_truth: 2c87381557615fe3925422df8f34a421f4e01e2caffac154a22aec3300d39675
        plan: b252bafb5a9145d595322187ea77725574d05d9dafd79b88489bd8a3741dcdf2
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 68
      seed:
      - 2026
      - 1
      - 68
      benchmark_task: benchmark_tasks/tier1/task_068.yaml
      ground_truth: ground_truth/tier1/task_068.yaml
      plan: plans/tier1/task_068.plan.yaml
      sha256:
        benchmark_task: 5ff27e9fe4b0001c2ce7f2671ea664a3334954584214e824c9b9835fd72d4165
        ground_truth: db34a62ea9f3a6a7f3b881bff7f1e17e4e629b78958ace83784689a4349cf30c
        plan: 1f71e3389b94b2e87bc48284310f3d7939c2f088ab473c755d840699df439acb
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 69
      seed:
      - 2026
      - 1
      - 69
      benchmark_task: benchmark_tasks/tier1/task_069.yaml
      ground_truth: ground_truth/tier1/task_069.yaml
      plan: plans/tier1/task_069.plan.yaml
      sha256:
        benchmark_task: b759a3aee8268e13ede1bd6ec3737386379d968d94c35090ec663f12e6aa0fab
        ground_truth: 0a8dfd4ebccf695cc9595499820a41771cdc93148bb9c1c17ad824ede2ed0af5
        plan: 4c2ce3f4fbc3a1bae4d5f52e36c1a594aefde4a9ace8efe18a0d3468d7cf24ba
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 70
      seed:
      - 2026
      - 1
      - 70
      benchmark_task: benchmark_tasks/tier1/task_070.yaml
      ground_truth: ground_truth/tier1/task_070.yaml
      plan: plans/tier1/task_070.plan.yaml
      sha256:
        benchmark_task: 133e8a3467c0c9effd270e6bd3ac597d7d3d96e60c463ef91c07aab0ac176177
        ground_truth: 0a8368bb2eb202e5ed267eded7b8329f08600762ccc4271441f1f04d77f99119
        plan: b1c808b52efcdcf5dd3bf8485c9da910a3254a4e4aed9a21be285c45cafd37a8
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 71
      seed:
      - 2026
      - 1
      - 71
      benchmark_task: benchmark_tasks/tier1/task_071.yaml
      ground_truth: ground_truth/tier1/task_071.yaml
      plan: plans/tier1/task_071.plan.yaml
      sha256:
        benchmark_task: b3b054cdf5eb4f37b47194aadfcddfa51247078ead270cdc3aeff8ad4f80c648
        ground_truth: f0abacecf5fb7363da23c2c615986f4d19551bed5a685ef8dc18f312df1e62cb
        plan: 4f592c2d0dbb05ce5ba9c247ea5e73c12bd78d916f891f75c2d067fe25fc5202
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 72
      seed:
      - 2026
      - 1
      - 72
      benchmark_task: benchmark_tasks/tier1/task_072.yaml
      ground_truth: ground_truth/tier1/task_072.yaml
      plan: plans/tier1/task_072.plan.yaml
      sha256:
        benchmark_task: b3b054cdf5eb4f37b47194aadfcddfa51247078ead270cdc3aeff8ad4f80c648
        ground_truth: 18dde70051e5c8495a7ac61a909fb7200d7f9f5ab086c3a7205787aee4c3949c
        plan: 8f429d440c8917bb657bce65da72226ceffe9b8081aba55e8e4f541420636da9
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 73
      seed:
      - 2026
      - 1
      - 73
      benchmark_task: benchmark_tasks/tier1/task_073.yaml
      ground_truth: ground_truth/tier1/task_073.yaml
      plan: plans/tier1/task_073.plan.yaml
      sha256:
        benchmark_task: bb11dc94af7d9eed8721d78bda015dd1f10e4ab192e550034e9ca64e887cb067
        ground_truth: b71dd24e5138b9066b29b0321dd7e3ecde15b51031bc13339e88550a8cb488b3
        plan: 019d678d8543a562ca33d89fb7842dfb5d9b2d03144a7a8f8fc94f9812ef2de8
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 74
      seed:
      - 2026
      - 1
      - 74
      benchmark_task: benchmark_tasks/tier1/task_074.yaml
      ground_truth: ground_truth/tier1/task_074.yaml
      plan: plans/tier1/task_074.plan.yaml
      sha256:
        benchmark_task: 5ff27e9fe4b0001c2ce7f2671ea664a3334954584214e824c9b9835fd72d4165
        ground_truth: 8ea66295ab8103953ae7ffd8351bed83c16c535ad88847e159ffcbd1b5733ca2
        plan: d8ce12841dfa136c984d3e15fc96860dbde6c437e4e0a165681fd2bbfa849790
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 75
      seed:
      - 2026
      - 1
      - 75
      benchmark_task: benchmark_tasks/tier1/task_075.yaml
      ground_truth: ground_truth/tier1/task_075.yaml
      plan: plans/tier1/task_075.plan.yaml
      sha256:
        benchmark_task: 579b714b0ebe29fb8097c3563a5887e8c85df499189ce94199c87fdebc65c591
        ground_truth: 70d1b082c8ab9bc310e4ae30d78c106327a42884b511e7c536bbc50d10864d71
        plan: 5d0a5d2812243e82a598ab2d25e3aea013b140923d3c350f3f53b4256486dc3e
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 76
      seed:
      - 2026
      - 1
      - 76
      benchmark_task: benchmark_tasks/tier1/task_076.yaml
      ground_truth: ground_truth/tier1/task_076.yaml
      plan: plans/tier1/task_076.plan.yaml
      sha256:
        benchmark_task: 645404f661e4ff2aa415136b6b35a25a9b54cff409bb54513dfc7fb6a2e668cc
        ground_truth: a891c54a3c5d9d22a2477879aa0588ba4e752fc4599c8e0a30ff793db4136128
        plan: 49f2cc2968683c0a37156c451105bf5c302d256ea038fdc6b80cda46252e3200
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 77
      seed:
      - 2026
      - 1
      - 77
      benchmark_task: benchmark_tasks/tier1/task_077.yaml
      ground_truth: ground_truth/tier1/task_077.yaml
      plan: plans/tier1/task_077.plan.yaml
      sha256:
        benchmark_task: eec87fb0db2fa78745c9300916384b24a13ceb5b6f2de55100298c1ed86a1ccb
        ground_truth: 54e853401579f996272dac13cb59e62a74ca32b73ffca6d6185fc0d74591bf65
        plan: bad73297cbbe516e2a153a32d6a718c45b88ea877201ee4983f1848ece6aa335
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 78
      seed:
      - 2026
      - 1
      - 78
      benchmark_task: benchmark_tasks/tier1/task_078.yaml
      ground_truth: ground_truth/tier1/task_078.yaml
      plan: plans/tier1/task_078.plan.yaml
      sha256:
        benchmark_task: 6a4032e30ac1ad530b8cfcf375973c3e1d95b2a48db3c62bb2bb5f4c93881d43
        ground_truth: 55d8e50c60a65ec6beb157868b0cccb4d4107abc51d6a2a2b603b421601a521b
        plan: 047ccea27990125849b34b9fa975944adabebb877106f0533513831612c2687f
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 79
      seed:
      - 2026
      - 1
      - 79
      benchmark_task: benchmark_tasks/tier1/task_079.yaml
      ground_truth: ground_truth/tier1/task_079.yaml
      plan: plans/tier1/task_079.plan.yaml
      sha256:
        benchmark_task: bfcef03b9cd6cf993a7a0ba8f9adf492dddde996ad8c1a17d4bf02cbe0bd5ce2
        ground_truth: b60fd57328d7d74d59860d3a06001c4011a9f8b17d096ddbeb7448f1bb3216da
        plan: b5817ac8c9825fd3e962818ba0e0b79646dc80f163b42fc8a947ddc7b033860e
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 80
      seed:
      - 2026
      - 1
      - 80
      benchmark_task: benchmark_tasks/tier1/task_080.yaml
      ground_truth: ground_truth/tier1/task_080.yaml
      plan: plans/tier1/task_080.plan.yaml
      sha256:
        benchmark_task: c0cfaa33579d1a7febf6246cd0b9a1c99297e92f86805540292330517f61462e
        ground_truth: 4303d8d22d0bdfa19bcc50f98d3e2a11b9fe5045ebecb01c55e7d179376c8773
        plan: 779f965f2f11236617f42b085828d765ab42bd2b9190d92d5e123f208707f5a3
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 81
      seed:
      - 2026
      - 1
      - 81
      benchmark_task: benchmark_tasks/tier1/task_081.yaml
      ground_truth: ground_truth/tier1/task_081.yaml
      plan: plans/tier1/task_081.plan.yaml
      sha256:
        benchmark_task: 12d8e8adb08a3675c5a95852f18458c8829ff3f33e02524120da881204d929fb
        ground_truth: d64f3492586b9d2f08577b3e07472c3e42b0f03b2635afdbe3bb74e5c5e57362
        plan: 4d1cff901870dd8b6024c9011fa01027f6f10e36092f98009a694e12e1fee0ba
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 82
      seed:
      - 2026
      - 1
      - 82
      benchmark_task: benchmark_tasks/tier1/task_082.yaml
      ground_truth: ground_truth/tier1/task_082.yaml
      plan: plans/tier1/task_082.plan.yaml
      sha256:
        benchmark_task: 95ddd64e859f0ae3bdd0c9d490d60248bd85141e9f8094e8b9798423c237d9bd
        ground_truth: 66c80445e595db6fcf96f97eb2ae3a4282dd55727295206a3e0f3b761f072b26
        plan: eedbdf688fff21124203ccb1fc4d561e3c4425bbb4e8ed040f9fa0b846f073bd
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 83
      seed:
      - 2026
      - 1
      - 83
      benchmark_task: benchmark_tasks/tier1/task_083.yaml
      ground_truth: ground_truth/tier1/task_083.yaml
      plan: plans/tier1/task_083.plan.yaml
      sha256:
        benchmark_task: bbb2c6cb219a6bdcd4131108cdecd80e62b1a4d15a6a58ce1dff7045a4de0175
        ground_truth: f2628278cafabb94dc3f86f8b342c2306c5f33cf80530b5d8c2bca6d647dee9d
        plan: d28ee4de53fb756bbc592bdadcb5468780faaa5d0e3bd18ce9772944d6c4d127
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 84
      seed:
      - 2026
      - 1
      - 84
      benchmark_task: benchmark_tasks/tier1/task_084.yaml
      ground_truth: ground_truth/tier1/task_084.yaml
      plan: plans/tier1/task_084.plan.yaml
      sha256:
        benchmark_task: 0eb8a294a684ef7b903abc1f13495fe53e3589134f0a295bcb8ff5d4518e4ea3
        ground_truth: 910906ec70b1cdbaf8ca2bf28137ccd678accf97ef792c7f4b781c9949a65494
        plan: 23921907aa29fa9ad70691c4fbd1bfae0737788bbb6eb78fb534e382e217e858
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 85
      seed:
      - 2026
      - 1
      - 85
      benchmark_task: benchmark_tasks/tier1/task_085.yaml
      ground_truth: ground_truth/tier1/task_085.yaml
      plan: plans/tier1/task_085.plan.yaml
      sha256:
        benchmark_task: eec87fb0db2fa78745c9300916384b24a13ceb5b6f2de55100298c1ed86a1ccb
        ground_truth: d01694361486883f7a8369183e75a226aa8baab877620d430f212db14ff84702
        plan: 956bd121ca68eec9b606e4b284aff282bed38f8eb48aa1dddd11002b3fbe987e
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 86
      seed:
      - 2026
      - 1
      - 86
      benchmark_task: benchmark_tasks/tier1/task_086.yaml
      ground_truth: ground_truth/tier1/task_086.yaml
      plan: plans/tier1/task_086.plan.yaml
      sha256:
        benchmark_task: fb5fa2b22847859a514cba1a513f34341d506262e4b6abe3916ec046d6ed61f6
        ground_truth: 8099f5cd3c02cef35401ef27e6a558abb0d05aad9a0fd8b01e83ee9b43bf0d0b
        plan: 161e04ee70b5d49287fef671b6444080c8291289dbf547febea8ef62df512a60
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 87
      seed:
      - 2026
      - 1
      - 87
      benchmark_task: benchmark_tasks/tier1/task_087.yaml
      ground_truth: ground_truth/tier1/task_087.yaml
      plan: plans/tier1/task_087.plan.yaml
      sha256:
        benchmark_task: 27996d128432c1b06a69fc42beb0dcb4de69de8a301c10d073c0220606e58c06
        ground_truth: f651d4883f1ee0aadbd9e77ac66e9293e338ad9fb3f0125133771f370798f0d2
        plan: fcf2839de5a74b49364abf692eb280b32a2b83cc4c541b4e40f67bfa14888d59
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 88
      seed:
      - 2026
      - 1
      - 88
      benchmark_task: benchmark_tasks/tier1/task_088.yaml
      ground_truth: ground_truth/tier1/task_088.yaml
      plan: plans/tier1/task_088.plan.yaml
      sha256:
        benchmark_task: 6a4032e30ac1ad530b8cfcf375973c3e1d95b2a48db3c62bb2bb5f4c93881d43
        ground_truth: c9a9d30944ddeac702937bc71929f94f78e512315905a78d1f2eaf91b1490181
        plan: 1b14ea228a2dd0aea22e54446215b1862cdc70c08624db2a49753ac3933fe593
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 89
      seed:
      - 2026
      - 1
      - 89
      benchmark_task: benchmark_tasks/tier1/task_089.yaml
      ground_truth: ground_truth/tier1/task_089.yaml
      plan: plans/tier1/task_089.plan.yaml
      sha256:
        benchmark_task: 5b3e3956b9317a6997d42ec8ed29d039c420a600846d5d106dfc3fabd1d4b7a5
        ground_truth: 8869b40edc204cc043765c4cf4d608c1a2a84c4193abd6df6dbf330747d7d2f0
        plan: b725af82f1f3e097e76670032b3294cb8f711843163d69a341fb97c1b68c33f9
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 90
      seed:
      - 2026
      - 1
      - 90
      benchmark_task: benchmark_tasks/tier1/task_090.yaml
      ground_truth: ground_truth/tier1/task_090.yaml
      plan: plans/tier1/task_090.plan.yaml
      sha256:
        benchmark_task: a54d8aa13e695bd659132eaa673acae0f1d2caeeaa788f856b052f1ea46fbd37
        ground_truth: c26888b2425d442a5d5f1cf22b97b436f1672ea166ddbc43e8b60ab345b5d0d5
        plan: 2038db32bddb1e08a84bceaf9a45f2c5df971a007362252c6a7f2f7ebfe38f63
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 91
      seed:
      - 2026
      - 1
      - 91
      benchmark_task: benchmark_tasks/tier1/task_091.yaml
      ground_truth: ground_truth/tier1/task_091.yaml
      plan: plans/tier1/task_091.plan.yaml
      sha256:
        benchmark_task: 579b714b0ebe29fb8097c3563a5887e8c85df499189ce94199c87fdebc65c591
        ground_truth: e45bf3baa45733e53344c68c275406c2f05e7d702dc1c00a035f1da967010f7f
        plan: 33328dabe9c992b51f65bab1cdd2ccea265447693a714f15675bf17aa0cf79c7
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 92
      seed:
      - 2026
      - 1
      - 92
      benchmark_task: benchmark_tasks/tier1/task_092.yaml
      ground_truth: ground_truth/tier1/task_092.yaml
      plan: plans/tier1/task_092.plan.yaml
      sha256:
        benchmark_task: 0eb8a294a684ef7b903abc1f13495fe53e3589134f0a295bcb8ff5d4518e4ea3
        ground_truth: b59e2db6045a5fc2bb3ebacc313ed92af2d20b529f566ad184c124c971787051
        plan: 6f726247d7307a91ee10739aaa8ab5e7f2f6f848592c690a4276d34c45604ad6
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 93
      seed:
      - 2026
      - 1
      - 93
      benchmark_task: benchmark_tasks/tier1/task_093.yaml
      ground_truth: ground_truth/tier1/task_093.yaml
      plan: plans/tier1/task_093.plan.yaml
      sha256:
        benchmark_task: af26948175080641afce17339f48409a0824542ee668063a60e754a5fca98dfd
        ground_truth: 14be2687e8f93f0a83bbe7aa3d7d1d131fecf85c5bf16034fcdceeb397aeaf67
        plan: 0a718e3a5ceefb1c1eff6f1033f49c33b499073b4376b6d79e6d4eb1cb229610
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 94
      seed:
      - 2026
      - 1
      - 94
      benchmark_task: benchmark_tasks/tier1/task_094.yaml
      ground_truth: ground_truth/tier1/task_094.yaml
      plan: plans/tier1/task_094.plan.yaml
      sha256:
        benchmark_task: bb11dc94af7d9eed8721d78bda015dd1f10e4ab192e550034e9ca64e887cb067
        ground_truth: 7f5d98e0f90eab907b4e727bf12001845c21f5468efcd69b16d0243efa05b746
        plan: 7cfe0f9fe5e601682cad33a3175a4906f166af442db4f9f80817e2efbf23e2ea
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 95
      seed:
      - 2026
      - 1
      - 95
      benchmark_task: benchmark_tasks/tier1/task_095.yaml
      ground_truth: ground_truth/tier1/task_095.yaml
      plan: plans/tier1/task_095.plan.yaml
      sha256:
        benchmark_task: 6dfdc2e14ac59a0eecd5e9814d83354d4e5577180f7bc05f634346d564fa1610
        ground_truth: a75e387b505d2016ab4bd2923f0c5ff47d6b480f866ab3b7103b9a70546502b3
        plan: 7a0440efd2ae27d262b0bf4ee45e0761e03001776979dd4a434f7b8a0e0e1b94
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 96
      seed:
      - 2026
      - 1
      - 96
      benchmark_task: benchmark_tasks/tier1/task_096.yaml
      ground_truth: ground_truth/tier1/task_096.yaml
      plan: plans/tier1/task_096.plan.yaml
      sha256:
        benchmark_task: dfb9ba6b5ab7f06659dfe976c74905a4400a0535bc7810e7d074f3fd6cb1343d
        ground_truth: 9677ed45b6d9a51f08bd2476dffd3323e5801ee3a1ed39c964a88038bb068c2c
        plan: 28d23e419b1314b49020bddd686c2f1ec02c0a0f66e38fb3669c3919d3426add
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 97
      seed:
      - 2026
      - 1
      - 97
      benchmark_task: benchmark_tasks/tier1/task_097.yaml
      ground_truth: ground_truth/tier1/task_097.yaml
      plan: plans/tier1/task_097.plan.yaml
      sha256:
        benchmark_task: beda9fa254e9206c6bafa999a047e3ad8a5ed2d3d47ced3146f0e966e3a2611e
        ground_truth: b6aa5297c8505d95a7c34cf90812f601a2e31711ac93c8ea18fe63e0e990fba8
        plan: 23827cf6294057dd34457d91cec7e06e6eec5d1f05cc4945e8bf1143974a539e
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 98
      seed:
      - 2026
      - 1
      - 98
      benchmark_task: benchmark_tasks/tier1/task_098.yaml
      ground_truth: ground_truth/tier1/task_098.yaml
      plan: plans/tier1/task_098.plan.yaml
      sha256:
        benchmark_task: 8757abdfeddb70b1ee497ac6b341c199caf86332cb8e7ae7af7705c7baf58d4f
        ground_truth: 6f69d3e3258d3f778bce89d35d2f632e5cab51c4949f969dc4f3accbaf11db9c
        plan: 875eaf2adf3b21bfd8c84dc9c1a710490a4131d1610ca0f909b31102fce68d56
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 99
      seed:
      - 2026
      - 1
      - 99
      benchmark_task: benchmark_tasks/tier1/task_099.yaml
      ground_truth: ground_truth/tier1/task_099.yaml
      plan: plans/tier1/task_099.plan.yaml
      sha256:
        benchmark_task: 12d8e8adb08a3675c5a95852f18458c8829ff3f33e02524120da881204d929fb
        ground_truth: c8a26cbdfe2cd1d24b8b99f1cb7efe4ca2552cd406339a69cf4cd61a201352ec
        plan: d5c238354bc700f00507bddfd2678be854072d23eecf055aa09514d0e2819262
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 100
      seed:
      - 2026
      - 1
      - 100
      benchmark_task: benchmark_tasks/tier1/task_100.yaml
      ground_truth: ground_truth/tier1/task_100.yaml
      plan: plans/tier1/task_100.plan.yaml
      sha256:
        benchmark_task: 3e24056e88d4306e1a3a7da4a6da91c25f263a77470d629cc4f62cc115669d80
        ground_truth: d3d395ef59f87b9a8181eb10fd69339b524cb657722617d483075c440aa66878
        plan: ebb9f731d25e31fb2533962dfa576e04b015af9795a1f81ab5a9e4c9b4da63b9
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
  tier2:
    command: wbm-gen generate --tier 2 -n 100 --seed 2026
    tier: 2
    seed: 2026
    start: 1
    n: 100
    options:
      layout: release
      initial_yaw: zero
      distractors: 0
      press_model: null
      max_attempts: 2000
    workspace_profile:
      name: workbenchmark-release
      sha256: bafa6e21671172d7dae8c6184db31115ef0df49b5b39c9c3da94725dfca0a5bf
    tier_profile:
      name: released
      sha256: 252f367acaf5df71ab2a05c31b28587031d96dcd3fedea5e468fe37bfe6a6679
    status: complete
    completed: 100
    tasks:
    - index: 1
      seed:
      - 2026
      - 2
      - 1
      benchmark_task: benchmark_tasks/tier2/task_001.yaml
      ground_truth: ground_truth/tier2/task_001.yaml
      plan: plans/tier2/task_001.plan.yaml
      sha256:
        benchmark_task: 77f39ac9ace9bcf607f1b34ed4985b966207211df77df7b53a33111d3911db2e
        ground_truth: 7b41b82939465f16101c2b1d6bb40232c305393dbb631d7282f9dc69e35772d0
        plan: 0e3b4efa70e38e14288869fad5049aa5e1f2ccf9fd8ea4d34233e51878d687d1
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 2
      seed:
      - 2026
      - 2
      - 2
      benchmark_task: benchmark_tasks/tier2/task_002.yaml
      ground_truth: ground_truth/tier2/task_002.yaml
      plan: plans/tier2/task_002.plan.yaml
      sha256:
        benchmark_task: f678fc06451fae6aef8d6b2c578183e1e409b30e84de79bdaaec578f87f8fbd2
        ground_truth: 320d61a34dec45d560c3839f820d7901294d06fb7a6edc1900b86881531588f0
        plan: a89ea56f6b7c5a5bbed85b36252c81a182fda1388f69a43f8ba3d3a82e157a85
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 3
      seed:
      - 2026
      - 2
      - 3
      benchmark_task: benchmark_tasks/tier2/task_003.yaml
      ground_truth: ground_truth/tier2/task_003.yaml
      plan: plans/tier2/task_003.plan.yaml
      sha256:
        benchmark_task: cb336c50c8d909b7b72284ac622a4da3b5f4377806a5f437c1aceb662461d87c
        ground_truth: 2127e63a07016cdab160ad962f1b867e5e38a3a1dfee7c8356d5d4cac9c9b3a6
        plan: e6f156d71888d03d3ae6cfdc0d2c4097e11c5f5f0030eff0a61101b109cf4905
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 4
      seed:
      - 2026
      - 2
      - 4
      benchmark_task: benchmark_tasks/tier2/task_004.yaml
      ground_truth: ground_truth/tier2/task_004.yaml
      plan: plans/tier2/task_004.plan.yaml
      sha256:
        benchmark_task: 3dc0b3ef45d19d3302b62785d3df27f00f166c5b98329e2cc492df67e8b999fd
        ground_truth: b1cb2974a34601043d74a7e7b58c7930792d1505e5dc2d7b86a4bfe69e103220
        plan: 1c5e531a8b86c79865fd80722c9090be442831d25507e6fbdcaaa201dc3649dd
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 5
      seed:
      - 2026
      - 2
      - 5
      benchmark_task: benchmark_tasks/tier2/task_005.yaml
      ground_truth: ground_truth/tier2/task_005.yaml
      plan: plans/tier2/task_005.plan.yaml
      sha256:
        benchmark_task: 0d38e5b021895c5d3caa83fb8ab7e172df9d544989a4278bc568a333dad05bdb
        ground_truth: a963081ae20c9c260ad643630af0cb01dcb0e12545152b839666ee5c2f929afd
        plan: 4789e66fc4365eaad24d51881252878dbe5caed9b3c3c0252b79c56e676f7420
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 6
      seed:
      - 2026
      - 2
      - 6
      benchmark_task: benchmark_tasks/tier2/task_006.yaml
      ground_truth: ground_truth/tier2/task_006.yaml
      plan: plans/tier2/task_006.plan.yaml
      sha256:
        benchmark_task: 58a09cb36edb0dbaf8e205904cb74c793387dd08d722d6b397915b199d9b393c
        ground_truth: b24d3411f33d7f883abc15deb6cb158522de1bcf379ff4f0d054bebe76004669
        plan: 9a4008f0bb34b25e3a37cc27807fce17a26dbc89cfc56a91da92373565230516
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 7
      seed:
      - 2026
      - 2
      - 7
      benchmark_task: benchmark_tasks/tier2/task_007.yaml
      ground_truth: ground_truth/tier2/task_007.yaml
      plan: plans/tier2/task_007.plan.yaml
      sha256:
        benchmark_task: cdc5e04baa7f8cfa189bfe4fd1a5020bf5fbf0f8db77cd968e298b524b0bd407
        ground_truth: c438f5964f82f1967f5011a80d4f01c10e172f4a1ae16fe459da4181b9078f82
        plan: 5cb2fe4202371d31bd0d0af68734f2a047bebff2d2b5bb592350472103aea44b
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 8
      seed:
      - 2026
      - 2
      - 8
      benchmark_task: benchmark_tasks/tier2/task_008.yaml
      ground_truth: ground_truth/tier2/task_008.yaml
      plan: plans/tier2/task_008.plan.yaml
      sha256:
        benchmark_task: 5c2a7a134e1f8ca3515cfb05d3918aca953b3db0b6bea47a7d9d69cae67db2ad
        ground_truth: f057288d8bf3656388881f7925747d4182b4430cbaf753e91cdbd9f9cdb2b613
        plan: 2d359c5b899403d396eb9454e8ec425f1fbaf7c194113f65b96d63bed4f67562
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 9
      seed:
      - 2026
      - 2
      - 9
      benchmark_task: benchmark_tasks/tier2/task_009.yaml
      ground_truth: ground_truth/tier2/task_009.yaml
      plan: plans/tier2/task_009.plan.yaml
      sha256:
        benchmark_task: 80b0588e11587d20e855b6d77c2d75d2d7672944d218e4ad4b50a3ad7b7ea569
        ground_truth: d65a42db6f26987196c37e8946cd5304a91375e87ff9e366ce9c3a044159b8c2
        plan: bc7f7e05ea3be020efc866dd3434d38a9e39a96537574f7c6e5788ac5ee5c3d6
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 10
      seed:
      - 2026
      - 2
      - 10
      benchmark_task: benchmark_tasks/tier2/task_010.yaml
      ground_truth: ground_truth/tier2/task_010.yaml
      plan: plans/tier2/task_010.plan.yaml
      sha256:
        benchmark_task: 49104a9438b5f4b9f9d6185c0bf233edffb7c3455b5cb97e6d81cd1ff3151b9c
        ground_truth: 329c486a7e2fa5f1d8932bfe803ad4d05da59d867aae3e456f8272c68dd254c5
        plan: 467bf8503d2b7d7aed0421e6ff9aa619bd36407dc700d3f6015c7e99dcfa058f
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 11
      seed:
      - 2026
      - 2
      - 11
      benchmark_task: benchmark_tasks/tier2/task_011.yaml
      ground_truth: ground_truth/tier2/task_011.yaml
      plan: plans/tier2/task_011.plan.yaml
      sha256:
        benchmark_task: 67f32bd48256ac61f531e202905dd809a9fe859300fe3b28018aa078f9f0a7e3
        ground_truth: 67648495c30d5a086e919e6b44eefa8a92219029dafc809a2b56863b1554142e
        plan: c244a621aeab862dea114e20680c73a046ccedfce9f9f9ad441406bced1730bd
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 12
      seed:
      - 2026
      - 2
      - 12
      benchmark_task: benchmark_tasks/tier2/task_012.yaml
      ground_truth: ground_truth/tier2/task_012.yaml
      plan: plans/tier2/task_012.plan.yaml
      sha256:
        benchmark_task: 9c0a1633eaac2466c34d5acf5c89ed89019be543063e2f8b03757f0783d3f8c7
        ground_truth: ba325f37b6f55eae60650156acfdf39f707f46c6cae80fa7a43073c7fee8bd4a
        plan: 5cd9a8ed74a2ccc67748dbf4665e7dee8e9d4c3fc23b3ed0681207ffce3b98f2
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 13
      seed:
      - 2026
      - 2
      - 13
      benchmark_task: benchmark_tasks/tier2/task_013.yaml
      ground_truth: ground_truth/tier2/task_013.yaml
      plan: plans/tier2/task_013.plan.yaml
      sha256:
        benchmark_task: 3573e4b9f488a3f6aa2a1d7edfaba8cf4ec8f265e2c2a9ea560bc6ec079d54a8
        ground_truth: b315ae3a7ee2ef591d4b8ea4269a60eb2db3a1a36e02401af312545f2408a78c
        plan: 36d99d8886ee6d5473ca80d4cc8bb552aed2f14252c940d4579009975905aac8
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 14
      seed:
      - 2026
      - 2
      - 14
      benchmark_task: benchmark_tasks/tier2/task_014.yaml
      ground_truth: ground_truth/tier2/task_014.yaml
      plan: plans/tier2/task_014.plan.yaml
      sha256:
        benchmark_task: 5ca665311c871e6c2d028bfaef05c9b1e5f0a907f584b7c0432de7dd93427e0e
        ground_truth: fee6cf57ff172b9aa4002a67ffa4f5bdb26f9be6215fd49344d6f492b1da9fea
        plan: 18a3f5a5e9c8d043985cb0a00acf2f4af752a4d17e0c64257e7b7c3e0de2bcc1
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 15
      seed:
      - 2026
      - 2
      - 15
      benchmark_task: benchmark_tasks/tier2/task_015.yaml
      ground_truth: ground_truth/tier2/task_015.yaml
      plan: plans/tier2/task_015.plan.yaml
      sha256:
        benchmark_task: 5f78004ddb119afb423ee465e8951bc45f2bafabe0365f98367a662c2bd3628b
        ground_truth: 1537db52ac672a5d68bb3aff9037340309e813b1fd205cb457a410dc84a3b1fb
        plan: 493a5563e51eed9b304e154b4c63dd86bb896768bb3a6709d11503ede3fcde88
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 16
      seed:
      - 2026
      - 2
      - 16
      benchmark_task: benchmark_tasks/tier2/task_016.yaml
      ground_truth: ground_truth/tier2/task_016.yaml
      plan: plans/tier2/task_016.plan.yaml
      sha256:
        benchmark_task: 14de4f418a0708ddf85c0c05680bea67a4f94348665dd24f1e8b902beb6c2958
        ground_truth: 43de60ae8f73148db31df64393ca71b13c40fc44f0a28c16d39374ec57ec84ce
        plan: a7eaf1d63e404029222553d2ed4defac418869f3fd59e77e1494c4d87378f42c
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 17
      seed:
      - 2026
      - 2
      - 17
      benchmark_task: benchmark_tasks/tier2/task_017.yaml
      ground_truth: ground_truth/tier2/task_017.yaml
      plan: plans/tier2/task_017.plan.yaml
      sha256:
        benchmark_task: cefff2ea1616fb4688aa98d05670b3328cc9c9a8c186430ddd43c03333fe355f
        ground_truth: 39f22f635a67b1fcbd241bd0b9b253a5909d9663b7ce0268982fb0f522282fe1
        plan: e9e628dbcb8b9289eacaa499c46ce0aa85f64c459887405f9b2cd2250bc26d87
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 18
      seed:
      - 2026
      - 2
      - 18
      benchmark_task: benchmark_tasks/tier2/task_018.yaml
      ground_truth: ground_truth/tier2/task_018.yaml
      plan: plans/tier2/task_018.plan.yaml
      sha256:
        benchmark_task: 74b32d29df6de177a23dd3af581189077b1dac8071251587297828ac8a2ee62b
        ground_truth: 229eeaf4f595f73238f9c62526f61c2237fd932a56babead2274d1378c95ce9f
        plan: edcfb7f23916bd962a3550087652c8c930823db92e151aa8d788a5b15a74ac1d
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 19
      seed:
      - 2026
      - 2
      - 19
      benchmark_task: benchmark_tasks/tier2/task_019.yaml
      ground_truth: ground_truth/tier2/task_019.yaml
      plan: plans/tier2/task_019.plan.yaml
      sha256:
        benchmark_task: 509a88425cf7ade0dd9db5ea438f7563c294514eba370fb39de137cf7b6e5445
        ground_truth: f2b8074328cc535e0e5774314996d40eaaa89f352279ab707de36bbb4336a87e
        plan: 1bf8503cb89f3ab380dcce8f7d147f06d8b6c2f1384ba430a39433bdc4cb774d
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 20
      seed:
      - 2026
      - 2
      - 20
      benchmark_task: benchmark_tasks/tier2/task_020.yaml
      ground_truth: ground_truth/tier2/task_020.yaml
      plan: plans/tier2/task_020.plan.yaml
      sha256:
        benchmark_task: 39067fc89325974d4ce3f0078ef2b07c134d06f3764824494c9ba16bf4417a9c
        ground_truth: c74a372eea165ed350ee5adbcb8d2ad6c8a33da801326a82377fe78752580476
        plan: b4421d621f2cfd823456fe3097e961dab6aa75b1e20ae15ae4dff3f85f380a81
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 21
      seed:
      - 2026
      - 2
      - 21
      benchmark_task: benchmark_tasks/tier2/task_021.yaml
      ground_truth: ground_truth/tier2/task_021.yaml
      plan: plans/tier2/task_021.plan.yaml
      sha256:
        benchmark_task: 555dec06298059dc2002356174c11d3b9e654268b0ed53944d270c610cbb5f21
        ground_truth: af1bd2532e0091f2254e69587510c8ca045c31d62847b7c43a87858c49ff2f19
        plan: 06dc117c564bf5e6910f4bdfbf8fa5e7196d569efe4a69821c279874394af4b4
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 22
      seed:
      - 2026
      - 2
      - 22
      benchmark_task: benchmark_tasks/tier2/task_022.yaml
      ground_truth: ground_truth/tier2/task_022.yaml
      plan: plans/tier2/task_022.plan.yaml
      sha256:
        benchmark_task: bad1adb083511d2d02f5aaf1c24d2302e4aeaea24c2cad9c28e88bd97ba33ef7
        ground_truth: de085821cf140dc00e195225e466ac2cc8bca8b2812e4656c63eb88d33ee3d89
        plan: 85eabe1f34b13d63305112877a9d04fb166b44dae24fb3c3b95b5106e931e5bc
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 23
      seed:
      - 2026
      - 2
      - 23
      benchmark_task: benchmark_tasks/tier2/task_023.yaml
      ground_truth: ground_truth/tier2/task_023.yaml
      plan: plans/tier2/task_023.plan.yaml
      sha256:
        benchmark_task: 3e49ab9957ba325b262e8e995a07916224537dc3a7397d2938d364babea738fa
        ground_truth: 0b15f8785cf20155e61274af6e145bd8d1bf410934ab73eaf18b7771040abf7e
        plan: abcc141abebdaac663b068d2c2ab71e83cd4fcc5a1d939e2170ccf0198b9a57c
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 24
      seed:
      - 2026
      - 2
      - 24
      benchmark_task: benchmark_tasks/tier2/task_024.yaml
      ground_truth: ground_truth/tier2/task_024.yaml
      plan: plans/tier2/task_024.plan.yaml
      sha256:
        benchmark_task: 32bf91e280d156c7a888a28e164e719a4613188b59a234b28e5c7867da51789f
        ground_truth: 09f5a46f5d801c9903dc5dcef73c109f16a9e5d46c1415f0d974b577714e51d9
        plan: 8398acae13c26761486b3ee43d08f4cbce24f7816fe1d8d58af9f2db2b1a7f6e
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 25
      seed:
      - 2026
      - 2
      - 25
      benchmark_task: benchmark_tasks/tier2/task_025.yaml
      ground_truth: ground_truth/tier2/task_025.yaml
      plan: plans/tier2/task_025.plan.yaml
      sha256:
        benchmark_task: 54eb2bd4b57c1eb93fc66abd9c65805f071b9ef8c1938d4db9890882ed88b89d
        ground_truth: d8593c73c7a4bdc22355bfad777ea5d360dd0093d6e9443ba7a5a860f94703a5
        plan: 724e877ad66aa7b685ca2b679a9fcd6fa58b6e62eb5dc472bdebf7a21084ca03
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 26
      seed:
      - 2026
      - 2
      - 26
      benchmark_task: benchmark_tasks/tier2/task_026.yaml
      ground_truth: ground_truth/tier2/task_026.yaml
      plan: plans/tier2/task_026.plan.yaml
      sha256:
        benchmark_task: ebc23935bce2b8375b583c478675ab44984f759a6953df041ed064232dcb50ab
        ground_truth: 4060cba87ea4d3229aa833402ec4f3e72b03f1054f404d90916e6dae25ae2eba
        plan: 84a2d8d598b05e42fd2a4a45f0c50412755a405bda168573d42634f5c5566bca
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 27
      seed:
      - 2026
      - 2
      - 27
      benchmark_task: benchmark_tasks/tier2/task_027.yaml
      ground_truth: ground_truth/tier2/task_027.yaml
      plan: plans/tier2/task_027.plan.yaml
      sha256:
        benchmark_task: 0e2d402c9f8f1af086417da8c8801b9ef282b2884d70cd75e3cc992349d48a14
        ground_truth: bcbc37e24e58f97fdd77d577280413961559dfb8a60cde8a9bbf3121b31ef265
        plan: 00f5e56c3562771585e041c81d561895f184bd4bdf5f2c97f6d82a74979cbac9
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 28
      seed:
      - 2026
      - 2
      - 28
      benchmark_task: benchmark_tasks/tier2/task_028.yaml
      ground_truth: ground_truth/tier2/task_028.yaml
      plan: plans/tier2/task_028.plan.yaml
      sha256:
        benchmark_task: 68b8f5df7b9c80c1272ce1d19b6d577bbc1b753ab0c561675b24eaa2c0db7714
        ground_truth: 5e331a2887af33ce13507af798d81e1ddccf3092cf49a8ff60743ecbc4541b0c
        plan: 4f34f3481ef69e3f1e68fb8396dfde0d946e47b00d6ad9b59b864c1dff23de76
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 29
      seed:
      - 2026
      - 2
      - 29
      benchmark_task: benchmark_tasks/tier2/task_029.yaml
      ground_truth: ground_truth/tier2/task_029.yaml
      plan: plans/tier2/task_029.plan.yaml
      sha256:
        benchmark_task: 8e26ec21980a3317e06941de44c65a474baf6e8d7aa0beeb9a9777d1f378bd25
        ground_truth: e7b9bd18c548f5f2d6514a3359a53fba6ab94a1fcd28c2390bf67dc3a9069a19
        plan: dc4f4b283d158407c70a77d750cdded4717cacb4f174a7df05eff85c7b334b40
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 30
      seed:
      - 2026
      - 2
      - 30
      benchmark_task: benchmark_tasks/tier2/task_030.yaml
      ground_truth: ground_truth/tier2/task_030.yaml
      plan: plans/tier2/task_030.plan.yaml
      sha256:
        benchmark_task: 1a02d489d1d7007507239fcdb4304f0880f2a44f7c2559abb8781226783dfd92
        ground_truth: da4467261774be996842962b531fd193d03df795461adfb02f385c871e1dfe6e
        plan: d4f7b3a48ecd918e18c8d5f5b17defc0ab0aa71ec2a8c168864078351c894659
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 31
      seed:
      - 2026
      - 2
      - 31
      benchmark_task: benchmark_tasks/tier2/task_031.yaml
      ground_truth: ground_truth/tier2/task_031.yaml
      plan: plans/tier2/task_031.plan.yaml
      sha256:
        benchmark_task: 5528128e3de5ba286a7c7a3a5256ce5ca6d0f8b76376aec1dfcbe9ff58d6ea50
        ground_truth: e58818afdc674fc8745434b05503b2cd1098ccdcc599ed745c1bad43ad38d4e4
        plan: e940596e0514a52bf1141fffc7990374124dd31310e9b73130f54daa94b32bef
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 32
      seed:
      - 2026
      - 2
      - 32
      benchmark_task: benchmark_tasks/tier2/task_032.yaml
      ground_truth: ground_truth/tier2/task_032.yaml
      plan: plans/tier2/task_032.plan.yaml
      sha256:
        benchmark_task: ebc7d4f9aa46b969ad831ab92c01f76231d20b60122cd722bb385e6ddd7f7102
        ground_truth: b0c45f98c00a1a3c9f092051475fb407b901b6aa18f3609a714aec0779e7b01f
        plan: e6863385b70869a77919f2ed7e8e86b47a1ad9a105d1834d47700a3210ddeffa
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 33
      seed:
      - 2026
      - 2
      - 33
      benchmark_task: benchmark_tasks/tier2/task_033.yaml
      ground_truth: ground_truth/tier2/task_033.yaml
      plan: plans/tier2/task_033.plan.yaml
      sha256:
        benchmark_task: bd9d66516f2819b5a073ec6fde0ff3704fcddb6834d7858285151213dd03b703
        ground_truth: c48fda069f653620f2ab9b02009eee2d6ee24af068acccb67d997e34fff60b1c
        plan: 45bb42b5df56bf5220c39c98fdf01b18cf820e90b9959ede3e2364c1c4a8df5b
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 34
      seed:
      - 2026
      - 2
      - 34
      benchmark_task: benchmark_tasks/tier2/task_034.yaml
      ground_truth: ground_truth/tier2/task_034.yaml
      plan: plans/tier2/task_034.plan.yaml
      sha256:
        benchmark_task: 1ed71271c5b6f26a91aa018fc81cc9b6767395641108ffa8084080f79ef364f4
        ground_truth: 5f0a06ba70d33dfb3aa061a598f36d958680e8a2225a0949264c6b0c2c450091
        plan: dd0faee6fd502c581fe4865f3e5dd44f0f93f2fe7e2c48d08ae70b345847970c
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 35
      seed:
      - 2026
      - 2
      - 35
      benchmark_task: benchmark_tasks/tier2/task_035.yaml
      ground_truth: ground_truth/tier2/task_035.yaml
      plan: plans/tier2/task_035.plan.yaml
      sha256:
        benchmark_task: eec968cd6eabe626127bae9dc837f2531055ff31d1594bd37f5390519c41cada
        ground_truth: cff7b53736cef5bd30e96b0f32b4d47fb44403de0e5b6d6f1357cb788c6dff00
        plan: b3e8ecea7f1a02467964d6c3f99d46ffafe7cceaab2b341ccc4638763f46064f
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 36
      seed:
      - 2026
      - 2
      - 36
      benchmark_task: benchmark_tasks/tier2/task_036.yaml
      ground_truth: ground_truth/tier2/task_036.yaml
      plan: plans/tier2/task_036.plan.yaml
      sha256:
        benchmark_task: 44da5b20222240254a79879eb97d94afa1509d621ba42a45e32dc6b25ac64b00
        ground_truth: a83f705faf18dfed17f267389ce9d6ce5fc2e4f7ae911d058a8d178e4b059a2b
        plan: c148d804bf2babb8cf516b23f48674d45d4ed021ec7c23fba5da60f3820df4d8
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 37
      seed:
      - 2026
      - 2
      - 37
      benchmark_task: benchmark_tasks/tier2/task_037.yaml
      ground_truth: ground_truth/tier2/task_037.yaml
      plan: plans/tier2/task_037.plan.yaml
      sha256:
        benchmark_task: c443c1e293da9e5a08a21b8be945af44f5b7cc7f633305db1c9c1ccbf2e03bf3
        ground_truth: 7c63590d7e68897fd427279e65d1badfa90509e15ee27f5bb8a2357917a50bbf
        plan: 249b37f47d26c8182e4ed3208b5a025b71ca7da03ee37d776cda4ef1a8a03451
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 38
      seed:
      - 2026
      - 2
      - 38
      benchmark_task: benchmark_tasks/tier2/task_038.yaml
      ground_truth: ground_truth/tier2/task_038.yaml
      plan: plans/tier2/task_038.plan.yaml
      sha256:
        benchmark_task: e50b6224fc88e3b3e87e3cb3827898f7a17c7bac054ef904195fc80a190c6bc2
        ground_truth: d7699155f7b4c55f53958d4992dab734e2c9aa4854345d3ab5b683d04d9f0bb0
        plan: e2d7ad735cb216c6ab10b613a3967dc2654e852e064624c31f06dcf071960a36
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 39
      seed:
      - 2026
      - 2
      - 39
      benchmark_task: benchmark_tasks/tier2/task_039.yaml
      ground_truth: ground_truth/tier2/task_039.yaml
      plan: plans/tier2/task_039.plan.yaml
      sha256:
        benchmark_task: 3461fc9b089e6abb3588964ec05ea7861920373ce6fb1c565a9c9b4ec85809a5
        ground_truth: 9a1674aee9fdb17aa8551a6fe4c56f9e4ac1db5b27d8d8da770fa8cffe9c1312
        plan: aa63fd44cac2f6593c1d2890af7093c9751e3c318d1e486b403a61b4ee8435b1
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 40
      seed:
      - 2026
      - 2
      - 40
      benchmark_task: benchmark_tasks/tier2/task_040.yaml
      ground_truth: ground_truth/tier2/task_040.yaml
      plan: plans/tier2/task_040.plan.yaml
      sha256:
        benchmark_task: ec34ba5d826453b25f85bab381adb25d7201a505ec09be161867b91a04ee309c
        ground_truth: db3d58d852d7a1fb248dd0137738f0f32d9d038e4cf7f043b0dd7c1325c95e40
        plan: 40a87cd57b21f2e063aa56c0b7a9853f31bf9e8e1387aceae5ac94db45f6801e
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 41
      seed:
      - 2026
      - 2
      - 41
      benchmark_task: benchmark_tasks/tier2/task_041.yaml
      ground_truth: ground_truth/tier2/task_041.yaml
      plan: plans/tier2/task_041.plan.yaml
      sha256:
        benchmark_task: 4d165652a61ea51b37c9d947a826657b6e5744c175c2490ee6617e3a2589c9cd
        ground_truth: 976ac3c9a178c9e2d64457a37755c7aee71629361f7071ac88c3fcbb7de4475e
        plan: 76b8fe300d297a062e421cf5ac03970d183d145948cc564856e6ab0c45d83ec1
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 42
      seed:
      - 2026
      - 2
      - 42
      benchmark_task: benchmark_tasks/tier2/task_042.yaml
      ground_truth: ground_truth/tier2/task_042.yaml
      plan: plans/tier2/task_042.plan.yaml
      sha256:
        benchmark_task: 0e2d402c9f8f1af086417da8c8801b9ef282b2884d70cd75e3cc992349d48a14
        ground_truth: 517ed0d257142173561bcd828071c8915a702ec374ce19e19903188561e139d3
        plan: 4a03f90262c496e0747998a7690a33b1df587087915b8d45e64bd63e702b2ff2
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 43
      seed:
      - 2026
      - 2
      - 43
      benchmark_task: benchmark_tasks/tier2/task_043.yaml
      ground_truth: ground_truth/tier2/task_043.yaml
      plan: plans/tier2/task_043.plan.yaml
      sha256:
        benchmark_task: fe206f272a6bc26f265eea684437c512e6dbefc16ccdd416dc885578fe9a99e2
        ground_truth: e9cf74e1269db73983c6fd23862c6e44ab3e0605ec483ed71309ad70ca3c6942
        plan: a1733af38b11e6ad3afe80ffe41215ba3e8233323be58b5b0667d5303dbf3e7a
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 44
      seed:
      - 2026
      - 2
      - 44
      benchmark_task: benchmark_tasks/tier2/task_044.yaml
      ground_truth: ground_truth/tier2/task_044.yaml
      plan: plans/tier2/task_044.plan.yaml
      sha256:
        benchmark_task: 3e6bc2570900ec0df6ac4b10f595be8107556047f2dcfcaca5aff12b931decaf
        ground_truth: 1b52052d747f47484da4ad5b9985137c1043fc7cf2e2045005ee12a8705affde
        plan: 4ca8dc5d9d250fddb08e12962a96199df98037d3d4897bc9259ddcdfa5747dca
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 45
      seed:
      - 2026
      - 2
      - 45
      benchmark_task: benchmark_tasks/tier2/task_045.yaml
      ground_truth: ground_truth/tier2/task_045.yaml
      plan: plans/tier2/task_045.plan.yaml
      sha256:
        benchmark_task: 3e9425570772a0e069c580db1e2f5f10f96cb38fa4b4578fed3d3867334959c7
        ground_truth: ee5eb5d66b605e4f0d0f46e73b074b3c88249c50fe15f8ff7675b03537e68485
        plan: 13d3e15886f9314257ab43f247261b58c4483c4f93d64d092e2271c0b98a3471
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 46
      seed:
      - 2026
      - 2
      - 46
      benchmark_task: benchmark_tasks/tier2/task_046.yaml
      ground_truth: ground_truth/tier2/task_046.yaml
      plan: plans/tier2/task_046.plan.yaml
      sha256:
        benchmark_task: 843e8b6245993079062e8320ea1227b111c8b36655e994355b96e4d1aa5bcdf6
        ground_truth: 9fb60d16a2e29e2d97ba950529e593d3e97fdbbbe4c08b4c44ea86ad2b762ac5
        plan: ce0e7d3cf23d6ae9a1e9236f52d2835e278dcd96b534d2197069d6e2a9404bcc
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 47
      seed:
      - 2026
      - 2
      - 47
      benchmark_task: benchmark_tasks/tier2/task_047.yaml
      ground_truth: ground_truth/tier2/task_047.yaml
      plan: plans/tier2/task_047.plan.yaml
      sha256:
        benchmark_task: ef45a59b79b9598365bcd3fd168e1a22f1aae0f075b8be8b7ca1b90dba5e8c1e
        ground_truth: 9d4bae8f029afbe2ed43763643691c93a308304d40d96f9365b3587b38f573bd
        plan: f5a6b784e6be65b62ecc3501dcaecc3787c782adcf7fd4b9c1e6ef931503cecf
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 48
      seed:
      - 2026
      - 2
      - 48
      benchmark_task: benchmark_tasks/tier2/task_048.yaml
      ground_truth: ground_truth/tier2/task_048.yaml
      plan: plans/tier2/task_048.plan.yaml
      sha256:
        benchmark_task: c8313d88fba2f8a77b919d0ac045a6146d34a92191dec9096d30bbb1bcc66c49
        ground_truth: 42c1f0fdadd379bb809a0a430208993620eba61d51afd898d4359163b4603891
        plan: 6d65a170bb7454d92dfcef57e674afbc4465802434920fdb528e28aefdc2492b
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 49
      seed:
      - 2026
      - 2
      - 49
      benchmark_task: benchmark_tasks/tier2/task_049.yaml
      ground_truth: ground_truth/tier2/task_049.yaml
      plan: plans/tier2/task_049.plan.yaml
      sha256:
        benchmark_task: 8e6df9c4e3f3013ecd838aa02e96c3ef46f902d3e8b0d6a94c1bc3fa28bb4207
        ground_truth: 03b48962a49a0628bc32d1932eaef8a2584db5fe81a3e020a732f67615de6538
        plan: be3f06642b4d886d83f59d149ae8b9eaafbe37ded6e3cbbaba17bc192dfe9049
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 50
      seed:
      - 2026
      - 2
      - 50
      benchmark_task: benchmark_tasks/tier2/task_050.yaml
      ground_truth: ground_truth/tier2/task_050.yaml
      plan: plans/tier2/task_050.plan.yaml
      sha256:
        benchmark_task: 8222d8eeada82798f0ac976308565f76774fddca030c5f1439e2a9c0aae0a571
        ground_truth: 73e507fd0767f5683d90d2581922678f901fe2360fd0444238b90aaeedccd773
        plan: f2f0cf3ab40eddb6d187c2dbac0df10510aa006db15868bfd9ebb036faa8ca97
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 51
      seed:
      - 2026
      - 2
      - 51
      benchmark_task: benchmark_tasks/tier2/task_051.yaml
      ground_truth: ground_truth/tier2/task_051.yaml
      plan: plans/tier2/task_051.plan.yaml
      sha256:
        benchmark_task: 67364a27d69de776e9d5f71f6f10a8f08c2a17771c89754fe780cf3282e12a44
        ground_truth: 82098bda7eb664cd5f7f1167135fea6e35d9174af811b9cf7e1cf437d4f312fd
        plan: b65f7ec8f332d3c002aff0579dc70f3dc1eea49e842fe6e013ce2ddbe8355126
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 52
      seed:
      - 2026
      - 2
      - 52
      benchmark_task: benchmark_tasks/tier2/task_052.yaml
      ground_truth: ground_truth/tier2/task_052.yaml
      plan: plans/tier2/task_052.plan.yaml
      sha256:
        benchmark_task: d6a0cfa9cef5180ae82d77fd066eb62848a9f255495156d16bb9a883cdc062c0
        ground_truth: 81af03799aa09f52a605cde56cb0a651da93a1ccb7da46dcd3c240281fd8a81b
        plan: 023aab6519c330663cc1d381ec981c650a424b702b6b29232abb7cb7fdfd5ed2
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 53
      seed:
      - 2026
      - 2
      - 53
      benchmark_task: benchmark_tasks/tier2/task_053.yaml
      ground_truth: ground_truth/tier2/task_053.yaml
      plan: plans/tier2/task_053.plan.yaml
      sha256:
        benchmark_task: 526772237a35ada66620e20e237c70eac49db0f3e29d8770edcb7e212933964e
        ground_truth: 85f57ba35f6f28f832dbcd5b709c3fff97f1d260e8362656e05dfede98b35680
        plan: 6f9cafe0bb2b0e12d365af245f550c148f91a248dfad106f1110856415554e94
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 54
      seed:
      - 2026
      - 2
      - 54
      benchmark_task: benchmark_tasks/tier2/task_054.yaml
      ground_truth: ground_truth/tier2/task_054.yaml
      plan: plans/tier2/task_054.plan.yaml
      sha256:
        benchmark_task: af673d6c86ed11f1b956010ea6fa4e2395884da1cd4ca539bb10fac3b61c7ee2
        ground_truth: 775f18838e789a5f0bd403bba824f6b68e7d4f840061f9eef2de0c1a84c7a5ef
        plan: b1eefa065b228ee84a1f33e3e1436c4f08364173fac5bf7fd20ede44862fd830
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 55
      seed:
      - 2026
      - 2
      - 55
      benchmark_task: benchmark_tasks/tier2/task_055.yaml
      ground_truth: ground_truth/tier2/task_055.yaml
      plan: plans/tier2/task_055.plan.yaml
      sha256:
        benchmark_task: 4140760b19fe8b6f875b31bade07b7a8ae8a3dd77406a09cfd0e2dba3dc7b7e4
        ground_truth: f672673b84760a4aea4f2b7e6f480de8aa3cab1c4a1267b9282d4d055b7180ae
        plan: eb518d934947049085e18496663ea22f054463a089359d54d1e1735160715647
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 56
      seed:
      - 2026
      - 2
      - 56
      benchmark_task: benchmark_tasks/tier2/task_056.yaml
      ground_truth: ground_truth/tier2/task_056.yaml
      plan: plans/tier2/task_056.plan.yaml
      sha256:
        benchmark_task: 60bb81470185d4da4db01296a55b3c4c4ab7ce5b0670da786d2c64b25c217261
        ground_truth: 97f2c0413c31b66085d5e7b0b927e81beb39289dfc6e97f1a14a8da39ee09856
        plan: 965b59ee0167f3b88e72f44e6786ad75ef076664b43687fff6e92b3610d67fd3
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 57
      seed:
      - 2026
      - 2
      - 57
      benchmark_task: benchmark_tasks/tier2/task_057.yaml
      ground_truth: ground_truth/tier2/task_057.yaml
      plan: plans/tier2/task_057.plan.yaml
      sha256:
        benchmark_task: 610315b08437ad24b53060535001fa7d5c28a79a3db2946d4c8610b5314a6f14
        ground_truth: 273a690bdae9eb42d908a7040c55ea92ecbef54b3c3f00a71acbc5652f1c4d80
        plan: feeb66b1aa0c6b6fdb58c6faf7b135a5492791cb928da73b0f63b05275eead47
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 58
      seed:
      - 2026
      - 2
      - 58
      benchmark_task: benchmark_tasks/tier2/task_058.yaml
      ground_truth: ground_truth/tier2/task_058.yaml
      plan: plans/tier2/task_058.plan.yaml
      sha256:
        benchmark_task: dc165e169fc8e4a620cc4fb85e020d5017586b1db2e6d46d60f8b4040eb67fd9
        ground_truth: c7e176d4f98b51316f2c153993fb011c50ddd09d151b2d834fea0c5440983d4f
        plan: 04ffdc992efef499158aca1b3920c19b9040f65d918f3a80cf15f10a610157a3
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 59
      seed:
      - 2026
      - 2
      - 59
      benchmark_task: benchmark_tasks/tier2/task_059.yaml
      ground_truth: ground_truth/tier2/task_059.yaml
      plan: plans/tier2/task_059.plan.yaml
      sha256:
        benchmark_task: ea6e8233130c717cdc67e2a84abb24d4573f181952a37e2339741db54670355a
        ground_truth: 2b0587255d0dba5cd5c25c65c0014fa17412fb9800fd02d36409cf363b3d6e83
        plan: 3f43466d5e01a7026ad0cc6b479be36d8b58f303447414b9a6c337d9b037816d
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 60
      seed:
      - 2026
      - 2
      - 60
      benchmark_task: benchmark_tasks/tier2/task_060.yaml
      ground_truth: ground_truth/tier2/task_060.yaml
      plan: plans/tier2/task_060.plan.yaml
      sha256:
        benchmark_task: 3423de76dd6e850c58fff23516b91381bdd3607b01e893279924ac1d61682e96
        ground_truth: 45771baa3823c8ccdea8b13b7dd860bfacd534203179d9b6d839af0c338af804
        plan: cd8c407fb83edefc2727b35942500593045b42c0ed6d4a00e3fcc461a60671cf
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 61
      seed:
      - 2026
      - 2
      - 61
      benchmark_task: benchmark_tasks/tier2/task_061.yaml
      ground_truth: ground_truth/tier2/task_061.yaml
      plan: plans/tier2/task_061.plan.yaml
      sha256:
        benchmark_task: 7659b3c362cf1a1d6b421783ff807cd63af80921e8dfa7c51207622610275ede
        ground_truth: e924d114aadd2aaa0068e3b2b7390e626b1a3e29db5c971f9215723b9d5eb207
        plan: f2c2cde4a90b205cd5c19ec386d5414263f080a06b247c3a008f26249dba3031
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 62
      seed:
      - 2026
      - 2
      - 62
      benchmark_task: benchmark_tasks/tier2/task_062.yaml
      ground_truth: ground_truth/tier2/task_062.yaml
      plan: plans/tier2/task_062.plan.yaml
      sha256:
        benchmark_task: 62c7841891e19ea6aee2057e9a3ae8e6351a6167cf39a399f7aae7676c492625
        ground_truth: 48f48cdd1e3c08aa3b778bdac7ed4268af008f2f303c3b53f1c1f5335573d7a8
        plan: 654cec7afbb25a41a9405015cb0c573e23d361592f52c68dafa0dd3cd39e9491
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 63
      seed:
      - 2026
      - 2
      - 63
      benchmark_task: benchmark_tasks/tier2/task_063.yaml
      ground_truth: ground_truth/tier2/task_063.yaml
      plan: plans/tier2/task_063.plan.yaml
      sha256:
        benchmark_task: b18693e3f125ad9c063189b17215954c26226674fe7d47498e0ccc7607a58bd8
        ground_truth: 7ab180030aaf36a10032e73e32a2454d3530a2916cf353b6738d71d7b098526d
        plan: 639ded500ec3323a803a85f9e37af11651c9b7d14d2ea2ce8e40d356dcc0d0a4
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 64
      seed:
      - 2026
      - 2
      - 64
      benchmark_task: benchmark_tasks/tier2/task_064.yaml
      ground_truth: ground_truth/tier2/task_064.yaml
      plan: plans/tier2/task_064.plan.yaml
      sha256:
        benchmark_task: 0924e96ca45ea585b2cfb8fcbe8794d72fe0c1312e1e6f8c57c8c8e12eeaa732
        ground_truth: f3f6c5025735b2579e27355834031390c9c77006cb7c00ec1fea00cb48f5c72a
        plan: 8bd9b2371814a858027536d81a69651d04888035651bb066f24778d30fadcf5d
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 65
      seed:
      - 2026
      - 2
      - 65
      benchmark_task: benchmark_tasks/tier2/task_065.yaml
      ground_truth: ground_truth/tier2/task_065.yaml
      plan: plans/tier2/task_065.plan.yaml
      sha256:
        benchmark_task: a3e0ecf13f95c0b1b9b505d529aedc0082aae6a68b0cefc25e3823b391c29dff
        ground_truth: 2592a2581d323582afd2176a851197b7769078845364960286037c6d4908e4c5
        plan: 876456ff8c81941ae70293474f17d61847252691fc390513b2a8bfd17bbf5d27
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 66
      seed:
      - 2026
      - 2
      - 66
      benchmark_task: benchmark_tasks/tier2/task_066.yaml
      ground_truth: ground_truth/tier2/task_066.yaml
      plan: plans/tier2/task_066.plan.yaml
      sha256:
        benchmark_task: 07dbefbf94d530f94dd3e374599f1fa05e8cdd38087fddc73263ed29b0b2b332
        ground_truth: 51fd790b6456cf98c8f0ca8c6d9e4cda86b482427cfdd2d8e970fe5d07c194e5
        plan: ebbf88869cf5eb722705d885a2be3c30ed674472d72ac19c4291e378396f15a2
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 67
      seed:
      - 2026
      - 2
      - 67
      benchmark_task: benchmark_tasks/tier2/task_067.yaml
      ground_truth: ground_truth/tier2/task_067.yaml
      plan: plans/tier2/task_067.plan.yaml
      sha256:
        benchmark_task: ca182d56b2fc0c023e89c04ee99d082e50447c4010713f3ae7f55dcb924436f3
        ground_truth: 89817b609f4b8f0eda5446bfd639e98eec988b4c80d5a74320602f4a61884a8d
        plan: 4a268f0d771ae82a68b9cd3ceaf6620962ec68a966cb94b79c4f9a8699012df3
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 68
      seed:
      - 2026
      - 2
      - 68
      benchmark_task: benchmark_tasks/tier2/task_068.yaml
      ground_truth: ground_truth/tier2/task_068.yaml
      plan: plans/tier2/task_068.plan.yaml
      sha256:
        benchmark_task: 0a667c0fceec1de3860936c282dab00fd0baceca0b49291a903138a9af481705
        ground_truth: 1a67e6b63a307390ba0d4e2c907c563da9f960d801b8f8d91b2e43a03cc8c0fb
        plan: 485110aa99a9abee8b5f0458ce3dff02ffcc2548afa7ad2177cf613e502f0bc0
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 69
      seed:
      - 2026
      - 2
      - 69
      benchmark_task: benchmark_tasks/tier2/task_069.yaml
      ground_truth: ground_truth/tier2/task_069.yaml
      plan: plans/tier2/task_069.plan.yaml
      sha256:
        benchmark_task: d7018127443ab512d74394c97351a51a66f57d3c33a5e784e1276505a79ea539
        ground_truth: 825ef16be899e36e6e2ad67b533da249fc40b07625079b0e476072a1fbaea10c
        plan: 71c7b83657040cea15afa94772f6f48693538bbc0efed2e042da74885cabfa7e
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 70
      seed:
      - 2026
      - 2
      - 70
      benchmark_task: benchmark_tasks/tier2/task_070.yaml
      ground_truth: ground_truth/tier2/task_070.yaml
      plan: plans/tier2/task_070.plan.yaml
      sha256:
        benchmark_task: 13c59b8ad1b3b39cfc06086705b28cff0d49a2d91dd661495a993eba78e26d1c
        ground_truth: c254fa63e2db4e70a0e585654420e37bd464791c3bc860295b602f3ceebdb6d7
        plan: 5d2787a79bbfadb8a21688c38bbdb005b7ab4816f1af0b83efbc4bc3f0cec0d3
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 71
      seed:
      - 2026
      - 2
      - 71
      benchmark_task: benchmark_tasks/tier2/task_071.yaml
      ground_truth: ground_truth/tier2/task_071.yaml
      plan: plans/tier2/task_071.plan.yaml
      sha256:
        benchmark_task: 6d812f95c0dbaeb611167256801cde220f10748687b16a25905c06cf54b204df
        ground_truth: 8f4e9acf146e67e9867dddba87ef81bb6397dae82f46338fcb5d6a7e3f2e1770
        plan: 6917d2c57afffa706c9f98d3b87a6fad1eef89523c286344f057e54c234a5539
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 72
      seed:
      - 2026
      - 2
      - 72
      benchmark_task: benchmark_tasks/tier2/task_072.yaml
      ground_truth: ground_truth/tier2/task_072.yaml
      plan: plans/tier2/task_072.plan.yaml
      sha256:
        benchmark_task: d27a456880e2378d8e680dd7d6b57eaecb75648fc9bb534d2dfd1eb8df1dc993
        ground_truth: 945b970c624142ca08b8a1c120ef96d898d5f04041fbe9b5a787e587701ed079
        plan: 020b356150f1a616011aabf930c7b893e336434c6c428280c951ca2477ffdf7b
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 73
      seed:
      - 2026
      - 2
      - 73
      benchmark_task: benchmark_tasks/tier2/task_073.yaml
      ground_truth: ground_truth/tier2/task_073.yaml
      plan: plans/tier2/task_073.plan.yaml
      sha256:
        benchmark_task: 6d489a3600d3a7bc0f555c0fd2c042a143f4b714bbef831f2dededb57a981459
        ground_truth: bab649fd5e61de67d8c8404359c5549baaad07020c280717bf9046b8200789a0
        plan: 6d27c3083f2486f0307344040f1af26f742769ecaf04d3b4fbe23c1cdd5c853b
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 74
      seed:
      - 2026
      - 2
      - 74
      benchmark_task: benchmark_tasks/tier2/task_074.yaml
      ground_truth: ground_truth/tier2/task_074.yaml
      plan: plans/tier2/task_074.plan.yaml
      sha256:
        benchmark_task: f027afa760b407c49bd8f7d87ddae815c42f42937a75b3717cf688b155afd381
        ground_truth: 38cd2da799b0904ea922cf8a5924482d7b638b57604c0eda362c319b27212117
        plan: cd9980fbb8496ce11e5bcaef95b0580eadc172b338d454546c7810659ffbe8e8
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 75
      seed:
      - 2026
      - 2
      - 75
      benchmark_task: benchmark_tasks/tier2/task_075.yaml
      ground_truth: ground_truth/tier2/task_075.yaml
      plan: plans/tier2/task_075.plan.yaml
      sha256:
        benchmark_task: a8977bc24e22fd1f8ea4aa1b0b55def06b68f1eeae27006a93b0104d143f313e
        ground_truth: e8500a456485f70e92ab5c488fc791f0c9d49950f6e90bad89dcf4c38390d934
        plan: 5e7f5e9b546d56b8d2accaf44a7b017e8bf17955ab155e69a1cfc4d6a65ef20b
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 76
      seed:
      - 2026
      - 2
      - 76
      benchmark_task: benchmark_tasks/tier2/task_076.yaml
      ground_truth: ground_truth/tier2/task_076.yaml
      plan: plans/tier2/task_076.plan.yaml
      sha256:
        benchmark_task: 3e2ac484d1c9a0e5facbab1bc77177c5b61f82399b602eb3b5e5c41fbf22918d
        ground_truth: 25820fbd5e80a318b25d4a11613358962f46cf62af82c937a1b57bb83a9eb631
        plan: 4a84fc74417832d7dbf8c1e18c694b77b4f5ec01e7d6c501337493d1d567cdf2
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 77
      seed:
      - 2026
      - 2
      - 77
      benchmark_task: benchmark_tasks/tier2/task_077.yaml
      ground_truth: ground_truth/tier2/task_077.yaml
      plan: plans/tier2/task_077.plan.yaml
      sha256:
        benchmark_task: 11c5b48e0348e9a0a9350d36cf011e3e6587c0d6c5067e3038bef1b6753ddbda
        ground_truth: d8a06159614a0b8c745d2f8a18a8fbabf904d2ce7419afd7cf9891b6945c458a
        plan: 2dc54e555075750819ab99dfa92e0968e13385b36ff91350cccd439e3be271bb
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 78
      seed:
      - 2026
      - 2
      - 78
      benchmark_task: benchmark_tasks/tier2/task_078.yaml
      ground_truth: ground_truth/tier2/task_078.yaml
      plan: plans/tier2/task_078.plan.yaml
      sha256:
        benchmark_task: 2934e478ee5ba12c04523d257d4b1b28498a7a5849f42240c602ddf388cf1cfc
        ground_truth: c8ae08fa694a2216c44bf7e7fb8b2db9455773b2d7144ebc6a8a4942434530bf
        plan: a752f8ae645154faca6782f135fd5ae29edd9fa92f175a3c2363d9b348eb0352
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 79
      seed:
      - 2026
      - 2
      - 79
      benchmark_task: benchmark_tasks/tier2/task_079.yaml
      ground_truth: ground_truth/tier2/task_079.yaml
      plan: plans/tier2/task_079.plan.yaml
      sha256:
        benchmark_task: 376fc863618197cee4f7b1d2f300b9ed512e054d9d2f5a8779ba470d8435d73a
        ground_truth: 9cce19bce145ae8da668b4f757abf9a325dc9ef49dae411100b8e8dd65795e01
        plan: 977044d09109b3664f77afd3c46237c33e6ca1f70788c7202bdad7f917ff26bf
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 80
      seed:
      - 2026
      - 2
      - 80
      benchmark_task: benchmark_tasks/tier2/task_080.yaml
      ground_truth: ground_truth/tier2/task_080.yaml
      plan: plans/tier2/task_080.plan.yaml
      sha256:
        benchmark_task: 60b55951d824ab093ff774f24e63169d1068658589558cadae83c051d0718ae8
        ground_truth: 1f91a1290a1ebd3d7a9a070ff44e1dbef266359d2ebe3c39cd1a259757bfa88f
        plan: 0121b653917b8246ee94232949fe7cac32a9bfa41b496d6190deeb2d2ee92852
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 81
      seed:
      - 2026
      - 2
      - 81
      benchmark_task: benchmark_tasks/tier2/task_081.yaml
      ground_truth: ground_truth/tier2/task_081.yaml
      plan: plans/tier2/task_081.plan.yaml
      sha256:
        benchmark_task: 1a61e8e1041c3f84cd01dc0ab992a0d5fae1cb2702410bec12b76657947ce5e4
        ground_truth: 31d3c1612a01fbd56489a81e41a8c0def82a9f9b9f8a01a524232ca73a9b7548
        plan: 03806b0dfde8655fc8ed5e88a72cf3198228fb6de459a4a4c1d33082fd3c9812
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 82
      seed:
      - 2026
      - 2
      - 82
      benchmark_task: benchmark_tasks/tier2/task_082.yaml
      ground_truth: ground_truth/tier2/task_082.yaml
      plan: plans/tier2/task_082.plan.yaml
      sha256:
        benchmark_task: da7c85e636820c07912806479e09bd89996c7b19cdbe1d6e57eb7133d5b855f1
        ground_truth: 7523b7344ff1566ad14d14c41c427f255ada3c875fc49f94a48a5dd7e603ccdf
        plan: d566791d2e82158a0224135fa8af0e3e92ef240bd4a295e5c5ef4ccfce9742fc
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 83
      seed:
      - 2026
      - 2
      - 83
      benchmark_task: benchmark_tasks/tier2/task_083.yaml
      ground_truth: ground_truth/tier2/task_083.yaml
      plan: plans/tier2/task_083.plan.yaml
      sha256:
        benchmark_task: 6abad6cc235bbb3e057c89b7ec6c4552624aea835d1d067d468c5822d75caa8d
        ground_truth: 8eec8b21ea8a711950a82f4749633ea3c7ee18191a9114573c77c1cc53ed9eea
        plan: afc2928e87be39feb60bfb8510e8b340abda2bb2658910e014e3aed82ad29565
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 84
      seed:
      - 2026
      - 2
      - 84
      benchmark_task: benchmark_tasks/tier2/task_084.yaml
      ground_truth: ground_truth/tier2/task_084.yaml
      plan: plans/tier2/task_084.plan.yaml
      sha256:
        benchmark_task: b22b0a61faef1f2fda60a4903c1d8ccfe0bce409bd0e7155c316fed81e796395
        ground_truth: 238ccacb0ba9cda44be78883c12c40b4c9e23b0c84078a062d78b8c71c963cd9
        plan: 200d949cea37f6df33e52eec3d0acb6a31d9a27c7e0cbf7cbed262da10cf8d0a
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 85
      seed:
      - 2026
      - 2
      - 85
      benchmark_task: benchmark_tasks/tier2/task_085.yaml
      ground_truth: ground_truth/tier2/task_085.yaml
      plan: plans/tier2/task_085.plan.yaml
      sha256:
        benchmark_task: 2d64e0512a094dcea20449fc17abe4ab1a700cc80c226937915e377213a61e9b
        ground_truth: be2bea8f9260b6b3ff86d93925ee35466b5111c48925c2eccf372b92188f8e1d
        plan: 0a4680db50796af8bf8b1bad4fbc53fba9d360cd04063c530bf1402a32dae4df
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 86
      seed:
      - 2026
      - 2
      - 86
      benchmark_task: benchmark_tasks/tier2/task_086.yaml
      ground_truth: ground_truth/tier2/task_086.yaml
      plan: plans/tier2/task_086.plan.yaml
      sha256:
        benchmark_task: f75706d188d1b746505ea9d8e22a6f6e3ac5ccf69bc01c6587d749d8898cb518
        ground_truth: 70d3a32b3e56ee500e5abeed9963da26e927db31fec8882d3527d24b4a4381bb
        plan: b65c77ffb2c02de60fea4c36ce230619fe8b2d6f1133dd31f10bcd55f9a5e321
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 87
      seed:
      - 2026
      - 2
      - 87
      benchmark_task: benchmark_tasks/tier2/task_087.yaml
      ground_truth: ground_truth/tier2/task_087.yaml
      plan: plans/tier2/task_087.plan.yaml
      sha256:
        benchmark_task: e6458a0e7e0c016e7a9ca31964fd9087f570183ff2c6b439f6334477d37228dd
        ground_truth: b0649ab5d880f4c5e8ad47e3c11464d0825a53c532d27e34f759c28a3eeb7dbe
        plan: b021ee409af9bd0773bc347721b1502a56c388eaefcfc481a7bf8202eb65ad6c
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 88
      seed:
      - 2026
      - 2
      - 88
      benchmark_task: benchmark_tasks/tier2/task_088.yaml
      ground_truth: ground_truth/tier2/task_088.yaml
      plan: plans/tier2/task_088.plan.yaml
      sha256:
        benchmark_task: 42e018d513c856a32eda6488ef2a5312b70a38c770dc86f46e5071f1a628a399
        ground_truth: 122671505d262f9c9315427467a317e53efb9b9d6e7744fe39ce9858b7da8efc
        plan: 2de40c4510111adeffec2f778a31986c7fdf3b599e7a8eb4e46611bac728183a
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 89
      seed:
      - 2026
      - 2
      - 89
      benchmark_task: benchmark_tasks/tier2/task_089.yaml
      ground_truth: ground_truth/tier2/task_089.yaml
      plan: plans/tier2/task_089.plan.yaml
      sha256:
        benchmark_task: 007270ae3d1a24154a7b871abd433cd7438fc715a640b439ed1552cd34b3ebf8
        ground_truth: eaf4b81d923e0fb8fdfa594a8f69c61f92157f8211756468924d129970cf8129
        plan: b4a531f40ea93d2de4393e24553a175a3e4bf65f117d265788e9feac98af53a0
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 90
      seed:
      - 2026
      - 2
      - 90
      benchmark_task: benchmark_tasks/tier2/task_090.yaml
      ground_truth: ground_truth/tier2/task_090.yaml
      plan: plans/tier2/task_090.plan.yaml
      sha256:
        benchmark_task: cc0b228603b310b1f08fdfa7292a93a794c3ca2a565c47dab65bcb727c0a3412
        ground_truth: 7bb117bde18c52c14323198fc048e9bad6514761b9262dfbcf04c8e13fa62746
        plan: a0c5d3183b2ab5723a4091770bd262cee0af41e3ab4fe4fb53046ed9e27eb1a2
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 91
      seed:
      - 2026
      - 2
      - 91
      benchmark_task: benchmark_tasks/tier2/task_091.yaml
      ground_truth: ground_truth/tier2/task_091.yaml
      plan: plans/tier2/task_091.plan.yaml
      sha256:
        benchmark_task: 04d515cef1ca219e93b70407c9d84e4387d5f423fdc11fec2807b2a055b4efeb
        ground_truth: 5afa89aa144b06e337a86cecb4d818774cef572cf981a3286127246b59c0db2a
        plan: d301ffa37f4466c07f9b5e3527d030b6cdd2f95b3749470ca149ba017b223987
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 92
      seed:
      - 2026
      - 2
      - 92
      benchmark_task: benchmark_tasks/tier2/task_092.yaml
      ground_truth: ground_truth/tier2/task_092.yaml
      plan: plans/tier2/task_092.plan.yaml
      sha256:
        benchmark_task: 7f2f5779fc38f4011197b6627694af484a6574ccb657cf803622af37a10d4890
        ground_truth: a716f6be9cbc4423c9b76dcf8663a781c1c7cedc6b8daf59b8894c185dfd9b3b
        plan: cb3c9f260d19a3e379141f85fc3e140322f26edee70dbc5cfc8956e7e7b48a58
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 93
      seed:
      - 2026
      - 2
      - 93
      benchmark_task: benchmark_tasks/tier2/task_093.yaml
      ground_truth: ground_truth/tier2/task_093.yaml
      plan: plans/tier2/task_093.plan.yaml
      sha256:
        benchmark_task: 9234d55d62d4e736f4949fdc0419c86b2aaa9a15a59df7f75a5110ded7ebce77
        ground_truth: c1cc8cfea6c234f48b1ab282cfbbff18b689466adef87320021f38fb3d084374
        plan: 2defda54268146b5bc985d8ad64d4fc12c41718922ae907ad946df899e9df789
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 94
      seed:
      - 2026
      - 2
      - 94
      benchmark_task: benchmark_tasks/tier2/task_094.yaml
      ground_truth: ground_truth/tier2/task_094.yaml
      plan: plans/tier2/task_094.plan.yaml
      sha256:
        benchmark_task: 117cc0058b56cd70a5d9a9a7d9d9d57fab01244ac66495d3c93476f40bd249d8
        ground_truth: 2de903b74b6b51d7be428548a2c0440ba637d51b20b322bb456dba5bcfa60b88
        plan: e8f91f74e76b3db5ea82d133e893456a0bb48402322598dc1ac44181f8e719ec
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 95
      seed:
      - 2026
      - 2
      - 95
      benchmark_task: benchmark_tasks/tier2/task_095.yaml
      ground_truth: ground_truth/tier2/task_095.yaml
      plan: plans/tier2/task_095.plan.yaml
      sha256:
        benchmark_task: 346fb73f48844852de07394a72a67efb0c70e78e36deeb4523e215605edf166b
        ground_truth: abfb6839c704fe2605837eec8f4b3aa08bf2419095936c385b763998592f3310
        plan: 6eec11d0a69da27e8aabda6bef02f21225348edfb8de208c5d41f883740cabe0
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 96
      seed:
      - 2026
      - 2
      - 96
      benchmark_task: benchmark_tasks/tier2/task_096.yaml
      ground_truth: ground_truth/tier2/task_096.yaml
      plan: plans/tier2/task_096.plan.yaml
      sha256:
        benchmark_task: 7e0e85527988e818ddebcbe3ffed6f042ad867a5e7ee86db7d3caa25646d6e3c
        ground_truth: 3373e654e3c526f6884769b683bf0e2c70425aa98d15f37c20c1bca1b95107eb
        plan: 436af4093c185b5d4d5919d5cd369d0cded55200e4f17ef5d01056eba1483469
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 97
      seed:
      - 2026
      - 2
      - 97
      benchmark_task: benchmark_tasks/tier2/task_097.yaml
      ground_truth: ground_truth/tier2/task_097.yaml
      plan: plans/tier2/task_097.plan.yaml
      sha256:
        benchmark_task: 072bfacdd082357a6df97138becc0a5d8889b58458aaf8da3e496c974c22f317
        ground_truth: fc1ff087fe436049866b785cc8cfc3a12a6d1ead50636d270daea2f6a9b07356
        plan: bd456c307f38e58fc3c8757df7c10cd3008e37d5f8ba4471cfc882b2312e2f7a
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 98
      seed:
      - 2026
      - 2
      - 98
      benchmark_task: benchmark_tasks/tier2/task_098.yaml
      ground_truth: ground_truth/tier2/task_098.yaml
      plan: plans/tier2/task_098.plan.yaml
      sha256:
        benchmark_task: 6e24d013a550a7791d55f6edd3cd766ad31b08f4dcb84f2d4d5d0b295cdffcd1
        ground_truth: 01bea0b962bf578cb09589693ce4c2b982156e96029ee2bf0ada68fee115217d
        plan: eeb3a55e30214097661f34485747f1796c292bbc4edc3acc1ab1914877e89f8a
      bricks: 3
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 3
        states_explored: 3
    - index: 99
      seed:
      - 2026
      - 2
      - 99
      benchmark_task: benchmark_tasks/tier2/task_099.yaml
      ground_truth: ground_truth/tier2/task_099.yaml
      plan: plans/tier2/task_099.plan.yaml
      sha256:
        benchmark_task: 6cc49ef7de91676b766d7c5fc49ca6d4813928e617e8b55a9f2be96c6dc7769a
        ground_truth: 42ada0cfa55421d61592c3f77c81ad42bdc72a52d642d2a8c2db02d7c71dd1a0
        plan: 619f85c78b963d3c29ddd8af0069c70199aebb2b38ca24cf4b38839929d09e24
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
    - index: 100
      seed:
      - 2026
      - 2
      - 100
      benchmark_task: benchmark_tasks/tier2/task_100.yaml
      ground_truth: ground_truth/tier2/task_100.yaml
      plan: plans/tier2/task_100.plan.yaml
      sha256:
        benchmark_task: 8318eac9a0054f8a9163ba28854e34e612c371762ddd34b7dab06326d3eb93e5
        ground_truth: 069c4856ae00f83e253d4b447973db37b4d641db5e1087acd2fb36ed3ca3c1fe
        plan: bd00e87551be5055facc55265a4d28dea8e3af6fb466c1d33ade541169054ae1
      bricks: 2
      distractors: 0
      attempts: 1
      orders: 1
      certificate:
        status: certified
        press_model: supported
        steps: 2
        states_explored: 2
  tier3:
    command: wbm-gen generate --tier 3 -n 100 --seed 2026
    tier: 3
    seed: 2026
    start: 1
    n: 100
    options:
      layout: release
      initial_yaw: zero
      distractors: 0
      press_model: null
      max_attempts: 2000
    workspace_profile:
      name: workbenchmark-release
      sha256: bafa6e21671172d7dae8c6184db31115ef0df49b5b39c9c3da94725dfca0a5bf
    tier_profile:
      name: released
      sha256: 252f367acaf5df71ab2a05c31b28587031d96dcd3fedea5e468fe37bfe6a6679
    status: complete
    completed: 100
    tasks:
    - index: 1
      seed:
      - 2026
      - 3
      - 1
      benchmark_task: benchmark_tasks/tier3/task_001.yaml
      ground_truth: ground_truth/tier3/task_001.yaml
      plan: plans/tier3/task_001.plan.yaml
      sha256:
        benchmark_task: a7b274afbb77bd38d3cfac6542c2d6b54ef6f194677d5fca7b821d3e93658013
        ground_truth: 02c8c44d210f182267654dadce25892f9a3d21323f5b0168480a3c6a333f01a2
        plan: a7d9d285875d3855de45675a33efe5742640cae7011a2861b4435c892790d0e8
      bricks: 4
      distractors: 0
      attempts: 10
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 2
      seed:
      - 2026
      - 3
      - 2
      benchmark_task: benchmark_tasks/tier3/task_002.yaml
      ground_truth: ground_truth/tier3/task_002.yaml
      plan: plans/tier3/task_002.plan.yaml
      sha256:
        benchmark_task: 899e065bf9f3305835fc2b677309909da6c2dde4ec6178b784fd619b42e1db17
        ground_truth: 4897c82abe1e5a248b197058081e715fd1b44fd89d7db900a1775db06f0351d6
        plan: 79b8a15adab9fbbaace739638d544c2058750e7d8697ed3788309d9a7e927ee8
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 32
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 3
      seed:
      - 2026
      - 3
      - 3
      benchmark_task: benchmark_tasks/tier3/task_003.yaml
      ground_truth: ground_truth/tier3/task_003.yaml
      plan: plans/tier3/task_003.plan.yaml
      sha256:
        benchmark_task: c094ceb94dedc50c1f68de58e156d49f2674e66f3ba46d6de0039cf8f38302aa
        ground_truth: c37e0f8c3b1179a1173d3484f4dd4a18a77a94c1a521d550b521c51f4305d697
        plan: 3b04baaef782479f3acf754e1fce58128111bd7bd3b79e9f2fd1ea752b890312
      bricks: 4
      distractors: 0
      attempts: 2
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 4
      seed:
      - 2026
      - 3
      - 4
      benchmark_task: benchmark_tasks/tier3/task_004.yaml
      ground_truth: ground_truth/tier3/task_004.yaml
      plan: plans/tier3/task_004.plan.yaml
      sha256:
        benchmark_task: a53cc95d286ef42e9328c7c53dc4c0ab96ddbfdff12aa0daa20ca228257ad5cf
        ground_truth: 724718d053d165813c6a24e57b1eddefeabea050299b0e8160e5fffe1e045508
        plan: 9a2aec79c933d98f2287759452a7c0eec2f783f171f7008ef06c893cba14bedc
      bricks: 4
      distractors: 0
      attempts: 5
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 5
      seed:
      - 2026
      - 3
      - 5
      benchmark_task: benchmark_tasks/tier3/task_005.yaml
      ground_truth: ground_truth/tier3/task_005.yaml
      plan: plans/tier3/task_005.plan.yaml
      sha256:
        benchmark_task: 2c5fbe42b638c037b6c54e9e92834ee0f9d831b66d449bdde8f618f742459d2c
        ground_truth: c653f7b04ca615491009f372b7d9cae56abe5eb6789bd5399ac32f880676c199
        plan: 25967d5ebd85ac8783eedea9e7bc7da7a9fef607a56a54436c6479dcc4123dec
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 50
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 6
      seed:
      - 2026
      - 3
      - 6
      benchmark_task: benchmark_tasks/tier3/task_006.yaml
      ground_truth: ground_truth/tier3/task_006.yaml
      plan: plans/tier3/task_006.plan.yaml
      sha256:
        benchmark_task: 3b091ada00f9d3b07ce5eadeef1f679f908a9aa76ed488c1f4cbcc7fbbe30f70
        ground_truth: 08f9ea3e98288b3b9beb519195ba0c9eabc800e0f07f3f2a971270d9ab1cc998
        plan: 62dfa4d28262bc79c34d839a0e8023b220ee3412093b8fe74efef1ece711ce29
      bricks: 8
      distractors: 0
      attempts: 6
      orders: 70
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 9
    - index: 7
      seed:
      - 2026
      - 3
      - 7
      benchmark_task: benchmark_tasks/tier3/task_007.yaml
      ground_truth: ground_truth/tier3/task_007.yaml
      plan: plans/tier3/task_007.plan.yaml
      sha256:
        benchmark_task: 60dfac3621dc08e660f5a6c6085b2eefa404d7bcc3211352b5528e9ca1f5afe6
        ground_truth: f1edf328815495a7742185eb9a955a48d825915661bc5589ebfac865fcdbd366
        plan: f8d1de40d1ba09005548b56f2c12d215d25876d0fb7d4b85b09ec3fa9244a53e
      bricks: 9
      distractors: 0
      attempts: 7
      orders: 168
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 8
      seed:
      - 2026
      - 3
      - 8
      benchmark_task: benchmark_tasks/tier3/task_008.yaml
      ground_truth: ground_truth/tier3/task_008.yaml
      plan: plans/tier3/task_008.plan.yaml
      sha256:
        benchmark_task: e052584a17ac2158a187904368ffb0f623687e17119489585b7d6bb0839799d8
        ground_truth: 2218fcafdee7a27dc281f2ae60ff2f8e70502a7d8e890df74fe5004c05a633d2
        plan: 49032e0055cec783bffc19d704c886c952be70db1b28dcec37650f4b49700ce5
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 282
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 9
    - index: 9
      seed:
      - 2026
      - 3
      - 9
      benchmark_task: benchmark_tasks/tier3/task_009.yaml
      ground_truth: ground_truth/tier3/task_009.yaml
      plan: plans/tier3/task_009.plan.yaml
      sha256:
        benchmark_task: 87fb30a22d79496f773124ac010ac669976738744aeaa0bb6f8243bbbaccb97d
        ground_truth: f57de3f12787fab6e92bfb411dd71d086801adcf7c71e75a031b1c357a974f5c
        plan: 282bf3d100d4ebb5bd319a7be72698a149d5479d536dfbe0a30063f73bff9535
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 14
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 10
      seed:
      - 2026
      - 3
      - 10
      benchmark_task: benchmark_tasks/tier3/task_010.yaml
      ground_truth: ground_truth/tier3/task_010.yaml
      plan: plans/tier3/task_010.plan.yaml
      sha256:
        benchmark_task: 22b55942dacca02b872e6ed6ea41113d3876034a8d3c08c5d7b538800bc4c2e5
        ground_truth: bcb44c55359a643754808b3acb9a06ae30fa6c1b37a40973527c1714958fa385
        plan: 332129956e1370f9f229a9ce7a5e6e62f5643fd379e68eb9ca8f5f4e5f41bd79
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 10
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 11
      seed:
      - 2026
      - 3
      - 11
      benchmark_task: benchmark_tasks/tier3/task_011.yaml
      ground_truth: ground_truth/tier3/task_011.yaml
      plan: plans/tier3/task_011.plan.yaml
      sha256:
        benchmark_task: bdf6d8e3fe33cdfd54fefb9d9bf66ba7a4d0cee49c4578480f123e8651f9ad1b
        ground_truth: 459971a0788bf3bf7395e51da6b1df066ac4a30f94c49eb565a3d1e2a2610286
        plan: 267a76af531668a0649d706358ef417d8678d3fe1cedc5341644cd803d9ce401
      bricks: 11
      distractors: 0
      attempts: 9
      orders: 247
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 12
      seed:
      - 2026
      - 3
      - 12
      benchmark_task: benchmark_tasks/tier3/task_012.yaml
      ground_truth: ground_truth/tier3/task_012.yaml
      plan: plans/tier3/task_012.plan.yaml
      sha256:
        benchmark_task: 0a5531d45ee6c99b99e22abb6d037c30dd7a014aab6c7bad9b5b36991f7b16d7
        ground_truth: 9af0627e6b13e8757a86dccfdef154200dd2f505870c8249cdb2f9ab383ab681
        plan: c9e9fd2af11d418051704f77471066bca95306925b38ff3173729b4017835caa
      bricks: 7
      distractors: 0
      attempts: 10
      orders: 14
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 13
      seed:
      - 2026
      - 3
      - 13
      benchmark_task: benchmark_tasks/tier3/task_013.yaml
      ground_truth: ground_truth/tier3/task_013.yaml
      plan: plans/tier3/task_013.plan.yaml
      sha256:
        benchmark_task: 25ab22426218c7a708f2796f3ea3fab6c08501cb4c23d1d1ccf82fcb464ca6c5
        ground_truth: aff644f3aae7ca506ac36f6802e12ad78471c6a016ea558d49b30e1da4014bb3
        plan: 46c9daac7f3f1fb734e6b2edc6b5f639b04a7aebbe0d6af62851d285d80c9931
      bricks: 5
      distractors: 0
      attempts: 3
      orders: 5
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 14
      seed:
      - 2026
      - 3
      - 14
      benchmark_task: benchmark_tasks/tier3/task_014.yaml
      ground_truth: ground_truth/tier3/task_014.yaml
      plan: plans/tier3/task_014.plan.yaml
      sha256:
        benchmark_task: 472e5398a37caf23dacec065349f649d5cda0e85a619b20b0451a2d2c2c2e759
        ground_truth: 72cfea7025563f5bef21b55edcfe42686129f32d2eb25e36a1813bf853597176
        plan: 28cbf5f846fee9a28a5132edfa4d59844d34e320f65aef077ea988ba23d8c37c
      bricks: 5
      distractors: 0
      attempts: 2
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 15
      seed:
      - 2026
      - 3
      - 15
      benchmark_task: benchmark_tasks/tier3/task_015.yaml
      ground_truth: ground_truth/tier3/task_015.yaml
      plan: plans/tier3/task_015.plan.yaml
      sha256:
        benchmark_task: ccbe2e2b0e3a1bf7a239ab61db6bed4b4d1d60debc366591cd98e7a2f83cdac3
        ground_truth: a250c3dfa2aaf566650c9b5b1ef2cfe5f7c96538a6a14d9e2ad0eea8ad69e67b
        plan: ffd99d23a891c900fc63f8c189817a2b6b87726e5e34ae9ded1b035dff57e26a
      bricks: 5
      distractors: 0
      attempts: 1
      orders: 9
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 16
      seed:
      - 2026
      - 3
      - 16
      benchmark_task: benchmark_tasks/tier3/task_016.yaml
      ground_truth: ground_truth/tier3/task_016.yaml
      plan: plans/tier3/task_016.plan.yaml
      sha256:
        benchmark_task: 1552e0e3081f81c5639b07d1e831ece19c20c28110994a449384a73a4028d1e8
        ground_truth: d6d71bff0fe47a1e3935c97d49c225c3f2fbfd8fd78ea4524208ec56c9313dd9
        plan: 287b651334f5c844b913bbe24dae80f62b58b290777197caa63d307951ef853a
      bricks: 4
      distractors: 0
      attempts: 2
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 17
      seed:
      - 2026
      - 3
      - 17
      benchmark_task: benchmark_tasks/tier3/task_017.yaml
      ground_truth: ground_truth/tier3/task_017.yaml
      plan: plans/tier3/task_017.plan.yaml
      sha256:
        benchmark_task: a5ae580b381347d57d588edc28bba8162802dbf760a7949235f1214937ffcb2b
        ground_truth: 13e7434bc23708af854deba2518f8bba5646949dc6fb9af18fea25e182fc24ba
        plan: 40f79fb6398d434cf82104b5c9965b28d09774b6e2db7e66ac47a2ab86dfbb61
      bricks: 8
      distractors: 0
      attempts: 7
      orders: 90
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 18
      seed:
      - 2026
      - 3
      - 18
      benchmark_task: benchmark_tasks/tier3/task_018.yaml
      ground_truth: ground_truth/tier3/task_018.yaml
      plan: plans/tier3/task_018.plan.yaml
      sha256:
        benchmark_task: ecf576c81af45838ff6c68349f9be5e99395b326cb3484f89b9ea7a7e58f17ad
        ground_truth: 033a9100f616599b28b0b887f02a968f53bd2796ade699ed9e81d8e2dcf51ed3
        plan: f34a84bd8b563a9859aff12f9ab871742b3c8a9f4e91aee38c325f363c82681c
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 19
      seed:
      - 2026
      - 3
      - 19
      benchmark_task: benchmark_tasks/tier3/task_019.yaml
      ground_truth: ground_truth/tier3/task_019.yaml
      plan: plans/tier3/task_019.plan.yaml
      sha256:
        benchmark_task: 16403b0f21c4b1dfdb26803ca998deb555f09d153ec81672a6101b7bc8aaddb8
        ground_truth: ab09d50bbc4ca3da0ac7d820cb6e25bf9b949dc34e3a221b9452d0d09f1ed0dc
        plan: f101f186f6aabae632b1d9bcc98bdad9fc8a2ea4936b13f0ec7c2e5e8d197a12
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 34
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 20
      seed:
      - 2026
      - 3
      - 20
      benchmark_task: benchmark_tasks/tier3/task_020.yaml
      ground_truth: ground_truth/tier3/task_020.yaml
      plan: plans/tier3/task_020.plan.yaml
      sha256:
        benchmark_task: c93dcbb8da077a9ab48905b1203945d18f3498231321d7649da774a0c21e200f
        ground_truth: 604a53fe2e2e7f4671d304972e96dee09d2c15ab04865fc11bbe8761f0f412db
        plan: b053887a4c0235511f82ed52f62540315c4c9b22fb747269e2747e4df25b0283
      bricks: 5
      distractors: 0
      attempts: 2
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 21
      seed:
      - 2026
      - 3
      - 21
      benchmark_task: benchmark_tasks/tier3/task_021.yaml
      ground_truth: ground_truth/tier3/task_021.yaml
      plan: plans/tier3/task_021.plan.yaml
      sha256:
        benchmark_task: 0e6b10bbbd291afa122948b7fcee26c10e638c025354137caa00b96681952d37
        ground_truth: 851b306782947d35c99ac92c99e3c1a8afdc7f5b468b87d5dbc2e837583d9280
        plan: 4f2734864759ba80d01ec502a6a30fe60706c9420fc271e8471504f2810e67af
      bricks: 4
      distractors: 0
      attempts: 11
      orders: 5
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 22
      seed:
      - 2026
      - 3
      - 22
      benchmark_task: benchmark_tasks/tier3/task_022.yaml
      ground_truth: ground_truth/tier3/task_022.yaml
      plan: plans/tier3/task_022.plan.yaml
      sha256:
        benchmark_task: 874e55bf40b5ce566aa891a953a49cd7d87b765a52f60e9a0c08f3e460f1ebfe
        ground_truth: 3064c807f00be199744f095d5196cafa63ff1aca0d346e3edfff4c3f5fdbeb9b
        plan: cfb72332bc52718536f0144229238d4eb7264005b361089c6e268366916b2a0f
      bricks: 4
      distractors: 0
      attempts: 43
      orders: 5
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 23
      seed:
      - 2026
      - 3
      - 23
      benchmark_task: benchmark_tasks/tier3/task_023.yaml
      ground_truth: ground_truth/tier3/task_023.yaml
      plan: plans/tier3/task_023.plan.yaml
      sha256:
        benchmark_task: 888d68d0f818b1170bb597e1e7508cd943bfa83d68c9f99b13686242ab242037
        ground_truth: fdd5a9f8b145a06af5d682ae7f0efba1b813c6f4ec8545549eeb73e5426f167e
        plan: 2ee0f587fce0e01580d72ee1375b24a7382ba943b095af160d658f0976e55e1f
      bricks: 7
      distractors: 0
      attempts: 7
      orders: 11
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 24
      seed:
      - 2026
      - 3
      - 24
      benchmark_task: benchmark_tasks/tier3/task_024.yaml
      ground_truth: ground_truth/tier3/task_024.yaml
      plan: plans/tier3/task_024.plan.yaml
      sha256:
        benchmark_task: d63ad66d2a8a7bc7183c04942668619c6071cbecdb378c7f9de35835f686e0eb
        ground_truth: 44483b9bc7e05425908226c1a3568dddb9c89bc5f304ec97f7824aac76386868
        plan: 767851637d57017e52d026037031f87d4c5d9a745debe6f056a4fdaf659f6efe
      bricks: 9
      distractors: 0
      attempts: 2
      orders: 40
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 25
      seed:
      - 2026
      - 3
      - 25
      benchmark_task: benchmark_tasks/tier3/task_025.yaml
      ground_truth: ground_truth/tier3/task_025.yaml
      plan: plans/tier3/task_025.plan.yaml
      sha256:
        benchmark_task: c2e18a51abb5deeed683894e9d87d6c782d47943a58b3bca5ab0576657b1b49c
        ground_truth: f5e086a9f2dd21f909d7433887ec8e3b81555084eb55f82b645f63a33269a875
        plan: 9e17c816587b4b6cfaed3dbf311e0f3f48b3dd9d4737e78b422de1d3ccf55688
      bricks: 9
      distractors: 0
      attempts: 8
      orders: 90
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 26
      seed:
      - 2026
      - 3
      - 26
      benchmark_task: benchmark_tasks/tier3/task_026.yaml
      ground_truth: ground_truth/tier3/task_026.yaml
      plan: plans/tier3/task_026.plan.yaml
      sha256:
        benchmark_task: f4054427ff5d63fafef83c3451d678b7bb71e012f1459df8384c601efbea32b6
        ground_truth: f08233167b3d0de0db9fd35bc77d32cab9d6bc771afc21c331b324398ff68f16
        plan: 0392b947dd641f4814cabf0ed595db5ad6a821e24d265a11541f66206040fc38
      bricks: 5
      distractors: 0
      attempts: 2
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 27
      seed:
      - 2026
      - 3
      - 27
      benchmark_task: benchmark_tasks/tier3/task_027.yaml
      ground_truth: ground_truth/tier3/task_027.yaml
      plan: plans/tier3/task_027.plan.yaml
      sha256:
        benchmark_task: f3fcdacfb9397194f8c3d8f96e75b45efb29704d3bc12da58e59404b50086397
        ground_truth: 9bc40118ade92f9ed72591135173af9472800d205b856c9f17577cfd3e772d27
        plan: 20a149e104295608a46292d9dfc167d32c7252634710ef8b0d02598b5e070861
      bricks: 9
      distractors: 0
      attempts: 4
      orders: 70
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 28
      seed:
      - 2026
      - 3
      - 28
      benchmark_task: benchmark_tasks/tier3/task_028.yaml
      ground_truth: ground_truth/tier3/task_028.yaml
      plan: plans/tier3/task_028.plan.yaml
      sha256:
        benchmark_task: fc25ab680f4e518d4117177e8229af7968a64033f2e53770457c8da314650ba8
        ground_truth: d2d1abae28abf9db7df5e41d34902e4cbdf3e474fc9d164a96351a4c2b1408e6
        plan: eff6482ffd5b37a60d055015746fa5dbf1787f90ca2a4065d799cebd3c0a09c1
      bricks: 7
      distractors: 0
      attempts: 2
      orders: 22
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 29
      seed:
      - 2026
      - 3
      - 29
      benchmark_task: benchmark_tasks/tier3/task_029.yaml
      ground_truth: ground_truth/tier3/task_029.yaml
      plan: plans/tier3/task_029.plan.yaml
      sha256:
        benchmark_task: f988c165fa213f037f3fdda5d3df766fbc3e0630e3c6ec9fffc6bfc8d2620b81
        ground_truth: f9fe915662aa80fecd93e54988722b636fc8c7c6e68b01148254ae42911e30b3
        plan: 03a3482ae197246ed31b0cbade0f165a19c5675938f823a852d7e9170a7183b5
      bricks: 8
      distractors: 0
      attempts: 2
      orders: 228
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 9
    - index: 30
      seed:
      - 2026
      - 3
      - 30
      benchmark_task: benchmark_tasks/tier3/task_030.yaml
      ground_truth: ground_truth/tier3/task_030.yaml
      plan: plans/tier3/task_030.plan.yaml
      sha256:
        benchmark_task: 69a9af53f20ccd042d6f55ca22691c785498d2ee02a3346fe2b2b683bf27a6d8
        ground_truth: e9367b9fbccb916d72d062ad939dce5e35c94a425d44000dc0f37ac246c8567e
        plan: 27e98b545111102c3d8132e7b963d0ee9a79c59e311bbc94f518ef6ae59899e0
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 12
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 31
      seed:
      - 2026
      - 3
      - 31
      benchmark_task: benchmark_tasks/tier3/task_031.yaml
      ground_truth: ground_truth/tier3/task_031.yaml
      plan: plans/tier3/task_031.plan.yaml
      sha256:
        benchmark_task: 5b743351f4c49baaf42f3d02f00ceae7dd55ba71a88592aa1d7ea58ea31cf244
        ground_truth: 178539f7f0c6beba8f77e53d7b8edd424b4b8b3d1ee5fe8a9290b26ed18643c0
        plan: ae019bac9f107e850b893ef5f203d2a8c6fc9be6ed6e5a4480ca438bf35fd642
      bricks: 6
      distractors: 0
      attempts: 16
      orders: 4
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 32
      seed:
      - 2026
      - 3
      - 32
      benchmark_task: benchmark_tasks/tier3/task_032.yaml
      ground_truth: ground_truth/tier3/task_032.yaml
      plan: plans/tier3/task_032.plan.yaml
      sha256:
        benchmark_task: 470fb9df6fdc709bc13052dbfa6a086a44efd2e8cb5ec73511bc1de18a82eeae
        ground_truth: 954c91cf665c69688888460a36b4eeb1af0e1734a5bd88327d8971e026d0ce2c
        plan: 992f501b1b2d95974c5803e1a7bdbcde95f1ca725d65ff21769b8db5fb89f73c
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 38
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 33
      seed:
      - 2026
      - 3
      - 33
      benchmark_task: benchmark_tasks/tier3/task_033.yaml
      ground_truth: ground_truth/tier3/task_033.yaml
      plan: plans/tier3/task_033.plan.yaml
      sha256:
        benchmark_task: e78cd62d62b4fd28d5b7d14500c19615a9e94fbf5442e8e15055a4faa5ddc56a
        ground_truth: 5d87e4593ca4676fc14e82fbdbee97cecdc47a5799146bd81286236a1eee2e2b
        plan: 07454bcb408f295848f50790a0283494dd8b992fd21010c6f3b8f467b43e0713
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 34
      seed:
      - 2026
      - 3
      - 34
      benchmark_task: benchmark_tasks/tier3/task_034.yaml
      ground_truth: ground_truth/tier3/task_034.yaml
      plan: plans/tier3/task_034.plan.yaml
      sha256:
        benchmark_task: 298d212d78e9c710797766b8a7eaea3e5bbb20994e26e770725330d838342b34
        ground_truth: a094db662008da0ada5786b3aa927b6496f792d21b607c7b996c3fbcd80fe63d
        plan: 72d4bbcbb9c2ada6ee555df3305c538b63bbf5e0e32b41d1f1c0e6ed68aab7de
      bricks: 4
      distractors: 0
      attempts: 3
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 35
      seed:
      - 2026
      - 3
      - 35
      benchmark_task: benchmark_tasks/tier3/task_035.yaml
      ground_truth: ground_truth/tier3/task_035.yaml
      plan: plans/tier3/task_035.plan.yaml
      sha256:
        benchmark_task: 3fbf311a17551e5dbd3dcb13bb2fb8b28abb6e30abf23f8ac483f18f9fc99ebc
        ground_truth: aef2145250c76f7b0d6c4ce36f9a4787864086744490ab97fa09bb4a4ed30c5b
        plan: c3974c3670ef9947cf673394d0b27c265d5e36fd98e94983adbca5c5a00c3ad5
      bricks: 8
      distractors: 0
      attempts: 5
      orders: 68
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 36
      seed:
      - 2026
      - 3
      - 36
      benchmark_task: benchmark_tasks/tier3/task_036.yaml
      ground_truth: ground_truth/tier3/task_036.yaml
      plan: plans/tier3/task_036.plan.yaml
      sha256:
        benchmark_task: 9667fdacbd39b780f8c42b312cf176a3e2b5e3a80ae02db2ba1c32b9f31535ce
        ground_truth: a14075a9518bd5c02ce186e5477b1b59f9cd67e9885be378cc9f4cbbc668dbfb
        plan: 90ea3d84f49acd8f25df58bcbf8e6392d0d1dbcd0bafe7f6685f4cdf0ed30c16
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 10
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 37
      seed:
      - 2026
      - 3
      - 37
      benchmark_task: benchmark_tasks/tier3/task_037.yaml
      ground_truth: ground_truth/tier3/task_037.yaml
      plan: plans/tier3/task_037.plan.yaml
      sha256:
        benchmark_task: 9054acded22c0bfae085db60be2fc6b9524c5bfad6853adc42f82633b8948483
        ground_truth: 77656b53e2ac8a6e9373ce332ed77278fac625798018cdc23944679a9eaa50a9
        plan: 2a226de7591c76d242545c3abbc6a271c3e97f605b752550d9dda4a66b044673
      bricks: 8
      distractors: 0
      attempts: 3
      orders: 342
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 38
      seed:
      - 2026
      - 3
      - 38
      benchmark_task: benchmark_tasks/tier3/task_038.yaml
      ground_truth: ground_truth/tier3/task_038.yaml
      plan: plans/tier3/task_038.plan.yaml
      sha256:
        benchmark_task: 83e5caf2df2f4de8b9683eb395d4dcc117223396e75abb3f396b2e6844129ecd
        ground_truth: c10c65620dda335a98d84355d302109a3b62a78439f0a0a97a1573482c052e0c
        plan: 07c5423e72eaefab048a09e10418899aded6cf4a9d6c217735ea706d5d70a82f
      bricks: 7
      distractors: 0
      attempts: 7
      orders: 37
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 39
      seed:
      - 2026
      - 3
      - 39
      benchmark_task: benchmark_tasks/tier3/task_039.yaml
      ground_truth: ground_truth/tier3/task_039.yaml
      plan: plans/tier3/task_039.plan.yaml
      sha256:
        benchmark_task: e7677567c6b3bf95aafa3e9f3f0702bb59a226e68be59c1f541801ba9b3cf4da
        ground_truth: 7f6d68b358a6aa8e9e0ea5295fc5760975256c3412ba9653c922625f728fec96
        plan: 6e7d0e75625688cf71681e57cc43c45e58f5b65b3c5aeaa838e48916976d7fe7
      bricks: 8
      distractors: 0
      attempts: 81
      orders: 47
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 40
      seed:
      - 2026
      - 3
      - 40
      benchmark_task: benchmark_tasks/tier3/task_040.yaml
      ground_truth: ground_truth/tier3/task_040.yaml
      plan: plans/tier3/task_040.plan.yaml
      sha256:
        benchmark_task: ba53e9e0e8d2b000fcad3894ef169739353d2d121a8734bc33f06e0cea57a1b8
        ground_truth: fd7e97d58b77a69160e82c782b8f41b6bce6689dcb3456570ed6ebd81ace0e60
        plan: a6f1586c0dde210f8b4666d8d4dc1ceebfbac6fcd47c9455930927e1547204d0
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 21
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 41
      seed:
      - 2026
      - 3
      - 41
      benchmark_task: benchmark_tasks/tier3/task_041.yaml
      ground_truth: ground_truth/tier3/task_041.yaml
      plan: plans/tier3/task_041.plan.yaml
      sha256:
        benchmark_task: 3ec894281a02c01c8ade4b51ba464f7e8ded3226158ec4fc3feeea6c27da413d
        ground_truth: 459408ace1c0621911f5badf58a3f39351ad56ee39a7ef35b5a96e1a3c5b6998
        plan: 67db126b27dbc4ce7a136d592d78698734ea7e44559901dac15c9920d208a5f1
      bricks: 9
      distractors: 0
      attempts: 2
      orders: 64
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 42
      seed:
      - 2026
      - 3
      - 42
      benchmark_task: benchmark_tasks/tier3/task_042.yaml
      ground_truth: ground_truth/tier3/task_042.yaml
      plan: plans/tier3/task_042.plan.yaml
      sha256:
        benchmark_task: 615b9729fd8fe12e31f285d7bfecf718ba3b9b2467451fa91ed784ddf04c42a5
        ground_truth: ec43056cbedba011a0eb4db7f7405e20b683b7820631067d2df5909551b6d302
        plan: 6345373042dde17de7a6a2a67ccea45f78399b45c572861576ec8d44e65083dc
      bricks: 5
      distractors: 0
      attempts: 2
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 43
      seed:
      - 2026
      - 3
      - 43
      benchmark_task: benchmark_tasks/tier3/task_043.yaml
      ground_truth: ground_truth/tier3/task_043.yaml
      plan: plans/tier3/task_043.plan.yaml
      sha256:
        benchmark_task: 6ba05ccc902b9e91ae0097b91786f70beed0325e3900c44c466332bb1a3b101e
        ground_truth: 3697b790266a3d978da33e53bb09b8b6b0875c0e60e7f13f4277ff79d7b6ff61
        plan: 59f2105cd6445b9ac1c284c9e99690c9b1d8b245d755c4744d26b0d0f91f3567
      bricks: 8
      distractors: 0
      attempts: 9
      orders: 32
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 44
      seed:
      - 2026
      - 3
      - 44
      benchmark_task: benchmark_tasks/tier3/task_044.yaml
      ground_truth: ground_truth/tier3/task_044.yaml
      plan: plans/tier3/task_044.plan.yaml
      sha256:
        benchmark_task: da790e045455be9878f7c73543df8d99380c5665d9c1394c5a95c47a76e8bfeb
        ground_truth: d20db47c751e40ed133c2e78b51a27fb7c90682ced540ff805cf6ac3f065a88d
        plan: b3fc3b4ede2a556bc08ad91ca0d28579961b39f04c6ef7777752762dab6d0ac7
      bricks: 8
      distractors: 0
      attempts: 5
      orders: 214
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 9
    - index: 45
      seed:
      - 2026
      - 3
      - 45
      benchmark_task: benchmark_tasks/tier3/task_045.yaml
      ground_truth: ground_truth/tier3/task_045.yaml
      plan: plans/tier3/task_045.plan.yaml
      sha256:
        benchmark_task: 1c2b41d314086f6f2b8589dbb909e41f1fc47e04706ff79d85755e761e343aa2
        ground_truth: 5a3b27672af0582322030b3bd2b3fa39de08a468693baa217c7b39d7cc3ea691
        plan: 84b205d0e78e2c6e2c7ec600af8f8459fecdff7da57baefccbb30953964e6b02
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 46
      seed:
      - 2026
      - 3
      - 46
      benchmark_task: benchmark_tasks/tier3/task_046.yaml
      ground_truth: ground_truth/tier3/task_046.yaml
      plan: plans/tier3/task_046.plan.yaml
      sha256:
        benchmark_task: eb84243b2a595832fc5ee0b1d963200c29f71e67e953dfc4aa5f8fe7271b5bf2
        ground_truth: 7d90da998dde1459c342d957a7eced1701f61aa3698d9a024cbcc948908d2307
        plan: 3b47e6fc9b40ccb9bc21cf03a4b2dba3023ab0c8bc4bd59d12051846f265c9f5
      bricks: 4
      distractors: 0
      attempts: 2
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 47
      seed:
      - 2026
      - 3
      - 47
      benchmark_task: benchmark_tasks/tier3/task_047.yaml
      ground_truth: ground_truth/tier3/task_047.yaml
      plan: plans/tier3/task_047.plan.yaml
      sha256:
        benchmark_task: 50dadf5aa34920188cddd0888e41511e80e7f96464664661372003b487c71249
        ground_truth: eda8c963fc49d9414abe4b9d26f34d4b7cdd9d07e37d33da2c01cbe3b7a769e1
        plan: 323d8244b522f57edd4c97a9f80b6bd54740cf4c5300d3513a438355b2ce3e64
      bricks: 11
      distractors: 0
      attempts: 23
      orders: 3006
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 12
    - index: 48
      seed:
      - 2026
      - 3
      - 48
      benchmark_task: benchmark_tasks/tier3/task_048.yaml
      ground_truth: ground_truth/tier3/task_048.yaml
      plan: plans/tier3/task_048.plan.yaml
      sha256:
        benchmark_task: 0f249a0efd17a9ad77253be2f19dfe1bc35078ff1d98c0e513c91d62312ad751
        ground_truth: fc17acf6c158b65f4a1eabb7b8ae1c444b5ff7de7c819a0b8fab2428e76a70d2
        plan: b7007579cfd5dd53bbdb96210b4d19ad8d815d46d73bae8a07b54db1031c68ff
      bricks: 4
      distractors: 0
      attempts: 3
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 49
      seed:
      - 2026
      - 3
      - 49
      benchmark_task: benchmark_tasks/tier3/task_049.yaml
      ground_truth: ground_truth/tier3/task_049.yaml
      plan: plans/tier3/task_049.plan.yaml
      sha256:
        benchmark_task: ad1e3f149f812ecf264baa98fbb11f0bdfb15ca56e3457b90560e7b714f44d00
        ground_truth: 306871b38825848a9af6f28e971d7cafe87b60d482d9e95054462cec8ebf375f
        plan: 266e8245e9a5dc3cefb38e1ae95f1ae16b86ed8f4085a5adc34c34274c67ad30
      bricks: 7
      distractors: 0
      attempts: 80
      orders: 10
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 50
      seed:
      - 2026
      - 3
      - 50
      benchmark_task: benchmark_tasks/tier3/task_050.yaml
      ground_truth: ground_truth/tier3/task_050.yaml
      plan: plans/tier3/task_050.plan.yaml
      sha256:
        benchmark_task: 4c4c5032320dbe1e01c77398822f11bcd7ad0b5c94b8ffee8ac7cc54191acd81
        ground_truth: fda44dbcf6b121f951af75c30ac336723bab046d9203ce0018f64975cc322f16
        plan: b62b041595851983ea1d1754185404f7b87ffd477343e880a508c5f812bda42c
      bricks: 8
      distractors: 0
      attempts: 2
      orders: 8
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 51
      seed:
      - 2026
      - 3
      - 51
      benchmark_task: benchmark_tasks/tier3/task_051.yaml
      ground_truth: ground_truth/tier3/task_051.yaml
      plan: plans/tier3/task_051.plan.yaml
      sha256:
        benchmark_task: 1d177837496ba51b28c96fcf098d2c0001a5ad58871d7d025a44dea44c97ad9e
        ground_truth: c614793228d3393aeb918812abcf977e525114cd67d855dc6295bb42f1886d00
        plan: 283007ec42bc7c28645a537ad23efb6492a07cc958d8c8f7bdf9c3ea150fc322
      bricks: 5
      distractors: 0
      attempts: 1
      orders: 6
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 52
      seed:
      - 2026
      - 3
      - 52
      benchmark_task: benchmark_tasks/tier3/task_052.yaml
      ground_truth: ground_truth/tier3/task_052.yaml
      plan: plans/tier3/task_052.plan.yaml
      sha256:
        benchmark_task: 5617497ef09267d3436c4463f3151e251ef3574343ec00e6ae72cb7b23008660
        ground_truth: 49dad2ff45564a8755d609033b755e65305c118223537f5cbcc341d369bf679e
        plan: 2f18bafb8e0996fda93a4e1db90c108b368d6603b89302452f73dfd10b9f533d
      bricks: 6
      distractors: 0
      attempts: 3
      orders: 14
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 53
      seed:
      - 2026
      - 3
      - 53
      benchmark_task: benchmark_tasks/tier3/task_053.yaml
      ground_truth: ground_truth/tier3/task_053.yaml
      plan: plans/tier3/task_053.plan.yaml
      sha256:
        benchmark_task: 656dbb4adf23dec93300eaa35de7b6b2653f12954b2cedaa8f23273c04e3dc1a
        ground_truth: f259b0d5208e95f0df404ccfd97f20f0e6f075846eadb4fbb6ad8ad0061332fd
        plan: c2a3863f1a97f11123142e52c8de1d0b6c45cd71bfb3e1efa9e52b3f327b092b
      bricks: 9
      distractors: 0
      attempts: 7
      orders: 112
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 54
      seed:
      - 2026
      - 3
      - 54
      benchmark_task: benchmark_tasks/tier3/task_054.yaml
      ground_truth: ground_truth/tier3/task_054.yaml
      plan: plans/tier3/task_054.plan.yaml
      sha256:
        benchmark_task: 2d6ecf5fa5f50b46670ac09c08f67526bc4512404febe350d7ed476b06d8e2ff
        ground_truth: f1943967220e188da76e6963bb5f85212f492c7b8f56ae3aab6ef232696c418f
        plan: 3d9787b382e747ab62793a2733d5f309c529750face0bf01c8baa50de62abd56
      bricks: 6
      distractors: 0
      attempts: 5
      orders: 8
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 55
      seed:
      - 2026
      - 3
      - 55
      benchmark_task: benchmark_tasks/tier3/task_055.yaml
      ground_truth: ground_truth/tier3/task_055.yaml
      plan: plans/tier3/task_055.plan.yaml
      sha256:
        benchmark_task: 16fe58d6289e183641c33b8e668d2d3b1e10b6ed8129ea3037a84e080633f036
        ground_truth: 669ac4a984dbb3079b14150cfc5045f32266525fcb600b080252c628a556ae45
        plan: 755429f801c76dbf798daa8246438fef2fe96ff9d7b82c868324fb93f8b22b0e
      bricks: 8
      distractors: 0
      attempts: 35
      orders: 30
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 56
      seed:
      - 2026
      - 3
      - 56
      benchmark_task: benchmark_tasks/tier3/task_056.yaml
      ground_truth: ground_truth/tier3/task_056.yaml
      plan: plans/tier3/task_056.plan.yaml
      sha256:
        benchmark_task: 2bdce5be1ed0e3f1b1c8a446b9a47c3cdfb6f105affd2534341c8c741f2568ec
        ground_truth: bf8e9bdf750646738bfbd54fefa3eb56c7d68a6dab27bf77c46f1f916260a1ee
        plan: 9e65249910dc82b53c0024c226de4e0280de4d522e7cbe32c3c6e0e3cee27394
      bricks: 7
      distractors: 0
      attempts: 40
      orders: 42
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 57
      seed:
      - 2026
      - 3
      - 57
      benchmark_task: benchmark_tasks/tier3/task_057.yaml
      ground_truth: ground_truth/tier3/task_057.yaml
      plan: plans/tier3/task_057.plan.yaml
      sha256:
        benchmark_task: fe9ceea3fda2fb32a9d4e3796280ce92dff18317b977acf771a1215c9105c46f
        ground_truth: 8829a8ea5b9ab1e0475ee98104ccd46ffd22b03df97fa179acfdc633c84b0021
        plan: 7de0cd8e4d82bc98475f2026a327109182d76db3ebc729e523ac5775d30bdc0d
      bricks: 4
      distractors: 0
      attempts: 7
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 58
      seed:
      - 2026
      - 3
      - 58
      benchmark_task: benchmark_tasks/tier3/task_058.yaml
      ground_truth: ground_truth/tier3/task_058.yaml
      plan: plans/tier3/task_058.plan.yaml
      sha256:
        benchmark_task: 271a1d43ad4894920b27666a161924fd3128aa379eaed8121f22552049eae7d6
        ground_truth: f2252464532fdd3d4ace1d570450194d7bd97031043490ba940d51e5a1f76dac
        plan: 5b2f63691d2d7adbbe2ca1ec2ebee2cc9234976652b6072a3057d6936fb2e8ba
      bricks: 5
      distractors: 0
      attempts: 7
      orders: 9
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 6
    - index: 59
      seed:
      - 2026
      - 3
      - 59
      benchmark_task: benchmark_tasks/tier3/task_059.yaml
      ground_truth: ground_truth/tier3/task_059.yaml
      plan: plans/tier3/task_059.plan.yaml
      sha256:
        benchmark_task: 0bd9a189d04f4f1baf50684bf9414c89a3b6624ec8a72e1b063f8e03dfde973d
        ground_truth: 46bae62acf8fb2cb86fc6226fb78b50f1a370d1663d577c9806bcabd470fd9ab
        plan: 86b8e5baf88e8f231d07a94b68b17a135cf030c7a0dff7552a165af9b0c826c6
      bricks: 4
      distractors: 0
      attempts: 4
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 60
      seed:
      - 2026
      - 3
      - 60
      benchmark_task: benchmark_tasks/tier3/task_060.yaml
      ground_truth: ground_truth/tier3/task_060.yaml
      plan: plans/tier3/task_060.plan.yaml
      sha256:
        benchmark_task: 940164f7d0a9bcd9189bb93ab3fbaab9da2af467610fdf19dc73519275e031c6
        ground_truth: 72f6466ca0beed43a0958c29b6fbf8332e7353fca67885ff36a56c21fc2139a8
        plan: 65ebc2dcddaa971b5219324ce0aa988765f4a6d944236307eb665dd98f17ee64
      bricks: 7
      distractors: 0
      attempts: 5
      orders: 50
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 61
      seed:
      - 2026
      - 3
      - 61
      benchmark_task: benchmark_tasks/tier3/task_061.yaml
      ground_truth: ground_truth/tier3/task_061.yaml
      plan: plans/tier3/task_061.plan.yaml
      sha256:
        benchmark_task: d1a7d6dddace301e7a74523349e1741748a9c77d6c6d22d4f1d66ec4ae14e5f3
        ground_truth: 43f9416ea6cce78c70767111cd8d4f8363a5ffe2692007549f2892f362d3cb28
        plan: 8d3bd46db0e52b377c558c92083f191daa5b0820ba909d534aa12e8ef600301a
      bricks: 8
      distractors: 0
      attempts: 6
      orders: 20
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 62
      seed:
      - 2026
      - 3
      - 62
      benchmark_task: benchmark_tasks/tier3/task_062.yaml
      ground_truth: ground_truth/tier3/task_062.yaml
      plan: plans/tier3/task_062.plan.yaml
      sha256:
        benchmark_task: 449f0b9f57ab5269f94ccb56b46dac8c9dc359a2627fc99510e764fcb04b905f
        ground_truth: 6b6ec21bd1f8b5a082171795670d49420aed112d006441e6bb410ee8574a07e4
        plan: 76368f590de021efc4864286441399f6513c38436547dca863e5d340c098a887
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 63
      seed:
      - 2026
      - 3
      - 63
      benchmark_task: benchmark_tasks/tier3/task_063.yaml
      ground_truth: ground_truth/tier3/task_063.yaml
      plan: plans/tier3/task_063.plan.yaml
      sha256:
        benchmark_task: 1f4fe5aa90e68418588009787b456074c5539a8d617842dcbd42864eafeb68e1
        ground_truth: ae63f75eff0a1759a66339ec9be55f5795672f24b350af411074bb83d60598da
        plan: cc8279c95d6315b5ac7ecd786ee5ec44d6163d6e3e42a884173613ae8aeb4d80
      bricks: 5
      distractors: 0
      attempts: 15
      orders: 7
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 64
      seed:
      - 2026
      - 3
      - 64
      benchmark_task: benchmark_tasks/tier3/task_064.yaml
      ground_truth: ground_truth/tier3/task_064.yaml
      plan: plans/tier3/task_064.plan.yaml
      sha256:
        benchmark_task: 5b5fea93d28355650a891e50f4dd931a84fcc7ed48736da0a139ea73864f59f9
        ground_truth: af5662e8416f3acad8a9f3e6ba27c16a57606e5a8fa3a799a3b09f2e9dbbd09f
        plan: d0d5042026d3cea07ae10e11dd994ab3b269d42dddc429ad372377566973bdc6
      bricks: 9
      distractors: 0
      attempts: 1
      orders: 123
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 65
      seed:
      - 2026
      - 3
      - 65
      benchmark_task: benchmark_tasks/tier3/task_065.yaml
      ground_truth: ground_truth/tier3/task_065.yaml
      plan: plans/tier3/task_065.plan.yaml
      sha256:
        benchmark_task: f09d3deb7c19c7b2f070b5cfbbf710f3b0bc4ccdbeeb9a5bc939b0199e714a71
        ground_truth: da03f51040b6880299d6f63971fe7169c295d0978d1fef254acd6b0a85ac3f4f
        plan: 8b465b32bf38eb9877add3e6f914dc9c70baf9d85f4520941db16077956ec497
      bricks: 6
      distractors: 0
      attempts: 16
      orders: 4
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 66
      seed:
      - 2026
      - 3
      - 66
      benchmark_task: benchmark_tasks/tier3/task_066.yaml
      ground_truth: ground_truth/tier3/task_066.yaml
      plan: plans/tier3/task_066.plan.yaml
      sha256:
        benchmark_task: 9991c0731006f1019305f27289a54de9a8cfd8de8408d7146d54a57bd90812ac
        ground_truth: 14a879e9cbcd7573c4801e2dcc1953c9e188326077ce8b1f1d841603402e2cd2
        plan: d405d7051fe60270eac77e1f4674e6a26bd73cdc8450b7af05ca0cffddd31515
      bricks: 7
      distractors: 0
      attempts: 5
      orders: 30
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 67
      seed:
      - 2026
      - 3
      - 67
      benchmark_task: benchmark_tasks/tier3/task_067.yaml
      ground_truth: ground_truth/tier3/task_067.yaml
      plan: plans/tier3/task_067.plan.yaml
      sha256:
        benchmark_task: cad433c9688245f6c78db224945a9f54108498e2a9eaaec8469b66d720338d28
        ground_truth: a8aa2b9df6847ef4fa958ba906b7f93ab319c70fd90c734f7be41c158f09a4cd
        plan: 5b30989427a500a9c26aa20bc61da158350a53254d11ea8e68a3afc0e37fc772
      bricks: 5
      distractors: 0
      attempts: 106
      orders: 6
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 68
      seed:
      - 2026
      - 3
      - 68
      benchmark_task: benchmark_tasks/tier3/task_068.yaml
      ground_truth: ground_truth/tier3/task_068.yaml
      plan: plans/tier3/task_068.plan.yaml
      sha256:
        benchmark_task: f7ac0efa9ac8ff236578e1fb22277e021fc336ad3e3b6835e0e0d51abe2baf56
        ground_truth: c66c43abcebaa9f66eeba49b84e9b1413dd7dbb3449e9f79c28a2f851545f4b1
        plan: 7220b6ed7288a7faac7a20aaac434c0a189d7b098ecd3764dd4e9bf30d462e36
      bricks: 4
      distractors: 0
      attempts: 4
      orders: 5
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 69
      seed:
      - 2026
      - 3
      - 69
      benchmark_task: benchmark_tasks/tier3/task_069.yaml
      ground_truth: ground_truth/tier3/task_069.yaml
      plan: plans/tier3/task_069.plan.yaml
      sha256:
        benchmark_task: ea64a77c65d51e8c2cb2fe701c0490bdd8883cd3b1b741deebc6ef7b80f72620
        ground_truth: 241baa3f339dffbb92901189f837a999e100581044edde2abb2b0b004ccb4b2d
        plan: 07e4a0f75db7414eef4d340c66dbd4a91170cd5e6c56796937c9cdb53c0c7395
      bricks: 7
      distractors: 0
      attempts: 5
      orders: 32
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 70
      seed:
      - 2026
      - 3
      - 70
      benchmark_task: benchmark_tasks/tier3/task_070.yaml
      ground_truth: ground_truth/tier3/task_070.yaml
      plan: plans/tier3/task_070.plan.yaml
      sha256:
        benchmark_task: 44f3dbc66a715125b797e971f2e9e0e6702879035827bd29ad53cadeb8632f49
        ground_truth: a7069b9c7c70103802dce017a020740afe5e872280d63a4b67bcda8a201ed7cc
        plan: 81b9749468e655727c7d613ff91cb593b7d19e6254600e8636a23b9a9b639cfe
      bricks: 5
      distractors: 0
      attempts: 5
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 71
      seed:
      - 2026
      - 3
      - 71
      benchmark_task: benchmark_tasks/tier3/task_071.yaml
      ground_truth: ground_truth/tier3/task_071.yaml
      plan: plans/tier3/task_071.plan.yaml
      sha256:
        benchmark_task: ec56824c2a550110eb9d0f1daded2414d1e1ff7f7f8b8659a0a504489375e6f6
        ground_truth: 5e26d22549bcc75b70c667b81c47563512ee16b38320aa5f446627d62c695586
        plan: 6442aec9f4301f80eabea77421bc4c798a1d1980a829bd90827e309ee3f965b4
      bricks: 4
      distractors: 0
      attempts: 3
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 72
      seed:
      - 2026
      - 3
      - 72
      benchmark_task: benchmark_tasks/tier3/task_072.yaml
      ground_truth: ground_truth/tier3/task_072.yaml
      plan: plans/tier3/task_072.plan.yaml
      sha256:
        benchmark_task: 0c89da5f4f5f0e459431bcf6a15177face5217d53d89c661f5070a1115de807b
        ground_truth: 02919a2b42fa1e31c9f9cc4a1d2693e19418c6b104d1d8d12a71556f34f26faf
        plan: c7b407a2f2cf108a1be922c4c661994f0d1c0a0c2284e24327b0222742557a96
      bricks: 5
      distractors: 0
      attempts: 3
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 73
      seed:
      - 2026
      - 3
      - 73
      benchmark_task: benchmark_tasks/tier3/task_073.yaml
      ground_truth: ground_truth/tier3/task_073.yaml
      plan: plans/tier3/task_073.plan.yaml
      sha256:
        benchmark_task: 5cbf2b284ae196160888138f6ab33359dcc8c81c74ea5fd5b15e3541e0ecb883
        ground_truth: 512b644c0dc551295794678f80440e77990b56828908232d67567637e05f2180
        plan: 46605d7097bd538424a8d3528d964d62491a368ba54310411a314b08bfd3537c
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 6
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 74
      seed:
      - 2026
      - 3
      - 74
      benchmark_task: benchmark_tasks/tier3/task_074.yaml
      ground_truth: ground_truth/tier3/task_074.yaml
      plan: plans/tier3/task_074.plan.yaml
      sha256:
        benchmark_task: ef7f3ecdf01df94a8adef075a74b781bf43e8286b7674b8059e3a49b3fc02859
        ground_truth: 5fb2658d29ca525524c551003acc3c627c5199028a745cceae212fa1bc1ca729
        plan: 8f7be12d7d5c7a00f6e7ad9ce101922ed20e585b2d861418e816188371018ed9
      bricks: 8
      distractors: 0
      attempts: 4
      orders: 198
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 75
      seed:
      - 2026
      - 3
      - 75
      benchmark_task: benchmark_tasks/tier3/task_075.yaml
      ground_truth: ground_truth/tier3/task_075.yaml
      plan: plans/tier3/task_075.plan.yaml
      sha256:
        benchmark_task: 049eed27d274ff9b9701a146155306752cded295349e11e6072bad26f9162fe5
        ground_truth: 03b8da0719414399bd471c811797f097dea5e5401739b08badd64962cb59ef9c
        plan: f23eddc5b04662f8494cfb1c26ab8371099eeef60a9e2f5581d93e331596ad3d
      bricks: 9
      distractors: 0
      attempts: 1
      orders: 68
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 76
      seed:
      - 2026
      - 3
      - 76
      benchmark_task: benchmark_tasks/tier3/task_076.yaml
      ground_truth: ground_truth/tier3/task_076.yaml
      plan: plans/tier3/task_076.plan.yaml
      sha256:
        benchmark_task: d71ff7421d25e85a21dc0bb1b282f628887342de8e2bab57030d4a4415a3ec74
        ground_truth: 886b9283ab02998b94a2eac297809916ed158606b61d14bde443dc5b7cdf3500
        plan: 2863c70198db89452d903a44d5a3ff3b238228c647a7de20307ed9d02163dfad
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 50
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 77
      seed:
      - 2026
      - 3
      - 77
      benchmark_task: benchmark_tasks/tier3/task_077.yaml
      ground_truth: ground_truth/tier3/task_077.yaml
      plan: plans/tier3/task_077.plan.yaml
      sha256:
        benchmark_task: ba17ab6b9243d8dc1c4d87bc1852ee16917ccc56b394e68b19509089e7d3a5dc
        ground_truth: 9397ba87d88c94d1e98112551daf1df8a7ab10b42c71da384058bef00d243e68
        plan: f8fb874c90f33cf63db26895c667deaf7f633197047eb9be50cc6ea49a172230
      bricks: 4
      distractors: 0
      attempts: 9
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 78
      seed:
      - 2026
      - 3
      - 78
      benchmark_task: benchmark_tasks/tier3/task_078.yaml
      ground_truth: ground_truth/tier3/task_078.yaml
      plan: plans/tier3/task_078.plan.yaml
      sha256:
        benchmark_task: 7e81e9c173446a4d89ceefb400835d6bf1b98eee22b5301ca198c6ba3a0af8e5
        ground_truth: 5c23ed26c326b1d188ee1cb48e59555a3317f48a609cbf3cab719c207da9e836
        plan: 524a2b2b8684183b922d43f14572dc292072e2655e20e18e718560ce0498fab8
      bricks: 6
      distractors: 0
      attempts: 43
      orders: 4
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 79
      seed:
      - 2026
      - 3
      - 79
      benchmark_task: benchmark_tasks/tier3/task_079.yaml
      ground_truth: ground_truth/tier3/task_079.yaml
      plan: plans/tier3/task_079.plan.yaml
      sha256:
        benchmark_task: ae021c275db39e159b6bea23cd82c3311736d25265f462c1bd90d3038a7ad42d
        ground_truth: c628b6e052b781af77b3b780412267ffdeace9b898142111f9775e72e9f40ef4
        plan: 2e342eca7147afc3f3faaea47a90e3ee6f7238c3b2d487ecc2202feb86039b31
      bricks: 4
      distractors: 0
      attempts: 12
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 80
      seed:
      - 2026
      - 3
      - 80
      benchmark_task: benchmark_tasks/tier3/task_080.yaml
      ground_truth: ground_truth/tier3/task_080.yaml
      plan: plans/tier3/task_080.plan.yaml
      sha256:
        benchmark_task: 788cae05247c6dd2325eb875493ad5afb1f04cb48f44316be0f25efa17766b72
        ground_truth: ba760afa2662e34d9bc288e1b6324f9d9b844316b6fd6d74ea7ff31fca25049e
        plan: 987241777230b8615cd67655827253428e60a893b8e70888c3fa1b40b06050ca
      bricks: 8
      distractors: 0
      attempts: 4
      orders: 109
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 81
      seed:
      - 2026
      - 3
      - 81
      benchmark_task: benchmark_tasks/tier3/task_081.yaml
      ground_truth: ground_truth/tier3/task_081.yaml
      plan: plans/tier3/task_081.plan.yaml
      sha256:
        benchmark_task: e86e32488f0fdf9d914e1c21b24c46b25b66bb31f417f6fec397b856b62f1a51
        ground_truth: 10ec77f25f290ecdeb6d40044505c234c592db887cc2c4f190791af19bc833e9
        plan: 5e363f4713bc796ffe11ef9af2c99f65bd3b14340366adcb3248997dd482318b
      bricks: 6
      distractors: 0
      attempts: 64
      orders: 6
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 82
      seed:
      - 2026
      - 3
      - 82
      benchmark_task: benchmark_tasks/tier3/task_082.yaml
      ground_truth: ground_truth/tier3/task_082.yaml
      plan: plans/tier3/task_082.plan.yaml
      sha256:
        benchmark_task: a37800eafdb0ec6c7f7d21e8c557b4dbe1594b188fec0704b24de6bcfcf26827
        ground_truth: fe73833fac24c9a9ab530ba7d5e34d7049dd8b698a17c27954d779564c4a516c
        plan: a2e9c67acfacc917814f5a66dfb94c2027740585d8fc9c5d8148808f4d93e1f1
      bricks: 10
      distractors: 0
      attempts: 26
      orders: 80
      certificate:
        status: certified
        press_model: supported
        steps: 10
        states_explored: 10
    - index: 83
      seed:
      - 2026
      - 3
      - 83
      benchmark_task: benchmark_tasks/tier3/task_083.yaml
      ground_truth: ground_truth/tier3/task_083.yaml
      plan: plans/tier3/task_083.plan.yaml
      sha256:
        benchmark_task: 19bde562e15a26ead340e278a6dc190dc54cebbb134668e09332a0dcda4f1a9b
        ground_truth: 77f9cae33e301b038c011b88ef3f2d4220e72d7bf24161d281691b0727b39a04
        plan: e05a8dda78826c0aba1e34b840db81c7380803ecb8d17b2842d30faedfd65a63
      bricks: 5
      distractors: 0
      attempts: 1
      orders: 10
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 84
      seed:
      - 2026
      - 3
      - 84
      benchmark_task: benchmark_tasks/tier3/task_084.yaml
      ground_truth: ground_truth/tier3/task_084.yaml
      plan: plans/tier3/task_084.plan.yaml
      sha256:
        benchmark_task: a67dd0824afb074df5dfc24cf6962b0a5075c8ebdf9d49c93cdaa65d426a8bac
        ground_truth: 30931c222b5d201000c26837ea6424f057333cf915cb4be66b3b267f812c3f2b
        plan: f6cbccc08a466ab4b418dba5a1c0d25c6949343823f614515f0ae7c4ce517be4
      bricks: 8
      distractors: 0
      attempts: 4
      orders: 32
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 85
      seed:
      - 2026
      - 3
      - 85
      benchmark_task: benchmark_tasks/tier3/task_085.yaml
      ground_truth: ground_truth/tier3/task_085.yaml
      plan: plans/tier3/task_085.plan.yaml
      sha256:
        benchmark_task: ea719aaea3966916020a23f085d4c69f7a6a5b1313e75dbeeebe92129ca14d52
        ground_truth: 27d2eafa2867f10bda115d5396eb5e2785533d3717613e859a81a682ee2e39f8
        plan: 905fd2a6e1f98f762c1383cf9f532b9690d3f64e08fc0c452466effd86895fee
      bricks: 7
      distractors: 0
      attempts: 8
      orders: 60
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 86
      seed:
      - 2026
      - 3
      - 86
      benchmark_task: benchmark_tasks/tier3/task_086.yaml
      ground_truth: ground_truth/tier3/task_086.yaml
      plan: plans/tier3/task_086.plan.yaml
      sha256:
        benchmark_task: 6de78e826720f2c5e98cf8b8dddd99b78c4e98103275b91eaf2aacb012c54b4a
        ground_truth: 886055377f0953aeee3ed2c0fae53ac53fc643745fb5f03756fb563fdeee77d3
        plan: eb187a82c8a7152f6f03c1c957fbd6100b9c8bc82889d17734a4a31c11bbfc80
      bricks: 4
      distractors: 0
      attempts: 49
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 87
      seed:
      - 2026
      - 3
      - 87
      benchmark_task: benchmark_tasks/tier3/task_087.yaml
      ground_truth: ground_truth/tier3/task_087.yaml
      plan: plans/tier3/task_087.plan.yaml
      sha256:
        benchmark_task: 7d38e8d6d7c1e1ae3663a2ccc05550eea00e2e8547695738e47e7a0b863df748
        ground_truth: f3884f61ae9f2e869a313e38d4224710b0b1ffa2b37edc9452df9b3a97354be0
        plan: 469ba1ec6c9999514ab00f7a8d10575818be9aa44e4adf3281a2001403cd9799
      bricks: 7
      distractors: 0
      attempts: 3
      orders: 20
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 88
      seed:
      - 2026
      - 3
      - 88
      benchmark_task: benchmark_tasks/tier3/task_088.yaml
      ground_truth: ground_truth/tier3/task_088.yaml
      plan: plans/tier3/task_088.plan.yaml
      sha256:
        benchmark_task: 6cdad5273e30f98656ebf8c2e647a8b51e6a50b7ef83cfd2ed55cba297b3a0a5
        ground_truth: 647ca5eff1a5ed5039bb559cfd8abdc412b329cabcb6b82ba60a4e55d602679a
        plan: 20bb3ce4ff6bcc077cd17f7b2a142606b9431c11aaba838d943602a097a6635e
      bricks: 7
      distractors: 0
      attempts: 13
      orders: 45
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 89
      seed:
      - 2026
      - 3
      - 89
      benchmark_task: benchmark_tasks/tier3/task_089.yaml
      ground_truth: ground_truth/tier3/task_089.yaml
      plan: plans/tier3/task_089.plan.yaml
      sha256:
        benchmark_task: c4257d038bdb690ef19dd7f4f58e761cd47f558737a6c7f54509e71a9d9598f1
        ground_truth: a67d24b454a144ff3c7f86ac687e891366ca981b64c7f2e44d28d1d95b592dd7
        plan: d59f143fe9018b4f9de0d5b293cff8b8ab0d532bfc53fba39ffa85e72a571cdd
      bricks: 4
      distractors: 0
      attempts: 8
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 90
      seed:
      - 2026
      - 3
      - 90
      benchmark_task: benchmark_tasks/tier3/task_090.yaml
      ground_truth: ground_truth/tier3/task_090.yaml
      plan: plans/tier3/task_090.plan.yaml
      sha256:
        benchmark_task: 9388320921b33876393f16d18ce67829d178777206c6fe575657f10599eeeccf
        ground_truth: cc6d1662e38a45178e6b96d8669969680acf479e0f0bcdf873b766ae098afe27
        plan: 55c3c9ac1df6fa453dc51eb380d230fdea52bac26b02172b084d06bdc40d27d0
      bricks: 6
      distractors: 0
      attempts: 26
      orders: 4
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 91
      seed:
      - 2026
      - 3
      - 91
      benchmark_task: benchmark_tasks/tier3/task_091.yaml
      ground_truth: ground_truth/tier3/task_091.yaml
      plan: plans/tier3/task_091.plan.yaml
      sha256:
        benchmark_task: 7b612cf860b4c8fde348903c284573149d0f321afed4df079849c178f6ac4f3b
        ground_truth: 5bad56c9862ae1675dddd026c9093506e9b71f1d89c79efcf413e1adbaf85055
        plan: 15726595e6b6bfd2d109c0703fcd487d0385e4971bcb16878ccdae61e99daa80
      bricks: 5
      distractors: 0
      attempts: 4
      orders: 7
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 92
      seed:
      - 2026
      - 3
      - 92
      benchmark_task: benchmark_tasks/tier3/task_092.yaml
      ground_truth: ground_truth/tier3/task_092.yaml
      plan: plans/tier3/task_092.plan.yaml
      sha256:
        benchmark_task: 8bf8a874583d9f4eb49ca686bb619321398db8b67dbad112f9fe70d0cd4d9710
        ground_truth: 782d1a6bcf6b77d984231b543043900ad9a19381e5534dd2a08c3171d6da7904
        plan: a2335417608012531640e0dc2c563579162e9e510ecd9831a3c397123c4e5306
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 19
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 93
      seed:
      - 2026
      - 3
      - 93
      benchmark_task: benchmark_tasks/tier3/task_093.yaml
      ground_truth: ground_truth/tier3/task_093.yaml
      plan: plans/tier3/task_093.plan.yaml
      sha256:
        benchmark_task: ad30fd724d686122363e0df173f39ee1c6088498b3537c4400ffe0af231527b0
        ground_truth: 067785b0f353346b338e19fa68ee46ab8315c62f25fa08b5ff55ba38d941cdef
        plan: fa654b566efd61044b3fd97c2dc663238c684d47367dd9e4a63f9ad05c8ca595
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 4
        states_explored: 4
    - index: 94
      seed:
      - 2026
      - 3
      - 94
      benchmark_task: benchmark_tasks/tier3/task_094.yaml
      ground_truth: ground_truth/tier3/task_094.yaml
      plan: plans/tier3/task_094.plan.yaml
      sha256:
        benchmark_task: 1e685bbc8888baa1ce7f3d8abf47d7114ed503ebfd867a8501f3c7ef3b159888
        ground_truth: c8c65e76cd12ff65d771a67a902701a613ea00404c6b62246eee31d9fd795947
        plan: 30766237b32ac69f582fd9302f9623d067ce9d06e47f5dbf5d067d9cacd53a86
      bricks: 7
      distractors: 0
      attempts: 10
      orders: 4
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 95
      seed:
      - 2026
      - 3
      - 95
      benchmark_task: benchmark_tasks/tier3/task_095.yaml
      ground_truth: ground_truth/tier3/task_095.yaml
      plan: plans/tier3/task_095.plan.yaml
      sha256:
        benchmark_task: 6e3d7d007a4c3f997a909f0ebe49017770e2a8377f4dfeb4bad03e8db4d3deb1
        ground_truth: 215c582f95046ea579b9b1b380da4cdf88e4f3bf2edfb7497cba96fd2e99d4d6
        plan: d9bcdc2b5413aadbd301645ceaa0b03d6c710684a2e07c6d7454370fe62c3039
      bricks: 8
      distractors: 0
      attempts: 45
      orders: 112
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 96
      seed:
      - 2026
      - 3
      - 96
      benchmark_task: benchmark_tasks/tier3/task_096.yaml
      ground_truth: ground_truth/tier3/task_096.yaml
      plan: plans/tier3/task_096.plan.yaml
      sha256:
        benchmark_task: f9742ea0dada926da856ebaf86bc5cac51413df885090048e25e24e37d6f3aa7
        ground_truth: 4fc7331872a720f747c75b151f2bbf6a7ac7634d380053dfb5bcd85867476d76
        plan: 4d9032032d8fbc0df16d82eb206f697c9b705372ffa01407fe37adcb749d0370
      bricks: 5
      distractors: 0
      attempts: 41
      orders: 7
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 97
      seed:
      - 2026
      - 3
      - 97
      benchmark_task: benchmark_tasks/tier3/task_097.yaml
      ground_truth: ground_truth/tier3/task_097.yaml
      plan: plans/tier3/task_097.plan.yaml
      sha256:
        benchmark_task: 856a816108772051a04dfcc79c2cfba1bede7938a2472b412620c2d1be79dda2
        ground_truth: 8649e4eef2bdebdc496e9bb15cfef3e16335e730184412dea9b9c9425318378a
        plan: 5b63a2a40cafbfe045ce81ce9114bd7460c2412031c5f481b257ea032bd61ad6
      bricks: 5
      distractors: 0
      attempts: 40
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 98
      seed:
      - 2026
      - 3
      - 98
      benchmark_task: benchmark_tasks/tier3/task_098.yaml
      ground_truth: ground_truth/tier3/task_098.yaml
      plan: plans/tier3/task_098.plan.yaml
      sha256:
        benchmark_task: e4550499537f42360a89bdf484b0eab7bda42da4a9605ede3486b306ed7fef42
        ground_truth: 95bbb91fdae5e547042dcfbc7f2e95f07c7bebcb09cab8a2647b7e1f77e4db1e
        plan: 00e0f15e32aae1e83f3c5b82186b3c011382239a3487c6cbfbde10afb1d806d1
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 48
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 99
      seed:
      - 2026
      - 3
      - 99
      benchmark_task: benchmark_tasks/tier3/task_099.yaml
      ground_truth: ground_truth/tier3/task_099.yaml
      plan: plans/tier3/task_099.plan.yaml
      sha256:
        benchmark_task: dfd36df8ac72cea0ce972877354ec4c23323c4dd5003afef80197789ce8e5429
        ground_truth: 9f7d38dc45e7bd2ab551d5ccd6f5a600ae6701be52d614d7d24d51db9bcb756f
        plan: 0e39ca2d52970aceb7d30dc7d343c7c67e05050146f97ba5492bda04862322d3
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 196
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 9
    - index: 100
      seed:
      - 2026
      - 3
      - 100
      benchmark_task: benchmark_tasks/tier3/task_100.yaml
      ground_truth: ground_truth/tier3/task_100.yaml
      plan: plans/tier3/task_100.plan.yaml
      sha256:
        benchmark_task: 8423a02dcce67066a24837b9545a696d3ba509f7ef58199684a098c24332aa0b
        ground_truth: 0836e836806010c3150457bc12eb8f80ec7aff643b5976738af999366da2d5ad
        plan: 165a603a8dd11945c06bcb5532066fe1dbc1aa99420bf304e43c588aeb6ddb35
      bricks: 5
      distractors: 0
      attempts: 2
      orders: 7
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
  tier4:
    command: wbm-gen generate --tier 4 -n 100 --seed 2026
    tier: 4
    seed: 2026
    start: 1
    n: 100
    options:
      layout: release
      initial_yaw: zero
      distractors: 0
      press_model: null
      max_attempts: 2000
    workspace_profile:
      name: workbenchmark-release
      sha256: bafa6e21671172d7dae8c6184db31115ef0df49b5b39c9c3da94725dfca0a5bf
    tier_profile:
      name: released
      sha256: 252f367acaf5df71ab2a05c31b28587031d96dcd3fedea5e468fe37bfe6a6679
    status: complete
    completed: 100
    tasks:
    - index: 1
      seed:
      - 2026
      - 4
      - 1
      benchmark_task: benchmark_tasks/tier4/task_001.yaml
      ground_truth: ground_truth/tier4/task_001.yaml
      plan: plans/tier4/task_001.plan.yaml
      sha256:
        benchmark_task: 972573f0d9b8d8db21f40e8c3b8a27f1ec48d550af10155b3be9dd405fcc1b9b
        ground_truth: f3226553c7106802b9056222920c82c04c82b6774726829b7e04ebdd3fd3caa0
        plan: abba0595b46cec8dc7b1a5b375034361e04307d5f68be90a6513e63c883946a2
      bricks: 6
      distractors: 0
      attempts: 6
      orders: 16
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 2
      seed:
      - 2026
      - 4
      - 2
      benchmark_task: benchmark_tasks/tier4/task_002.yaml
      ground_truth: ground_truth/tier4/task_002.yaml
      plan: plans/tier4/task_002.plan.yaml
      sha256:
        benchmark_task: a27bebaf61920b08f5c49540ed3034adb2d541dda6c9d376dbb84802b8b9a360
        ground_truth: c4726c3e5171ceb14da7d275a03e4a56519afbe066b8b968b75845045dfe0c15
        plan: b223447030e69452a3887f4bfd5347eb307ef1796257911180dd85bb2f38483f
      bricks: 6
      distractors: 0
      attempts: 43
      orders: 32
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 3
      seed:
      - 2026
      - 4
      - 3
      benchmark_task: benchmark_tasks/tier4/task_003.yaml
      ground_truth: ground_truth/tier4/task_003.yaml
      plan: plans/tier4/task_003.plan.yaml
      sha256:
        benchmark_task: b3aac36446193e88cbcb8f1a46c1ce21f53d0546ae50f8c5336491dec850b5e5
        ground_truth: 74cbea3cf3ac1cb34dd6cd2efb96d6ba5423e33ea9ef04620b0474dd5313be3f
        plan: 94ee93159cca48ba345b43f8648a84276426935c137db0e9371aa8b5b0de0ed7
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 16
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 4
      seed:
      - 2026
      - 4
      - 4
      benchmark_task: benchmark_tasks/tier4/task_004.yaml
      ground_truth: ground_truth/tier4/task_004.yaml
      plan: plans/tier4/task_004.plan.yaml
      sha256:
        benchmark_task: 410e21508670a1645289618751d42f14bba9373d82d95b7fac126f1af616a156
        ground_truth: b25133646d85f3fe2c13dc9c44e52af45f41e741e8813d5ec109370423c40f80
        plan: e38bb1a7a340de32d0238b08ec663a9a47888b90f887c4f6aff091539b4b0846
      bricks: 6
      distractors: 0
      attempts: 5
      orders: 35
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 5
      seed:
      - 2026
      - 4
      - 5
      benchmark_task: benchmark_tasks/tier4/task_005.yaml
      ground_truth: ground_truth/tier4/task_005.yaml
      plan: plans/tier4/task_005.plan.yaml
      sha256:
        benchmark_task: de25827831f35c5ddbd9ee45565612d4a6acac98d01dcee2207beea7efb522e3
        ground_truth: 760600d1ff06a26c6be87593becfa526fb505f5356946e0dddc74db7b39d48f7
        plan: 99d516c13b1a7c89a5829790f7fb34aa698bded07d800a1f645507fe4dc00ba2
      bricks: 6
      distractors: 0
      attempts: 10
      orders: 5
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 6
      seed:
      - 2026
      - 4
      - 6
      benchmark_task: benchmark_tasks/tier4/task_006.yaml
      ground_truth: ground_truth/tier4/task_006.yaml
      plan: plans/tier4/task_006.plan.yaml
      sha256:
        benchmark_task: 6b39c4b724c8c9f0a5a8b5745d8a633ba006b82422de8eb278343d1fb8cc8692
        ground_truth: 05ed509dbf67e9dd19bfcbd00873eff40cdf0028085a7cc491a3f0d1cf423caa
        plan: 93579b0217eb059359185cbf7fdcef2f65f759be91c6157f750843681924756f
      bricks: 11
      distractors: 0
      attempts: 50
      orders: 70
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 7
      seed:
      - 2026
      - 4
      - 7
      benchmark_task: benchmark_tasks/tier4/task_007.yaml
      ground_truth: ground_truth/tier4/task_007.yaml
      plan: plans/tier4/task_007.plan.yaml
      sha256:
        benchmark_task: 0828f7be5a1c3ceb563540411cb19b347a4062478276e468730a976db2b982d4
        ground_truth: 90baabf959b436e34ba0577efbd8dab829af8aa88ffcbd1e115097d6a82f51d2
        plan: ec139c21b6af34deff769296d61b5a43d7ed8dfbc3f884e518ebb94768da10bb
      bricks: 12
      distractors: 0
      attempts: 6
      orders: 53970
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 8
      seed:
      - 2026
      - 4
      - 8
      benchmark_task: benchmark_tasks/tier4/task_008.yaml
      ground_truth: ground_truth/tier4/task_008.yaml
      plan: plans/tier4/task_008.plan.yaml
      sha256:
        benchmark_task: eaa704391b9be0c7d5a0c9d78c342b92071ad392bae4dd046b065f88b7af47ac
        ground_truth: baf77a6a4416aa7f0e7027e100d54bdf8c8d00c92a20bc8b9811fdbc333ecf73
        plan: 2639802c9381442c25d671454879d2a31ee35628d24cc67debaaf191039bf922
      bricks: 11
      distractors: 0
      attempts: 8
      orders: 538
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 9
      seed:
      - 2026
      - 4
      - 9
      benchmark_task: benchmark_tasks/tier4/task_009.yaml
      ground_truth: ground_truth/tier4/task_009.yaml
      plan: plans/tier4/task_009.plan.yaml
      sha256:
        benchmark_task: 0a020bba86d2be8822e4ef75c6606934532ab5eab8c423c1969f2d6531893955
        ground_truth: 7a449fba38fd372948220ab7baa7c799a32a7e47142b8075713311c249216fd2
        plan: fd0c7a59d5152a4e1157dc105469db5ef9692acf3179556216705934f065ec68
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 24
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 10
      seed:
      - 2026
      - 4
      - 10
      benchmark_task: benchmark_tasks/tier4/task_010.yaml
      ground_truth: ground_truth/tier4/task_010.yaml
      plan: plans/tier4/task_010.plan.yaml
      sha256:
        benchmark_task: befb47f0cf0f883f73a8671b96aace3d21b74fa59ce63c099f0262a2a390745e
        ground_truth: 16111ea2f55ca672d98cf705825b51899cf563fbbae6c74de5de511fc6e53efe
        plan: 27266431934f64938505304bdc6afe8fca89d588a1a94db69ac9a722072e0fea
      bricks: 6
      distractors: 0
      attempts: 8
      orders: 16
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 11
      seed:
      - 2026
      - 4
      - 11
      benchmark_task: benchmark_tasks/tier4/task_011.yaml
      ground_truth: ground_truth/tier4/task_011.yaml
      plan: plans/tier4/task_011.plan.yaml
      sha256:
        benchmark_task: ee5cd7e423e8e571136946c3eb2bb80737fd69d88a6bf1ffa8694396eecac600
        ground_truth: 45f970c11c95d863270da39d31678fdda2087f10e7ff5cb18817a2c20db79e8d
        plan: 6b7794c89d8b73a62bc75432588f0e1e89d14e1695e51d9bb291d99d00e6cfdf
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 14
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 12
      seed:
      - 2026
      - 4
      - 12
      benchmark_task: benchmark_tasks/tier4/task_012.yaml
      ground_truth: ground_truth/tier4/task_012.yaml
      plan: plans/tier4/task_012.plan.yaml
      sha256:
        benchmark_task: 9f93ce9f36bcb165a511a7b862414271222c7465b45a1dd7910f9f33024c44bf
        ground_truth: cb51bacfd1f40ce31cd20d25c659c3b901e9d626625c70397b95f633567f14bd
        plan: 17db1665d7b21ac286e2c9cda99636915bcd88927801f7e48e0f0a65a9ce4ad5
      bricks: 11
      distractors: 0
      attempts: 3
      orders: 3447
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 13
      seed:
      - 2026
      - 4
      - 13
      benchmark_task: benchmark_tasks/tier4/task_013.yaml
      ground_truth: ground_truth/tier4/task_013.yaml
      plan: plans/tier4/task_013.plan.yaml
      sha256:
        benchmark_task: 5e4830b11a35ba80f286cf7bc8c7f04b365729ac3cb9ba4bcbe67228ca4c5be4
        ground_truth: e7fbf80907157f463c03f50b0ad4567fd97b0093653d2287dca8f7c7f7a85cca
        plan: 724da522a4b3f98681dcf0855450fe7c64c60d645ff2b2a93adb6bbe632ab436
      bricks: 6
      distractors: 0
      attempts: 4
      orders: 19
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 14
      seed:
      - 2026
      - 4
      - 14
      benchmark_task: benchmark_tasks/tier4/task_014.yaml
      ground_truth: ground_truth/tier4/task_014.yaml
      plan: plans/tier4/task_014.plan.yaml
      sha256:
        benchmark_task: faac88a8f2878d0df4ba609c06642f24bc18a18e996f57c8d3cfe1fd73cdd4fe
        ground_truth: 03998418fb55f6db0ed4035daa23b63be438ae7d9dd99a267825d75a4c22c174
        plan: f79b1a91bf4d4c97fc70c0e46162825ecf66abd54f4de0f7ddca839bfa59295c
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 16
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 15
      seed:
      - 2026
      - 4
      - 15
      benchmark_task: benchmark_tasks/tier4/task_015.yaml
      ground_truth: ground_truth/tier4/task_015.yaml
      plan: plans/tier4/task_015.plan.yaml
      sha256:
        benchmark_task: 0b4e2e78dc43e1840c1ab9c18e8762623c138782b771faf4551059464f1a38a2
        ground_truth: 20fe69d277dcfe6fbe8223812c14a888bee1f782d3aa8290243e3f9cbf40c7d4
        plan: 5675fa5ca4816b1ccd18ff3fd3d5f707bf1643627524f66f5a98e0df2ba72cc3
      bricks: 6
      distractors: 0
      attempts: 3
      orders: 19
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 16
      seed:
      - 2026
      - 4
      - 16
      benchmark_task: benchmark_tasks/tier4/task_016.yaml
      ground_truth: ground_truth/tier4/task_016.yaml
      plan: plans/tier4/task_016.plan.yaml
      sha256:
        benchmark_task: 09a9fe07338de1ee2d8856961fc75e014fc24c0a283328f44528e2bd45d7e79b
        ground_truth: 5fd09246fd20afa38e6e553cadc8024deadabf25129037288a70fd224f1b0936
        plan: 413fc1a0e79a57098b10be69d319484f04d6bfa72c3422ea25e8075c59da1530
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 974
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 17
      seed:
      - 2026
      - 4
      - 17
      benchmark_task: benchmark_tasks/tier4/task_017.yaml
      ground_truth: ground_truth/tier4/task_017.yaml
      plan: plans/tier4/task_017.plan.yaml
      sha256:
        benchmark_task: 2f63623936ce2a20a2d0bcd5eb0507b88b9972cafda3944f634ab46178d9eb80
        ground_truth: ba83a2b9d43129ca79192b3c3a3a527a7dd457e7d4feae2f19d593492316333b
        plan: 8ed7a9e7c04bece5075a17edc60b5e731c6879422181c4c1b88253ef3bebdbd2
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 16
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 18
      seed:
      - 2026
      - 4
      - 18
      benchmark_task: benchmark_tasks/tier4/task_018.yaml
      ground_truth: ground_truth/tier4/task_018.yaml
      plan: plans/tier4/task_018.plan.yaml
      sha256:
        benchmark_task: 5a28c6c51493306235c67484a1c668cda10166e0b3e8a2f9753d70594f9670ca
        ground_truth: 7858d487f4ff934347e0ac42a034515426b1849349063aaf59361aa301fc1d19
        plan: d676cf5368476edeeb7b21dcccc48938c322cbe9fa1c669fb139891a7dd15105
      bricks: 6
      distractors: 0
      attempts: 40
      orders: 8
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 19
      seed:
      - 2026
      - 4
      - 19
      benchmark_task: benchmark_tasks/tier4/task_019.yaml
      ground_truth: ground_truth/tier4/task_019.yaml
      plan: plans/tier4/task_019.plan.yaml
      sha256:
        benchmark_task: 694e9760fe4e611f5ab2f362d7dfefe5ceed1f49333c99e28fefd48c0ced8c43
        ground_truth: 9b80b137dfbcaf32cc00a94b277194bf8b2aece3de20a4185cd39fef17bb8333
        plan: 4533270b6a1080d4465fb990855c7e567e69e11d10c0f04e0332abcc1fe8d8cf
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 5
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 20
      seed:
      - 2026
      - 4
      - 20
      benchmark_task: benchmark_tasks/tier4/task_020.yaml
      ground_truth: ground_truth/tier4/task_020.yaml
      plan: plans/tier4/task_020.plan.yaml
      sha256:
        benchmark_task: c464522bb723edeb86d7014df61a07b566782b3a38a0633be2c11effbd6c4217
        ground_truth: f101d7c073cd950b1b53c4c32ffa0e8ed73038ba6251d8742715a32ab3d711d3
        plan: 616dfad96491ba584d53b5226a72b50aa5f2b4c3b993fbcca3c3435066804a19
      bricks: 6
      distractors: 0
      attempts: 4
      orders: 30
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 21
      seed:
      - 2026
      - 4
      - 21
      benchmark_task: benchmark_tasks/tier4/task_021.yaml
      ground_truth: ground_truth/tier4/task_021.yaml
      plan: plans/tier4/task_021.plan.yaml
      sha256:
        benchmark_task: f568453edfaad19fd15a7bed6523904e04e386da42f5c0145700cd13d3ae6a28
        ground_truth: 0a65c58d0a9f72de65e4e8c1ade5d01bf78c32a0c6707d51d5b6a6a708617e1c
        plan: 55b851dcc1af83099b6cb28c3abe36e072f121a075001d3b35e457edc80405f5
      bricks: 7
      distractors: 0
      attempts: 2
      orders: 84
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 22
      seed:
      - 2026
      - 4
      - 22
      benchmark_task: benchmark_tasks/tier4/task_022.yaml
      ground_truth: ground_truth/tier4/task_022.yaml
      plan: plans/tier4/task_022.plan.yaml
      sha256:
        benchmark_task: 60dacc2e4909c6efe2b99c250456d74a0494fa0b98bed6ea1b56a30f38669a18
        ground_truth: 9fc9da5244d2625ef360fcd8eefa8e704b0dfa41e40a0eb4de286c7a43f3740c
        plan: 9aa13e091572e8bc58b79782eba1a589d6f233a99fdf07c20457b48160d8929b
      bricks: 11
      distractors: 0
      attempts: 6
      orders: 200
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 23
      seed:
      - 2026
      - 4
      - 23
      benchmark_task: benchmark_tasks/tier4/task_023.yaml
      ground_truth: ground_truth/tier4/task_023.yaml
      plan: plans/tier4/task_023.plan.yaml
      sha256:
        benchmark_task: a477d2675238cd03b4e3791cfb6dbb4a7a4d6b12e835c7c9efd9652c558ba098
        ground_truth: 877e219d18535ece92ef9a66c9aad12012948f3e8971f3c969356b8600b87efb
        plan: 8a89ef7fdcdc1f59619113a7eef62e1eff10a94d82a2ce1f5ab494b46d0c9c8e
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 13
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 24
      seed:
      - 2026
      - 4
      - 24
      benchmark_task: benchmark_tasks/tier4/task_024.yaml
      ground_truth: ground_truth/tier4/task_024.yaml
      plan: plans/tier4/task_024.plan.yaml
      sha256:
        benchmark_task: 74b1ff2c9b1bc85a4eb3f3e701744635697e2d9c9c8c1adcffb39b11c41bd686
        ground_truth: c28e83e0ee96d60702b1f358855b4a0c7649669db9f0b7e333b4ff8204569826
        plan: c8c5957df782127a73587e3e78689ae46c39f51a356c58238d011d7509897020
      bricks: 11
      distractors: 0
      attempts: 3
      orders: 785
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 25
      seed:
      - 2026
      - 4
      - 25
      benchmark_task: benchmark_tasks/tier4/task_025.yaml
      ground_truth: ground_truth/tier4/task_025.yaml
      plan: plans/tier4/task_025.plan.yaml
      sha256:
        benchmark_task: 7b1e0c1bc1377302f5d6e5516d68c37956a8a9e19789eebb9641479ad263f6ab
        ground_truth: bdd60c861eadf1b11ccf268236c9cc25167eae15143ca756aaa87dd80cca3ba1
        plan: 69c436da58d42d4521df87242cedc156098563fe44c8f39effc63c5353233cd9
      bricks: 12
      distractors: 0
      attempts: 3
      orders: 20025
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 13
    - index: 26
      seed:
      - 2026
      - 4
      - 26
      benchmark_task: benchmark_tasks/tier4/task_026.yaml
      ground_truth: ground_truth/tier4/task_026.yaml
      plan: plans/tier4/task_026.plan.yaml
      sha256:
        benchmark_task: 12e0b2a0c2b84cae32be411c664f2fd9a6d33a623e1c9db98c7655ab3eae9d5a
        ground_truth: 54b6d56d9a8dcb2dea15e6a9282e6c05799f22ff4a8d4341a4fdc4453563854c
        plan: a781476da867017256d6e466a865c6c0f937f92d6b7a100d7ba8ed56fe489fc3
      bricks: 12
      distractors: 0
      attempts: 9
      orders: 34452
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 27
      seed:
      - 2026
      - 4
      - 27
      benchmark_task: benchmark_tasks/tier4/task_027.yaml
      ground_truth: ground_truth/tier4/task_027.yaml
      plan: plans/tier4/task_027.plan.yaml
      sha256:
        benchmark_task: d2fa19e9ba3f6a3c8878099e8ecd3a38b3f83f7d28e9aeb95d62bbde7d83642a
        ground_truth: 6427a08b4c2c845f68037c13e35436c3aa45c79f79cdbd731b49bf18d3991477
        plan: b7c97819df3b4470acd670ce7d80970e707832ff72b54164de7bc5409a9701f4
      bricks: 9
      distractors: 0
      attempts: 2
      orders: 260
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 28
      seed:
      - 2026
      - 4
      - 28
      benchmark_task: benchmark_tasks/tier4/task_028.yaml
      ground_truth: ground_truth/tier4/task_028.yaml
      plan: plans/tier4/task_028.plan.yaml
      sha256:
        benchmark_task: 08f90513e29b52db532d649ded6b853398de1145a0ec25bbebc3b4e1f575ec00
        ground_truth: fe7ec8f08028adb44e28f1e92fd41e345d7977c160061b529c8fbeda026f86b4
        plan: 9d8363fc3c1902382a56be9a020f06d62f99ab2080cc1bfe6931dfbf4b039cab
      bricks: 8
      distractors: 0
      attempts: 3
      orders: 96
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 9
    - index: 29
      seed:
      - 2026
      - 4
      - 29
      benchmark_task: benchmark_tasks/tier4/task_029.yaml
      ground_truth: ground_truth/tier4/task_029.yaml
      plan: plans/tier4/task_029.plan.yaml
      sha256:
        benchmark_task: b7f9ba0bcd2944a63d2eaf3b87ad57e5ee402f995a95371b4ac77886f096387b
        ground_truth: a67bf8eeaea0a51943dea0e1813b8068060e27309faa65458fff5a37293f4b7b
        plan: 73c14ba0ddfb220467daaefb95438751e8a9085672e2d6b065fb9c78f7b1ffe5
      bricks: 9
      distractors: 0
      attempts: 24
      orders: 528
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 30
      seed:
      - 2026
      - 4
      - 30
      benchmark_task: benchmark_tasks/tier4/task_030.yaml
      ground_truth: ground_truth/tier4/task_030.yaml
      plan: plans/tier4/task_030.plan.yaml
      sha256:
        benchmark_task: f098c98d907946348e8c5a2166ca5d9d08e9cf00de2b272ae79bd2117b5eee15
        ground_truth: c8f82aa3e7214a0c8f86ff5a86b11696dede2be7cd63db67380ff52aca1d01d8
        plan: 269e33da0188ce1b06c2e0237a2cdab99546683f6c6fe7abc1f40e9488a11b81
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 15
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 31
      seed:
      - 2026
      - 4
      - 31
      benchmark_task: benchmark_tasks/tier4/task_031.yaml
      ground_truth: ground_truth/tier4/task_031.yaml
      plan: plans/tier4/task_031.plan.yaml
      sha256:
        benchmark_task: ca387050bcfd75d63f2fdbb2f2e65d90a5089f85f020f089939c1a5b30af95f2
        ground_truth: 159c36ad5547137b2b9eda17323b82bf00294d2fdbf614d7508713d968630507
        plan: 0d40d7c2fe5e5032c3e0e586ba10b05cb4578eec4a4d59979c21c08ddeed4cde
      bricks: 11
      distractors: 0
      attempts: 36
      orders: 2188
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 32
      seed:
      - 2026
      - 4
      - 32
      benchmark_task: benchmark_tasks/tier4/task_032.yaml
      ground_truth: ground_truth/tier4/task_032.yaml
      plan: plans/tier4/task_032.plan.yaml
      sha256:
        benchmark_task: 51a243806d322ab9f79f60b8b769c70f31d77e07bf149dbef8f858ae3d14460a
        ground_truth: ac4a6dd983de64351a7af617d4728dd12e58c9f40834c20ca577a62546bc1902
        plan: ec07dd1c37db9c5aae958e65bd8f6f7cce9cc5e059e959b8d8ac6ff6c12f6687
      bricks: 8
      distractors: 0
      attempts: 7
      orders: 126
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 33
      seed:
      - 2026
      - 4
      - 33
      benchmark_task: benchmark_tasks/tier4/task_033.yaml
      ground_truth: ground_truth/tier4/task_033.yaml
      plan: plans/tier4/task_033.plan.yaml
      sha256:
        benchmark_task: a8b52535ce81e7b8f88a5f7dcbcf94c83a3e77783ec80f57b7323cf25dee4c2a
        ground_truth: ad13eeb39d634766fb9c8e33dca43f62d8e47b1b27c610dde33f09a2aeb75c01
        plan: 3dd0a066d112c4a3027ffb72c0bce115db6b9bfc37f97c080e003ba3bf18a6c0
      bricks: 11
      distractors: 0
      attempts: 3
      orders: 610
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 34
      seed:
      - 2026
      - 4
      - 34
      benchmark_task: benchmark_tasks/tier4/task_034.yaml
      ground_truth: ground_truth/tier4/task_034.yaml
      plan: plans/tier4/task_034.plan.yaml
      sha256:
        benchmark_task: a0f9fa18fb1c74feceb5fb7d535c04a4eb7baaf25bbc61544b7acd5ea35c6ba4
        ground_truth: 561bb13f63479a7e9f94d0f6e389ae4f65a6260c8d7a0f93b325cf8db893bd52
        plan: f8d3bd98131f4c9fe70f6a62f1d81c12ed3c2744e43d6bde29c007ff9bb4715c
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 4741
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 12
    - index: 35
      seed:
      - 2026
      - 4
      - 35
      benchmark_task: benchmark_tasks/tier4/task_035.yaml
      ground_truth: ground_truth/tier4/task_035.yaml
      plan: plans/tier4/task_035.plan.yaml
      sha256:
        benchmark_task: a58b4186829db080f403d393b61619c13797127906f65adbe48fcaa37c038ff0
        ground_truth: 16ac6e7912645e877f1dab6d1a80f8618aea9780cffe7cf0c9194d6d1a7556b2
        plan: 716bb68128f9e653b7a88256fc23a0cf41d84973ce54ecfaba7d9e82fcfaee5f
      bricks: 9
      distractors: 0
      attempts: 2
      orders: 1667
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 36
      seed:
      - 2026
      - 4
      - 36
      benchmark_task: benchmark_tasks/tier4/task_036.yaml
      ground_truth: ground_truth/tier4/task_036.yaml
      plan: plans/tier4/task_036.plan.yaml
      sha256:
        benchmark_task: 9cfa39acc3f345f5a35f0bfb1e28d6f68b060b1a9ccab22cfe3fb0150ef01d31
        ground_truth: 363ca709c54eb6ba0923d1635f04d15eeadbe956eaf74dbd9ed235387eb82caf
        plan: 1e1ad2eecaa600554fc024b92253966cdaf829e81fbd64f06c63bebfbf0966db
      bricks: 9
      distractors: 0
      attempts: 23
      orders: 112
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 37
      seed:
      - 2026
      - 4
      - 37
      benchmark_task: benchmark_tasks/tier4/task_037.yaml
      ground_truth: ground_truth/tier4/task_037.yaml
      plan: plans/tier4/task_037.plan.yaml
      sha256:
        benchmark_task: 2fcf84080bd12cea9502ebc200891cdf2b0a2ad98bb686677a0ea836d4a9ae61
        ground_truth: df7576f4638595d177b41c97d8e57af4668635a5a38c8023ed8316538f0ad3c3
        plan: 1a457f739e81f5cb9638f923764bc0c49921df085d6c757085b690d8cc966fd3
      bricks: 9
      distractors: 0
      attempts: 1
      orders: 34
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 38
      seed:
      - 2026
      - 4
      - 38
      benchmark_task: benchmark_tasks/tier4/task_038.yaml
      ground_truth: ground_truth/tier4/task_038.yaml
      plan: plans/tier4/task_038.plan.yaml
      sha256:
        benchmark_task: 86dd189be038d68fc1f509c78d3ba67a59c486d8edd0e47767f81ed9cf1a6211
        ground_truth: caecc01f997ff698844cd89c782e05199f5f319b6b776906099f75ef55c1461c
        plan: 2eb5364ec4fb8ebe4cc24af436cb527fb125e3089a1d92d9a98581b72f1c1413
      bricks: 6
      distractors: 0
      attempts: 3
      orders: 23
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 39
      seed:
      - 2026
      - 4
      - 39
      benchmark_task: benchmark_tasks/tier4/task_039.yaml
      ground_truth: ground_truth/tier4/task_039.yaml
      plan: plans/tier4/task_039.plan.yaml
      sha256:
        benchmark_task: 0a0622ed29b93bbeea90af22b714e109e5d81e3ed0ac677766ed448089595d0c
        ground_truth: e121b07f47f8dc91d4312b613e3215aa9775c68269874c8161e183fe748055ef
        plan: d12fce4875bf25224acafddece9bf7199358b747e22d4d4c172b76cc1aedb752
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 67
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 40
      seed:
      - 2026
      - 4
      - 40
      benchmark_task: benchmark_tasks/tier4/task_040.yaml
      ground_truth: ground_truth/tier4/task_040.yaml
      plan: plans/tier4/task_040.plan.yaml
      sha256:
        benchmark_task: 6742b142e140dff843f65dcf559d734849c1edae907f03923ef96ffc06286736
        ground_truth: 073ef2ef637dc3220fd8748fcc3f23918f08209e55a5cbe8f1dda7cd6af38dbd
        plan: b0599aa8d46c8d3673f7ee0b835447ce859f3a3cd7db5936cd06852743f48c5b
      bricks: 6
      distractors: 0
      attempts: 3
      orders: 6
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 41
      seed:
      - 2026
      - 4
      - 41
      benchmark_task: benchmark_tasks/tier4/task_041.yaml
      ground_truth: ground_truth/tier4/task_041.yaml
      plan: plans/tier4/task_041.plan.yaml
      sha256:
        benchmark_task: d61ff42c586ccac8b4f896581482877912dfe6ec778f18041d3f10c8ea873c23
        ground_truth: a5941e7dcb4399e7588972d4d52cc63b255c50bdc4f1fece8a2dda28acbf2be7
        plan: c0d080f24438b0531d8d628b2612a8ac36c974655624c0fea67eeac0d18bf60f
      bricks: 10
      distractors: 0
      attempts: 5
      orders: 1377
      certificate:
        status: certified
        press_model: supported
        steps: 10
        states_explored: 10
    - index: 42
      seed:
      - 2026
      - 4
      - 42
      benchmark_task: benchmark_tasks/tier4/task_042.yaml
      ground_truth: ground_truth/tier4/task_042.yaml
      plan: plans/tier4/task_042.plan.yaml
      sha256:
        benchmark_task: 8349482a09b8032d4d50a4eb837ddd3e643b77d8f8f1e39ecd46cc08a9267851
        ground_truth: 7c777f544b23961210def5fd2ed50992a9035fd7987318070bb650bd9fcae711
        plan: 42be86d8a3d21d169af83b699806e64d7405d182338098e0ecbfbbf75d0d4e93
      bricks: 9
      distractors: 0
      attempts: 4
      orders: 149
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 43
      seed:
      - 2026
      - 4
      - 43
      benchmark_task: benchmark_tasks/tier4/task_043.yaml
      ground_truth: ground_truth/tier4/task_043.yaml
      plan: plans/tier4/task_043.plan.yaml
      sha256:
        benchmark_task: a430a8519f8489bba338cc717a83062cc3caf445caa545e423ac953bde300088
        ground_truth: ec0d4533f3047aaf96a616e1f2a6a0d8ede183f36bdc1fb2058c5d110222279e
        plan: a50135eb341efe59ba7994914116aee8307992e4609247920db284f44e836283
      bricks: 7
      distractors: 0
      attempts: 2
      orders: 50
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 44
      seed:
      - 2026
      - 4
      - 44
      benchmark_task: benchmark_tasks/tier4/task_044.yaml
      ground_truth: ground_truth/tier4/task_044.yaml
      plan: plans/tier4/task_044.plan.yaml
      sha256:
        benchmark_task: a90b48bfeeb6e25896fc51cb1a1fc5761eb48525217cd923cd66cf57a5f1c308
        ground_truth: 4eb8255643b5bf0c76c72c54192bcd7ea0fe5e19346f1353ebfa30c887c91217
        plan: 1686046cf02c8bd4dfcaf5ef90d800308b6fa9529dcb33c9bb5cd38449acafca
      bricks: 6
      distractors: 0
      attempts: 40
      orders: 10
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 45
      seed:
      - 2026
      - 4
      - 45
      benchmark_task: benchmark_tasks/tier4/task_045.yaml
      ground_truth: ground_truth/tier4/task_045.yaml
      plan: plans/tier4/task_045.plan.yaml
      sha256:
        benchmark_task: 3306e4a4bd8be920f2553e65467c91b7d870ee1bd011ab4e38aad82b80b2bc79
        ground_truth: b9fcf9cc25a682d27a49ca36fe2a5d70bd0545496ef4f27677594fde6dc144d6
        plan: 733639ed5e7067030ac5ec4b34c70c76f17e8623c25d543cc781476f3ad070e1
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 1320
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 12
    - index: 46
      seed:
      - 2026
      - 4
      - 46
      benchmark_task: benchmark_tasks/tier4/task_046.yaml
      ground_truth: ground_truth/tier4/task_046.yaml
      plan: plans/tier4/task_046.plan.yaml
      sha256:
        benchmark_task: 04f3afb239f6ce6bab9bd6e5cd4354cbf56611332ab8b3bbe9dfd985f56d45e2
        ground_truth: b85d49f38b5132099c74d2c6c8f25f7a6dc14982b8ee39b4b4f8c6fecc8e4c8e
        plan: bbf3ae521c5d935cb267f4c1605228513fbe1f4ba90ae8718b05705805ffbe34
      bricks: 12
      distractors: 0
      attempts: 15
      orders: 1040
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 47
      seed:
      - 2026
      - 4
      - 47
      benchmark_task: benchmark_tasks/tier4/task_047.yaml
      ground_truth: ground_truth/tier4/task_047.yaml
      plan: plans/tier4/task_047.plan.yaml
      sha256:
        benchmark_task: b1cc3e077e38efb4db7bdc3df7a426a7fb01a59666aac590ef6e3776056aeebe
        ground_truth: bcfb365d89b1b7ece673aad109dbc20ff1284cd12defe3fe25bc11c279947ac5
        plan: a2b1ef312740a5e3a5fd09c4833f6d5c74c9541d512123c855e1162346df3d55
      bricks: 12
      distractors: 0
      attempts: 45
      orders: 4784
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 48
      seed:
      - 2026
      - 4
      - 48
      benchmark_task: benchmark_tasks/tier4/task_048.yaml
      ground_truth: ground_truth/tier4/task_048.yaml
      plan: plans/tier4/task_048.plan.yaml
      sha256:
        benchmark_task: 619567bb40ac6405e015b09543d7bd7f887a4a2717b861c907e20e4dd3cc1592
        ground_truth: 1fe9a4e858c1051653c31f8897137bb89fc5b2dacf7744f22f3626a78331fbe1
        plan: 7d0968db301d479abb8e04516e0be2df0483e565956c9d685de0df9e6170e3e0
      bricks: 12
      distractors: 0
      attempts: 9
      orders: 819
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 49
      seed:
      - 2026
      - 4
      - 49
      benchmark_task: benchmark_tasks/tier4/task_049.yaml
      ground_truth: ground_truth/tier4/task_049.yaml
      plan: plans/tier4/task_049.plan.yaml
      sha256:
        benchmark_task: 93658aa6c18573899bf0a16bb10457d9ecb2744fabd897523e53ff89fe13e247
        ground_truth: c5d3bfdee3303876b39197db9b2a49a535c3dce269a125e00c6182289a2ae2d7
        plan: 4d3848f9b23955e2be56a42c987f39f3a4a5d22453ff8c350ef27225abaf596a
      bricks: 11
      distractors: 0
      attempts: 7
      orders: 11453
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 50
      seed:
      - 2026
      - 4
      - 50
      benchmark_task: benchmark_tasks/tier4/task_050.yaml
      ground_truth: ground_truth/tier4/task_050.yaml
      plan: plans/tier4/task_050.plan.yaml
      sha256:
        benchmark_task: 32207b6bb0a3ca8612a2022800a2e5d117c39185242eed176cf38e9966a288e9
        ground_truth: 388d7378638d7564482c4da09f6c32ef2706e41af51b71304c71671b71b2fa78
        plan: f5399d88d17e3f2536fc6c79ce718bda1193d5b1d1798cbb1b97111c861c7bda
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 20
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 51
      seed:
      - 2026
      - 4
      - 51
      benchmark_task: benchmark_tasks/tier4/task_051.yaml
      ground_truth: ground_truth/tier4/task_051.yaml
      plan: plans/tier4/task_051.plan.yaml
      sha256:
        benchmark_task: 95074c81d0f673980ff5d039b40b26a5916c0b2d5d1ca51680c8774fd77e5d5f
        ground_truth: 848badef65c4eb5ef8bfea5d77d9a450c05b37dfe4cc23e0691cbf597a036fd6
        plan: 273a1ad4867fc6b85586e1101c03d8143c71dbb8968ab051185f0c2407b63414
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 12
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 7
    - index: 52
      seed:
      - 2026
      - 4
      - 52
      benchmark_task: benchmark_tasks/tier4/task_052.yaml
      ground_truth: ground_truth/tier4/task_052.yaml
      plan: plans/tier4/task_052.plan.yaml
      sha256:
        benchmark_task: 7735fe9f5f37060896ee002012cb486232ae94c5355f2302b4f2869de4a4c72f
        ground_truth: c90aaaea7491ab9051b6f0d27529af45af0d17282b7874de51861314a6a06031
        plan: b82b72e5ccd8d03dd14ea0f977cfa9c71ff9a5a2aebafac2bef30555e29dd228
      bricks: 6
      distractors: 0
      attempts: 40
      orders: 21
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 53
      seed:
      - 2026
      - 4
      - 53
      benchmark_task: benchmark_tasks/tier4/task_053.yaml
      ground_truth: ground_truth/tier4/task_053.yaml
      plan: plans/tier4/task_053.plan.yaml
      sha256:
        benchmark_task: d443223ba49885befe24d20b09abd1a5b52638c904e8e6e55d186597f427ab67
        ground_truth: 1a8da674fac5b93edc242ee348dfcd0370840c86b8f33f0111c7888a63c5d579
        plan: c42db45784c67eeddfc670ae7205c34a4063c2e926542130177807f27eb725fd
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 15
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 54
      seed:
      - 2026
      - 4
      - 54
      benchmark_task: benchmark_tasks/tier4/task_054.yaml
      ground_truth: ground_truth/tier4/task_054.yaml
      plan: plans/tier4/task_054.plan.yaml
      sha256:
        benchmark_task: 275c1357c293026c4a7ffd3602ea36fcac4e4c5b28b85e1f1e5fd6cec38cd23e
        ground_truth: e25674b19594326741a48861c7d117f5bebff6da8d857132cb81e9d11bb0f4e1
        plan: 004b3c38beec260e7233d641c3941067304b5fc4feb7ca6623c2972860e9674d
      bricks: 11
      distractors: 0
      attempts: 4
      orders: 1294
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 55
      seed:
      - 2026
      - 4
      - 55
      benchmark_task: benchmark_tasks/tier4/task_055.yaml
      ground_truth: ground_truth/tier4/task_055.yaml
      plan: plans/tier4/task_055.plan.yaml
      sha256:
        benchmark_task: 1243b85aff91cd1b1bd9ae0145f199f03da9c7b1b3e1205d7e7e5930240ef7da
        ground_truth: a98fe838ddefd207103715adf8aa14de0a7db9b05c092daaed389f80ca1a9c59
        plan: 6a2844aad15f0d21bbadcfe84a5fe75d4cc57e45b334954546ea8d9057898724
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 30
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 56
      seed:
      - 2026
      - 4
      - 56
      benchmark_task: benchmark_tasks/tier4/task_056.yaml
      ground_truth: ground_truth/tier4/task_056.yaml
      plan: plans/tier4/task_056.plan.yaml
      sha256:
        benchmark_task: d29c8bf982f33ebc3cd697583e59e9d57474e728ed0799ca5a361c03776d177d
        ground_truth: e1a9f00bd840212f2146391ae8d3a99ca44dd00e0df1e159793fbf5a5d5da33e
        plan: 85a5f5ac4a71358c926d44b21bf5b49f5740797cc0979a1d42d58212ec853ce0
      bricks: 12
      distractors: 0
      attempts: 14
      orders: 556
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 57
      seed:
      - 2026
      - 4
      - 57
      benchmark_task: benchmark_tasks/tier4/task_057.yaml
      ground_truth: ground_truth/tier4/task_057.yaml
      plan: plans/tier4/task_057.plan.yaml
      sha256:
        benchmark_task: 4043bd16c1a4f7d5e59f03fd06dc285977c1f3be9d4912fe9d4c0685893c0639
        ground_truth: 3eb9edefd9a88dec035b92e57d26d42930b9d13ef09e1c8f90350d31579185cc
        plan: 05210a633aa196934489daeaa0fd4d19b356e9a4bf05785e14373e41b11ee035
      bricks: 11
      distractors: 0
      attempts: 7
      orders: 3901
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 58
      seed:
      - 2026
      - 4
      - 58
      benchmark_task: benchmark_tasks/tier4/task_058.yaml
      ground_truth: ground_truth/tier4/task_058.yaml
      plan: plans/tier4/task_058.plan.yaml
      sha256:
        benchmark_task: 609205bc5af906d4c6eca751f92f922e06a8e1b2ed2d19cdc22d1782c4738c5b
        ground_truth: 60b7e740de0394abe7e9ae14c9bd5963c58419d129ad08cb5230393f45e6acd2
        plan: f10603f7488a0d58102731b325b302aa0fca1a9e48828e07c515a08788767e3d
      bricks: 10
      distractors: 0
      attempts: 7
      orders: 132
      certificate:
        status: certified
        press_model: supported
        steps: 10
        states_explored: 10
    - index: 59
      seed:
      - 2026
      - 4
      - 59
      benchmark_task: benchmark_tasks/tier4/task_059.yaml
      ground_truth: ground_truth/tier4/task_059.yaml
      plan: plans/tier4/task_059.plan.yaml
      sha256:
        benchmark_task: 4e41b48084f86cb9bacb5b69ec07975990f99589b5f590e8d668e8ff9f1f390d
        ground_truth: 7685201771d3feb4fe94e4337432123a7940ad2b0f51d244afe7e91e2bb7d7b5
        plan: 3609b3ab0e66837e2c73afc367fa7759a4a7d93d24b9fdcabf122af33199d7a2
      bricks: 12
      distractors: 0
      attempts: 2
      orders: 2578
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 60
      seed:
      - 2026
      - 4
      - 60
      benchmark_task: benchmark_tasks/tier4/task_060.yaml
      ground_truth: ground_truth/tier4/task_060.yaml
      plan: plans/tier4/task_060.plan.yaml
      sha256:
        benchmark_task: 5744dacbc71427f8d973fe2ae8eea825d737d87d6b733deb229b7c834b0f97b6
        ground_truth: 48a0e799ddb0717f25f4f121e2f5b1819427628a14f994fca9bbecc6055ac605
        plan: b5f79e95c59f92138364c231a91eeef84068fc8e24919e51544114a8d07a4b52
      bricks: 8
      distractors: 0
      attempts: 4
      orders: 258
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 9
    - index: 61
      seed:
      - 2026
      - 4
      - 61
      benchmark_task: benchmark_tasks/tier4/task_061.yaml
      ground_truth: ground_truth/tier4/task_061.yaml
      plan: plans/tier4/task_061.plan.yaml
      sha256:
        benchmark_task: 00e06fa2884a4c70f484ef941ed32fc349d912e963353422009201babd96aaca
        ground_truth: 0d16d03271ab0390a3e7216b624c085723761c0c2e6e98c7242c5c330555dad3
        plan: 92098df9ab966ed3b2e3d1c0d61ce76056102b60532aa84adb6bee49cabf9368
      bricks: 12
      distractors: 0
      attempts: 1
      orders: 3576
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 62
      seed:
      - 2026
      - 4
      - 62
      benchmark_task: benchmark_tasks/tier4/task_062.yaml
      ground_truth: ground_truth/tier4/task_062.yaml
      plan: plans/tier4/task_062.plan.yaml
      sha256:
        benchmark_task: ba5c9b7708d05272218bb2134f3507e8f3b083729388dbb6f53211a51bbd4207
        ground_truth: 49800b5ffc3c6c94aa2dedc9b4f457fee6935c14a14c0dedfe0fa9b6b5891439
        plan: a715abd3f75d63ab718c19785b89c33cff54126f160affa47b41b3baf2472b14
      bricks: 11
      distractors: 0
      attempts: 5
      orders: 177
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 63
      seed:
      - 2026
      - 4
      - 63
      benchmark_task: benchmark_tasks/tier4/task_063.yaml
      ground_truth: ground_truth/tier4/task_063.yaml
      plan: plans/tier4/task_063.plan.yaml
      sha256:
        benchmark_task: a61a8f4188379e9cfb6cf233cd831675a3c965861a496ce888592fd15ccf4d7d
        ground_truth: 20d88afb2cea65fcc1abd874555d4991644814e4ec0a235a589a3d90ddb24109
        plan: fd1bd00af8f7f01514652f343a6d2fe5c481b91488581607dbe46e41bf2b526a
      bricks: 6
      distractors: 0
      attempts: 5
      orders: 16
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 64
      seed:
      - 2026
      - 4
      - 64
      benchmark_task: benchmark_tasks/tier4/task_064.yaml
      ground_truth: ground_truth/tier4/task_064.yaml
      plan: plans/tier4/task_064.plan.yaml
      sha256:
        benchmark_task: 3b1452a4df15a9c6460273ee4b02589fbfa4850c0de90aeda5024b2233780276
        ground_truth: edad389a0aa37a04299479df63b4e115536ef12e395686b12ad25a4c52040c09
        plan: 7f1c75c5ec6fcd4e0bd09fa5ba841ba1b7c113ed2a17a7b8c0c351f37ecbc7fd
      bricks: 9
      distractors: 0
      attempts: 1
      orders: 275
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 65
      seed:
      - 2026
      - 4
      - 65
      benchmark_task: benchmark_tasks/tier4/task_065.yaml
      ground_truth: ground_truth/tier4/task_065.yaml
      plan: plans/tier4/task_065.plan.yaml
      sha256:
        benchmark_task: fed47ad7420f1befe3e266758ce006ed75bd71796abb66919e2e9d50a31c3b8f
        ground_truth: f2b73ef04e74a88ec66d44996405125428fad369bad57723835ad8e046773313
        plan: 652143eb7d6241efd1071e35be35cdcc18b2ca241563ba747039f3c1b47964d5
      bricks: 12
      distractors: 0
      attempts: 3
      orders: 7130
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 66
      seed:
      - 2026
      - 4
      - 66
      benchmark_task: benchmark_tasks/tier4/task_066.yaml
      ground_truth: ground_truth/tier4/task_066.yaml
      plan: plans/tier4/task_066.plan.yaml
      sha256:
        benchmark_task: 5e25941ffd8bb00caf3b66e9e800f8f448ffa8460fd6650e9836a46720adbace
        ground_truth: 59208a20638b9594c6bd7fbbc2e40a5197623dee1709f79cdbad0dbaa0d22663
        plan: 7f832363436fc559486f4df4bcf0f30a7ea68cd91d07c5826a336e52f3a31dd3
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 19
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 67
      seed:
      - 2026
      - 4
      - 67
      benchmark_task: benchmark_tasks/tier4/task_067.yaml
      ground_truth: ground_truth/tier4/task_067.yaml
      plan: plans/tier4/task_067.plan.yaml
      sha256:
        benchmark_task: 782b57303044bc871266de115ca7c6b19fd07cd96d857abe79c6a6f67fe90bdf
        ground_truth: 09a845b74fbc4b9a6c22ed8b2c1c0a0625e341ff489a9a24ec8569082f39cb08
        plan: 12afce264093a364dfadc7a95286bb9350d094e1f5c686f2a42b45a1b2b4d40b
      bricks: 10
      distractors: 0
      attempts: 3
      orders: 114
      certificate:
        status: certified
        press_model: supported
        steps: 10
        states_explored: 11
    - index: 68
      seed:
      - 2026
      - 4
      - 68
      benchmark_task: benchmark_tasks/tier4/task_068.yaml
      ground_truth: ground_truth/tier4/task_068.yaml
      plan: plans/tier4/task_068.plan.yaml
      sha256:
        benchmark_task: b01688a469b4dc677dda9452f906a866b7fc4632a87913eff5efb4ee9c212e9b
        ground_truth: 9340423b27a00198c10044c4b9c4ecdf76a781944a9fb26fa9c654309f648440
        plan: 1e3578f71b2690482e6bba43a170a3c5c0706cc8fa216a7f11e32381e678603a
      bricks: 6
      distractors: 0
      attempts: 4
      orders: 16
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 7
    - index: 69
      seed:
      - 2026
      - 4
      - 69
      benchmark_task: benchmark_tasks/tier4/task_069.yaml
      ground_truth: ground_truth/tier4/task_069.yaml
      plan: plans/tier4/task_069.plan.yaml
      sha256:
        benchmark_task: 518306dd8c423f1729a2f046c7ec1e688e5c4beaaa03bf010de79f02d807a6b2
        ground_truth: 2b7881ad7a1c85b08025ac4be2a681d3886aab985d53cd847578f082233ebad4
        plan: 4afda7e5b84c1c8c34fbf6e71edb5b1c03f018793cbc6ef105b2c1f8eeaee5fd
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 16
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 7
    - index: 70
      seed:
      - 2026
      - 4
      - 70
      benchmark_task: benchmark_tasks/tier4/task_070.yaml
      ground_truth: ground_truth/tier4/task_070.yaml
      plan: plans/tier4/task_070.plan.yaml
      sha256:
        benchmark_task: bef415fdfa3982bc5ae2f04ae535da3db7d754376435dc36eed547521fa3b467
        ground_truth: 3824646c3d7f3064e57ccb2e128a7f5758bc52680fbd035e4a69ae9d3bcf4783
        plan: bec4987c2658c50cf4e031e53f65712328375704d1acddd9bae5ffb165e31d30
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 15
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 71
      seed:
      - 2026
      - 4
      - 71
      benchmark_task: benchmark_tasks/tier4/task_071.yaml
      ground_truth: ground_truth/tier4/task_071.yaml
      plan: plans/tier4/task_071.plan.yaml
      sha256:
        benchmark_task: a45e0bbe2b95040864783d9a1a83be7b4a1021943aca964db34476147e4c0813
        ground_truth: 859a4a30fc1a278990069238b3f35d72a7450abca73b93d92959fff73b1eadee
        plan: 10ee22f3aaebb07fcb3fa0f57ed122af81d0f8f314894aedfb8435438dc8cd3f
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 28
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 72
      seed:
      - 2026
      - 4
      - 72
      benchmark_task: benchmark_tasks/tier4/task_072.yaml
      ground_truth: ground_truth/tier4/task_072.yaml
      plan: plans/tier4/task_072.plan.yaml
      sha256:
        benchmark_task: b678170211b12ae0495e041faffeaf98153d306eefbb29c8b46f152b091ecbb3
        ground_truth: 25eab2958ff1210872a3198b0d828d523e028f77b0e987ba937bd13679df982e
        plan: 94154e16e559e78ce82381cee4da77f4c0ff120fb435044bc2f32c3cf7610238
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 21
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 73
      seed:
      - 2026
      - 4
      - 73
      benchmark_task: benchmark_tasks/tier4/task_073.yaml
      ground_truth: ground_truth/tier4/task_073.yaml
      plan: plans/tier4/task_073.plan.yaml
      sha256:
        benchmark_task: 61b0e315c84f8bf33ad8252e69d300eedfd6b74a9f6e8ef19955c06e62d2f245
        ground_truth: c4ad39e4b39b977fe0552a8711e25bca3a9b051ac5a06b88ce5444830072ea16
        plan: 3b89668bb282a3518ccb44b618964930d162c87ec220710f3e46e1eb83a7fdb2
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 14
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 74
      seed:
      - 2026
      - 4
      - 74
      benchmark_task: benchmark_tasks/tier4/task_074.yaml
      ground_truth: ground_truth/tier4/task_074.yaml
      plan: plans/tier4/task_074.plan.yaml
      sha256:
        benchmark_task: d609c07fffbe183a8f9d570c03c7cdcc754635162b10005d074ca9826f26c0a8
        ground_truth: a127b7df3f202720190a6f8c6bf00e8a4c27de1c811cd4f7991e2963dc5f2781
        plan: 49b5b90bf14417c4376128862d5a35bd2912ed3c5ebab402a48dfe0f533af9eb
      bricks: 12
      distractors: 0
      attempts: 10
      orders: 16033
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 75
      seed:
      - 2026
      - 4
      - 75
      benchmark_task: benchmark_tasks/tier4/task_075.yaml
      ground_truth: ground_truth/tier4/task_075.yaml
      plan: plans/tier4/task_075.plan.yaml
      sha256:
        benchmark_task: 04934c9f16fe944bf387a4939e9b54df3172d144126da47a049565f76518d7ce
        ground_truth: feeb4c2f5b80be2b7b0bf23db3fae252590b4c1b1d1b6ede0c443689006afaa0
        plan: 98c236f70afd25c053aa52ba7a6fe87a91b2c6761a9435d87380912f959f6694
      bricks: 8
      distractors: 0
      attempts: 24
      orders: 32
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 76
      seed:
      - 2026
      - 4
      - 76
      benchmark_task: benchmark_tasks/tier4/task_076.yaml
      ground_truth: ground_truth/tier4/task_076.yaml
      plan: plans/tier4/task_076.plan.yaml
      sha256:
        benchmark_task: a8759ca6e660867edce1000bca7d741ffc11e36074cc435ced3079adb4f77873
        ground_truth: 553b7a341903f40c72b4adc08a8a3d42704ec9c05fd33c87d3a074a406c821f3
        plan: 383fe6b3654b0f0d2561b1270a0a6172f9f3d356893862b378dde80006c685ff
      bricks: 6
      distractors: 0
      attempts: 6
      orders: 28
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 77
      seed:
      - 2026
      - 4
      - 77
      benchmark_task: benchmark_tasks/tier4/task_077.yaml
      ground_truth: ground_truth/tier4/task_077.yaml
      plan: plans/tier4/task_077.plan.yaml
      sha256:
        benchmark_task: 9ae2560354dbfb7f0b6304d8caab65b71c01eb51253948e202d29bd608eb3a26
        ground_truth: 508fde1e0419528d7860ce9a32f35c145479932e1bd09a69a8f46ad43ebe24a4
        plan: bb8514abfa7f986fd7d0900aa4769acef63bdf372f47a5c79790c28cb6c02689
      bricks: 10
      distractors: 0
      attempts: 1
      orders: 444
      certificate:
        status: certified
        press_model: supported
        steps: 10
        states_explored: 10
    - index: 78
      seed:
      - 2026
      - 4
      - 78
      benchmark_task: benchmark_tasks/tier4/task_078.yaml
      ground_truth: ground_truth/tier4/task_078.yaml
      plan: plans/tier4/task_078.plan.yaml
      sha256:
        benchmark_task: fffe3ea0fc689e39e7aed95b470d3f434ed8b18266ead7dcc82cbc28900bc943
        ground_truth: 6cd0149e93c8241031ed8c53e8925465043b283d92b4a258bcdfba25dd695ee7
        plan: 0a30c2365b17bc22ed206f74d51ef723917540e8f5c610522deedc81f43ad242
      bricks: 6
      distractors: 0
      attempts: 10
      orders: 49
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 79
      seed:
      - 2026
      - 4
      - 79
      benchmark_task: benchmark_tasks/tier4/task_079.yaml
      ground_truth: ground_truth/tier4/task_079.yaml
      plan: plans/tier4/task_079.plan.yaml
      sha256:
        benchmark_task: 2cf1ef6b5c15fe9d870141456a8b21c87c214613a0cca44ab81713eb4d84a409
        ground_truth: c27443eb63e1c88df98fbca9116a8f5750800e983ce441149f118cdceb6e3b2f
        plan: a3cbf7e44aa3d56ce4019fd71aaeaaa5c611e14fd63934e1b6c0d9229e07e27a
      bricks: 12
      distractors: 0
      attempts: 4
      orders: 4323
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 80
      seed:
      - 2026
      - 4
      - 80
      benchmark_task: benchmark_tasks/tier4/task_080.yaml
      ground_truth: ground_truth/tier4/task_080.yaml
      plan: plans/tier4/task_080.plan.yaml
      sha256:
        benchmark_task: 5bda27c4146a5b22ff4aff70f33a03c3242aca1d009e5146e44b07541e31691c
        ground_truth: db8ad321a418782f147500249078ba25fc25b2898d4ab35bca97345a279b347c
        plan: 4809570df445f1b8801e2b32f5b5db73d71a231909f9b890d7699359e265872b
      bricks: 8
      distractors: 0
      attempts: 7
      orders: 46
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 81
      seed:
      - 2026
      - 4
      - 81
      benchmark_task: benchmark_tasks/tier4/task_081.yaml
      ground_truth: ground_truth/tier4/task_081.yaml
      plan: plans/tier4/task_081.plan.yaml
      sha256:
        benchmark_task: 6a883128ce849db18a18b077b7dee0a05a23b3796c61c1b503d633bf63b6a01c
        ground_truth: f3e191df6702cadaecd4194afb7f159c5a9330c190a0cc2fce0fe91a67454000
        plan: 6bb29cc26788076d2dc29b871d585fb2fc7bcd3f7fa7fe2eb8ea21360b5de7fe
      bricks: 8
      distractors: 0
      attempts: 2
      orders: 18
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 82
      seed:
      - 2026
      - 4
      - 82
      benchmark_task: benchmark_tasks/tier4/task_082.yaml
      ground_truth: ground_truth/tier4/task_082.yaml
      plan: plans/tier4/task_082.plan.yaml
      sha256:
        benchmark_task: df3cd0e0382b8e76e9b9524f7313deb30b5cdf4695b070612b5353809f0918ad
        ground_truth: 43432ed60df72e887dad73d9cd13f54451a6f7748aa712dc4fe7c2f2603ec8da
        plan: b7f7a4ea31a54085226839403bba9fe0e5db5016007e305170c4bc1a81949f57
      bricks: 9
      distractors: 0
      attempts: 5
      orders: 780
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 10
    - index: 83
      seed:
      - 2026
      - 4
      - 83
      benchmark_task: benchmark_tasks/tier4/task_083.yaml
      ground_truth: ground_truth/tier4/task_083.yaml
      plan: plans/tier4/task_083.plan.yaml
      sha256:
        benchmark_task: 3c808565a5b099912018b278c3b46258a36239206879f76f123a57f18f6adc77
        ground_truth: c11c68ec87e87f075b2a4cdfdd0161dc1a48d4e18d58196a8cf0b445bfb4e28d
        plan: 02bb5da5238899f273e4f73451347ace85f1268be4a97c3c85fe634ca411a89a
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 18
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 84
      seed:
      - 2026
      - 4
      - 84
      benchmark_task: benchmark_tasks/tier4/task_084.yaml
      ground_truth: ground_truth/tier4/task_084.yaml
      plan: plans/tier4/task_084.plan.yaml
      sha256:
        benchmark_task: e0683643acac5759f2225a2c4b6e6435c933c37d4d0ba2f1dd828bdc0581daf0
        ground_truth: 7c810baf40b4259b665a1dfd842f1c74da03f24786b6d9660fdefaa18a879ff4
        plan: adba8dee150fb539d5b9cd0c700b96a8120831c360fab5feb7065cf2a6604f60
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 30
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 85
      seed:
      - 2026
      - 4
      - 85
      benchmark_task: benchmark_tasks/tier4/task_085.yaml
      ground_truth: ground_truth/tier4/task_085.yaml
      plan: plans/tier4/task_085.plan.yaml
      sha256:
        benchmark_task: eff79b8353e2979f7a22f4aea0361dc1ae6bd2895d793b7c0903ee628866ed29
        ground_truth: fe4a35c7ac27991becccde659bbb328dc33f665ca6c9c27611ecd1e1b5ffdea3
        plan: fc22aff0dd213ebe40df8a754185a33b3fcfb605bdc5db1d6da4f10bc33efeea
      bricks: 8
      distractors: 0
      attempts: 4
      orders: 92
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 86
      seed:
      - 2026
      - 4
      - 86
      benchmark_task: benchmark_tasks/tier4/task_086.yaml
      ground_truth: ground_truth/tier4/task_086.yaml
      plan: plans/tier4/task_086.plan.yaml
      sha256:
        benchmark_task: 0ab7b6ff1b8c3f9d168a7ef954dfe539ea7e75abf9c69ba49c40aba25af6b2c3
        ground_truth: 579c7a1068675efc44c009c40336126246c88851d7de0eb4501a518ba63991c8
        plan: 7cf2882b36484909351a9916782a1eddae1f4d2ab7604dc29cc461289ab3790f
      bricks: 10
      distractors: 0
      attempts: 3
      orders: 918
      certificate:
        status: certified
        press_model: supported
        steps: 10
        states_explored: 10
    - index: 87
      seed:
      - 2026
      - 4
      - 87
      benchmark_task: benchmark_tasks/tier4/task_087.yaml
      ground_truth: ground_truth/tier4/task_087.yaml
      plan: plans/tier4/task_087.plan.yaml
      sha256:
        benchmark_task: d35b393498c04fe2d3f94ff72b3eb1c956e5dd512c195be4b7ea7f2f940ef335
        ground_truth: 5cb8accf1c647236749ed055150b0f2350f64ed91c0ed57a1b1ade007977d575
        plan: 913ab17aa2d7fd8bf29b510381ce363581a667db5386a9a367bd61d5aadede28
      bricks: 6
      distractors: 0
      attempts: 7
      orders: 16
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 88
      seed:
      - 2026
      - 4
      - 88
      benchmark_task: benchmark_tasks/tier4/task_088.yaml
      ground_truth: ground_truth/tier4/task_088.yaml
      plan: plans/tier4/task_088.plan.yaml
      sha256:
        benchmark_task: cba2868b0eb5ffb99942621d141ee88172457dd065714864fbdf335ed51db8a8
        ground_truth: c54fec686c040f0ef5383736abe2154e97d018544af6273400b9bb5b94ff37df
        plan: 61ec420d193c439492bcc39e9a85d35408879621c9a9fae6a5766e73863a195c
      bricks: 6
      distractors: 0
      attempts: 5
      orders: 6
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 89
      seed:
      - 2026
      - 4
      - 89
      benchmark_task: benchmark_tasks/tier4/task_089.yaml
      ground_truth: ground_truth/tier4/task_089.yaml
      plan: plans/tier4/task_089.plan.yaml
      sha256:
        benchmark_task: a26b4e1047d119e65b1ce48ba0a75ee31ecaf02d81e14474e89bb71afa863c97
        ground_truth: e209684630244c6b56169feba6f46edadc32279a941070d8d3ff838e854a352d
        plan: 114b77b7999bd9baa2c18a84330fae248ffecb4c2c81d61f1aa56da6e682354e
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 12
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 90
      seed:
      - 2026
      - 4
      - 90
      benchmark_task: benchmark_tasks/tier4/task_090.yaml
      ground_truth: ground_truth/tier4/task_090.yaml
      plan: plans/tier4/task_090.plan.yaml
      sha256:
        benchmark_task: dce26460db5665cdcf291b49ac05d13bd13f92bf26df0efd8b206ec103add8ed
        ground_truth: ef50250e8bbe9331393611aa02684375c9085743300b2e73dbb4cc0bb19702c2
        plan: 193a09da2b46ea90af68dd2eb945332e96ffd2cb96b7a944f62bfc21f4a52ce8
      bricks: 11
      distractors: 0
      attempts: 6
      orders: 2524
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 12
    - index: 91
      seed:
      - 2026
      - 4
      - 91
      benchmark_task: benchmark_tasks/tier4/task_091.yaml
      ground_truth: ground_truth/tier4/task_091.yaml
      plan: plans/tier4/task_091.plan.yaml
      sha256:
        benchmark_task: 4a1fcf27957c3f216ec84fa09c05151b19102a4a20129b58603a03cc0a742775
        ground_truth: 6fe089fef5b169998631fd9117449b2a743f78082629bc080d87b8e6cdfa7bde
        plan: 9e150b965494657998971ef39f355e6d981e70827b0a49568dd19a7a3c7e2389
      bricks: 10
      distractors: 0
      attempts: 4
      orders: 798
      certificate:
        status: certified
        press_model: supported
        steps: 10
        states_explored: 10
    - index: 92
      seed:
      - 2026
      - 4
      - 92
      benchmark_task: benchmark_tasks/tier4/task_092.yaml
      ground_truth: ground_truth/tier4/task_092.yaml
      plan: plans/tier4/task_092.plan.yaml
      sha256:
        benchmark_task: 30ec3f85b20f7b6f4d22b129a2280c58de1a817d4efc4ed606c08114201d551d
        ground_truth: 27ca3a85ecc04ccb9afc0862a51ebbd853560e152ec7d72a4b9f9e2e17c3487a
        plan: 8dc1651a641624208166b3cf987155585304c5b9f93288b76ab53ed351f82dc3
      bricks: 12
      distractors: 0
      attempts: 5
      orders: 27302
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 93
      seed:
      - 2026
      - 4
      - 93
      benchmark_task: benchmark_tasks/tier4/task_093.yaml
      ground_truth: ground_truth/tier4/task_093.yaml
      plan: plans/tier4/task_093.plan.yaml
      sha256:
        benchmark_task: a8c81085e3a87e23e1b8e7e1430ecdc82bcc8d86997a2afb2e4be6282520f4d4
        ground_truth: 5b615eb2d2684224ea184463cbf50eafe07cb1dbf3e47de0b8650964b2395920
        plan: c0c923e3861faee69f5d0668956ac23fbfae9b649f2e8a92a533e6b60c2040ec
      bricks: 12
      distractors: 0
      attempts: 5
      orders: 6416
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 13
    - index: 94
      seed:
      - 2026
      - 4
      - 94
      benchmark_task: benchmark_tasks/tier4/task_094.yaml
      ground_truth: ground_truth/tier4/task_094.yaml
      plan: plans/tier4/task_094.plan.yaml
      sha256:
        benchmark_task: 3d54770765682f34286aa80499b308d288647556f531aaafea426c2fcb588c65
        ground_truth: d58801402f3df8b99f82b2244ac6b53eee233096c1b86a9683c58fc1385c1e20
        plan: 58f8ab5c1e58b5cf1e5bdefc339b4ba306d47acd675bcfdfa3ad0da46382ec03
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 13
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 95
      seed:
      - 2026
      - 4
      - 95
      benchmark_task: benchmark_tasks/tier4/task_095.yaml
      ground_truth: ground_truth/tier4/task_095.yaml
      plan: plans/tier4/task_095.plan.yaml
      sha256:
        benchmark_task: d645048cd901cef7f00814cdc060c3f1bd4ab9b0c6398934cd715bc9168d62de
        ground_truth: db542748c465c984627b0ac091c1f8cc4992e9757c0742ee7a79f0f70813b339
        plan: 0885259e1852f531435ed916ef4ca062e6a4d98da0ff3a7fe98df04a6dfc7ec1
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 21
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 96
      seed:
      - 2026
      - 4
      - 96
      benchmark_task: benchmark_tasks/tier4/task_096.yaml
      ground_truth: ground_truth/tier4/task_096.yaml
      plan: plans/tier4/task_096.plan.yaml
      sha256:
        benchmark_task: 1e2fa2abd86d0ed2a32055ab785315409c8bae212061b098a01e238ee0adf134
        ground_truth: e07df034df3cae9142954037ea98b15a348390fa6b15e0a66e65bcf81498cf3f
        plan: 56ac2273a14fbee163ce09af79c78ac5c06ce81a0f307e62162db168c436e08f
      bricks: 8
      distractors: 0
      attempts: 3
      orders: 68
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 9
    - index: 97
      seed:
      - 2026
      - 4
      - 97
      benchmark_task: benchmark_tasks/tier4/task_097.yaml
      ground_truth: ground_truth/tier4/task_097.yaml
      plan: plans/tier4/task_097.plan.yaml
      sha256:
        benchmark_task: 3ef0fdff9d26c1da5c7dc841edf0a4be4c56254fa6b21a8e2327a49fdd3320a8
        ground_truth: c39e7c5577084f58550f58bef48577bc9c4af71f5473cc09a5f87db453833dc9
        plan: 23c8b7ef0a120975b4d405279a763e4ef2deb59736452ce8802396eb289b005f
      bricks: 9
      distractors: 0
      attempts: 2
      orders: 399
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 98
      seed:
      - 2026
      - 4
      - 98
      benchmark_task: benchmark_tasks/tier4/task_098.yaml
      ground_truth: ground_truth/tier4/task_098.yaml
      plan: plans/tier4/task_098.plan.yaml
      sha256:
        benchmark_task: 7cbb10f017d793b581dbfdcfc1acfe1eec2824b159a9a048734fcfba5eca6645
        ground_truth: 62265643f62b4a347f6f7a70e3c09c5901d04fd7c025927b7f2b773f205059d2
        plan: b382ee9006454a6594ec2ed4a569eb63587b0f9f420a5e245ec845baec31a719
      bricks: 6
      distractors: 0
      attempts: 46
      orders: 14
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 99
      seed:
      - 2026
      - 4
      - 99
      benchmark_task: benchmark_tasks/tier4/task_099.yaml
      ground_truth: ground_truth/tier4/task_099.yaml
      plan: plans/tier4/task_099.plan.yaml
      sha256:
        benchmark_task: ebe4fd1edc83b9b641f7c4e7831ee3818f8e5009345671e57533999072043473
        ground_truth: f30a11474b62ed788c31d77684ddbbb95f3634cc39cb8ad1141ec7fad1a1d590
        plan: 2a78af608ba672a7657b8547c691377451c39dc8ba7ad978f38b2189b96eec62
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 14
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 100
      seed:
      - 2026
      - 4
      - 100
      benchmark_task: benchmark_tasks/tier4/task_100.yaml
      ground_truth: ground_truth/tier4/task_100.yaml
      plan: plans/tier4/task_100.plan.yaml
      sha256:
        benchmark_task: 3f24af80c6e7be6aec1af3557da45c6ef8fef681aff7dd8afaceccc9833666ae
        ground_truth: 56d48733213addab3807cf4179d85b33f94725c0db91402c693c995fe0a22c7f
        plan: ea9a8e82d20afccccfa1aacb7d1f71bb8feea4a1bacf0b713300023b349fb819
      bricks: 11
      distractors: 0
      attempts: 4
      orders: 906
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
