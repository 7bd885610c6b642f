# hsm workflow baselines: the figures of a run of hsm df7d250-dirty on 2026-12-21 (workflow/scripts/report.py --write-baselines),
# each with the tolerance a change may move it by before it counts as regressed.
figures:
  offices/office-4p-s1/pooled accuracy, classifier 0.2, none:
    value: 0.197721
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, T:
    value: 0.643751
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, day:
    value: 0.309275
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, day+T:
    value: 0.82989
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, day+week:
    value: 0.301584
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, day+week+T:
    value: 0.829612
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, dirichlet day+week:
    value: 0.287501
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, dirichlet day+week+T:
    value: 0.865932
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, day+week+T-prior:
    value: 0.895766
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, dirichlet day+week+T-prior:
    value: 0.877699
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, auto:
    value: 0.911331
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, candidate stay x1:
    value: 0.877699
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, candidate stay x10:
    value: 0.90883
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, candidate stay x100:
    value: 0.870564
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, candidate spectral x1:
    value: 0.890763
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, candidate spectral x10:
    value: 0.910498
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.2, candidate spectral x100:
    value: 0.881868
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, none:
    value: 0.804966
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, T:
    value: 0.986751
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, day:
    value: 0.908644
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, day+T:
    value: 0.909386
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, day+week:
    value: 0.908552
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, day+week+T:
    value: 0.906328
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, dirichlet day+week:
    value: 0.954878
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, dirichlet day+week+T:
    value: 0.990549
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, day+week+T-prior:
    value: 0.989252
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, dirichlet day+week+T-prior:
    value: 0.995182
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, auto:
    value: 0.991476
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, candidate stay x1:
    value: 0.995182
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, candidate stay x10:
    value: 0.992217
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, candidate stay x100:
    value: 0.986287
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, candidate spectral x1:
    value: 0.994441
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, candidate spectral x10:
    value: 0.991476
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/pooled accuracy, classifier 0.8, candidate spectral x100:
    value: 0.985176
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/replay accuracy:
    value: 0.841696
    tolerance: 0.005
    better: higher
  offices/office-4p-s1/replay mean log-loss:
    value: 0.442165
    tolerance: 0.005
    better: lower
  offices/office-8p-s2/pooled accuracy, classifier 0.2, none:
    value: 0.202103
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, T:
    value: 0.642016
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, day:
    value: 0.466558
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, day+T:
    value: 0.824724
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, day+week:
    value: 0.46692
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, day+week+T:
    value: 0.825086
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, dirichlet day+week:
    value: 0.31412
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, dirichlet day+week+T:
    value: 0.840856
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, day+week+T-prior:
    value: 0.879917
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, dirichlet day+week+T-prior:
    value: 0.876654
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, auto:
    value: 0.921606
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, candidate stay x1:
    value: 0.876654
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, candidate stay x10:
    value: 0.908283
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, candidate stay x100:
    value: 0.870763
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, candidate spectral x1:
    value: 0.86741
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, candidate spectral x10:
    value: 0.922059
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.2, candidate spectral x100:
    value: 0.874751
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, none:
    value: 0.805238
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, T:
    value: 0.985318
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, day:
    value: 0.880279
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, day+T:
    value: 0.875566
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, day+week:
    value: 0.879282
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, day+week+T:
    value: 0.879101
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, dirichlet day+week:
    value: 0.957042
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, dirichlet day+week+T:
    value: 0.991572
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, day+week+T-prior:
    value: 0.98849
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, dirichlet day+week+T-prior:
    value: 0.993837
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, auto:
    value: 0.9913
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, candidate stay x1:
    value: 0.993837
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, candidate stay x10:
    value: 0.991934
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, candidate stay x100:
    value: 0.985953
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, candidate spectral x1:
    value: 0.99429
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, candidate spectral x10:
    value: 0.990665
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/pooled accuracy, classifier 0.8, candidate spectral x100:
    value: 0.984593
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/replay accuracy:
    value: 0.841489
    tolerance: 0.005
    better: higher
  offices/office-8p-s2/replay mean log-loss:
    value: 0.451722
    tolerance: 0.005
    better: lower
  timelines/aruba/pooled accuracy, classifier 0.2, none:
    value: 0.199343
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, T:
    value: 0.895269
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, day:
    value: 0.660837
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, day+T:
    value: 0.853413
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, day+week:
    value: 0.661779
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, day+week+T:
    value: 0.851173
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, dirichlet day+week:
    value: 0.744494
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, dirichlet day+week+T:
    value: 0.931836
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, day+week+T-prior:
    value: 0.963405
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, dirichlet day+week+T-prior:
    value: 0.963706
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, auto:
    value: 0.978286
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, candidate stay x1:
    value: 0.963706
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, candidate stay x10:
    value: 0.974399
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, candidate stay x100:
    value: 0.974069
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, candidate spectral x1:
    value: 0.973081
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, candidate spectral x10:
    value: 0.976808
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.2, candidate spectral x100:
    value: 0.974323
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, none:
    value: 0.801984
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, T:
    value: 0.991425
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, day:
    value: 0.867541
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, day+T:
    value: 0.898752
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, day+week:
    value: 0.865423
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, day+week+T:
    value: 0.874016
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, dirichlet day+week:
    value: 0.969589
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, dirichlet day+week+T:
    value: 0.98479
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, day+week+T-prior:
    value: 0.987359
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, dirichlet day+week+T-prior:
    value: 0.994626
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, auto:
    value: 0.993581
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, candidate stay x1:
    value: 0.994626
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, candidate stay x10:
    value: 0.993261
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, candidate stay x100:
    value: 0.990494
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, candidate spectral x1:
    value: 0.994127
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, candidate spectral x10:
    value: 0.992583
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier 0.8, candidate spectral x100:
    value: 0.989863
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, none:
    value: 0.877151
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, T:
    value: 0.994258
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, day:
    value: 0.924702
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, day+T:
    value: 0.924495
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, day+week:
    value: 0.88005
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, day+week+T:
    value: 0.909388
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, dirichlet day+week:
    value: 0.975933
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, dirichlet day+week+T:
    value: 0.984046
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, day+week+T-prior:
    value: 0.987237
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, dirichlet day+week+T-prior:
    value: 0.995115
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, auto:
    value: 0.993571
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, candidate stay x1:
    value: 0.995115
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, candidate stay x10:
    value: 0.993863
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, candidate stay x100:
    value: 0.990588
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, candidate spectral x1:
    value: 0.994306
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, candidate spectral x10:
    value: 0.993073
    tolerance: 0.005
    better: higher
  timelines/aruba/pooled accuracy, classifier matrix, candidate spectral x100:
    value: 0.98975
    tolerance: 0.005
    better: higher
  timelines/aruba/replay accuracy:
    value: 0.991011
    tolerance: 0.005
    better: higher
  timelines/aruba/replay mean log-loss:
    value: 0.032039
    tolerance: 0.005
    better: lower
  skeletons/florence/lfo accuracy, joint:
    value: 0.884008
    tolerance: 0.005
    better: higher
  skeletons/florence/lfo accuracy, majority:
    value: 0.690283
    tolerance: 0.005
    better: higher
  skeletons/florence/lfo accuracy, posture:
    value: 0.884008
    tolerance: 0.005
    better: higher
  skeletons/florence/lopo accuracy, joint:
    value: 0.778363
    tolerance: 0.005
    better: higher
  skeletons/florence/lopo accuracy, majority:
    value: 0.690032
    tolerance: 0.005
    better: higher
  skeletons/florence/lopo accuracy, posture:
    value: 0.778363
    tolerance: 0.005
    better: higher
  skeletons/kard/lfo accuracy, joint:
    value: 0.777759
    tolerance: 0.005
    better: higher
  skeletons/kard/lfo accuracy, majority:
    value: 0.516694
    tolerance: 0.005
    better: higher
  skeletons/kard/lfo accuracy, posture:
    value: 0.777759
    tolerance: 0.005
    better: higher
  skeletons/kard/lopo accuracy, joint:
    value: 0.73521
    tolerance: 0.005
    better: higher
  skeletons/kard/lopo accuracy, majority:
    value: 0.516749
    tolerance: 0.005
    better: higher
  skeletons/kard/lopo accuracy, posture:
    value: 0.73521
    tolerance: 0.005
    better: higher
  groups/f-formation/H.maxprox held-out accuracy:
    value: 0.711329
    tolerance: 0.005
    better: higher
  groups/f-formation/H.maxprox held-out mean log-likelihood:
    value: -0.545836
    tolerance: 0.005458
    better: higher
  groups/f-formation/H.mprox held-out accuracy:
    value: 0.711329
    tolerance: 0.005
    better: higher
  groups/f-formation/H.mprox held-out mean log-likelihood:
    value: -0.558191
    tolerance: 0.005582
    better: higher
  groups/f-formation/H.ord held-out accuracy:
    value: 0.711329
    tolerance: 0.005
    better: higher
  groups/f-formation/H.ord held-out mean log-likelihood:
    value: -0.592128
    tolerance: 0.005921
    better: higher
  groups/f-formation/proximity held-out F1 T=2/3:
    value: 0.640808
    tolerance: 0.005
    better: higher
  groups/f-formation/proximity held-out F1 T=1:
    value: 0.418704
    tolerance: 0.005
    better: higher
  groups/f-formation/gcff held-out F1 T=2/3:
    value: 0.685088
    tolerance: 0.005
    better: higher
  groups/f-formation/gcff held-out F1 T=1:
    value: 0.47193
    tolerance: 0.005
    better: higher
  groups/f-formation/ospace held-out F1 T=2/3:
    value: 0.761862
    tolerance: 0.005
    better: higher
  groups/f-formation/ospace held-out F1 T=1:
    value: 0.597379
    tolerance: 0.005
    better: higher
  groups/f-formation/best held-out F1 T=2/3:
    value: 0.761862
    tolerance: 0.005
    better: higher
  groups/f-formation/best held-out F1 T=1:
    value: 0.597379
    tolerance: 0.005
    better: higher
  worlds/willow/hsm ratio to oracle:
    value: 0.972821
    tolerance: 0.005
    better: higher
  worlds/willow/no-history ratio to oracle:
    value: 0.940601
    tolerance: 0.005
    better: higher
  worlds/willow/passive ratio to oracle:
    value: 0.269322
    tolerance: 0.005
    better: higher
  worlds/drawn-office/hsm ratio to oracle:
    value: 0.118761
    tolerance: 0.005
    better: higher
  worlds/drawn-office/no-history ratio to oracle:
    value: 0.966992
    tolerance: 0.005
    better: higher
  worlds/drawn-office/passive ratio to oracle:
    value: 0.118761
    tolerance: 0.005
    better: higher
