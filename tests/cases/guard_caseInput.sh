# label: guard
# timeout: 600
#------------------------------------------------------------------------------
# Bad input of the tutorials' scripts and dictionaries stops with a message
# naming the dictionary, the entry and the allowed range or values:
#   - pneuBendMesh, every entry of system/bendGeometryDict (a table below:
#     bad value -> expected message fragment; the values of the issue that
#     meshed illegal cells or degenerate meshes reported "Mesh OK"), from the
#     dictionary and as a command-line option, and a dictionary it cannot
#     parse; the good values still mesh (checkMesh: Mesh OK);
#   - system/caseSettings `speed turbo`: the case's Allrun stops before
#     meshing, pneuBendFoam (and any application) stops at controlDict's
#     deltaT on the word caseSettings_speed_allowed_reference_or_fast
#     (before, it ran as `reference`);
#   - verification case B copied alone (no baseCaseA beside it) reads every
#     dictionary and runs 5 gas steps with particles: it stands alone;
#   - pneuBendFoam: the bad-input table (issue 14.4, below the mesher's):
#     one bad input of constant/cloudProperties, system/controlDict, the gas
#     dictionaries (transportProperties, g, fvSolution, fvSchemes,
#     turbulenceProperties, 0/U) and system/caseSettings per line, with the
#     fragment (regex) of the named error it must stop with (non-zero exit,
#     no crash: no signal, no "Floating point exception"), or, marked
#     accept, a documented acceptance (the run ends, the log holds the
#     fragment).  The mesher's table above and its extra lines count too:
#     the total, at least 80, is printed and checked.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
mesher=$PNEUBEND_DIR/applications/utilities/pneuBendMesh/pneuBendMesh
failures=0
# the bad-input table's entries checked by pneuBendMesh and the speed setting
meshEntries=0
pass() { echo "ok   $1"; }
fail() { echo "FAIL $1"; failures=$((failures + 1)); }

copyTutorial baseCaseA mesh
good=mesh/system/bendGeometryDict.good
cp mesh/system/bendGeometryDict "$good"

# entry  bad value  expected fragment (regex) of pneuBendMesh's message
while read -r entry value pattern; do
    [ -n "$entry" ] || continue
    meshEntries=$((meshEntries + 1))
    for how in dictionary option; do
        cp "$good" mesh/system/bendGeometryDict
        if [ $how = dictionary ]; then
            # (appended: a later entry overrides, as in OpenFOAM)
            echo "$entry $value;" >> mesh/system/bendGeometryDict
            options=
        else
            options="-$entry $value"
        fi
        rm -f mesh/system/blockMeshDict
        # shellcheck disable=SC2086
        if (cd mesh && "$mesher" $options > ../log.mesh 2>&1); then
            fail "$entry $value ($how): meshed"
        elif grep -qE "^pneuBendMesh: .*$pattern" log.mesh && ! grep -q Traceback log.mesh \
             && grep -q "bendGeometryDict" log.mesh && [ ! -f mesh/system/blockMeshDict ]; then
            pass "$entry $value ($how): $(tail -n 1 log.mesh | cut -c1-140)"
        else
            fail "$entry $value ($how): stopped without '$pattern' naming bendGeometryDict:"
            tail -n 3 log.mesh
        fi
    done
