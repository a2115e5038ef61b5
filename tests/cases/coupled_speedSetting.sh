# label: coupled
# timeout: 300
#------------------------------------------------------------------------------
# The speed setting of the tutorials: one keyword, `speed reference | fast`
# in system/caseSettings, switches base case A between the reference study's
# settings and the speed-accuracy chart's recommended fast setting.  On the
# coarse mesh, with the particles injected from t = 0, each setting runs
# 20 gas steps; the log must show the setting's gas step, DEM sub-step and
# multi-rate stepping, the mass must balance, and the cloud's dictionary
# must not keep the `speed` keyword (cloudProperties refuses unknown ones).
# Base case A's fast gas step comes from its Courant target (controlDict
# adjustTimeStep, maxCo 6.5, maxDeltaT 1e-3 s; at 16 m/s:
# coupled_fastCourant.sh), multiRate off (no particle qualified for free
# flight over its gas step).  Case B's fast setting keeps its gas step (its
# Courant number) and is its reference's DEM step without multi-rate
# stepping (2.5e-6 s with multiRate on moved its bend contacts by 8 % against
# the reference run: benchmarks/speedAccuracy/results/extremes.md).
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
for c in baseCaseA verificationCaseB; do
    copyTutorial "$c"
done
failures=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; failures=$((failures + 1)); fi; }

runSetting()
{
    local case=$1 speed=$2 dir=$1.$2
    rm -rf "$dir"
    cp -r "$case" "$dir"
    sed -i "s/^speed .*/speed       $speed;/" "$dir/system/caseSettings"
    (
        cd "$dir" || exit 1
        "$PNEUBEND_DIR/applications/utilities/pneuBendMesh/pneuBendMesh" -density 0.5 > log.pneuBendMesh 2>&1 || exit 1
        blockMesh > log.blockMesh 2>&1 || exit 1
        deltaT=$(foamDictionary -expand system/controlDict 2>/dev/null | awk '$1 == "deltaT" {sub(";", "", $2); print $2}')
        endTime=$("$PNEUBEND_PYTHON" -c "print(repr(20*$deltaT))")
        # (appended: it overrides the endTime above it)
        printf '\nendTime         %s;\n' "$endTime" >> system/controlDict
        sed -i "s/^injectionStartTime .*/injectionStartTime  0;/" constant/cloudProperties
        pneuBendFoam > log.pneuBendFoam 2>&1
    )
}

expect()
{
    local dir=$1 deltaT=$2 timeStep=$3 multiRate=$4 log=$1/log.pneuBendFoam
    check "$dir: ran to the end" "grep -q '^End' $log"
    check "$dir: gas step $deltaT s" "(cd $dir && foamDictionary -expand system/controlDict 2>/dev/null) | grep -qE '^deltaT +$deltaT;'"
    check "$dir: 20 gas steps" "[ \$(grep -c '^Time = ' $log) -eq 20 ]"
    check "$dir: DEM sub-step $timeStep s" "grep -q 'DEM sub-step $timeStep s' $log"
    check "$dir: multiRate $multiRate" "(cd $dir && foamDictionary -expand constant/cloudProperties 2>/dev/null) | grep -qE '^multiRate +$multiRate;'"
    check "$dir: no speed keyword left in the cloud's dictionary" "(cd $dir && foamDictionary -expand constant/cloudProperties 2>/dev/null) | grep -q '^timeStep' && ! (cd $dir && foamDictionary -expand constant/cloudProperties 2>/dev/null) | grep -q '^speed'"
    check "$dir: particles injected, mass balanced" "grep 'demCloud mass:' $log | tail -1 | awk '{ok = \$4 > 0 && (\$NF + 0)^2 < 1e-24; exit !ok}' FS='[ )(]+'"
}

# (runCaseTest runs this under bash -e: a failed run is reported by the checks)
runSetting baseCaseA reference || true
runSetting baseCaseA fast || true
runSetting verificationCaseB fast || true
expect baseCaseA.reference 0.0001 1e-06 off
expect baseCaseA.fast 0.001 4e-06 off
expect verificationCaseB.fast 5e-05 1e-06 off
check "baseCaseA.fast: dragSource semiImplicit" "grep -q 'dragSource semiImplicit' baseCaseA.fast/log.pneuBendFoam"
# (the coarse mesh at 11.9 m/s: Co about 3, below the target, so the step
# stays maxDeltaT = 1e-3 s and the 20 steps above hold)
check "baseCaseA.fast: gas step from the Courant target 6.5, 1e-3 s at most, in DEM sub-steps" \
    "grep -q 'Gas step from the Courant target: maxCo 6.5, maxDeltaT 0.001 s, whole DEM sub-steps of 4e-06 s' baseCaseA.fast/log.pneuBendFoam"
check "baseCaseA.reference: fixed gas step" "! grep -q 'Gas step from the Courant target' baseCaseA.reference/log.pneuBendFoam"
check "baseCaseA.reference: dragSource explicit" "grep -q 'dragSource explicit' baseCaseA.reference/log.pneuBendFoam"
check "verificationCaseB.fast: dragSource explicit" "grep -q 'dragSource explicit' verificationCaseB.fast/log.pneuBendFoam"
for d in baseCaseA.reference baseCaseA.fast verificationCaseB.fast; do
    grep -m1 "DEM sub-step [0-9]" "$d/log.pneuBendFoam" | sed "s/^/     $d: /"
    grep "demCloud mass:" "$d/log.pneuBendFoam" | tail -1 | sed "s/^/     $d: /"
done
[ "$failures" -eq 0 ] && echo PASS || { echo "$failures failed"; exit 1; }
