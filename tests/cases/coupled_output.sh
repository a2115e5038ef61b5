# label: coupled
# timeout: 900
#------------------------------------------------------------------------------
# Lagrangian output of pneuBendFoam's DEM cloud, ascii and binary: a short
# coupled run (coarse base case A, 0.01 s, ~47 particles) writes
# 0.01/lagrangian/demCloud (legacy positions, d, U, omega, origId); it must
# read back with the particle count the solver reports, through
#   - foamToVTK (count in VTK/lagrangian/demCloud/*.vtp), and
#   - ParaView's OpenFOAM reader (pvpython: points of lagrangian/demCloud).
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
top=$(pwd)

for format in ascii binary; do
    mkdir "$top/$format" && cd "$top/$format"
    coupledCase 0.01 0.01
    foamDictionary -entry writeFormat -set $format system/controlDict > /dev/null
    pneuBendFoam > log.pneuBendFoam 2>&1 || { tail -30 log.pneuBendFoam; exit 1; }

    n=$(grep '^demCloud demCloud: ' log.pneuBendFoam | tail -1 | awk '{print $3}')
    echo "$format: solver reports $n particles in the domain at t = 0.01"
    [ "$n" -gt 10 ] || { echo "FAIL: too few particles ($n)"; exit 1; }
    for field in positions coordinates d U omega origId; do
        [ -f 0.01/lagrangian/demCloud/$field ] || { echo "FAIL: no $field"; exit 1; }
    done
    grep -aq "format *$format;" 0.01/lagrangian/demCloud/positions \
        || { echo "FAIL: positions not $format"; exit 1; }

    foamToVTK -latestTime > log.foamToVTK 2>&1 || { tail log.foamToVTK; exit 1; }
    vtp=$(ls VTK/lagrangian/demCloud/*.vtp)
    nVTK=$(grep -aoE "NumberOfPoints=['\"][0-9]+"  "$vtp" | head -1 | tr -dc '0-9')
    echo "$format: foamToVTK wrote $nVTK particles ($vtp)"
    [ "$nVTK" = "$n" ] || { echo "FAIL: foamToVTK count $nVTK != $n"; exit 1; }

    touch case.foam
    cat > pvcount.py <<'PYEOF'
from paraview.simple import OpenFOAMReader
from paraview import servermanager
r = OpenFOAMReader(FileName='case.foam')
r.MeshRegions = ['lagrangian/demCloud']
r.CellArrays = []
r.UpdatePipeline(max(r.TimestepValues))
data = servermanager.Fetch(r)
n, names = 0, set()
it = data.NewIterator()
it.InitTraversal()
while not it.IsDoneWithTraversal():
    block = it.GetCurrentDataObject()
    n += block.GetNumberOfPoints()
    pd = block.GetPointData()
    names |= {pd.GetArrayName(k) for k in range(pd.GetNumberOfArrays())}
    it.GoToNextItem()
print('pvpythonPoints', n)
print('pvpythonFields', ' '.join(sorted(names)))
PYEOF
    timeout 300 xvfb-run -a -n $((100 + $$ % 800)) pvpython pvcount.py > log.pvpython 2>&1 || { tail log.pvpython; exit 1; }
    nPV=$(awk '/^pvpythonPoints/{print $2}' log.pvpython)
    echo "$format: ParaView reads $nPV particles, fields: $(grep pvpythonFields log.pvpython | cut -d' ' -f2-)"
    [ "$nPV" = "$n" ] || { echo "FAIL: ParaView count $nPV != $n"; exit 1; }
    for field in d U omega origId; do
        grep pvpythonFields log.pvpython | grep -qw $field || { echo "FAIL: ParaView misses $field"; exit 1; }
    done
done
echo "PASS"
