# label: coupled
# timeout: 300
#------------------------------------------------------------------------------
# A decomposed case with a cloud runs with it: base case A (coarse, 20 gas
# steps, particles injected from t = 0) decomposed over 2 processors
# (hierarchical along the pipe) and run with `mpirun -np 2 pneuBendFoam
# -parallel` says it is decomposed, injects and carries the particles
# (decomposePar copies no dictionary into processor*/constant: the solver
# reads the root case's constant/cloudProperties, and once took its absence
# for a gas-only case).  Every processor writes its particles (lagrangian
# fields and DEM state), and reconstructPar (which reconstructs the lagrangian fields with the gas fields in v1912; it has no -lagrangian option) gathers them.
# (multiRate and concurrentDEM run decomposed: parallel_multiRate,
# parallel_concurrentDEM.)
# Case B (the mitre) runs decomposed too, its mass balanced.  The same case
# without constant/cloudProperties runs the gas alone.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
fail() { echo "FAIL: $*"; exit 1; }
command -v mpirun > /dev/null || { echo "SKIP: no mpirun"; exit 77; }
coupledCase 4e-3 4e-3
foamDictionary -entry multiRate -set off constant/cloudProperties > /dev/null
cat > system/decomposeParDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          hierarchical;
coeffs          { n (2 1 1); order xyz; }
DICT
decomposePar > log.decomposePar 2>&1 || { tail log.decomposePar; exit 1; }
[ ! -f processor0/constant/cloudProperties ] \
    || fail "decomposePar copied cloudProperties: the test no longer tests the root case's dictionary"

mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)
"${mpi[@]}" pneuBendFoam -parallel > log.parallel 2>&1 \
    || { tail -30 log.parallel; fail "the decomposed run with its cloud"; }
grep -q "decomposed over 2 processors" log.parallel || fail "the run did not say it is decomposed"
grep -q "single-phase gas" log.parallel && fail "the decomposed case ran as a single-phase gas"
injected=$(grep -o '[0-9]* injected, ' log.parallel | tail -1 | cut -d' ' -f1)
[ "${injected:-0}" -gt 0 ] || fail "no particle injected in the decomposed run"
echo "decomposed run: $injected particles injected ($(grep -c '^Time = ' log.parallel) gas steps)"
for p in 0 1; do
    [ -f "processor$p/0.004/uniform/demState" ] || fail "processor$p wrote no DEM state"
done
reconstructPar -latestTime > log.reconstructPar 2>&1 || { tail log.reconstructPar; fail "reconstructPar"; }
n=$(sed -n '/^[0-9][0-9]*$/{p;q}' 0.004/lagrangian/demCloud/origId 2>/dev/null)
inDomain=$(grep -o ': [0-9]* in domain' log.parallel | tail -1 | awk '{print $2}')
[ "${n:-x}" = "$inDomain" ] || fail "reconstructPar (fields and lagrangian): ${n:-no} particles, the run had $inDomain"
echo "reconstructPar (fields and lagrangian): $n particles, as in the domain"

# Case B (the mitre, its exact wall, multiRate on as at its fast setting),
# decomposed the same way: it runs
# with its particles and their mass account balances
(
    mkdir caseB && cd caseB || exit 1
    coupledCase 4e-3 4e-3 verificationCaseB || exit 1
    foamDictionary -entry multiRate -set on constant/cloudProperties > /dev/null
    cp ../system/decomposeParDict system/
    decomposePar > log.decomposePar 2>&1 || { tail log.decomposePar; exit 1; }
    "${mpi[@]}" pneuBendFoam -parallel > log.parallel 2>&1 || { tail -30 log.parallel; exit 1; }
    grep -q "decomposed over 2 processors" log.parallel || exit 1
    "$PNEUBEND_PYTHON" - <<'PY' || exit 1
import os, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import checkCloudBalances, finish
import re
log = open('log.parallel').read()
n = int(re.findall(r': (\d+) in domain', log)[-1])
checkCloudBalances('case B, np 2', log, n)
finish()
PY
) || fail "case B decomposed"
echo "case B: ran decomposed with its particles"

mv constant/cloudProperties constant/cloudProperties.off
"${mpi[@]}" pneuBendFoam -parallel > log.gasAlone 2>&1 \
    || { tail -20 log.gasAlone; fail "the gas alone did not run decomposed"; }
grep -q "single-phase gas" log.gasAlone || fail "the gas-alone run did not say so"
echo "without constant/cloudProperties: the gas alone ran decomposed"
echo PASS