done <<'TABLE'
firstCellHeight  0.1    'firstCellHeight' .* outside the allowed range \(0, 0.0060983[0-9]*\]
firstCellHeight  0      'firstCellHeight' .* outside the allowed range \(0,
nCore            0      'nCore' .* outside the allowed range \[1, inf\)
nCore            2.5    'nCore' .* not a whole number
nRing            0      'nRing' .* outside the allowed range \[1, inf\)
density          -1     'density' .* outside the allowed range \(0, inf\)
D                0      'D' .* outside the allowed range \(0, inf\)
D                abc    'D' .* = abc is not a number
RbyD             0.4    'RbyD' .* outside the allowed range \(0.5, inf\)
LhByD            -2     'LhByD' .* outside the allowed range \(0, inf\)
LvByD            0      'LvByD' .* outside the allowed range \(0, inf\)
axialCellSizeByD 11     'axialCellSizeByD' .* outside the allowed range \(0, 10\]
bendCellSizeByD  0      'bendCellSizeByD' .* outside the allowed range \(0, 2\]
coreRatio        1      'coreRatio' .* outside the allowed range \(0, 1\)
coreCurvature    1      'coreCurvature' .* outside the allowed range \[0, 1\)
cornerLengthByD  -1     'cornerLengthByD' .* outside the allowed range \(0, inf\)
TABLE

# The mitre's corner zones must end inside both pipes
meshEntries=$((meshEntries + 1))
cp "$good" mesh/system/bendGeometryDict
if (cd mesh && "$mesher" -RbyD 0 -cornerLengthByD 12 > ../log.mesh 2>&1); then
    fail "mitre cornerLengthByD 12: meshed"
elif grep -qE "'cornerLengthByD' .*outside the allowed range \(0.5, 10\)" log.mesh; then
    pass "mitre cornerLengthByD 12: $(tail -n 1 log.mesh | cut -c1-140)"
else
    fail "mitre cornerLengthByD 12: $(tail -n 1 log.mesh)"
fi
# An unknown keyword and a file that does not parse
meshEntries=$((meshEntries + 2))
cp "$good" mesh/system/bendGeometryDict
echo "nCores 8;" >> mesh/system/bendGeometryDict
(cd mesh && "$mesher" > ../log.mesh 2>&1) && fail "unknown keyword: meshed" || {
    grep -q "Unknown keyword 'nCores' in .*bendGeometryDict (allowed keywords: D, " log.mesh \
        && pass "unknown keyword: $(tail -n 1 log.mesh | cut -c1-110)" || fail "unknown keyword: $(tail -n 1 log.mesh)"; }
cp "$good" mesh/system/bendGeometryDict
echo "D (0.05;" >> mesh/system/bendGeometryDict
(cd mesh && "$mesher" > ../log.mesh 2>&1) && fail "unparsable file: meshed" || {
    grep -q "^pneuBendMesh: Cannot read .*bendGeometryDict" log.mesh && ! grep -q Traceback log.mesh \
        && pass "unparsable file: $(tail -n 1 log.mesh)" || fail "unparsable file: $(tail -n 3 log.mesh)"; }

# The edges of the allowed ranges still make good meshes
cp "$good" mesh/system/bendGeometryDict
for options in "-density 0.5 -firstCellHeight 0.006" "-density 0.5 -nCore 1 -nRing 1"; do
    # shellcheck disable=SC2086
    if (cd mesh && "$mesher" $options -run > ../log.mesh 2>&1 && checkMesh > log.checkMesh 2>&1) \
       && grep -q "Mesh OK" mesh/log.checkMesh; then
        pass "$options: Mesh OK"
    else
        fail "$options: $(grep -E 'Failed|\*\*\*' mesh/log.checkMesh | head -3)"
    fi
done

# speed turbo: refused by the case's Allrun and by the solver
meshEntries=$((meshEntries + 1))
copyTutorial baseCaseA speed
(cd speed && blockMesh > mesh.out 2>&1) || fail "speed reference: blockMesh"
sed -i 's/^speed .*/speed       turbo;/' speed/system/caseSettings
if (cd speed && ./Allrun -short > log.Allrun 2>&1); then
    fail "speed turbo: Allrun ran"
elif grep -q "system/caseSettings: speed 'turbo' is not allowed (allowed: reference, fast)" speed/log.Allrun \
     && [ ! -f speed/log.blockMesh ]; then
    pass "speed turbo: Allrun stopped before meshing: $(grep -m1 turbo speed/log.Allrun)"
else
    fail "speed turbo: Allrun: $(tail -n 3 speed/log.Allrun)"
fi
# (every application reads deltaT of system/controlDict)
for application in pneuBendFoam blockMesh; do
    if (cd speed && $application > log.$application 2>&1); then
        fail "speed turbo: $application ran"
    elif grep -qE "word 'caseSettings_speed_allowed_reference_or_fast'|Entry 'deltaT' in .*system/controlDict\"? = caseSettings_speed_allowed_reference_or_fast is not a number" speed/log.$application \
         && grep -qE "file: .*system/controlDict(.deltaT)?" speed/log.$application; then
        pass "speed turbo: $application stopped: $(grep -m1 'speed_allowed' speed/log.$application | cut -c1-140)"
    else
        fail "speed turbo: $application: $(grep -A3 FATAL speed/log.$application | head -4)"
    fi
done

# pneuBendFoam's bad-input table: kind | commands (in the case) | fragment
# S entry value [file]: set (default file constant/cloudProperties); A: add;
# R entry [file]: remove
mkdir solverTable
(cd solverTable && coupledCase 0.0004 1) || exit 1
S() { foamDictionary -entry "$1" -set "$2" "${3:-constant/cloudProperties}"; }
A() { foamDictionary -entry "$1" -add "$2" "${3:-constant/cloudProperties}"; }
R() { foamDictionary -entry "$1" -remove "${2:-constant/cloudProperties}"; }
named=0; accepted=0; entries=0
while IFS='|' read -r kind commands pattern; do
    kind=$(echo "$kind" | tr -d ' ')
    [ -n "$kind" ] || continue
    case "$kind" in \#*) continue ;; esac
    pattern=$(echo "$pattern" | sed 's/^ *//; s/ *$//')
    entries=$((entries + 1))
    rm -rf bad
    cp -r solverTable bad
    (cd bad && eval "$commands") > /dev/null 2>&1 || { fail "[$commands]: the commands failed"; continue; }
    rc=0
    (cd bad && pneuBendFoam > log.pneuBendFoam 2>&1) || rc=$?
    label="[$(echo "$commands" | sed 's/^ *//' | cut -c1-70)]"
    if [ "$kind" = accept ]; then
        if [ "$rc" -eq 0 ] && grep -qE "$pattern" bad/log.pneuBendFoam; then
            accepted=$((accepted + 1))
            pass "$label accepted: $(grep -m1 -E "$pattern" bad/log.pneuBendFoam | sed 's/^ *//' | cut -c1-110)"
        else
            fail "$label: rc $rc, expected an acceptance with '$pattern': $(grep -A3 FATAL bad/log.pneuBendFoam | tr '\n' ' ' | cut -c1-200)"
        fi
    elif [ "$rc" -eq 0 ]; then
        fail "$label: accepted silently (rc 0)"
    elif [ "$rc" -ge 128 ] || grep -qE 'printStack|Segmentation fault' bad/log.pneuBendFoam; then
        fail "$label: crashed (rc $rc)"
    elif grep -qE "$pattern" bad/log.pneuBendFoam; then
        named=$((named + 1))
        pass "$label: $(grep -m1 -E "$pattern" bad/log.pneuBendFoam | sed 's/^ *//' | cut -c1-110)"
    else
        fail "$label: rc $rc without '$pattern': $(grep -A3 FATAL bad/log.pneuBendFoam | tr '\n' ' ' | cut -c1-200)"
    fi
done <<'TABLE'
# constant/cloudProperties: the cloud's controls
foam | S timeStep nan                     | Entry 'timeStep' in .*cloudProperties"? = nan is not a number
foam | S timeStep abc                     | Entry 'timeStep' in .*cloudProperties"? = abc is not a number
foam | S timeStep -1                      | Entry 'timeStep' .* outside the allowed range \(0, 1\]
foam | S timeStep 2e-5                    | 'timeStep'.*too large.*T_R
foam | S timeStep 3e-6                    | not an integer multiple of 'timeStep'
foam | S timeStep '(1e-6)'                | Entry 'timeStep' .* is not a number
foam | S injectionStartTime -1            | Entry 'injectionStartTime' .* outside the allowed range \[0,
foam | S maxImpactSpeed 0                 | Entry 'maxImpactSpeed' .* outside the allowed range \(0,
foam | S checkInterval 0                  | Entry 'checkInterval' .* must be >= 1
foam | S checkInterval 2.5                | Entry 'checkInterval' .* = 2.5 is not a whole number
foam | S interpolationInterval 0          | Entry 'interpolationInterval' .* must be >= 1
foam | S interpolation linear             | Entry 'interpolation' .* = linear is not one of the allowed values .*cell cellPoint
foam | S coupling twoWay                  | Entry 'coupling' .* not one of the allowed values
foam | A dragModel stokes                 | Entry 'dragModel' .* not one of the allowed values
foam | S dragSource implicit              | Entry 'dragSource' .* not one of the allowed values
foam | A concurrentDEM maybe              | Entry 'concurrentDEM' .* not one of the allowed values
foam | A particleMotion flying            | Entry 'particleMotion' .* not one of the allowed values
foam | A modelSelection clever            | Entry 'modelSelection' .* not one of the allowed values
foam | A restartParticles some            | Entry 'restartParticles' .* not one of the allowed values .*state none
foam | A skin 0                           | Entry 'skin' .* outside the allowed range \(0, 0.1\]
foam | echo 'multiRate yes;' >> constant/cloudProperties | Entry 'multiRate' .* not one of the allowed values
foam | A multiRateCoeffs '{ maxReach 1; }' | Entry 'maxReach' .* outside the allowed range \(0, 0.1\]
foam | A voidFreeSolidsFractionLimit 2    | Entry 'voidFreeSolidsFractionLimit' .* outside the allowed range \(0, 1\]
foam | A explicitCouplingLimit 0          | Entry 'explicitCouplingLimit' .* outside the allowed range \(0,
foam | A timeStepp 1e-6                   | Unknown keyword 'timeStepp' in .*cloudProperties
foam | A manualInjection '"constant/none.particles"' | Entry 'manualInjection' in .*: no file
# the contact models and materials
foam | S contactModel/normalTangential hooke | Entry 'normalTangential' .* not one of the allowed values
foam | S contactModel/rolling viscous     | Entry 'rolling' .* not one of the allowed values
foam | A contactModel/normalDamping linear | Entry 'normalDamping' .* not one of the allowed values
foam | A contactModel/particleParticle maybe | Entry 'particleParticle' .* not one of the allowed values
foam | S particle/density 0               | Entry 'density' .* outside the allowed range \(0, 30000\]
foam | S particle/density 1e12            | Entry 'density' .* = 1e\+12 is outside the allowed range \(0, 30000\]
foam | S particle/density nan             | Entry 'density' .* = nan is not a number
foam | S particle/shearModulus -1         | Entry 'shearModulus' .* outside the allowed range \(0,
foam | S particle/poissonsRatio 0.5       | Entry 'poissonsRatio' .* = 0.5 is outside the allowed range \(-1, 0.5\)
foam | S particle/poissonsRatio -1        | Entry 'poissonsRatio' .* = -1 is outside the allowed range \(-1, 0.5\)
foam | S wall/poissonsRatio 0.7           | Entry 'poissonsRatio' .*wall"? = 0.7 is outside the allowed range \(-1, 0.5\)
foam | A wall/density 7800                | Entry 'density' in .*wall"? is not used
foam | S particleParticle/restitution 1.5 | Entry 'restitution' .* outside the allowed range \(0, 1\]
foam | S particleParticle/restitution 0   | Entry 'restitution' .* outside the allowed range \(0, 1\]
foam | S particleParticle/slidingFriction -0.1 | Entry 'slidingFriction' .* outside the allowed range \[0,
foam | S particleWall/rollingFriction -1  | Entry 'rollingFriction' .* outside the allowed range \[0,
foam | R particleWall/restitution         | Entry 'restitution' not found in dictionary .*particleWall
# the injection
foam | S injection/patch inflow           | Entry 'patch' in .*injection"?: no patch 'inflow' in the mesh
foam | S injection/solidsMassFlux -1      | Entry 'solidsMassFlux' .* outside the allowed range \[0,
foam | S injection/solidsMassFlux 5000    | solids volume fraction mdot/\(rho_p v_n A\) = 0.636.* above 0.3
foam | S injection/solidsMassFlux 1e9     | solids volume fraction mdot/\(rho_p v_n A\) = 127210.* above 0.3
foam | A injection/massFlowRate 0.06      | Give exactly one of 'solidsMassFlux' \[kg/m\^2/s\] or 'massFlowRate'
foam | S injection/velocity '(7 0)'       | Entry 'velocity' in .*injection"? = \( 7 0 \) is not a vector \(x y z\)
foam | S injection/velocity '(nan 0 0)'   | Entry 'velocity' in .*injection"? = .*nan.* is not a vector \(x y z\)
foam | S injection/velocity '(-7 0 0)'    | Entry 'velocity' .* = \(-7 0 0\) does not point into the domain at patch 'inlet'
foam | S injection/velocity '(0 7 0)'     | Entry 'velocity' .* does not point into the domain .* is 0 m/s
foam | R injection/velocity               | Entry 'velocity' not found in dictionary .*cloudProperties.injection
foam | S injection/seed -1                | Entry 'seed' .* must be >= 0
foam | A injection/deliveryTolerance 2    | Entry 'deliveryTolerance' .* outside the allowed range \(0, 1\]
foam | S injection/sizeDistribution/type lognormal | Entry 'type' .* not one of the allowed values .*fixed
foam | S injection/sizeDistribution/maxDiameter 1e-3 | Entry 'maxDiameter' in .* must be >= minDiameter
foam | S injection/sizeDistribution/minDiameter 0.06; S injection/sizeDistribution/maxDiameter 0.07 | particles of diameter up to 0.07 m are larger than the inlet 'inlet'
foam | S injection/sizeDistribution/maxDiameter -3e-3 | Entry 'maxDiameter' .* outside the allowed range \(0,
foam | S injection/sizeDistribution/type truncatedNormal | Entry 'meanDiameter' not found in dictionary
# the patches
foam | S outlets '()'                     | Entry 'outlets' in .* is empty, and patch 'outlet' \(type patch\) is neither in 'outlets'
foam | S outlets '(exit)'                 | Entry 'outlets' in .*: no patch 'exit' in the mesh
foam | S outlets '(outlet inlet)'         | Entry 'outlets' in .* names the injection patch 'inlet'
foam | S wallPatches '(wall inlet)'       | Entry 'wallPatches' in .* names the injection patch 'inlet'
foam | S wallPatches '(wall outlet)'      | Entry 'wallPatches' in .* names the outlet patch 'outlet'
foam | S wallPatches '()'                 | No wall patches: set 'wallPatches'
foam | S analysis/nBins 0                 | Entry 'nBins' .* outside the allowed range
# system/controlDict
foam | S deltaT nan system/controlDict    | Entry 'deltaT' in .*controlDict"? = nan is not a number
foam | S deltaT 0 system/controlDict      | Entry 'deltaT' in .*controlDict"? = 0 is outside the allowed range \(0,
foam | S deltaT 2.01e-4 system/controlDict | not an integer multiple of 'timeStep'
foam | S endTime abc system/controlDict   | Entry 'endTime' in .*controlDict"? = abc is not a number
foam | S endTime -1 system/controlDict    | Entry 'endTime' in .*controlDict"? = -1 is outside the allowed range \[0,
foam | S writeInterval 0 system/controlDict | Entry 'writeInterval' in .*controlDict"? = 0 is outside the allowed range \(0,
foam | S writeControl sometimes system/controlDict | Entry 'writeControl' in .*controlDict"? = sometimes is not one of the allowed values
foam | S startFrom never system/controlDict | Entry 'startFrom' in .*controlDict"? = never is not one of the allowed values
foam | S stopAt later system/controlDict  | Entry 'stopAt' in .*controlDict"? = later is not one of the allowed values
foam | S writeFormat text system/controlDict | Entry 'writeFormat' in .*controlDict"? = text is not one of the allowed values .*ascii binary
foam | S writePrecision 0 system/controlDict | Entry 'writePrecision' in .*controlDict"? = 0 is outside the allowed range \[1,
foam | S purgeWrite 1.5 system/controlDict | Entry 'purgeWrite' in .*controlDict"? = 1.5 is not a whole number
foam | S adjustTimeStep maybe system/controlDict | Entry 'adjustTimeStep' in .*controlDict"? = maybe is not one of the allowed values
foam | S maxCo -1 system/controlDict      | Entry 'maxCo' in .*controlDict"? = -1 is outside the allowed range \(0,
# the gas dictionaries
foam | S nu '[0 2 -1 0 0 0 0] -1' constant/transportProperties | Entry 'nu' in .*transportProperties"? must be > 0 \(m\^2/s\), found -1
foam | S rho 0 constant/transportProperties | Entry 'rho' in .*transportProperties"? must be > 0 \(kg/m\^3\), found 0
foam | S value '(0 -9.81)' constant/g     | Entry 'value' in .*constant/g"? = \( 0 -9.81 \) is not a vector \(x y z\)
foam | S PIMPLE/nCorrectors 0 system/fvSolution | Entries 'nOuterCorrectors' \(1\) and 'nCorrectors' \(0\) in .* must be >= 1
foam | A PIMPLE/maxCourantDivergence 1 system/fvSolution | Entry 'maxCourantDivergence' in .* must be > 1
foam | A PIMPLE/maxPressureDropSwing 0 system/fvSolution | Entry 'maxPressureDropSwing' in .* must be > 0
foam | A PIMPLE/pressureDropSwingWindow 2 system/fvSolution | Entry 'pressureDropSwingWindow' in .* must be >= 3 gas steps
foam | S solvers/p_rgh/solver PCGG system/fvSolution | Unknown symmetric matrix solver type PCGG
foam | S ddtSchemes/default Euler2 system/fvSchemes | Unknown ddt type Euler2
foam | S RAS/RASModel kOmegaWrong constant/turbulenceProperties | Unknown RASModel type kOmegaWrong
foam | sed -i 's/^Uinlet .*/Uinlet (0 0 0);/' 0/U | The gas does not flow into the domain through the injection patch 'inlet' .*0/U"?, patch inlet
foam | sed -i 's/^Uinlet .*/Uinlet (-5 0 0);/' 0/U | The gas does not flow into the domain through the injection patch 'inlet'
# documented acceptances
accept | S particle/poissonsRatio 0.499    | ^End$
accept | S injection/solidsMassFlux 0      | mass loading \(solids/gas mass flow\) 0$
accept | A restartParticles none           | ^End$
accept | A concurrentDEM on                | concurrentDEM: the DEM and coupling lines ran on the DEM thread
accept | S injection/velocity '(7 1 0)'    | ^End$
accept | S injection/solidsMassFlux 0.01   | delivers no particle in this run: one particle of the mean diameter
TABLE
total=$((meshEntries + entries))
echo "bad-input table: $total entries ($meshEntries of pneuBendMesh and caseSettings above," \
     "$entries of pneuBendFoam: $named named errors, $accepted documented acceptances)"
[ "$total" -ge 80 ] || fail "the bad-input table has $total < 80 entries"

# Case B alone: no dictionary reaches outside the case, and it runs
mkdir alone
copyTutorial verificationCaseB alone/verificationCaseB
if grep -rlE '\$FOAM_CASE/\.\.|baseCaseA' alone/verificationCaseB/0 alone/verificationCaseB/constant \
       alone/verificationCaseB/system; then
    fail "case B: the files above name another case"
else
    pass "case B: no file names another case"
fi
(
    cd alone/verificationCaseB || exit 1
    for f in 0/* constant/* system/*; do
        [ -f "$f" ] || continue
        foamDictionary -expand "$f" > /dev/null 2> log.expand || { echo "cannot read $f"; cat log.expand; exit 1; }
    done
    printf 'endTime 2.5e-4;\nwriteInterval 2.5e-4;\n' > system/controlDict.short
    printf 'injectionStartTime 0;\n' > constant/cloudProperties.short
    blockMesh > log.blockMesh 2>&1 && pneuBendFoam > log.pneuBendFoam 2>&1
) > log.alone 2>&1 && grep -q '^End' alone/verificationCaseB/log.pneuBendFoam \
    && [ "$(grep -c '^Time = ' alone/verificationCaseB/log.pneuBendFoam)" -eq 5 ] \
    && grep 'demCloud demCloud: ' alone/verificationCaseB/log.pneuBendFoam | tail -n 1 | grep -qv ': 0 in domain' \
    && pass "case B alone: 5 gas steps with particles ($(grep 'demCloud demCloud: ' alone/verificationCaseB/log.pneuBendFoam | tail -n 1 | cut -d';' -f1))" \
    || { fail "case B alone did not run"; cat log.alone; tail -n 20 alone/verificationCaseB/log.pneuBendFoam; }

[ "$failures" -eq 0 ] && echo PASS || { echo "$failures failed"; exit 1; }
