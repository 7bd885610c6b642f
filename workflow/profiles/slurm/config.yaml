# Snakemake profile for Slurm (docs/workflow.md#on-a-slurm-cluster):
#
#   snakemake --snakefile workflow/Snakefile --configfile workflow/manifest.yaml \
#       --profile workflow/profiles/slurm
#
# Each job is one sbatch submission with the rule's threads, memory and time; Snakemake
# learns that a job ended from the files its job script leaves, so no Slurm accounting
# database is needed. The job logs go to slurm-logs/ in the working folder. The shared file
# system must hold the working folder, the data and the hsm binary.
cluster: >-
  mkdir -p slurm-logs &&
  sbatch --parsable --job-name=hsm-{rule} --cpus-per-task={threads}
  --mem={resources.mem_mb} --time={resources.runtime}
  --output=slurm-logs/{rule}-%j.log
cluster-cancel: scancel
jobs: 50
latency-wait: 60
# Memory (MB) and time (minutes) per job: the defaults, then the rules that need more (the
# figures of docs/performance.md with room to spare). train_objects and train_hog took 140 MB
# and 60 MB at most on the shipped sets, the speed-up jobs are single programs: the defaults.
default-resources:
  - mem_mb=2000
  - runtime=60
set-resources:
  - train_skeleton:mem_mb=6000
  - train_skeleton:runtime=240
  - eval_groups:runtime=120
  - eval_timeline:runtime=120
  - simulate_world:mem_mb=4000
  - simulate_world:runtime=240
