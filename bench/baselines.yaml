# hsm baselines: the figures of out/workflow/report/figures.json (hsm 1da9ce5), written by `hsm eval compare --bless`;
# each figure with the tolerance it may move by, in its worse direction, before it counts as regressed.
figures:
  benchmarks/line-cover/BM_MinLineCover/layout:0/n:12 over BM_NaiveExact/layout:0/n:12 speed-up: {value: 24.1915935, relative_tolerance: 0.25, better: higher}
  benchmarks/service-planner/BM_BranchAndBound/10/6 over BM_Dfs/10/6 speed-up: {value: 41.4690488, relative_tolerance: 0.25, better: higher}
  benchmarks/sparse-fusion/BM_Fuse/mode:0 over BM_NaiveDenseFuse speed-up: {value: 1.51074386, relative_tolerance: 0.25, better: higher}
  groups/f-formation/H.maxprox held-out accuracy: {value: 0.711328976, tolerance: 0.005, better: higher}
  groups/f-formation/H.maxprox held-out mean log-likelihood: {value: -0.545835764, tolerance: 0.005458, better: higher}
  groups/f-formation/H.mprox held-out accuracy: {value: 0.711328976, tolerance: 0.005, better: higher}
  groups/f-formation/H.mprox held-out mean log-likelihood: {value: -0.558191446, tolerance: 0.005582, better: higher}
  groups/f-formation/H.ord held-out accuracy: {value: 0.711328976, tolerance: 0.005, better: higher}
  groups/f-formation/H.ord held-out mean log-likelihood: {value: -0.592127723, tolerance: 0.005921, better: higher}
  groups/f-formation/best held-out F1 T=1: {value: 0.597379123, tolerance: 0.005, better: higher}
  groups/f-formation/best held-out F1 T=2/3: {value: 0.761861726, tolerance: 0.005, better: higher}
  groups/f-formation/gcff held-out F1 T=1: {value: 0.471929825, tolerance: 0.005, better: higher}
  groups/f-formation/gcff held-out F1 T=2/3: {value: 0.685087719, tolerance: 0.005, better: higher}
  groups/f-formation/ospace held-out F1 T=1: {value: 0.597379123, tolerance: 0.005, better: higher}
  groups/f-formation/ospace held-out F1 T=2/3: {value: 0.761861726, tolerance: 0.005, better: higher}
  groups/f-formation/proximity held-out F1 T=1: {value: 0.418703507, tolerance: 0.005, better: higher}
  groups/f-formation/proximity held-out F1 T=2/3: {value: 0.640807651, tolerance: 0.005, better: higher}
  objects/mosd/Depth HSSL pooled accuracy: {value: 0.951219512, tolerance: 0.005, better: higher}
  objects/mosd/HSSD + Depth HSSL pooled accuracy: {value: 1, tolerance: 0.005, better: higher}
  objects/mosd/HSSD + Intensity + Depth HSSL pooled accuracy: {value: 1, tolerance: 0.005, better: higher}
  objects/mosd/HSSD pooled accuracy: {value: 1, tolerance: 0.005, better: higher}
  objects/mosd/Intensity + Depth HSSL pooled accuracy: {value: 0.93902439, tolerance: 0.005, better: higher}
  objects/mosd/Intensity HSSL pooled accuracy: {value: 0.847560976, tolerance: 0.005, better: higher}
  objects/mosd/VFH pooled accuracy: {value: 0.975609756, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, T: {value: 0.643750579, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, auto: {value: 0.911331419, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, candidate spectral x1: {value: 0.890762531, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, candidate spectral x10: {value: 0.910497545, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, candidate spectral x100: {value: 0.881867877, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, candidate stay x1: {value: 0.877698508, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, candidate stay x10: {value: 0.908829797, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, candidate stay x100: {value: 0.870564255, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, day: {value: 0.30927453, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, day+T: {value: 0.829889743, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, day+week: {value: 0.30158436, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, day+week+T: {value: 0.829611785, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, day+week+T-prior: {value: 0.895765774, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, dirichlet day+week: {value: 0.287501158, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, dirichlet day+week+T: {value: 0.865931622, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, dirichlet day+week+T-prior: {value: 0.877698508, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.2, none: {value: 0.197720745, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, T: {value: 0.986750672, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, auto: {value: 0.991475957, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, candidate spectral x1: {value: 0.994440841, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, candidate spectral x10: {value: 0.991475957, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, candidate spectral x100: {value: 0.985175577, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, candidate stay x1: {value: 0.995182062, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, candidate stay x10: {value: 0.992217178, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, candidate stay x100: {value: 0.986287409, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, day: {value: 0.908644492, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, day+T: {value: 0.909385713, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, day+week: {value: 0.908551839, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, day+week+T: {value: 0.906328176, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, day+week+T-prior: {value: 0.989252293, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, dirichlet day+week: {value: 0.954878162, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, dirichlet day+week+T: {value: 0.99054943, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, dirichlet day+week+T-prior: {value: 0.995182062, tolerance: 0.005, better: higher}
  offices/office-4p-s1/pooled accuracy, classifier 0.8, none: {value: 0.804966182, tolerance: 0.005, better: higher}
  offices/office-4p-s1/replay accuracy: {value: 0.841695502, tolerance: 0.005, better: higher}
  offices/office-4p-s1/replay mean log-loss: {value: 0.442164595, tolerance: 0.005, better: lower}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, T: {value: 0.642015588, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, auto: {value: 0.921605945, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, candidate spectral x1: {value: 0.867409824, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, candidate spectral x10: {value: 0.92205909, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, candidate spectral x100: {value: 0.87475077, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, candidate stay x1: {value: 0.876653979, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, candidate stay x10: {value: 0.908283487, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, candidate stay x100: {value: 0.870763096, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, day: {value: 0.466557912, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, day+T: {value: 0.824723582, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, day+week: {value: 0.466920428, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, day+week+T: {value: 0.825086098, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, day+week+T-prior: {value: 0.879916621, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, dirichlet day+week: {value: 0.314119993, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, dirichlet day+week+T: {value: 0.840855537, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, dirichlet day+week+T-prior: {value: 0.876653979, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.2, none: {value: 0.202102592, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, T: {value: 0.985318108, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, auto: {value: 0.991299619, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, candidate spectral x1: {value: 0.994290375, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, candidate spectral x10: {value: 0.990665217, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, candidate spectral x100: {value: 0.984593076, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, candidate stay x1: {value: 0.99383723, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, candidate stay x10: {value: 0.991934022, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, candidate stay x100: {value: 0.98595251, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, day: {value: 0.880279137, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, day+T: {value: 0.875566431, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, day+week: {value: 0.879282219, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, day+week+T: {value: 0.879100961, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, day+week+T-prior: {value: 0.988490121, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, dirichlet day+week: {value: 0.957041871, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, dirichlet day+week+T: {value: 0.991571506, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, dirichlet day+week+T-prior: {value: 0.99383723, tolerance: 0.005, better: higher}
  offices/office-8p-s2/pooled accuracy, classifier 0.8, none: {value: 0.805238354, tolerance: 0.005, better: higher}
  offices/office-8p-s2/replay accuracy: {value: 0.841489229, tolerance: 0.005, better: higher}
  offices/office-8p-s2/replay mean log-loss: {value: 0.451721541, tolerance: 0.005, better: lower}
  renders/kard/detection precision: {value: 0.982683983, tolerance: 0.005, better: higher}
  renders/kard/detection recall: {value: 0.982683983, tolerance: 0.005, better: higher}
  renders/kard/detection recall in range: {value: 0.986928105, tolerance: 0.005, better: higher}
  renders/kard/evidence accuracy on the training views: {value: 0.86784141, tolerance: 0.005, better: higher}
  renders/kard/lfo accuracy, hog: {value: 0.734722222, tolerance: 0.005, better: higher}
  renders/kard/lfo accuracy, hog-flat: {value: 0.779166667, tolerance: 0.005, better: higher}
  renders/kard/lfo accuracy, joint: {value: 0.783333333, tolerance: 0.005, better: higher}
  renders/kard/lfo accuracy, majority: {value: 0.375, tolerance: 0.005, better: higher}
  renders/kard/lfo accuracy, posture: {value: 0.783333333, tolerance: 0.005, better: higher}
  renders/kard/lopo accuracy, hog: {value: 0.38718663, tolerance: 0.005, better: higher}
  renders/kard/lopo accuracy, hog-flat: {value: 0.381615599, tolerance: 0.005, better: higher}
  renders/kard/lopo accuracy, joint: {value: 0.331476323, tolerance: 0.005, better: higher}
  renders/kard/lopo accuracy, majority: {value: 0.378830084, tolerance: 0.005, better: higher}
  renders/kard/lopo accuracy, posture: {value: 0.331476323, tolerance: 0.005, better: higher}
  skeletons/florence/lfo accuracy, joint: {value: 0.884008097, tolerance: 0.005, better: higher}
  skeletons/florence/lfo accuracy, majority: {value: 0.690283401, tolerance: 0.005, better: higher}
  skeletons/florence/lfo accuracy, posture: {value: 0.884008097, tolerance: 0.005, better: higher}
  skeletons/florence/lopo accuracy, joint: {value: 0.778768233, tolerance: 0.005, better: higher}
  skeletons/florence/lopo accuracy, majority: {value: 0.690032415, tolerance: 0.005, better: higher}
  skeletons/florence/lopo accuracy, posture: {value: 0.778768233, tolerance: 0.005, better: higher}
  skeletons/kard/lfo accuracy, joint: {value: 0.779483996, tolerance: 0.005, better: higher}
  skeletons/kard/lfo accuracy, majority: {value: 0.51669426, tolerance: 0.005, better: higher}
  skeletons/kard/lfo accuracy, posture: {value: 0.779483996, tolerance: 0.005, better: higher}
  skeletons/kard/lopo accuracy, joint: {value: 0.735292494, tolerance: 0.005, better: higher}
  skeletons/kard/lopo accuracy, majority: {value: 0.516749448, tolerance: 0.005, better: higher}
  skeletons/kard/lopo accuracy, posture: {value: 0.735292494, tolerance: 0.005, better: higher}
  timelines/aruba/absent ROC AUC: {value: 0.995119787, tolerance: 0.005, better: higher}
  timelines/aruba/context ROC AUC: {value: 0.994897959, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, T: {value: 0.89526938, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, auto: {value: 0.978285833, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, candidate spectral x1: {value: 0.973080833, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, candidate spectral x10: {value: 0.976808102, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, candidate spectral x100: {value: 0.974323256, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, candidate stay x1: {value: 0.963706186, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, candidate stay x10: {value: 0.974398554, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, candidate stay x100: {value: 0.974069124, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, day: {value: 0.660837318, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, day+T: {value: 0.853412899, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, day+week: {value: 0.661778547, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, day+week+T: {value: 0.851172772, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, day+week+T-prior: {value: 0.963404992, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, dirichlet day+week: {value: 0.744493807, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, dirichlet day+week+T: {value: 0.931836151, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, dirichlet day+week+T-prior: {value: 0.963706186, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.2, none: {value: 0.199343022, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, T: {value: 0.991425398, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, auto: {value: 0.993580814, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, candidate spectral x1: {value: 0.994126727, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, candidate spectral x10: {value: 0.992583111, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, candidate spectral x100: {value: 0.989862957, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, candidate stay x1: {value: 0.994625579, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, candidate stay x10: {value: 0.993260796, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, candidate stay x100: {value: 0.990493581, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, day: {value: 0.867540755, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, day+T: {value: 0.89875193, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, day+week: {value: 0.865422989, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, day+week+T: {value: 0.874016415, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, day+week+T-prior: {value: 0.987359286, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, dirichlet day+week: {value: 0.969588871, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, dirichlet day+week+T: {value: 0.984789729, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, dirichlet day+week+T-prior: {value: 0.994625579, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier 0.8, none: {value: 0.801984112, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, T: {value: 0.994258499, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, auto: {value: 0.993571402, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, candidate spectral x1: {value: 0.994305561, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, candidate spectral x10: {value: 0.99307255, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, candidate spectral x100: {value: 0.989750009, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, candidate stay x1: {value: 0.995115018, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, candidate stay x10: {value: 0.993863183, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, candidate stay x100: {value: 0.990587704, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, day: {value: 0.92470163, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, day+T: {value: 0.92449456, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, day+week: {value: 0.880049697, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, day+week+T: {value: 0.909387824, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, day+week+T-prior: {value: 0.987236926, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, dirichlet day+week: {value: 0.975932759, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, dirichlet day+week+T: {value: 0.984046158, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, dirichlet day+week+T-prior: {value: 0.995115018, tolerance: 0.005, better: higher}
  timelines/aruba/pooled accuracy, classifier matrix, none: {value: 0.87715071, tolerance: 0.005, better: higher}
  timelines/aruba/presence fremen Brier score: {value: 0.0487829211, tolerance: 0.0005, better: lower}
  timelines/aruba/presence fremen log-loss: {value: 0.174917691, tolerance: 0.002, better: lower}
  timelines/aruba/presence frequency Brier score: {value: 0.0500384572, tolerance: 0.0005, better: lower}
  timelines/aruba/presence frequency log-loss: {value: 0.184494439, tolerance: 0.002, better: lower}
  timelines/aruba/presence hsm Brier score: {value: 0.0489238757, tolerance: 0.0005, better: lower}
  timelines/aruba/presence hsm log-loss: {value: 0.175125028, tolerance: 0.002, better: lower}
  timelines/aruba/replay accuracy: {value: 0.991011257, tolerance: 0.005, better: higher}
  timelines/aruba/replay mean log-loss: {value: 0.0320386487, tolerance: 0.005, better: lower}
  timelines/aruba/swap ROC AUC: {value: 0.545918367, tolerance: 0.005, better: higher}
  worlds/drawn-office/hsm ratio to oracle: {value: 0.118761343, tolerance: 0.005, better: higher}
  worlds/drawn-office/no-history ratio to oracle: {value: 0.966991833, tolerance: 0.005, better: higher}
  worlds/drawn-office/passive ratio to oracle: {value: 0.118761343, tolerance: 0.005, better: higher}
  worlds/willow/hsm ratio to oracle: {value: 0.972820716, tolerance: 0.005, better: higher}
  worlds/willow/no-history ratio to oracle: {value: 0.940600909, tolerance: 0.005, better: higher}
  worlds/willow/passive ratio to oracle: {value: 0.269322, tolerance: 0.005, better: higher}
