#!/bin/bash
# The commands' outputs on shipped data, to compare two builds of pcl_ibs byte for byte (issue
# 21: commands that only parse must keep their outputs). Usage:
#   scripts/cli_outputs.sh BIN OUT_DIR
# runs the set with BIN into OUT_DIR/<run>/ (stdout, stderr, rc and the run's files). Run two
# binaries into the same OUT_DIR one after the other (paths inside outputs stay equal), moving it
# aside in between, then compare with scripts/cli_outputs_normalise.py A > a.txt (and B), diff.
# Pictures are drawn on an X server of their own (common.sh on_display).
set -u
BIN=$(realpath "$1"); OUT=$(realpath -m "$2")
R=$(cd "$(dirname "$0")/.." && pwd); D=$R/../shared/data
rm -rf "$OUT"; mkdir -p "$OUT"; cd "$OUT"
run() { local name=$1; shift; mkdir -p "$OUT/$name"; ( cd "$OUT/$name" && "$@" >stdout 2>stderr; echo $? >rc ); }
# common.sh for on_display only: a run that fails is recorded (rc), not the end of the script.
source "$R/scripts/common.sh"
set +e +o pipefail
X="on_display 1280x1024x24"
# help texts of every command and subcommand
for c in compute features render section scf scf-bands synthesize oracle hierarchy query segment; do run help_$c $BIN $c --help; done
for c in "dataset pairs" "dataset scenes" "dataset furniture" "dataset pictures" "classify train" "index add" "index list" "retrieval report" "motion describe" "motion generate" "motion retrieve" "motion report" "motion render" "motion scene"; do run help_${c// /_} $BIN $c --help; done
run help_top $BIN --help
run help_classify $BIN classify --help
run help_index $BIN index --help
# compute
run compute_cup $BIN compute $R/data/scenes/cup_on_table.json --output ibs.ply --output ibs.vtk --summary s.json --scene-cloud c.pcd --samples 300
run compute_mosd $BIN compute $D/scans/mosd_test16.pcd --label-scheme mosd --samples 300 --output x.ply --summary s.json --verbose
run compute_office $BIN compute $D/scans/office1.pcd --samples 200 --output x.vtk --summary s.json
# features
run features_cup $BIN features $R/data/scenes/cup_on_table.json --reference cup --output f.json --ibs-cloud f.pcd --samples 300 --ibs-samples 200
run features_mosd $BIN features $D/scans/mosd_test16.pcd --label-scheme mosd --reference 2 --up-from 1 --samples 300 --ibs-samples 200 --output f.json
run features_other $BIN features $R/data/scenes/desk_chair_lamp.json --reference desk --other chair --up 0,1,0 --samples 300 --ibs-samples 200 --output f.json
run features_err_both $BIN features $D/scans/mosd_test16.pcd --label-scheme mosd --reference 2 --up 0,0,1 --up-from 1 --samples 100 --output f.json
run features_err_upfrom $BIN features $D/scans/mosd_test16.pcd --label-scheme mosd --reference 2 --up-from nosuch --samples 100 --output f.json
run features_err_ref $BIN features $R/data/scenes/cup_on_table.json --reference nosuch --samples 100 --output f.json
# hierarchy
run hierarchy_dcl $BIN hierarchy $R/data/scenes/desk_chair_lamp.json --samples 300 --output h.json
run hierarchy_mosd $BIN hierarchy $D/scans/mosd_test16.pcd --label-scheme mosd --up-from 1 --samples 300 --output h.json
# section
run section_cup $BIN section $R/data/scenes/cup_on_table.json --samples 300 --output cut.png
# render (needs compute_cup's ibs.ply)
run render_cup $X $BIN render $R/data/scenes/cup_on_table.json --ibs $OUT/compute_cup/ibs.ply --output v.png
run render_mosd $X $BIN render $D/scans/mosd_test16.pcd --label-scheme mosd --ibs $OUT/compute_mosd/x.ply --up-from 1 --output v.png
# scf
run scf_chair $BIN scf $D/meshes/furniture/chair.obj --pole 0,1,0 --open-space 300 --bands 8 --output s.pcd --summary s.json
run scf_mosd $X $BIN scf $D/scans/mosd_test43.pcd --label-scheme mosd --object 2 --open-space 200 --bands 8 --output s.pcd --summary s.json --render v.png
run scf_points $BIN scf $R/data/scenes/cup_on_table.json --points $OUT/scf_chair/s.pcd --bands 8 --invariant --output s.pcd --summary s.json
run scf_err $BIN scf $D/meshes/furniture/chair.obj --output s.pcd
run scf_bands $BIN scf-bands $D/meshes/furniture/chair.obj --open-space 100 --max-bands 12 --output c.png --summary s.json
# motion scene
run mscene_climb $BIN motion scene $D/motion/01_03.bvh --kind climb-hang --unit 0.056444 --output clip.json
run mscene_punch $BIN motion scene $D/motion/Boxing_Toes.bvh --kind punch --unit 0.01 --output clip.json
run mscene_err $BIN motion scene $D/motion/Boxing_Toes.bvh --kind kick --unit 0.01 --output clip.json
# synthesize
F=$D/meshes/furniture
run synth_chair $X $BIN synthesize $R/data/scenes/chair_under_desk.json --new desk=$F/desk.obj,$F/table.obj,$F/squareTable.obj --new chair=$F/chair2.obj,$F/chair.obj --view -0.6,0.5,1.2 --top 4 --seed 1 --threads 2 --render --output out
run synth_oracle $BIN oracle $OUT/synth_chair/out --relation chair,desk=tucked_under
run synth_scan $X $BIN synthesize $D/scans/mosd_test16.pcd --label-scheme mosd --scan-object top=3 --scan-object bottom=2 --support 1 --new top=$D/scans/mosd_learn17.pcd:3,$D/scans/mosd_learn20.pcd:3 --new bottom=$D/scans/mosd_learn17.pcd:2,$D/scans/mosd_learn20.pcd:2 --view 0.7,0.1,-1 --top 2 --threads 2 --render --output out
run synth_err $BIN synthesize $R/data/scenes/chair_under_desk.json --new sofa=$D/meshes/furniture/chair.obj --output out
# classify (a small model as the suite makes it)
run dataset_pairs $BIN dataset pairs --count 48 --seed 3 --quiet --output $OUT/pairs
run classify_train $BIN classify train $OUT/pairs --model $OUT/model.yml --samples 300 --ibs-samples 200 --max-rounds 1 --quiet
run predict_cup $BIN classify predict --model $OUT/model.yml $R/data/scenes/desk_chair_lamp.json --output p.json
run predict_mosd $BIN classify predict --model $OUT/model.yml $D/scans/mosd_test16.pcd --label-scheme mosd --up-from 1 --complete-support 1 --reference 2
# motion describe (on the clips motion scene wrote)
run mdescribe_punch $BIN motion describe $OUT/mscene_punch/clip.json --frames 100:106 --step 2 --body-samples 500 --object-samples 300 --output d.json
run mdescribe_climb $BIN motion describe $OUT/mscene_climb/clip.json --frames 0:4 --body-samples 500 --object-samples 300 --output d.json
run mdescribe_err $BIN motion describe $OUT/mscene_climb/clip.json --frames 5:5 --output d.json
