# label: regression
# timeout: 600
#------------------------------------------------------------------------------
# `Allrun -short -np 2` of base case A (on a copy with the coarse mesh of
# coupled_functions' coupledCase, so it takes a minute): the case's
# system/decomposeParDict (scotch) for 2 processors, decomposePar, the run
# with mpirun, reconstructPar and pneuBendDEMState -reconstruct, then the
# figures.  Checks: Allrun exits 0; the run was decomposed over 2 processors
# and ended; the reconstructed end time holds the particles of the run
# (lagrangian origId and the merged uniform/demState, as many as the log's
# last "in domain"); the figures are there; Allclean removes the run
# options (system/decomposeParDict.np) and the processor folders.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
fail() { echo "FAIL: $*"; exit 1; }
command -v mpirun > /dev/null || { echo "SKIP: no mpirun"; exit 77; }
coupledCase 0.02 0.02 || exit 1
export PNEUBEND_PROGRESS_INTERVAL=2
./Allrun -short -np 2 > log.Allrun 2>&1 || { tail -20 log.Allrun; fail "Allrun -short -np 2 (exit $?)"; }
grep -q "decomposed over 2 processors" log.pneuBendFoam || fail "the run was not decomposed"
grep -q '^End' log.pneuBendFoam || fail "the run did not end"
inDomain=$(grep -o ': [0-9]* in domain' log.pneuBendFoam | tail -1 | awk '{print $2}')
n=$(sed -n '/^[0-9][0-9]*$/{p;q}' 0.02/lagrangian/demCloud/origId 2>/dev/null)
[ -n "$inDomain" ] && [ "$inDomain" -gt 0 ] || fail "no particles in the run"
[ "${n:-x}" = "$inDomain" ] || fail "reconstructed lagrangian: ${n:-no} particles, the run had $inDomain"
m=$(sed -n 's/^particles \([0-9]*\)$/\1/p' 0.02/uniform/demState | head -1)
[ "${m:-x}" = "$inDomain" ] || fail "merged demState: ${m:-no} particles, the run had $inDomain"
echo "Allrun -short -np 2: $inDomain particles, reconstructed (lagrangian and DEM state)"
[ -f postProcessing/plots/pressureDrop.png ] || fail "no figures"
echo "figures: $(ls postProcessing/plots | wc -l) files"
./Allclean > /dev/null 2>&1
[ ! -e system/decomposeParDict.np ] && [ ! -d processor0 ] || fail "Allclean left the decomposed run"
echo PASS
