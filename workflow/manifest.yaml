# The full manifest: every data set of $HSM_DATA (default ../shared/data) that hsm's stages
# run on, plus generated offices. Paths of data sets are relative to `data`, configs and
# mappings relative to the repository. Keys per kind: docs/workflow.md.
out: out/workflow
threads: 2
offices:
  - {name: office-4p-s1, people: 4, days: 28, seed: 1}
  - {name: office-8p-s2, people: 8, days: 28, seed: 2}
timelines:
  - {name: aruba, path: timelines/aruba}
skeletons:
  - {name: florence, path: skeletons/florence, format: florence,
     mapping: datasets/florence/office-contexts.yaml}
  - {name: kard, path: skeletons/kard, format: kard, mapping: datasets/kard/office-contexts.yaml}
groups:
  - {name: f-formation, path: groups}
renders:
  # KARD's real skeleton motion rendered as Kinect-like RGB-D views (two people, furniture), as
  # the demo does: HOG beside the skeleton classifier, detections scored against the masks.
  - {name: kard, skeletons: skeletons/kard, format: kard, mapping: datasets/kard/office-contexts.yaml,
     config: configs/render-demo.yaml,
     sequences: [a06_s01_e01_realworld, a06_s02_e01_realworld, a06_s03_e01_realworld,
                 a16_s01_e01_realworld, a16_s02_e01_realworld, a16_s03_e01_realworld,
                 a02_s01_e01_realworld, a02_s02_e01_realworld, a02_s03_e01_realworld]}
objects:
  - {name: mosd, mosd: objects/mosd/learn, hold_out: 3}
worlds:
  - {name: willow, world: configs/worlds/willow/world.yaml,
     config: configs/simulate-large-office.yaml, days: 7}
  - {name: drawn-office, world: configs/worlds/drawn-office/world.yaml, days: 7}
benchmarks:
  # Speed-ups of hsm's algorithms over their naive baselines, timed in the same run.
  - {name: sparse-fusion, program: mapping_bench, baseline: BM_NaiveDenseFuse,
     benchmark: BM_Fuse/mode:0}
  - {name: line-cover, program: line_cover_bench, baseline: BM_NaiveExact/layout:0/n:12,
     benchmark: BM_MinLineCover/layout:0/n:12}
  - {name: service-planner, program: planner_bench, baseline: BM_Dfs/10/6,
     benchmark: BM_BranchAndBound/10/6}
