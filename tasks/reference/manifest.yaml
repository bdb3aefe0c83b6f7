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
      sha256: 56b0c31c080a7571ed7372d6c0ec5b86ba5010e794f86c6bb5d1d9a4ed16634d
    tier_profile:
      name: released
      sha256: 39ee5355fc4b95ef717770d8dd1ce006e99717c0f135a8cccfd61ed02c5016ab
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
      sha256: 56b0c31c080a7571ed7372d6c0ec5b86ba5010e794f86c6bb5d1d9a4ed16634d
    tier_profile:
      name: released
      sha256: 39ee5355fc4b95ef717770d8dd1ce006e99717c0f135a8cccfd61ed02c5016ab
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
      sha256: 56b0c31c080a7571ed7372d6c0ec5b86ba5010e794f86c6bb5d1d9a4ed16634d
    tier_profile:
      name: released
      sha256: 39ee5355fc4b95ef717770d8dd1ce006e99717c0f135a8cccfd61ed02c5016ab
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
        benchmark_task: e57cddfe5197b7ef38f3a0177fcdacf6acdf1d60f185e4f475a6f95ec2cd3171
        ground_truth: 60e90fc79ca27d1c6418213cfed9e4da3a7e88640b55f76f12c4f7baeb4554b0
        plan: a0cded350fe1edf3b6121568f6f24cd637c9678be43ac1d7b7d289794c950302
      bricks: 4
      distractors: 0
      attempts: 2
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
        benchmark_task: 79ecac3bf164ed8ba1e9ccbe0cd1605edf3c2308f4f9db794dc9b1ddcb41c434
        ground_truth: ce8f59244f093b39c96e448653eea784d35c992a5593e893f2ee0033611e0aed
        plan: bb129a56c9bdaf7f4fea37dcd3c1a86d6962d9623e395a7ec681e03b5ba9a1cb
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
        benchmark_task: bc09d195cae6189b02afda92f68f5caca6f4de1de8df388b2324195d7ff6ee1d
        ground_truth: 93e16afb6e3eaaac5abfdfd8d5a7b1b3acba597e56889ca59932e3f495591cec
        plan: 567755bae517068b0ffd1a1a49b6de151752c3b9228320d96da318f028de2314
      bricks: 4
      distractors: 0
      attempts: 1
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
        benchmark_task: 5cd1c374f9fb28786132ed6bcf3d4ce9c9e4a160dc9542fc54e7e1127981b882
        ground_truth: 8d18aaa3cb5ff024ba5b6a1b4a687cba7ae255b48f69b979ea8e0d7fdcd32bc2
        plan: 1c160d9ef8a0202e303c6b7cbdedc6c0024e8741e3318a973123f6133ab40173
      bricks: 4
      distractors: 0
      attempts: 1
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
        benchmark_task: 62867547a6dc700a48ebb9200cdae97dbd8eb0003b2e739f15fcf87c7a77018c
        ground_truth: 266cbe0a4f4b80b15a29660cdc2f0e84d02feb8957e66d0f46123bbd9aec9578
        plan: 23f236d280799a9a9514ca52ddd53b23e6deade71bd5f3efdd1f79399c58752e
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 39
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
        benchmark_task: 5043489d82064e8d8407592f6797274df51cdf1bc1d1bbe45f6772946b12be6f
        ground_truth: ac96306ad1c0a31cfe4047edd72f1c3ddfb1751e33e604edb03212f5dcc6d4d1
        plan: cfbc89d3170b2daf560db33054728c0d64a267bcec14b00adcec11be820f2d4a
      bricks: 8
      distractors: 0
      attempts: 2
      orders: 72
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
        benchmark_task: 913cc99a8f8be759b0707a08e98bf6be4e68cf63c7f70034e83878999871c732
        ground_truth: f127eef888eb4bec86b17e84dcb6d82c9064618ce95af1cd0c2ad30cc8175119
        plan: 1032cccd4936b7cdb759ea9d6b2c4a9653b2abcb83b8d858ea6b1592816da999
      bricks: 9
      distractors: 0
      attempts: 4
      orders: 496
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
        benchmark_task: 9d5df989582102086f960de45e7cddb0bc32b4a65b25d6dcc5ece80ecc074c81
        ground_truth: 6e92f48691b5d2d59b75dd2644ecf6b94a71febbc021bb4c31fc608d82e02398
        plan: 5ac7c863bc5e9fd91ab851614f72cab0f5260d64c19b44a7cc5962a0916903c1
      bricks: 8
      distractors: 0
      attempts: 3
      orders: 168
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 9
      seed:
      - 2026
      - 3
      - 9
      benchmark_task: benchmark_tasks/tier3/task_009.yaml
      ground_truth: ground_truth/tier3/task_009.yaml
      plan: plans/tier3/task_009.plan.yaml
      sha256:
        benchmark_task: bc41f068f7e9ab54cc93953cec9a7de8a0607932d67af39e9f09db0410366562
        ground_truth: 1f93f79fef709d08eab99113455168d9c084cfcdbe757e0983eac623ca259d98
        plan: fb7dcf91fd33a11ed9a044524921a9f362fbcbcbf59725a31663dc05e78bb72a
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 5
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
        benchmark_task: eae40c3adee41a29bba0b312bba2b4308382af6f1faffde6addff9dbdf0829de
        ground_truth: 8b071a47e9e7a505ce1c61d6f8e69f04189055f9e295189bb86f831d53de1c2c
        plan: dbd3af226cb86f88d6a1c14086a9c1281b10e3b2c7d4c034ff0d9e09bdd9182c
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 18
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
        benchmark_task: 98b7a7a9e65e478dfcb9787c2d0ae706a37fa01cfbab9ca04b41ed028f1cfb2d
        ground_truth: 3c4850019514f021ba368c294612970724cd55d8f4baf4453601d94f5b03b2dc
        plan: 1cb4fdcf6924f5e95e338f2ea44ff68a70b93cddf91495997d43f0013f82fa18
      bricks: 11
      distractors: 0
      attempts: 2
      orders: 322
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
        benchmark_task: a3e24908b5d2601feca520d1b9c92bb6a16361b3969d74f87906264615d12054
        ground_truth: f07b2f2a8a108102263bd6efb1e936800eb53ea80fa4040f0f2f4d3eab42ce87
        plan: d39782aedff1a074d65cb2af243419b324ce7a9fc86bf1583a553f65cbfbc84b
      bricks: 7
      distractors: 0
      attempts: 12
      orders: 8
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
        benchmark_task: 967efef8db5f094ef193c620153de0253d9395add506ebd7be59d8719090cca0
        ground_truth: 148d8e724949a0d2b9aed6b624433c6d2cec1482350ffee523b9e9fefaaf9c97
        plan: f7454376d452f7b4e06379c000e8840bcda2f91007e143b33a62bf43331e152d
      bricks: 5
      distractors: 0
      attempts: 1
      orders: 9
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
        benchmark_task: dce3dbce09ce58dcb8979830ad522633bac818c0de4894792002a653f7207e0a
        ground_truth: 290dc5df5930a9718f216cc4773c0ba408511a36858dfd14c22e1733bb51a321
        plan: bd24604d57b9c9b3255f75c4117a681e647a2fc433bb0ee1e7c0246d6b3145f4
      bricks: 5
      distractors: 0
      attempts: 3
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
        benchmark_task: 7d5c348c0f3559f8d1cf0607fbfc1267a6040460e4ff187761d5346ecfd0239c
        ground_truth: 4e0518470e880694b5744c27bef59c843635e8399ca5a7207f2cdff0215d6fef
        plan: 3a4a16bddf445178cd13b51284327df7b9c24a772b773531453432a26c3cdd1a
      bricks: 5
      distractors: 0
      attempts: 1
      orders: 7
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
        benchmark_task: 685163d423c260de6827b0ee89b1dec12d5a48be21ae09542f5ca6987ed93217
        ground_truth: 79959e820a0ebafc2758e4ab9dee370acdaa0f755350d7cff2a76bb03b936478
        plan: 1c2f48498137c062c23b574ea9eab2b50d6852e2279b169aac1703dd61a375e9
      bricks: 4
      distractors: 0
      attempts: 1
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
        benchmark_task: 3d65e635920ead8c2df8192dc2a9bebd599f67ec65e0fe898cce2e21e714dce0
        ground_truth: 3547078fbc62baf6e48f3bc403fc173f54f38bae0f6659056f4cc4fd4b2b7c14
        plan: f0195bf65f1f93c4771a02952869482283013aed861b537f179a999e96bc47bf
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 52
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
        benchmark_task: c16ec1857c0643c71c87e154e2ec48ec06c521df0028529d592e47ee6b63bdde
        ground_truth: eb66db8cb4dcb3fa95f89377f46a2e841edf8d85bf7fbe33cd32d168b97a30de
        plan: 3a907691347d921f85f1454e33bbd944092764e95c5563bdce7e9834fbfaf1c7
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
        benchmark_task: 607d1a3172118fd3e72bc6e06b035e4aedb9d1104a440ae938275a15e4bb2bfb
        ground_truth: 6b49cc2b0b5f242b83e69eba9ffb0e3aafa510e272fc0b00f522bcd40afc8ffb
        plan: e0eabc33b976b26535e665dd6e0758d902a1a57b1afa623a980afb0f9267be73
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 234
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
        benchmark_task: dcea91175275bd0b03e0d7fb9911e0b15309c582d20e90617eb3d9fe5b4d3978
        ground_truth: dd0b0a8ef961f8ff0db3a593286a7c8ae2383c4eae41489539f711edec3b0443
        plan: 846917967fd69d3559007d85cc79014b377a2ec96780b13bdbf72ee271b1b824
      bricks: 5
      distractors: 0
      attempts: 1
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
        benchmark_task: d9fb040757c8d511631fcfd6bd27233fe6afb5fa0f7cd9c27d76bd3b500686d7
        ground_truth: 4464473962a3fa53db0dc8d7682ccbf3cffe9b321ad0fd72a85a44edcaf0f602
        plan: 1d223f6d87a6b3602b569cff3fa5b2989ac88f91377e98f10dc293f1e3f169fb
      bricks: 4
      distractors: 0
      attempts: 4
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
        benchmark_task: 777dbe9ab955bb4af221beb59547f815e9938df5c54786eaca9c2b34c99f0594
        ground_truth: a995e1f989fd8943b93fcfbfa497fdd12ade203bf33a3ed991d2049cb21f21bb
        plan: 13c052779edde1ebc6f045b6d4139022d45b208108b11f0c175e0eb80297bc70
      bricks: 6
      distractors: 0
      attempts: 9
      orders: 4
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 23
      seed:
      - 2026
      - 3
      - 23
      benchmark_task: benchmark_tasks/tier3/task_023.yaml
      ground_truth: ground_truth/tier3/task_023.yaml
      plan: plans/tier3/task_023.plan.yaml
      sha256:
        benchmark_task: 27f7160cb4df17b21633c9a94cd2d3d089d8969ab7ee18ef5fbe95422fba2e45
        ground_truth: aa232ebfc45787fcdbda68a89c26782278680514f6f8544af80605ea8d2a326c
        plan: e4de22e97fcc2cad1c533498a639581a55eccaa4295a68832fb10bfa5125e3dd
      bricks: 7
      distractors: 0
      attempts: 2
      orders: 96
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
        benchmark_task: ce271dd4611a0d1e8f21012a71868ed2655a2a0542391da418bfca458c2226db
        ground_truth: c93e4c2a606ce0b19937bd201de27f02a6331119ec71f0d4ba928bfa3ada25ba
        plan: 8363682827f7a5eccb22fdb88420f30c1942317f3c1c4517e67411f536ce020c
      bricks: 9
      distractors: 0
      attempts: 2
      orders: 216
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 10
    - index: 25
      seed:
      - 2026
      - 3
      - 25
      benchmark_task: benchmark_tasks/tier3/task_025.yaml
      ground_truth: ground_truth/tier3/task_025.yaml
      plan: plans/tier3/task_025.plan.yaml
      sha256:
        benchmark_task: 9c4cf93e5abf2f7ef0dbb5653e62e0093244570d45770585f07ce172d36d6f15
        ground_truth: b7398d963e8495e38c06de9a14d881739dde584f3270adc496c719f02277147b
        plan: 428262f70e19e3f860381ff8579b8b25dc11c1d1c3f37067674c54006db35e73
      bricks: 9
      distractors: 0
      attempts: 2
      orders: 327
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
        benchmark_task: ddb9c1e9ca42c6951416671169e5dc51e4d59c0a8ad9ad8e78426a1399c193f7
        ground_truth: 1ac7fa8df8a127a5abb88cbdc5f732073035ad501af4427a8c304ff12215b0d1
        plan: 587944ca4993358ae0fa61c19ad4f5cc042cb0263a545a8d88e37bd5cbe032e0
      bricks: 5
      distractors: 0
      attempts: 1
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
        benchmark_task: f499b10765b29dd041343d9ff9a39540e29570bd735280ed4e2c43da237af3ca
        ground_truth: 7b5c16ad6313b000b3ba3aeb3a446b38728623b93fe27ad98958803b8c330355
        plan: dc3cdc3ceaca3a0fea396f15eb078d1d20f78bb696da0198720e2a9b7eab5a7d
      bricks: 9
      distractors: 0
      attempts: 1
      orders: 52
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 10
    - index: 28
      seed:
      - 2026
      - 3
      - 28
      benchmark_task: benchmark_tasks/tier3/task_028.yaml
      ground_truth: ground_truth/tier3/task_028.yaml
      plan: plans/tier3/task_028.plan.yaml
      sha256:
        benchmark_task: 9c76f577d2bcec3f37bb35b73188094620338133760fbcc27599519592dfa0fa
        ground_truth: da4f8b26eaaa265deb1b11360141f373c4a15d27d24a2aea12d7cb3b9c80fdf9
        plan: 065093017f1840f11cc86989f93215953ccd8619a5ab22bdc3bb6c9831e674b1
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 21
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
        benchmark_task: 43e591fc253418dd9c15b52c2d3989870ed77a525655f78377cf8b6c2de4bd86
        ground_truth: a35bb3badf8b33d8e9a30f0d9429e2f728445a8a1c80a629256dccea116958fc
        plan: 5c88273169129f1771fee909d7e063635007ea4aac9a012e9afb4c6644abb272
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 64
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 30
      seed:
      - 2026
      - 3
      - 30
      benchmark_task: benchmark_tasks/tier3/task_030.yaml
      ground_truth: ground_truth/tier3/task_030.yaml
      plan: plans/tier3/task_030.plan.yaml
      sha256:
        benchmark_task: 18a7618843b8e30cf4adf6c23a93a94edd560f30eca553acdd9477d0b4aca186
        ground_truth: 33d33d2a2f21461fd921cef8efc2132efb8dcc3c468cc4e0ca36e58202a157a4
        plan: 05b4b53819cf261ec39a99dbd2ad7e316994086849bad577a040dc326c71c0c3
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 10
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
        benchmark_task: fb7a43aa2e890f7e3d17bd91514493782959f0e4d71fe6ef56b870f66435b0b0
        ground_truth: ce5bed62d8d86560f861b0b3690f495018bf2ee6a63f98980c860f97ad8018f0
        plan: 1ef55900a6f0345933cb6ae7882a5d16378a896f58b58727bdf95c5b7daada16
      bricks: 8
      distractors: 0
      attempts: 40
      orders: 32
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 32
      seed:
      - 2026
      - 3
      - 32
      benchmark_task: benchmark_tasks/tier3/task_032.yaml
      ground_truth: ground_truth/tier3/task_032.yaml
      plan: plans/tier3/task_032.plan.yaml
      sha256:
        benchmark_task: 4467b1e2b8e888737b3b84de9f9807a25e9190cfbd200022d4bf1b046a575624
        ground_truth: 0c7d666e9b5b3d2faebb20ad8f137dc3ad5fb0dd1fc7586e69ef3497dd71722a
        plan: be081c8c87137be5d2190514b0e3f59d303d1625a087a9612ec046d3d19b568c
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 36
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
        benchmark_task: 6d559236f5ec1170cf9b5eccbb2509b12fb88c45dd10fbf72ff32ee2dd4ae639
        ground_truth: 59bfda4717897455a560adb1e630f2d11bdb85aefc21ddeab0170c60be152f90
        plan: 00da307ea945c9815674a6c3187d1615b0fb594829df17876bcc76989b207b3c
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
        benchmark_task: e9fae20b6c13b3b2cf029f419f006e5c4d3ce176ca3db0b9570d54bb7e1080db
        ground_truth: e3b880de1c3def5eb9d4663dfb7bad8f1d6df064b5375ef119084b3959d24796
        plan: 0393b4174e045af9b4927543cc5776f8978596c922c79c8b9b439927a6c426df
      bricks: 4
      distractors: 0
      attempts: 4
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
        benchmark_task: 8feb2f664213c415eaa0190a3f860e3f8d5f9030b47424e6b0002af27acdc2fd
        ground_truth: 246832cdf0ce752c59405c9bc0d5a6bb859b3610e6aac1238790e6862f7f656b
        plan: 4a22f6c318c27fe85e676c4d09ded8be91d57dcfb6c20fb67c7b51d6fe4bb627
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 189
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
        benchmark_task: d58beb650e23136e818711f6b5fdd63971710feb53b8050cc185785755ec60d4
        ground_truth: d803dcba6554c9c9b27b26d42b5ce72eb2360eaf063f524d2ccc26b9e3b97a54
        plan: a1df8521de6426fb7cf56082c16e0c32eb34508a574ae8be3e0c22d149ef983a
      bricks: 7
      distractors: 0
      attempts: 2
      orders: 67
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 8
    - index: 37
      seed:
      - 2026
      - 3
      - 37
      benchmark_task: benchmark_tasks/tier3/task_037.yaml
      ground_truth: ground_truth/tier3/task_037.yaml
      plan: plans/tier3/task_037.plan.yaml
      sha256:
        benchmark_task: 263122c30c9e41286647f1063ca0a9792642bf9a6d4c4ae93d887264d50e5f6f
        ground_truth: 313c682896bec7cf0f83dc3992406f1534ceec5653ef90b830f181861f509853
        plan: c13fee3aedf91a93db7bdb8fe6b063023fdcd6665a4b6d67f2e7c8f3df08a8a8
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 176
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
        benchmark_task: e84fee61a6e8c7680fa3e807ee99d090e63a852ebdfc435210281e89c8cefd91
        ground_truth: e638be932d46f5fb929ba705ae2e4bf9d22e3ea7e1373401e3eeabe201b7357a
        plan: e25bb6caecf270f793f81817f42b773dc8be6835c31d223b1eaf92132bfb0ea6
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 42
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
        benchmark_task: c320a77bd38a2eb3c594eb070061d07f38281069b754d56060cf3792ef54a5ae
        ground_truth: 2830aa498dfe8e1edec61a454c4c8f9213c17826996a24dec12b52b99135c555
        plan: 9f170069ad4ffb04228ee3cc3e803eac822791fd75b8d7653c23c85c86500d58
      bricks: 8
      distractors: 0
      attempts: 36
      orders: 30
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
        benchmark_task: d8ed4927f68d83fd081aaae341278797b318539bd480d322b3a35a993f3c9f0f
        ground_truth: 6bd9e6f07cddf0fdb8150f193c059e74e0e110ef28655b32de58339aad59544e
        plan: 81b44146b730afb352274d372e38ea4491dde01a13af365880f48090fb31c1da
      bricks: 8
      distractors: 0
      attempts: 23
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
        benchmark_task: 716403c46e205dc5a07355b86b14c828a932b5691c575068a38dc8bbbd2dc5df
        ground_truth: 7e37b2785c949a88691236535707e8ed538f9e6178feda5fa2169b73380c2ba5
        plan: eeef8d5b6aa1e25b976c2b6cdc39b33142dc845d1e86e1e90618068bd61d336c
      bricks: 9
      distractors: 0
      attempts: 3
      orders: 416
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
        benchmark_task: 6db07c02201bef7a656c9c96bd064bfd383077ecac0c5993f4cca5005d90921b
        ground_truth: 9de8d85e9d9a5631b98faca250327fbbbe715b3b7dc9eeafd9f3efeb83fb447c
        plan: 1eeaf639f270b1b054043e52ac3f17714b19ee5290ba0707fafb445d780e43a0
      bricks: 5
      distractors: 0
      attempts: 1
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
        benchmark_task: 5878bcf2f93951844036872a7ded7d5803e6a1cf2bc6441d66a58318cfdd2ae0
        ground_truth: 3b573db6e6dbfe16f592201416d14837c64a94887ea488affd4d1e6a76b2d855
        plan: 2179b21664f6e73f719dcd0b50c00a3d72bc008af88f5fa458bcf150ae9a040a
      bricks: 8
      distractors: 0
      attempts: 11
      orders: 56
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
        benchmark_task: 341f5b4a30ceeb4de1d6af3e92a0749f2723c2e81bc8d6384c24929a2bb83e79
        ground_truth: a31d4dd7602c944ffa5580ba96ea7734e9901bb6cf0f7a117804f06c0c8e8217
        plan: a6447c03d39e6f08a5921a1bbdab6f356311ba5d2590f4890228f19a16cd03b9
      bricks: 8
      distractors: 0
      attempts: 2
      orders: 96
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 45
      seed:
      - 2026
      - 3
      - 45
      benchmark_task: benchmark_tasks/tier3/task_045.yaml
      ground_truth: ground_truth/tier3/task_045.yaml
      plan: plans/tier3/task_045.plan.yaml
      sha256:
        benchmark_task: 4107383750de5c5b2f5dd6b3ff7b3353d205663539f745d69afafae61d424775
        ground_truth: 786fe3a8567a69a03e60232d9ae21efdba5ca793ec3e9bb45732d8943f0b7510
        plan: e798443f73f5132fc4a8592e72986b1cefc6722c989fe567d559f01ab06e593b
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
        benchmark_task: f372d4c2d120349d1afb532cd8f98852f3f93cb1d88a7e87f5a9df55494155d1
        ground_truth: cb4f554c28b19f4e8a37ab72569847654603c2f1a7e8e4fd8839dce53d5dc118
        plan: a931811aea1310c00b69e805c1d4686a85bd4d04b27533987c1e7d9f7724b150
      bricks: 4
      distractors: 0
      attempts: 1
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
        benchmark_task: c547786bfc6da3b2b5ae5e627ae176c6723395ae1906f2211ebb0661c4638ed2
        ground_truth: 79eec5b98c047258f857cd104b2e877014729ea9bb189df61ffbae8d464fa5f6
        plan: 977ad8c65d0ec19b8055644ee5b86d8fab38db5cb906ec8c5c1e8677587e759d
      bricks: 11
      distractors: 0
      attempts: 5
      orders: 30
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 48
      seed:
      - 2026
      - 3
      - 48
      benchmark_task: benchmark_tasks/tier3/task_048.yaml
      ground_truth: ground_truth/tier3/task_048.yaml
      plan: plans/tier3/task_048.plan.yaml
      sha256:
        benchmark_task: 80d547fda3efb6d25b2e416c6c16c72103b7f4e5fa8e73247b1ca530bebec326
        ground_truth: 9fb2e798d07dcaa81e6eeb1e275ea93b1a95f18f6b88048a5781271ee382ab2c
        plan: 944d2fdb2b902287d4702ead8891fd0e6c3da9a9c5d7cab8705bc7a4d38a46d8
      bricks: 4
      distractors: 0
      attempts: 1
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
        benchmark_task: 5fdfc17d6275c17d6af7013ead4d55e9c24ceb1cc156a3af5e87d0a8ff1bb2cf
        ground_truth: e7046fdf05269153896e93b3760fdd3ba68aef73614101cb757508f2a0ea1c61
        plan: e00076390d4f75aae5d1e6372235ad335fd22963fb79d065ec83b1147456ad15
      bricks: 11
      distractors: 0
      attempts: 10
      orders: 138
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 50
      seed:
      - 2026
      - 3
      - 50
      benchmark_task: benchmark_tasks/tier3/task_050.yaml
      ground_truth: ground_truth/tier3/task_050.yaml
      plan: plans/tier3/task_050.plan.yaml
      sha256:
        benchmark_task: 42f7b761bf3e5bf3e4c5dc6064e317f299d51cfdc6b29c5e68fe69243c239936
        ground_truth: 1a4c0e320d672342d19fd3f54de43e2af428a1e393767ff1afa4226532e51873
        plan: ee9d11ce1d5a9d25c78d63646eddba4fe087d791a8e76fb3b74e1aceedf91dce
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
        benchmark_task: b9483513f93529b6094a5726d153d218304e0b6e00d811d2c974a7bdc95c44a6
        ground_truth: 6aa28d6c85923d99159538514ba3993d42741f9d1aab1c395b06f783629f54f4
        plan: 2ba77de969fcd49df2acdf67e993ad7e2a9a753547058963695705398e81e9f9
      bricks: 5
      distractors: 0
      attempts: 1
      orders: 4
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
        benchmark_task: e70d5483e1bb9f770625bebee8ccb0e343301f460de54332a9a7934c1d38f450
        ground_truth: f0fddd51d9784006a032e8765a82cf15ddc0ca67cd1ac1fd6912e6d7fd7450a0
        plan: 62daa0640cc38106e7eec20eb6f46ec8ab270b7be32c28ca40187e97742eac23
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 5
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
        benchmark_task: dc2c63e3769beb48502d04c79d65957c4f070fe8fe8b58b6b3cf6b906f6984fb
        ground_truth: c1c01503c9d04260f6acd67ff1eaed697869331b2515cc87ed67aae11300e6f7
        plan: 17df1cbf3668192765f070f7da33d333b365ce78295566290641acf26e3ef370
      bricks: 9
      distractors: 0
      attempts: 1
      orders: 411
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
        benchmark_task: eb9ce6a5cc54ce2a25adeb31a7dbf6ff280e414aceccd7cbe6ecb17605afd0ad
        ground_truth: cde1ede3fd2640b14bea2a23fe567a36cb16e708bd304ecd85a82776202732e1
        plan: 554a5e2f2efcbbd23e233ecb22ef508d1dd2b75132c749c4235559eb92edfec9
      bricks: 6
      distractors: 0
      attempts: 5
      orders: 21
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
        benchmark_task: 1eb6b487df5dbbddb388973428f9eac47ff1d48c19135469069da9ba5175872a
        ground_truth: b829382bc83f1bbc40aeeaa48db95a0a06db38051f4e95df2da5082c126b2a9f
        plan: 190ebe05611df3a8c657e540b91b76afab1336086b480a0b17ac4b177aa6bfa9
      bricks: 8
      distractors: 0
      attempts: 2
      orders: 83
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
        benchmark_task: 48b7f52ec48d58754939c47253c0f099dec9612d5fee574391bbf662a74e8b5f
        ground_truth: cb4b7b6d76fd6f5dd4b7f6ba96dc4f258df168a38ae98d8f113accda1c553035
        plan: 0bc43065214cc05d9f10351d0e9c5af28b820ee1485b30969a295bb95fa84f13
      bricks: 5
      distractors: 0
      attempts: 43
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 57
      seed:
      - 2026
      - 3
      - 57
      benchmark_task: benchmark_tasks/tier3/task_057.yaml
      ground_truth: ground_truth/tier3/task_057.yaml
      plan: plans/tier3/task_057.plan.yaml
      sha256:
        benchmark_task: 5c7bbe30b62364b91c88d82da9ab1363fa7ab16b95e8c72311f34e107114609c
        ground_truth: 7304e48c7585bdf2ef5f7008e732df6e5f879c80ed3840d41c5963273797e655
        plan: 6a46269412670e79a655d6cc370ce1430b9736415de408933e2b0181e4b9ad0f
      bricks: 4
      distractors: 0
      attempts: 3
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
        benchmark_task: 79ece297505d9c11531cd79e65940af7f967a55e3d3ee9c428dae0a4032284ee
        ground_truth: 44126dee3ed711e5937e2dc14d6cbee29c24e1e5ff42b1e45114f10191ad5a57
        plan: 1c3311b99c92cfc1adc0aa45df6b0042bbc86ae671f3304d65cd334b5591300d
      bricks: 5
      distractors: 0
      attempts: 1
      orders: 9
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 59
      seed:
      - 2026
      - 3
      - 59
      benchmark_task: benchmark_tasks/tier3/task_059.yaml
      ground_truth: ground_truth/tier3/task_059.yaml
      plan: plans/tier3/task_059.plan.yaml
      sha256:
        benchmark_task: f84862f641a40a80618acd3fabe77b8bd7aabcf1febb7b70e5d1a7994c368070
        ground_truth: cabf1abb23c0a747f5b47f7285769204e35abfeff7047adc62ba79fe6c48ad20
        plan: ecf829bdc93f598aff61d469820558f05fd0a6caebd85459f7c45a2431f7add5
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
        benchmark_task: ff71ace6e5887af8971bf6b6183e213fecf465bd723060af4152a385c9e54d6d
        ground_truth: e6cc3294232f1148fb7408453a5f6f40d708bba4dbf5fafe98e4ebe0e10a3e6c
        plan: e7b77717331df81fc9b12eaef63e76b041f436563d074f9797bf86b4849ccf42
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 33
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
        benchmark_task: eab9798bb3bc81ba9363153567e35fe214da876c13486d21c07f8fe5b4b54a1e
        ground_truth: 32de1a5394cbeeafa9401193261a95341b0e85ccaf92872ff3d5cb7ea09134f0
        plan: 3683462bfe429501721217a5dbe6f8bb85097547fd2a19745d224b576aa0f7ec
      bricks: 5
      distractors: 0
      attempts: 41
      orders: 2
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 62
      seed:
      - 2026
      - 3
      - 62
      benchmark_task: benchmark_tasks/tier3/task_062.yaml
      ground_truth: ground_truth/tier3/task_062.yaml
      plan: plans/tier3/task_062.plan.yaml
      sha256:
        benchmark_task: 08dac8be75bbdbc9cdded5fb954d2ebc8c6d4941e31aaae6a2877d9808313d1b
        ground_truth: 8259d99ab90be0789886599bc4a896f20150445521f2c98764ff4ba359ef2665
        plan: eff33bce488cc981eee6bc27a63aeced889b92b3c42f0c1ebd22b5f0aee9f213
      bricks: 4
      distractors: 0
      attempts: 2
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
        benchmark_task: 0604f37bc659ac07b4ca20b80052f5b976b13d545ee4f224c78d167ae60ce543
        ground_truth: b23165996a6c00d6c210ca2c28b59d81995cafe145ce6f20e6baf2b933b681be
        plan: ce659fc4390ce3a0065152fdb82c1972ee0f7220ce3827d2462c724159c2fa10
      bricks: 5
      distractors: 0
      attempts: 2
      orders: 5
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
        benchmark_task: a84a71b710695cab9097032f4970dba131351b30051b31b17892c4bcf204af2b
        ground_truth: 071929a3d8cb57bb39ac9d8aa1246f812b8cc92b7fc26e96e35c1f532c53ae76
        plan: b1a1923e285f74bd50dcff94a9cc4b04f144179a1342e18aff6bdd5346037e4f
      bricks: 9
      distractors: 0
      attempts: 3
      orders: 162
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
        benchmark_task: 0fed5d15f5a157e6da7691c876ea80cac9dbd1fc6e14bc1048134b6e3f507738
        ground_truth: b4a77ce5f5594d9114699579b717faf7b2342728e241e2686fe5a5624c96390b
        plan: a29e660b3da2d4f477b52ab759c07dc5754d03fbc10e5807f9b3501ba6978739
      bricks: 6
      distractors: 0
      attempts: 3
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
        benchmark_task: 16c522d9c1cdbee920d5ee720f8419408b197f64734bc8dfdb6a186e5b8a230d
        ground_truth: f23e812afa2a8749f3067d49b347b01b97ad56467f553720002f5c57a3ea1fc0
        plan: cb15db0390bba57c49597abd4fa99b9b9bee2ecb8a17c20818aaa2fb113de5d6
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 134
      certificate:
        status: certified
        press_model: supported
        steps: 7
        states_explored: 8
    - index: 67
      seed:
      - 2026
      - 3
      - 67
      benchmark_task: benchmark_tasks/tier3/task_067.yaml
      ground_truth: ground_truth/tier3/task_067.yaml
      plan: plans/tier3/task_067.plan.yaml
      sha256:
        benchmark_task: f964192752f180d6a60023407952e151f35ae2e0db9fca08daec3a024a129c19
        ground_truth: b05f4a1ef48eb11bfb1bb8db8c717a54af422961e57ad9ba0401dc8da6d5b0f2
        plan: ae08dc847ef2d74cf1f7806706035f74f02201ee714208afa0594f842f23f9ac
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 4
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 68
      seed:
      - 2026
      - 3
      - 68
      benchmark_task: benchmark_tasks/tier3/task_068.yaml
      ground_truth: ground_truth/tier3/task_068.yaml
      plan: plans/tier3/task_068.plan.yaml
      sha256:
        benchmark_task: 571a60d66b78a87acb9c505952789b09cbc8239ee1bc7248e8d23f0d821d0492
        ground_truth: c631a388b55c684fa8c40045cecf095fa188259fbb4425ee48e4091b03c4e1cb
        plan: bedee25efa44fe19aabd881621cb7e10016cb2954a788549d152b3a2d82a1512
      bricks: 4
      distractors: 0
      attempts: 1
      orders: 4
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
        benchmark_task: 89d92a02b65f046aebee00f3a33b0ed210b736a3fb9787759c5e8fd4f90cb177
        ground_truth: 0e683563ed25754fac42ffee4bc263dad2bb5c2fae4de8034f98c1e17f8871ba
        plan: bc1f7e2ba37ccaa08e479d049492f2c60f9aa15f3e58f629a2993b09184aa2dc
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 14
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
        benchmark_task: 233f72c7272b12fa91f957964c7dcb3263de2a0dce0bbdb151926cc8d35ecd77
        ground_truth: 57585489a0d751c6707cdff4bb9d295f184b4052f9085e1e1afd2468c979e359
        plan: 903c66a4b7603f4e7ec1831d4f65a289bc28fc90ec2b710f32102e5222e6183d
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
        benchmark_task: e2e5c8f365361e2d7ac934b291e75a1ed3e1a25d6c32808b59093e1487ff4142
        ground_truth: b0cf23e260beec9e2474f0fc41e8ad2cf47224ecfd5a694651697d9539f141ac
        plan: fafdf59ac3ef5706cfdff0da98822d9aaeeb1cf24f94c9bb464210b789af6be5
      bricks: 4
      distractors: 0
      attempts: 5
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
        benchmark_task: 9d81f477dd2be8af13ea36573337af3a0181cccbfa92f4a875cdb32eca5b0875
        ground_truth: 90834f0469a7d17e0163aa6fe36d54031f864e7526a9014ece964b625eba53e4
        plan: b83e9e7903feadc345273698b197c079fd763df942b5445d38adfe472d2f051d
      bricks: 5
      distractors: 0
      attempts: 1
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
        benchmark_task: 6b109fe9a03de2993721557c0f4bcefbd4542154c254e03c310898a2746e6a5b
        ground_truth: 981ad12fbd1d199b9fbbe2a439dfefd90b488af02c04797b19a75734390b14b6
        plan: c01e8d5c1ace240e131c348d822178cd32fd251009e5971aacec758e00d92a43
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
        benchmark_task: 006d704dc74e6b724f11f41edf66b785e1c7b2d5e881205bd41bd6e0f519c404
        ground_truth: b710226fb6fc76cacdfcd0b1c72a1615f8dd4fa4373728013e0fa0cd85e6d68a
        plan: c3393e068473363a5c41789c97180cf49ed5f87f187351568898cb832b364f68
      bricks: 8
      distractors: 0
      attempts: 4
      orders: 62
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
        benchmark_task: 1b8e54b80cd9d6db0c6e54126f16c320e71b71e091a903fbe443dd8315c4ff40
        ground_truth: a760ed8aebe72aad5728372ecbc8567663d31afb39cc396865f6ff420d5a2373
        plan: f621276ba0a897a6f0482ecf347edd7f47711db0fbaf28d1f562354d089df8ff
      bricks: 9
      distractors: 0
      attempts: 2
      orders: 330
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
        benchmark_task: 662596bad2d0906963dc700d7bc9f6db6656b53a0b1e994d47f8bb0d4e49426a
        ground_truth: e6c261c07b29ae92e5ea3a56f045897a316468e86ef212d69f0623410bd2b1be
        plan: 0ff46f1f70f3f42ab090485387e329657983e127f289f28643d8254932992c5f
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 31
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
        benchmark_task: d448bc8028d5f3a20c333f354f4af718402293e98ef30b57d3d56507ac28b141
        ground_truth: bf9ab1155bf6f04488318090fd8bbfb89af04afbc3aec6d2077150ec62c44a7b
        plan: a8bf8ca8d5a0ba413de08f3e13675662b4decabbbb3e155bc63eee726ff94953
      bricks: 4
      distractors: 0
      attempts: 3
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
        benchmark_task: fc2ce75ee97addd43b01ad3d747c2523752e41ab06de256a233e8aa8587b92bb
        ground_truth: 651d17a762824492a11741695df4091e22bdce46b694490f4cab0a30eefdb1a7
        plan: 5d0412212e00df9f202efe1880362bfdbe14ad6e3c6736102f6b876e3e3a98a0
      bricks: 10
      distractors: 0
      attempts: 2
      orders: 220
      certificate:
        status: certified
        press_model: supported
        steps: 10
        states_explored: 10
    - index: 79
      seed:
      - 2026
      - 3
      - 79
      benchmark_task: benchmark_tasks/tier3/task_079.yaml
      ground_truth: ground_truth/tier3/task_079.yaml
      plan: plans/tier3/task_079.plan.yaml
      sha256:
        benchmark_task: f146e09a0368cb541ead1b7707259e05eba4ad69fa0a05f9fdc5ab5b426a51cb
        ground_truth: f050e276b9f2212475511bc69317bee8c3ea2eba6baec865228dfde966264f0a
        plan: 58c8b4590d2abf52125600ca4bcb64bf814727c10952a629a55cada15c9b601c
      bricks: 4
      distractors: 0
      attempts: 5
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
        benchmark_task: 6febe643afc13505155ca60d576b4b647550f3527109e35f106973ac42598e04
        ground_truth: 982ec4a31407aed747b090f2985a506c8d9ff5d8db9c74c9b40c9f3a796f3af5
        plan: 6ec49436f16c9311264a43cf720a051b063330be8623e3b3ff739179ae41f3cc
      bricks: 8
      distractors: 0
      attempts: 4
      orders: 46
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
        benchmark_task: ed01bd229a3914a29a24835488ef596a242530b45babdd5faa289f590d979b48
        ground_truth: 2a1127c70d0e711a4a41e1d474d22dffdeadd65810e8caea40950c98cebc7dda
        plan: be2dcd14c5cd57f9c0758434c68c1c2cab0e5056728be6d852c1d31abd350b74
      bricks: 6
      distractors: 0
      attempts: 13
      orders: 4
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
        benchmark_task: fc2dea9f3a52b49962b06e618f5186217d1130942427294048fd325ba798e36f
        ground_truth: e9d70317b2dc4f3ca9a10cd30af7db711a4754309f50b087229be9d9c27ae7a7
        plan: c1ec04cd78452b7195fd461e522bdadd27aee8289a6d192ec88c68f5986051e1
      bricks: 10
      distractors: 0
      attempts: 1
      orders: 404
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
        benchmark_task: 2e118c3517a71d95be4e2e02247fe67353411b5ffec3e12fbc2fca839a00d063
        ground_truth: 35a4ed69a6bd71f2ffe3c67b167f2c64835495cb1725d262fa6ff41014b42460
        plan: 4132f7e9f6577dbb3747150eb55c9d46fda6fbfad00265e18056eec78e107525
      bricks: 5
      distractors: 0
      attempts: 1
      orders: 16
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
        benchmark_task: 189431822755736b4880dd23bbca85e5f0e42c0f5ebec8023e17bf5f5d427868
        ground_truth: e800d5a213ba8959f40997bcfb82e6b040cb6478e08273d63a2724f30970721c
        plan: 49debe4cf08ed4d9fc3481479baf5e4044dd6b7925378411e1d5749e5631fc29
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 42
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
        benchmark_task: ad13614d3e7aebb483b70eb4504d9b7f58e0ad96507d26426cc0058236675d16
        ground_truth: 18e4dcb9e8e6aff14d5a88a8f1fb0a39889f3db55ca6753120d3e7b9b0705681
        plan: bebb5083366912de4de1ad3121503adab173c69c506840dc67c3a38e0624fd92
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 11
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
        benchmark_task: 56bebda5be485b61cf2a746a3b6598e775d78aaa9c07b1bfaa077fa5db2c6245
        ground_truth: 2871a22dbdb33842f5cd18ae55c3daa54e8df5af943c51447adecce08963d2e3
        plan: 849637d18bed2977e144b1e6badbeb79f4679f7e6f046118e6521ae38ad23430
      bricks: 8
      distractors: 0
      attempts: 72
      orders: 4
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 87
      seed:
      - 2026
      - 3
      - 87
      benchmark_task: benchmark_tasks/tier3/task_087.yaml
      ground_truth: ground_truth/tier3/task_087.yaml
      plan: plans/tier3/task_087.plan.yaml
      sha256:
        benchmark_task: 073b2de4db24ad370fc7cfc78eed75998c0272b99d184b3e0cfa17ca392939ef
        ground_truth: e02605e7d0ba7cabac1ace1d3a192e3dbee831fd933a9a45e3dad06d7b261df2
        plan: 5cc6f4aa0e90d48ba59107b717721a2f066e622e900bc4608888552d5105c72a
      bricks: 7
      distractors: 0
      attempts: 2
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
        benchmark_task: 2ba451c6cec19946cf82aa5fd9e9f312c57c9393f80d99854b497ad2993ab365
        ground_truth: 78cfc246d939640f1bfc9a967557a7f7b5711a5f765f7f1e8af613d7b13f9d06
        plan: 7daaf3663d820ec092a15dfef6e9275c3cd4f40e575652ab627d5a2cad747145
      bricks: 7
      distractors: 0
      attempts: 11
      orders: 40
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
        benchmark_task: bea06e70726205ed528a43d8a75717d9f25b3ffbe85c23704fcdc008a81fc86f
        ground_truth: 3b7e50a07a0edf23a5f908a64e443f903adc79229c643b13508f6ec154fd8230
        plan: 11b2893690859dff89a60844bbe263e648548b230c7ec383afbabed57be82440
      bricks: 4
      distractors: 0
      attempts: 1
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
        benchmark_task: 91a38b73662c0d01fe9cf22a73a31f90b2ef50e688f17820652b62ed3acfb01d
        ground_truth: b3e4641a795f5b47d54f3b0e8cbee75ab9ce2febf7ae4b1512375e767987401a
        plan: 32f1228257f62a93e3835dba65aedcdeb73127a1e8da2fd6895aba7da30920d8
      bricks: 6
      distractors: 0
      attempts: 4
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
        benchmark_task: ade71f4121477ea125c0b667da58bc2ad82518d4fc73d90d766747c785190962
        ground_truth: 0dd5097aacba7e17b8cf98d7afc56cb713328f0dc620a24dc1a3b1ff6b258f6c
        plan: 62ee4076e79f8e20cbf201266ed75c2196e40ca972462158a208a185037d5275
      bricks: 5
      distractors: 0
      attempts: 1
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
        benchmark_task: 7f2d47ac3ec41c90f0b89d771a2fc988ef634efd4d357ce33ed263bb6b87b43f
        ground_truth: 4504138934d51b03e77e5f3c6408a511c3c0974b1ccbcaef7916d9be66e96138
        plan: 5f4abf4c2f9ae73d36ed6da9d68e85a3e8acca4992c0c8b06d12c8a30e5c787a
      bricks: 6
      distractors: 0
      attempts: 3
      orders: 24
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
        benchmark_task: a43450a47aeedcf93c430548d66cfdddd3e1e5f9b6d6c60f791c8f7d88a87330
        ground_truth: 791821a757ecdffee375deb964e5279010644e3388d7f1abfa3f43da75d97116
        plan: bb9b41a245cb8c88833e3843afacdb2202540206bec1566d4cfd9dbdb722f90c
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
        benchmark_task: bbcdafaf9adce37e023bffdcff7ce90709b2459325aef022ada9218e98b9dd7e
        ground_truth: c7e81d6c3229dbe2e651f9de14fa1c33bd6a9cda4af011f8f4f6c13d8ad8be23
        plan: d2a6502cb3667d3e6ccf352d0434a905c6843f071505f35bdd3a2e73085c85d9
      bricks: 5
      distractors: 0
      attempts: 40
      orders: 7
      certificate:
        status: certified
        press_model: supported
        steps: 5
        states_explored: 5
    - index: 95
      seed:
      - 2026
      - 3
      - 95
      benchmark_task: benchmark_tasks/tier3/task_095.yaml
      ground_truth: ground_truth/tier3/task_095.yaml
      plan: plans/tier3/task_095.plan.yaml
      sha256:
        benchmark_task: ab34d24bebddbe02b4d5d2d6d0992283c1dc832f037af38be811470cc4fa5acd
        ground_truth: 04507fca34df4921d46edb4b23cb7d678d8746ca8092fafc884327530b32c663
        plan: 01ace3e94a967e503d5bf87437943cc16246666c24818692844a758f887f863a
      bricks: 8
      distractors: 0
      attempts: 40
      orders: 20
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
        benchmark_task: 661834f2a30dd0ac1532d1e20a3a3b63ba5e11f10ba1799908e0bb4b55c92c78
        ground_truth: 6580e00e842ee9074cd01d8cfd0668e2222e9edd0d84f1c0d0bb391a15595bf0
        plan: e4437a4131f4e999185e6fb731c23a8f3b40f98ec9bdeb9461442391d654e9fb
      bricks: 9
      distractors: 0
      attempts: 120
      orders: 215
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 97
      seed:
      - 2026
      - 3
      - 97
      benchmark_task: benchmark_tasks/tier3/task_097.yaml
      ground_truth: ground_truth/tier3/task_097.yaml
      plan: plans/tier3/task_097.plan.yaml
      sha256:
        benchmark_task: 97fa8c9ac81e0d24fba3dd94090eb60847efa02a087f120a28800dee310e354f
        ground_truth: 6294027fa9d16ed9e6470ea803f799b6217cc23ef6fd576f49720fbfb3e98830
        plan: 04cd9d06f37e91a739391b3783acf8548f2a828b0f82c7b43e1c3728a82ce558
      bricks: 8
      distractors: 0
      attempts: 41
      orders: 73
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 98
      seed:
      - 2026
      - 3
      - 98
      benchmark_task: benchmark_tasks/tier3/task_098.yaml
      ground_truth: ground_truth/tier3/task_098.yaml
      plan: plans/tier3/task_098.plan.yaml
      sha256:
        benchmark_task: 9c7c87462461aeb66f4691fa7ee33295cba144787855681655502d78efbc2bd8
        ground_truth: 47ff1d50a196546439d79b7df3b6e03bbb691384aad042852bd1bca06feb625d
        plan: 460ba2610777c73df03e81af320d4c2c41fa723bbd0a1493c8f5dd86f58c448f
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 98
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
        benchmark_task: b2a57fc3a2dfcc6045f381e1bba9d7539b1f2a00199bef21e777376b0d6fc8f3
        ground_truth: 1be17934149a3b0492b146727485c6b9006d01e12ac27eccfc3e5658b8fb3daf
        plan: 5bbb0a8f4a11fc2998d2a5caea7674a5e15a079ea77a23db22650f75f2c7ba4e
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 80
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
        benchmark_task: 97a824f798fbe3e8d71d032588b1fdd90b630d8fbf166c8c9ff6355325926df6
        ground_truth: 44a2cb37f20e38e8f37527264196a3b459c89f785bc3c80d4c3517c14ce09179
        plan: 40c8a135389b7e6ff448bd33f2f3dd733fec5176ae8f452ac56198889dcd6f89
      bricks: 5
      distractors: 0
      attempts: 2
      orders: 5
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
      sha256: 56b0c31c080a7571ed7372d6c0ec5b86ba5010e794f86c6bb5d1d9a4ed16634d
    tier_profile:
      name: released
      sha256: 39ee5355fc4b95ef717770d8dd1ce006e99717c0f135a8cccfd61ed02c5016ab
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
        benchmark_task: 692c963737acb36979121cf727bae4878b2a0346fc6361de8e2fdc3eb3a70d71
        ground_truth: e3f8467a1e47d8cc8ac5f99507cfbfa372934b71ae95ef9939271e25b314f74c
        plan: e37d844c4be09fa05b5bd4017e795ffe753797709971727a44843a8683977983
      bricks: 6
      distractors: 0
      attempts: 1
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
        benchmark_task: 666b702c01bc795ba3f5445c7cf511851ec74fd2da8ebe313171f81935fb5d6a
        ground_truth: 6459a7bfaed2e947e37feeea8b4c7ddacb4c911e686de7c12e0dcce5e82592e5
        plan: 26f808d097bf1087e372e981d40b2777cf88fd847466c125279f194d8dc695af
      bricks: 12
      distractors: 0
      attempts: 6
      orders: 5974
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 3
      seed:
      - 2026
      - 4
      - 3
      benchmark_task: benchmark_tasks/tier4/task_003.yaml
      ground_truth: ground_truth/tier4/task_003.yaml
      plan: plans/tier4/task_003.plan.yaml
      sha256:
        benchmark_task: 8631b652a89acf1553f94a5251411cae65c97f313e736cab46315b1cd277773e
        ground_truth: 6420a7bb152cd1ac55ead3d9c68b6f04dcea20964cdad6231f6f1cb746fcb01b
        plan: 0561455d7646a150da5f1c403bb88fbc4583d9532941cbaac3e2d33f70b63c9e
      bricks: 6
      distractors: 0
      attempts: 1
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
        benchmark_task: 8577969d46909997c0d26d9316fbbfdb03fb17e591c7f581b8ebd58f030f4f4f
        ground_truth: 0cf3abfa986a1f7872f24e5bb62980df7710c728ae467b16624f2291bd9e20c3
        plan: de1075e2b83b40d0a2fc6eb473658da4147f41d6f69c4c1a521153ef10510dfa
      bricks: 6
      distractors: 0
      attempts: 1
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
        benchmark_task: cfe27eea9d1a4b1ac015ee6f5eb674aa372a74a19f91c4c1a446565168fb4948
        ground_truth: 28e6b3bf5d9ca6566b2d60c15aac7f9670fb34df52d9778327dced0610e14746
        plan: 95a453c9ff66ea3757beae5b40a7654a11599c54bee65536a4b95bf913fe665c
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 14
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
        benchmark_task: 85ed51f41efb25ac1b5eab2327988410af6d78de115af115fc2ece650f925beb
        ground_truth: 0d8e1cc7862f21a5b26ddf2520f65db73cd79bb63b90b32f238c97e7d630f400
        plan: 142f105ef606e873d7b98b37f3a62a72416ac1a1e9160820caec61309dd5cc13
      bricks: 9
      distractors: 0
      attempts: 40
      orders: 1072
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 10
    - index: 7
      seed:
      - 2026
      - 4
      - 7
      benchmark_task: benchmark_tasks/tier4/task_007.yaml
      ground_truth: ground_truth/tier4/task_007.yaml
      plan: plans/tier4/task_007.plan.yaml
      sha256:
        benchmark_task: 2d788e50c3330a175e24e31a249e749a85cd1d89f9808fc96c2ea6dcecb408ee
        ground_truth: 1a238815fb3b8b8312edc613d62c3d98bda934f815bc6195d13450ebdb9e0555
        plan: b6ff062485ab963e116eafc9c15db2c7cf01257aa0377aa626c1fa1037ff28cc
      bricks: 12
      distractors: 0
      attempts: 3
      orders: 890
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
        benchmark_task: 3305dd5187fbf376dee32ec6f5e8a73778b56d406b436338c11b301bc1bf0817
        ground_truth: 662d11dd41bf504496ac324cb1cd68288ba48e79496fc47e3b5e3b8170b9be85
        plan: 732b849f1b4659cab5d5a6aa90a744086d15767a4d0690487c7da49106c78efd
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 2042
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
        benchmark_task: b845def64983b0cbc433d55ac959d04a71a65ae5926b64291848117a11cad312
        ground_truth: 39be9f7f469ed748bd80e953fe5606f34fa3258ca94aa0c1877d200e099fcc2d
        plan: 08b6e836379c2e71d977e9192d1c76e7e48a390d40326a706a9888f1ee7fa652
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 4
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
        benchmark_task: 6ce6c9b5f416e0ba6c6d604567ac96955717ab3cf8025e3ec6486fd790e69db8
        ground_truth: 8546b4fb742c717a0640806f56f60c3576e8c6b569942f1d9adca7b388a8237f
        plan: 63a29fd7d3a7f9075cdf3f9f158f73ae4e30b3eeab15adefeaf93bd696884cfc
      bricks: 6
      distractors: 0
      attempts: 1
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
        benchmark_task: 4f8d380c652ac9b378c12ceabb4007a67d64d82284a3e183aead1adc508c3f5b
        ground_truth: b1b436eeb9456031ff71243bd445954a6393d5e4c03729ca47a0ba5e9eda9904
        plan: 4caa9f215c11075dc2bb7cab01b42a5cc1b7fea093a5325d8a378019ea1f93ca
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
        benchmark_task: fd1027dc7087f5570e930f6ec93670b94fd17161f9ea4ba361b359f333a2868c
        ground_truth: 3cd227cfcaf107ddffa40d6fe8b677b43e92485499bcc42fa9a41c3c3be34195
        plan: 47f3511e51b0681f58997502d034cd72437ce9987a428fe768a0a507f772deae
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 1560
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 12
    - index: 13
      seed:
      - 2026
      - 4
      - 13
      benchmark_task: benchmark_tasks/tier4/task_013.yaml
      ground_truth: ground_truth/tier4/task_013.yaml
      plan: plans/tier4/task_013.plan.yaml
      sha256:
        benchmark_task: 473e10d844d77cdc844dd4559cec80b4efcf5c5f10b68c92331ef496d5dab833
        ground_truth: 66df0903af88ad25dcf3d767993ec4cba4809526612a6bb8b0a96430b0db85c5
        plan: 9e04481b3fa9c41e5bce559d53523eae19ed6c91d566947596275f00323cccf7
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 15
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
        benchmark_task: 4c3e1ffb0b1ca90f3cce66797691667352dab967aeca46780df6db3780746333
        ground_truth: ccafd5c9f35f26edf5f4172557842459fb5653f10e29e539a90ca2c98d9be069
        plan: 763751608a6e7ffaa4ebe454c63685a6c1a027cb76b21fd256c368db47ad380c
      bricks: 6
      distractors: 0
      attempts: 1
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
        benchmark_task: f041cc84fc69a8ecca5e7b016b1245c4699d58c694bc3f3d45a2d87d68ff726f
        ground_truth: a28b508e356b1982a9f32db203e07d15b30ac4de1ef4ceff3685726fc71d785e
        plan: 018d5380d74582743e46bc590c61072c1971d45b31e19326ab87eb5bb2cff186
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 21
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
        benchmark_task: fdbf237e61f4489d28baf69142472916c2e41788f26d77d0a8276dea19fe27c1
        ground_truth: d64aed06922968994b7e65f427c3978c38a628d4d2e024140f716c4033474b15
        plan: 619f7b1497506f5fb188a9784e3823fa46dbf345e778832890fdc1ea7ca3bc40
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 1840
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
        benchmark_task: 4ddc8b48fc21014c7badc3debe63c8ba5771a2d6e538ba579896d760a53d19a7
        ground_truth: daa69683ce600fa475bb8202f8d0bf77c03485dc3968fd2c8cbb891d4ce025ac
        plan: 25d93789387f8bd68d57e0c36a40a1f9043ba8c248411dac6ab3b0b6f6ab5e54
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 12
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
        benchmark_task: d730599191356b0f4fe62b9ac08b910d9c198fa33d062a565ec1aeec15aa7294
        ground_truth: 4f6b7c983c53ff288fc49392653921f7068fdb5a82e3d771e96d4fc19d9f83f1
        plan: b0ee8378e63a070a0008472a4c3ab79951b496442b60cb25cfae16b10ee88a7f
      bricks: 12
      distractors: 0
      attempts: 10
      orders: 3888
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 13
    - index: 19
      seed:
      - 2026
      - 4
      - 19
      benchmark_task: benchmark_tasks/tier4/task_019.yaml
      ground_truth: ground_truth/tier4/task_019.yaml
      plan: plans/tier4/task_019.plan.yaml
      sha256:
        benchmark_task: b395ab4fc68a4bf04c3dca0c79f6619fe42ab2efdec5a870831f2e159d22414f
        ground_truth: f74cb372bf4f8eefa1b0a89b5ea064d6ced411d98f9a3d036186780cdd0cf4e2
        plan: c45822b0d2018838365601156b7e81ee62a135ef44f66ebf0ae1d81ca1787405
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 9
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
        benchmark_task: 42b36f99d55f3b9adc5b1de349b30ddaf0b09965c51157aa4150f0c27554f424
        ground_truth: f7906238096d44f9d9a99a4f529d63696d92cd586ec328452cb4b6e520b18818
        plan: 8f6c67037bfb9ad00b8c0a72f7d72c89e14b77151bd772d64874f1263422451c
      bricks: 6
      distractors: 0
      attempts: 3
      orders: 20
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
        benchmark_task: f2492c6c4c6134179389313f61db870070d02602138135af39d821854c5433a5
        ground_truth: c0efa1ef35a2829f9f7eacf91fbdeb4ece7b8c4b89da02574e0c3af70f41b06c
        plan: 2eb252caa11173a1931cc090506d1c01f784a8ffb9cbdd5f49cfff8572946210
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 13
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
        benchmark_task: 707dc5bafdeb755049f46e242d02ee1c43b2eb2d8b9f15f9f691ae4311eb2e5b
        ground_truth: 4f9ceae277f3be66002f3cd8c64fd2dccf1d428d6d72ec345ae80fbf8fc23929
        plan: eb2687f76c3f7298301cee4063489036d71b5f71ebb1a7ed4497d85816846da3
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 1124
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
        benchmark_task: afe41684c7b841633506aafc6d3d83458b775de8c074c4b79dde7bd3ab959623
        ground_truth: 7922c2275fff0b66e874a1abd12c226a626472867d6e488226f505eb91c60834
        plan: b74f15cebc87a742f8cfbcd76229c4818c375fbf1d08bf466504965c4ffac8fd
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
        benchmark_task: fbcd0a863f833ad52fef9a5b81b7f5df58009be5d8efe5dc64861a454224895a
        ground_truth: e964749103222de5cf129db85f1dca0d9b418c3fddfd444c84e3623b4f1f458d
        plan: 96284313763ee8b900e8b858f581f287f1bcf08290724d9c43cdba56b5964756
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 50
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
        benchmark_task: 2400cc11f672f4f9921706e285aa2c7248b153908c506e2e3dc105042c022533
        ground_truth: 80f63d2478ffa39771504319159b57028eaf1739789c7fb178f7f148a570cfea
        plan: 9f8ea61565a44cbf3911c939f1d96a20040df5ff785ec1494f4f4261e789ef99
      bricks: 12
      distractors: 0
      attempts: 1
      orders: 9514
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 26
      seed:
      - 2026
      - 4
      - 26
      benchmark_task: benchmark_tasks/tier4/task_026.yaml
      ground_truth: ground_truth/tier4/task_026.yaml
      plan: plans/tier4/task_026.plan.yaml
      sha256:
        benchmark_task: 5fdf7d04f9e6682ebc60140064e93454f3dfa6a152ba1dcbb81bdaa660df3298
        ground_truth: 0a028832669c05d1d245813c7c69afcef78fecc30c890fe69c69e71a9adb61a1
        plan: ce82fafc5ca1ecde1f49f403acbe7ac9bf333fca9b148b8368e8d23f05ced44e
      bricks: 12
      distractors: 0
      attempts: 1
      orders: 4696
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
        benchmark_task: f9ab92d61c753c804ad72695e855aaa551d720cb5e402c822e15ac0cef52bd95
        ground_truth: 5dce94dbead94f6a4785ace532267563094375bd121b56d77d7c5aaf93f0ab94
        plan: dc6f6573c397a82ef097e8b1a78be086ca52a6b3206549baad90409ad53b43ef
      bricks: 9
      distractors: 0
      attempts: 2
      orders: 141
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
        benchmark_task: e0f3e9f9285549621badd0b3df81ffc9dfd2e72a2dd2da350c0c2d4afa802d69
        ground_truth: be96b982f6fba2f4aab83c7478d5a3b384983c789c561a047b84b14ba01d7fbd
        plan: 1b72f0110b66c453f8bcbde4d79443012fb3d0fe12c2c074249fdc2d8f50d26c
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 178
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 8
    - index: 29
      seed:
      - 2026
      - 4
      - 29
      benchmark_task: benchmark_tasks/tier4/task_029.yaml
      ground_truth: ground_truth/tier4/task_029.yaml
      plan: plans/tier4/task_029.plan.yaml
      sha256:
        benchmark_task: 1ab9726f223d3e98a62d05b91139bada8a8da8157539c9e40ea04b8940a1b0ce
        ground_truth: 87cc486ea1e68fcf8ddf4a003694644901bebc580e850e02b65cc58d3f725e8f
        plan: 1a40206e1504aa16299932c5d7180b67f4ad9630f9c9168fcf25b144c58480bd
      bricks: 9
      distractors: 0
      attempts: 1
      orders: 196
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
        benchmark_task: 5e21b09bbc0413bb51ab07dffee4faec6927a715f73f269a763351ca16eddae0
        ground_truth: da72eb56564139fc7a1c728b33f3b019102cf649f999c33a21979e7fca4d264e
        plan: 007a2e48656853f4b510153dd3adbc11a54ac1fb0d0e5181f34c50d45debac2e
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 10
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
        benchmark_task: 879316678f621fd67f37c77dc0ff8bd512c9f94ee748b58fad2d458c7fe4c14f
        ground_truth: 1172ac51f8745f48e6f1385a9b8a190ca27dd1c2bc8e036584ba6d37187b1335
        plan: 7d9e360bd3a2efc2f612a6918876e519711e4c25ef0c7cc2b8c9825611586fed
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 2375
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 12
    - index: 32
      seed:
      - 2026
      - 4
      - 32
      benchmark_task: benchmark_tasks/tier4/task_032.yaml
      ground_truth: ground_truth/tier4/task_032.yaml
      plan: plans/tier4/task_032.plan.yaml
      sha256:
        benchmark_task: 9e42e74375eb4be58a34dfd0630c02eeab98c3372b01d19b14a715202f8209ba
        ground_truth: f9ba832a65ef7a52d54e140eaffa85817366f4a78521c075250bbb695789a973
        plan: 979a5375400908095de0b3da4cbdbbf36d8f6123cac9f084f03a095a5dd9b711
      bricks: 8
      distractors: 0
      attempts: 2
      orders: 289
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 9
    - index: 33
      seed:
      - 2026
      - 4
      - 33
      benchmark_task: benchmark_tasks/tier4/task_033.yaml
      ground_truth: ground_truth/tier4/task_033.yaml
      plan: plans/tier4/task_033.plan.yaml
      sha256:
        benchmark_task: cee0f1bef7e4ab5a185d614cca057cd63357dc00d4a662e56ba6baf562b61695
        ground_truth: a9bc4597d9edc437f2f6e55701e4487ab126e62597d1b47d33bf7baab0ba212b
        plan: e98641184b2971b0bf73709536f46f811bba607bd4fcc0017e27118a3a433009
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 887
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 12
    - index: 34
      seed:
      - 2026
      - 4
      - 34
      benchmark_task: benchmark_tasks/tier4/task_034.yaml
      ground_truth: ground_truth/tier4/task_034.yaml
      plan: plans/tier4/task_034.plan.yaml
      sha256:
        benchmark_task: 8f6719c9f4a32616fd21fd85edc52bc44d477337d898f5d5d4ff3b459b8e0b4f
        ground_truth: 7ef25a97223cf611543716c67e6756d2814cd9cda2bf38479fb413f7a703bade
        plan: 4b834787874ed446579d01ad2b02811b2ffbf365e51ae979e9f4994dd72e613a
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 5170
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
        benchmark_task: 8fcc0897df170ca1e464c9b64a5c03aa7296805ecd734eea76f5efd298f11d33
        ground_truth: f825e9ddbe4f3783be7e2e21a6f2f96157eddf8692f498a6ee8d0266e6890087
        plan: 91c98b1a1106e8c7f51ef98b7bf12bef95574c976d2a9dc9f70d3da74acee49d
      bricks: 9
      distractors: 0
      attempts: 1
      orders: 496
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
        benchmark_task: 353e423028de7179125f9bf2788c2ffdde46e51dced56610e2453dba6ce586b5
        ground_truth: b6f225ff1566b3fbc94a383a6bd1738cd83e5202fa23f05af52529e4103dcb5b
        plan: 55980543009d60962d277ac8f96e176522413af8746743bb7cb6dac19a50b28e
      bricks: 9
      distractors: 0
      attempts: 1
      orders: 447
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
        benchmark_task: aaeaa8db17c702c5181ba0d0485c403291077a4f4b114dfe0e9cce5b6ec6f90b
        ground_truth: d1292a9db0c92e3cbb652feb749a8707f048f6b3ce31b43b6533f1ad8ca2c58d
        plan: 41f7ea80aa3933697a4ded13e573fd55c5142ee1de55fa7faf466a69b1323489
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
        benchmark_task: b7f6d11c1a9f9660972d7e935d52aeaee7e979f1225a3d90263f1c471a6c347a
        ground_truth: 042ae38710e860e4b0d2db656fc4483421fa0fe0d4894b4a6d086597daeec8a5
        plan: 30cc12fae3b82d9c938b1096422f9569b270ed67f93dd03f8693c2c7cd5be2a7
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 21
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
        benchmark_task: 4c22b5c5e7ef2289c5b4ec5b76c2ba8b250675f3c01931d8c7af6640c821b190
        ground_truth: 472e2b33305893f7c232ac4fbaee6d89c06d1a7b0a915b8ec4d5c18b9f6a3a9a
        plan: cc11f89ec99f2de7d75eafae1e50e60ed5a0766651fd59d946dc4707f9cde349
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 23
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
        benchmark_task: 1b71478851707ab05ac60de3523e24ab786fce0b9b4f37f762a46ff4bbbdc646
        ground_truth: c430557004562b44e18fdcf176a1fafdcb8f10e478c9ab39feabca842113bac4
        plan: e5c4c58efacf35e0e90877acb0cc3ce89daf84a3d7cb312686130c006e422693
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 18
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
        benchmark_task: 7854f7159ac395fa79e518f5a2dd27f39c5ff082aefbb13e4f644e1c81f6fe0d
        ground_truth: 21e3834067feb1616015395a1c5a2571d9adfd9418ceaa12f38d3d3540a09c13
        plan: 0b9787f8368fa0b74e5081af9fb3d20a2c0d6450f6da8a41d0692c6f56eb1901
      bricks: 10
      distractors: 0
      attempts: 1
      orders: 1041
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
        benchmark_task: f455cfe95a6c14106baf554540a2c5602b506671649154d069f9c159d68c3797
        ground_truth: b80b19ba5f45c8171bfac66602b14871d69041b97cdc8d7372a808145d43ae35
        plan: 838d8cbec892b4a9ecb35073f3e84c02abc01128cfccafd11229acab61e558f4
      bricks: 9
      distractors: 0
      attempts: 1
      orders: 129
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
        benchmark_task: 3967b10499b0aadc1a7a1efb3a0a983b46e8c4f12a73547523d9dbbe6a3f7b74
        ground_truth: 03d31e7d147b6fc63acf9744c1dd634e0717d7689325bbb2965f441ab0df8b6e
        plan: 72453dfd0df90e521951eb0f2ecd692b0cade31b15832b0650530d51afce59e2
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 66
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
        benchmark_task: 7f929ad383ed3f45991a1a19bfb8b122b36e9b77fda944eb8acd7e365ee66206
        ground_truth: 1406aa750ac676a111dadb4f09511f2b073ee91df6f280a7506665f2ba90f478
        plan: 6a566e9f46e5c409f55fc102528983a2a2176f992775b8f2532884a6fcb64b81
      bricks: 11
      distractors: 0
      attempts: 6
      orders: 194
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 45
      seed:
      - 2026
      - 4
      - 45
      benchmark_task: benchmark_tasks/tier4/task_045.yaml
      ground_truth: ground_truth/tier4/task_045.yaml
      plan: plans/tier4/task_045.plan.yaml
      sha256:
        benchmark_task: 015545d9abb4d2ec6824392682727b3fb64d8d634ac81fc35dc7b43d9ca0e81b
        ground_truth: 77bb185a182912c0c38534c8e38dfe95fa7a36884e62af7328bbd854444a3cc0
        plan: 34f522564583a029977a0a5f375f2b1a08f2fa6e7a50504f9afa422bc4145530
      bricks: 11
      distractors: 0
      attempts: 2
      orders: 840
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
        benchmark_task: 1908c355be168d2864c82cf701000320d13cecb6f8bb3b1fae7c4eaf8f9c832c
        ground_truth: b02c7d6ad9a8bfaef2e65394638229d222a616a59321d8a14f30899dee3ff473
        plan: d540a8aa19ec2b3d5aa7d7dc6c650322045f9e5a7e7e0d85fa7fb3d35b50e82c
      bricks: 12
      distractors: 0
      attempts: 1
      orders: 66888
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 13
    - index: 47
      seed:
      - 2026
      - 4
      - 47
      benchmark_task: benchmark_tasks/tier4/task_047.yaml
      ground_truth: ground_truth/tier4/task_047.yaml
      plan: plans/tier4/task_047.plan.yaml
      sha256:
        benchmark_task: 5d43c2ba8a900850352095bb76c4ff81aa7cd0e574560da23ec3be226098d397
        ground_truth: 715414cbfe2d95681c3c3c783aa7f13887bec46afa5c412083ca04578aa873da
        plan: b95f1faa003c60d93506d1fe1ba946b7f72dc6ec0f21e8ef36ec23ffdb8945f6
      bricks: 11
      distractors: 0
      attempts: 40
      orders: 5640
      certificate:
        status: certified
        press_model: supported
        steps: 11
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
        benchmark_task: f40b1d56a645acee9486a5d46215569123349358f2587a2b9b36c94d136e73c3
        ground_truth: 7f3f922efb3405c5205a85416d7109e289e291f1ddd4f056ccc6aebb6f62884a
        plan: 9cb14c096ebac431130ab2420d059069cf3787de9360f2370cc4752badeac7a5
      bricks: 12
      distractors: 0
      attempts: 5
      orders: 26432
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
        benchmark_task: 3fc58bf6efe36e8469d79c44c8f16367d42bd15db6888fe8e01d02b9080c5da4
        ground_truth: 2445ab357937d91ab3afa43b2666e7e611d8cc0f7ccf6432d336a2f3c8bbb976
        plan: 322c63467014d64e90fab5ce2f1b24e4a79f43d72cc84038b57693d34305ec74
      bricks: 11
      distractors: 0
      attempts: 8
      orders: 8625
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 12
    - index: 50
      seed:
      - 2026
      - 4
      - 50
      benchmark_task: benchmark_tasks/tier4/task_050.yaml
      ground_truth: ground_truth/tier4/task_050.yaml
      plan: plans/tier4/task_050.plan.yaml
      sha256:
        benchmark_task: ceaaf7123bcb0bff775be9670e92604d132a8cd6cd4c52feda1ccbe9ecd9c1b2
        ground_truth: e907d962a2a0eea846c80f71940d27ac46ba9e1e8272fea9126a2a28f8aec52e
        plan: d07a6ee84d866973b9baf24f5af3ed27ef44698a3330accc3a51b93f2b86a564
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 12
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
        benchmark_task: 6b3ffde53f25cba70919d3b4fcf9ec1a34b42d1e8f7f113c10b16945279822ae
        ground_truth: 2c3e1787e5e639ba9e22e52323afffcdbf3759fbfba311cfe8f449a704031b45
        plan: 835d42d8a92fad53dbe23103b413a302dbe75b762f97b4c153baaac3838ea00e
      bricks: 7
      distractors: 0
      attempts: 1
      orders: 10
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
        benchmark_task: 881a6ca7a550f8c610ca9b2cdc143dc13e893d6ae5199bc70835f370c52449b4
        ground_truth: cb473693757f103ddf529a2d9afa389c7a39c1985f284ab22cb32db234c6e15a
        plan: 19e911670132fdae0bab5585ad080630c5629a37059d0d973365162e9d16b464
      bricks: 6
      distractors: 0
      attempts: 40
      orders: 10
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
        benchmark_task: d2d882c3cd9657f288d2147883a236f3cf136f6adfe211e65d7aab09cb1052b9
        ground_truth: 7cdbec26c100a70898f81087dff2cf5739282abecf582f079d22bafc63fac2ff
        plan: db878c667479f229ce91e1e567160dff27bdc4e311ee8e3cf2f1c23300a1c642
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 24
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
        benchmark_task: ef753a62df84c6dcae8fa5ff04668c50e16f0fe3f7a1dfa4f57b1cd374c08f6c
        ground_truth: 54d88e9cdd7808ce41d0d55f123cd306e4378530a199cd4ebe564b5e000558c7
        plan: a09813e57a08474cefed6132593cc0716b394afce4ac76d2558e48b5f1350e81
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 14150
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
        benchmark_task: 5d8dff12024d75ecde20e86773468346f8650159980f61190a43a2ad3f219460
        ground_truth: 97d1a7952a63221dae433763e0bccaeaea725f12fe6c5c2598f362ac4fabfb47
        plan: 280a2bb80ed1c6623e1d9a1417a7fb3ac4be2c147d37514128cb96e460c6da90
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 11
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
        benchmark_task: 0982751304e11bf5e8c32e426f7945262c3d5fad34a522ad778f4ef53625c935
        ground_truth: 11b76de3e9ab82325ed7d2a8683972fe82a6b1a8a394ce0fc36a3d108f097037
        plan: 941a0e39c85e84914cc0846e6f7307d17111160e3bc6043a37f34a68ba0de0ee
      bricks: 12
      distractors: 0
      attempts: 2
      orders: 20428
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 13
    - index: 57
      seed:
      - 2026
      - 4
      - 57
      benchmark_task: benchmark_tasks/tier4/task_057.yaml
      ground_truth: ground_truth/tier4/task_057.yaml
      plan: plans/tier4/task_057.plan.yaml
      sha256:
        benchmark_task: 6402dc541df24bf6ca6ce6811b914429f1998f1854ec9b589201f60c2b5df309
        ground_truth: adb70363a2f769e7ca27eb319a7922ecad79892c18d7355be6c61a7a81962a3d
        plan: 8baf011f7a64ab62b712b3444eae8d8db52c3c4582bf619850d35c139b686411
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 876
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
        benchmark_task: d11b7a3dbff0e453eb02a5be6d0fd238debbe9fd7d988e8b154a1fc902d7b26c
        ground_truth: 709cdf09e2e550718e7f58a3b391227165695784360d90b6a8bea5f3fd7603fd
        plan: 1f245ae5f00d048390ade3f161b973495ddae960a57f430ed01da5864470d8c6
      bricks: 10
      distractors: 0
      attempts: 1
      orders: 248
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
        benchmark_task: f9068d6f4906f5c5e7fffc329effe5de5dfc357df32c15ea006ffd75a7dfe187
        ground_truth: 6dfec1c7257c34e36bd79061711e294d7b3ab723e7d2c4b0b6c79ddeb2ebad26
        plan: f6d47c715a6436c5fd4232ee8904324202934584739895b55b585443a342c36d
      bricks: 12
      distractors: 0
      attempts: 6
      orders: 1592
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
        benchmark_task: 17cd432f4a67f1556b0e37bdc6ed2426416f79dd230f1cce594195ccd1244b6c
        ground_truth: a6394c8e2d82c82be8db26315651c2f049c8aa8da71b78462f2ab147b64db043
        plan: b013f1f21889f8eb7df9266910a451dc810b6bcdf34299b4c0540c36205a7fee
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 260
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
        benchmark_task: 74f3a2cb4614c6553f0dd50be7ed3e007fa49356cb9171426bc5788e33966b7e
        ground_truth: 3101430a2c70883eb0e5d3ed616975787fa8af296d7e70eab4abe24dc137377a
        plan: dfc04583f57bf4f5fc5c20582c18b5918cb4d7fe79780556db1aa3c5e2b3d61f
      bricks: 12
      distractors: 0
      attempts: 1
      orders: 1888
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
        benchmark_task: b7fbd846963cd64099a4ba6bc259c1e9b5a0f1a944b56da266af7091fd0d3b72
        ground_truth: c60f2215f10d95d31aeddbdd7126db1338ee6f6f4880231291f83ebb718f8531
        plan: 6181a97c460a1da0a6d6e44e9b9da2344e3256edc2d65475534653a217ddf697
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 672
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
        benchmark_task: 5800a168416036598e4788529f56bfd17c8e5e721015357e6fbf703dd809814f
        ground_truth: f22753d21f72bbfce2f09a54ae6f3baf32146be38036a1278930ee449baf5add
        plan: 7bd2d71455aeed994fdcb2335f15dcd2c8327b119d065fbc610fe7838fa1f96b
      bricks: 6
      distractors: 0
      attempts: 1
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
        benchmark_task: 86eae64a717f5908865586889559f11a68fa5198ee576e92c1139762b7997b2c
        ground_truth: bd22cb15da46989cf819482717c2c13d08d96a44b9f3c508ddc0c814e0f3074c
        plan: 76e807a4e1ba9f139df95ce10c27a33fda7765b43b70260e7dfdc09613bf4bc1
      bricks: 9
      distractors: 0
      attempts: 1
      orders: 497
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
        benchmark_task: 29f4a3cd35c85b9cb06a9521deb4d8715918c751d7b5ffaf0037957f88db2ce6
        ground_truth: 2c8dfd80db1eb9c67f30fc7fe1b5f21087eecc2d7e11a7e0c818517c207e494b
        plan: d38360c9169ecb89a28a27e8bcac2269029141a2e12110883b5de9cf5af33b3d
      bricks: 12
      distractors: 0
      attempts: 6
      orders: 10626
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
        benchmark_task: 90d8fc3504c3d55c46b05c223f0d8355a6c8351b83711212943a978813b9ced3
        ground_truth: 68365afc81acee978fd7d5562a21f9e8270eed8ca713383509a9305a65a4aed5
        plan: 802b3e28dc30bb7ae41c58796af02d7672182fca4081efcc95e6393816441d4e
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 5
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
        benchmark_task: 4de1490f1866d02799e22522e763e13a948e101d8e18919e2659e56c82598f23
        ground_truth: b4cfb19a07d76de71ccaa6b08ea1d8e79410a7a702d6f44bcf2128c3fa3c2eef
        plan: ef543ecc121168db6fc4faf0bfb0ce2b6ec5dfded0e2863570893ce379ec2dd0
      bricks: 10
      distractors: 0
      attempts: 1
      orders: 96
      certificate:
        status: certified
        press_model: supported
        steps: 10
        states_explored: 10
    - index: 68
      seed:
      - 2026
      - 4
      - 68
      benchmark_task: benchmark_tasks/tier4/task_068.yaml
      ground_truth: ground_truth/tier4/task_068.yaml
      plan: plans/tier4/task_068.plan.yaml
      sha256:
        benchmark_task: 2b8d22f84b90d442f371d42f8cb79fd3f6876e4c07c4ab2c4aada431e04854de
        ground_truth: 4f9a827b0f8fd1eb1e80fec5446d1357bc5f00fb80e8bf20b621b74aea09254c
        plan: 711822bf0fa5bbd08c76ea91ca5ed2efc6d071d590a9ab32e53aa123a43ef7ee
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 12
      certificate:
        status: certified
        press_model: supported
        steps: 6
        states_explored: 6
    - index: 69
      seed:
      - 2026
      - 4
      - 69
      benchmark_task: benchmark_tasks/tier4/task_069.yaml
      ground_truth: ground_truth/tier4/task_069.yaml
      plan: plans/tier4/task_069.plan.yaml
      sha256:
        benchmark_task: 69c2cf11497195e441bb6fe359075938e84f526a53d264ff95b6634ef058ae88
        ground_truth: 3bba0fb9f2ec09fb8d8d1067871dae395f8147a7f6b54d8c712113f70eb4a454
        plan: a7a112a8dcdfd8ab7724f2cc8412ed5b032be01eb959098cebaab50d5b5823a9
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
        benchmark_task: 7771787c28e6e312bea4c49df66a526040325c509585d6c07b72555d9d17ba17
        ground_truth: 906cfdd2a3330bcf8b733acc0358ceb2d3465f25a5292e21b032a77a219711ac
        plan: 56dbaf41f0664d1f49a4e627195e5ed85dd3edc3973fe0c1a66e22ef9dca3b26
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
        benchmark_task: 9dd9cadcad3584a4397484021b39dadd694d91be11abdc7343ce76d331b20d9d
        ground_truth: 1ce8d428f36cfbccc52bf2681817031fb424c43f3c4c1794218415a3bdd1e83e
        plan: efb4cc7529ad8906fbcca4203c69d9be63cdd439afc96d57fc4d42a7df440d09
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 16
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
        benchmark_task: 1ed5774384edd595985ac769c2ca4db30b0fbe38a0be754e27d82b6d5a72a675
        ground_truth: 0a03af5d9c891eef68df888a039fb2a7c82d25c4e5719256384dc9f97908f27a
        plan: aceec0faa847c9f794f9109413ed0ebdb332542c635f89fc9bfc01789aa31c15
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 27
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
        benchmark_task: 77209ec0b3650eb4ec2079b922aa9f2c054fd2acdea13f559a92659c48290204
        ground_truth: 82b19174ad5e2987d12bbdeb3ec702307c51ae0c9050c19b7d2a9bd7388eea85
        plan: b0987c6ce02c473d065d79ded20d55a9b1a3483a1dfd095a028d8cd7fc3a7cec
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 9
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
        benchmark_task: a512902f6bbebb5bedf499cb204d65e20b64d496f75a989f96db4bf838f7516d
        ground_truth: 16f904f0fb1d8f7cbf72304cad540568b7eafd3fabee831db75c62b4721b4d3b
        plan: 618e5a68af039d75a420dc75af4f32e210a4e3c8b77114226754bdf0cd159f95
      bricks: 12
      distractors: 0
      attempts: 2
      orders: 42312
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 13
    - index: 75
      seed:
      - 2026
      - 4
      - 75
      benchmark_task: benchmark_tasks/tier4/task_075.yaml
      ground_truth: ground_truth/tier4/task_075.yaml
      plan: plans/tier4/task_075.plan.yaml
      sha256:
        benchmark_task: 69ce7d873600f6e5096eb159d3d29ebfbe3f16fae56fba730425af0530a004c3
        ground_truth: d3c68cb968ecf9087945fd1309a054d80172431c2658b02ca3de0e2e3c738252
        plan: b395ef7ad327b1a0d579104f31a17b8cb1731ec0c39cef3a2f62a6beca9435cd
      bricks: 8
      distractors: 0
      attempts: 3
      orders: 34
      certificate:
        status: certified
        press_model: supported
        steps: 8
        states_explored: 9
    - index: 76
      seed:
      - 2026
      - 4
      - 76
      benchmark_task: benchmark_tasks/tier4/task_076.yaml
      ground_truth: ground_truth/tier4/task_076.yaml
      plan: plans/tier4/task_076.plan.yaml
      sha256:
        benchmark_task: e17072e730d1abfedc7ec70ca8ce60ae02fc78bab4f10493c39aaffc4f56c1c9
        ground_truth: b3c229066dc6d4a2563905739f99718162f4a05a77ba9e4db8ef09d637970519
        plan: 0e6bafdc65325da12780f004369da7464b0f82c0dfcd5910cdb4a34a4c874735
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 10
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
        benchmark_task: d46656e1ff649fd2f53e5c94f7e2d1010501414f643979681adbfc6b5323fb96
        ground_truth: 40f7dc7a953acd9688f9c098b0bf37a1a473592d0ad55e6909b531a14fa86be9
        plan: 3fc90bbf224dee44d8a9160d62326b83c8f5814760a9fc267ec6b445cbcaf9ac
      bricks: 10
      distractors: 0
      attempts: 1
      orders: 122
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
        benchmark_task: 830238ba4f8846e870bc6d22305f8c552e23343661240e09ffc90c6ee18c2464
        ground_truth: f467808432f3f9eb50ccd57402c0ccc5d4deb31e5952396ca17ebcf2f8f51f90
        plan: ebe5c73a5c26fef47fa0895555e7535384387529ca8eb47ede839ce22cd60a4c
      bricks: 6
      distractors: 0
      attempts: 4
      orders: 23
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
        benchmark_task: 7ea15b639cc3ae74cfec0f1a1b600179290a68752ecdb7f4f0504a390c056961
        ground_truth: 9b1932ceb7702ef0fd4450ff6a7b71db18759621662ab68c3a7b45840b3517a7
        plan: 2d83fbeef0cfc58928a6349d37acfe22d5b2220b0a719076fd2ce4781d13112c
      bricks: 12
      distractors: 0
      attempts: 1
      orders: 11444
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 13
    - index: 80
      seed:
      - 2026
      - 4
      - 80
      benchmark_task: benchmark_tasks/tier4/task_080.yaml
      ground_truth: ground_truth/tier4/task_080.yaml
      plan: plans/tier4/task_080.plan.yaml
      sha256:
        benchmark_task: 7f3a68046853511f9dc2e71480262ea4325fc3bf38d73d741f420835732211b3
        ground_truth: 1565e166a40dcce8b23b2a8bd847013a786688680830816ad8339dfc4b26d395
        plan: b1f8c57c477ef226acd4e4f7e0e8e5f551d3be46daa3e1cea81f745c49a9a26e
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 69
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
        benchmark_task: 4246dcaf24b7b41a7002e7adcada830c94f8c33778b8afc52038a1f1a1c3c779
        ground_truth: c9a5d9f4907364a730eebc765590f629b2855a84dff0d0aeb0a931ead70fb519
        plan: 0b53c1aad0806abf15710764894a55f7610fa5f6783d311472b895eeba44ad6d
      bricks: 8
      distractors: 0
      attempts: 2
      orders: 45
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
        benchmark_task: abaeca70a0c3b1d771125ae1a9255e453e288fb3d21206220da6850836527b45
        ground_truth: 1cae0e6c6b19337df66ad57c616fcca2f2cf59b398675b703e3e2f67a310fd01
        plan: e41f6887c58fa5badd0fc168cb7fda7a078e567a467b8916e32c37449f552926
      bricks: 9
      distractors: 0
      attempts: 20
      orders: 398
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 9
    - index: 83
      seed:
      - 2026
      - 4
      - 83
      benchmark_task: benchmark_tasks/tier4/task_083.yaml
      ground_truth: ground_truth/tier4/task_083.yaml
      plan: plans/tier4/task_083.plan.yaml
      sha256:
        benchmark_task: b3d320c81f1ae97c543df9b0d9dc8003aed6166a71757e63e8d34d17021ae3a7
        ground_truth: 4328c4431ea4f6a71d61926f45c2a3fe380a5d5acafead200f1b6ab03945503c
        plan: 243d7cbf3ee259951d01dcaf5f7285c36e8af60337f953de29c1cf479b96aeb6
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 10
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
        benchmark_task: 1aae2eabcf06d48fd0188d793fea1c5af7994ae2a5baef7dfa4598ceb67cdba8
        ground_truth: 96eec121569fb9cb20a02e0f73ed3cacb229ac04ccd54cacfa6b3e58380bdd4f
        plan: e1b73cfa879cb27a254713a92abdd73def86c9372ae083f6644cdad1b0d31c57
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 23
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
        benchmark_task: 78fb9a288dfe8f42a65a1c688777b946073062baf58c80970fb3b22b067586bb
        ground_truth: ac63d85949d6d8e821077e24bb3e624071cc156ac762003d5e10ca99c232daea
        plan: 3cf3afc66695f3f3570d03be83d2cbda40f61e29145e76f93543a60253d1db25
      bricks: 8
      distractors: 0
      attempts: 6
      orders: 153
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
        benchmark_task: ea51b60805e44a12d3d8d3f4274028e1eaea24376c68936f3cf8a652df468e6d
        ground_truth: 6b4e7570ea6456fb819226cc64e97b770525186a277f1f359e4aac0014c539e6
        plan: 64c9241b5e5060ec044b6071ec112d7bc23158d6a8d109372f122ea8fa175ee9
      bricks: 10
      distractors: 0
      attempts: 1
      orders: 888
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
        benchmark_task: 0b40b7e258231ba605bcc6fc64bab199f70372fc0d4d189ae111fa083ee6f80f
        ground_truth: 1c3910b8e300778e6358081964d7fc2864ba5b9884775c12ee497d57583c5cd3
        plan: 0f9b325d1af2d20889c39cd5d76ccb074b48b3fc83ef4104498a10635be4d779
      bricks: 6
      distractors: 0
      attempts: 1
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
        benchmark_task: 366687758f2b466d25430700fc40b8fa07330ca8429ce33dd489bb605ee954af
        ground_truth: f2acc0eca022c00fd7716d6cca2a7daf36fc3728cea4b72a489f817ee550a582
        plan: 86adab868c7da8f6cb37efcdd320335003bf262527fac117cf155baf038a4882
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 9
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
        benchmark_task: 442a33e78134e58676c5b0ea35f4289d629a102e03b50385ccb1c9102229d16e
        ground_truth: a128636e27d574774c7db96842893e7c067e25d91796861fc162dec76bbdb350
        plan: 01d3a118d22c228080b030dfa5754e43c810aae60e3fec4d87a1f753175ba12d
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
        benchmark_task: 69639271c21c1cca171acc48e02c09fba6ac7764cf34faf5bfee002fbf5ac549
        ground_truth: 2519fa146509f9f78c63a8a2064b1e331482dee292a9d0fd9e43bacff836c1c5
        plan: 90faf2815fb0336460fd9f0a96d1af129e5e65f4483114e328f41b0e9484f47c
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 1360
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
    - index: 91
      seed:
      - 2026
      - 4
      - 91
      benchmark_task: benchmark_tasks/tier4/task_091.yaml
      ground_truth: ground_truth/tier4/task_091.yaml
      plan: plans/tier4/task_091.plan.yaml
      sha256:
        benchmark_task: f8055e78343ac365cad48d5b998d48e54cb4761a15a24bf466d2208ac69ee484
        ground_truth: 2018f0197612fa09bff965e169b635e1a0b084fb30db5135b1dfc02e32890c32
        plan: 72561f4c5a47ad0e837ae3344d7ac0ee5969f2956354b9cdab493232ed0b4c31
      bricks: 10
      distractors: 0
      attempts: 1
      orders: 1620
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
        benchmark_task: 9490767cd657fca800d09a86570404a39f6ae8466fd9ffb2258ab94538f30fbe
        ground_truth: 0db375586e73b63f1d1b98bb30f8b7a4af2bf84586f323e0d37a2e8859aacf91
        plan: c39c7ac56c9334c21d7f24920d00710ac8a706e79c95c11f5ef71230021c411e
      bricks: 12
      distractors: 0
      attempts: 1
      orders: 10108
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
        benchmark_task: c0b952f25fe11cd37c4284cfc092fda8a074bd55f01f2f8899fda144f633f72c
        ground_truth: d22e2f44e9276b9b39f7ad36ea955961569915a2a7884c9882447c617b3ba08a
        plan: 3e480ff168629a83e8e7efc291927bf1b4b74027b7435be743fa722e751a3ef8
      bricks: 12
      distractors: 0
      attempts: 1
      orders: 1971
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
        benchmark_task: d4cce7f04a671b085c83ac329e10cd417930a48d4cdd814f2abdc884ff433b1e
        ground_truth: 3aff5a1869ac2dabb9ac9405e108bdba1b424ace9450c04d375ad767c5a849ca
        plan: 321f8c903c597fb293e7a7d33d417dd03c9bc98f054539fa9f10fe4238c8afab
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 19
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
        benchmark_task: d2eee4b4d7c2095b4379951c6254eb7003cd17db01bf100761a0eb0c614f4930
        ground_truth: b0f136923e652a266f0e9ee79efd16cfcc145c6b809933f66f4345ed4c5bc200
        plan: 2f40c62fb297a3fa1420abc14d3d3d927adc6ae0258966ee2d17f236ae598f96
      bricks: 6
      distractors: 0
      attempts: 2
      orders: 8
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
        benchmark_task: e856d4c6ca7833ebb42b03428c5ca471ac258b1ca08e3e8d6bc4fa73a85c3f88
        ground_truth: d2d460720c105bafcc96a59abe464fcdf042c6c25ab0a81c476e29a740016707
        plan: 428b9ff49e373259a48735b61bc707b34ea0a694c15021ee1bf7c9661c640ed0
      bricks: 8
      distractors: 0
      attempts: 1
      orders: 80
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
        benchmark_task: 1c23918e789f4a9d70b8595b5829233a51ef120fbaeb15e7f3faf74189ae6427
        ground_truth: a7504ccdba2a1cd94725afa4553c5fe9c74408cf3798c0c8f4cc2e2ceb2fa72b
        plan: dbfb02b507253fa183666f0afbcdb615825cedc87f6b2faaebb2488abaca4571
      bricks: 9
      distractors: 0
      attempts: 1
      orders: 585
      certificate:
        status: certified
        press_model: supported
        steps: 9
        states_explored: 10
    - index: 98
      seed:
      - 2026
      - 4
      - 98
      benchmark_task: benchmark_tasks/tier4/task_098.yaml
      ground_truth: ground_truth/tier4/task_098.yaml
      plan: plans/tier4/task_098.plan.yaml
      sha256:
        benchmark_task: f56abd455c3ed3661d822b6a7b7b68d106986ffbe9fe2095d1c4494fb701202c
        ground_truth: bece00f9251a28e9519a373ca896babf43cdb28ce830357112ce5a4be1bdc5ce
        plan: e101d982567d6cd0a1edf507f0a876c7c9061d59fb21e791b80a7cde81cb0488
      bricks: 12
      distractors: 0
      attempts: 17
      orders: 223
      certificate:
        status: certified
        press_model: supported
        steps: 12
        states_explored: 12
    - index: 99
      seed:
      - 2026
      - 4
      - 99
      benchmark_task: benchmark_tasks/tier4/task_099.yaml
      ground_truth: ground_truth/tier4/task_099.yaml
      plan: plans/tier4/task_099.plan.yaml
      sha256:
        benchmark_task: 5709d3c1eda8ff461a7c6d708f7157eadc32e703776234f880f882516f57a8ea
        ground_truth: 0f99538fb4227e7497876dd4135d82d6a54256fb7687c27d6025e83faf1e88c9
        plan: e90831ae88d461bbc69ac8bc57a4cd68ab389cdef7547855183f3def5ce90b9f
      bricks: 6
      distractors: 0
      attempts: 1
      orders: 16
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
        benchmark_task: aa2b8edd22e43c624210ddaf97bb294d31ae47272d998f3cf932a9c2a33411b3
        ground_truth: e18aef86cdab29ab74559692bbcade743e5c7fa4534fc49b72ce10e5fc472b0c
        plan: 6d5af74ec0ce7d8f277ade420fdd46207ec3d245fe6e0a6276224ec566bd3866
      bricks: 11
      distractors: 0
      attempts: 1
      orders: 980
      certificate:
        status: certified
        press_model: supported
        steps: 11
        states_explored: 11
