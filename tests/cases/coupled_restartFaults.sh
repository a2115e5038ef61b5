# label: coupled
# timeout: 900
#------------------------------------------------------------------------------
# Faults of the restart and of the writes (issue 14.1): every fault ends in
# a correct continuation or a clear stop, never a silent loss.  Coarse base
# case A, particles from t = 0, a write every gas step (2e-4 s).
#   1. Each state file of the restart time deleted in turn (uniform/demState,
#      uniform/demCloudState, lagrangian/demCloud/{positions, origId, U, d,
#      omega}, the whole lagrangian folder), and the cloud state of another
#      write put in (demCloudState, then the lagrangian fields): each restart
#      stops, naming the file; restartParticles none restarts the gas alone
#      with a Warning and an empty cloud.
#   2. SIGKILL at random points of the writes, in a loop ($kills kills): a
#      watcher kills the solver 0-5 ms (a quarter of the kills: 5-30 ms)
#      after the first or second new time folder appears; each next start (startFrom
#      latestTime) must move an interrupted folder aside with a Warning and
#      restart from the newest complete time (never "cannot find file",
#      never 0 particles).  The killed chain is then run to the end: its
#      particles must equal a straight run's to round-off (1e-9 m, 1e-9 m/s)
#      and its mass account exactly.
#   3. A full disk (a small tmpfs): the run stops with "No space left on
#      device", the folder being written stays marked, and a restart from a
#      copy moves it aside and continues from the last complete time.  Skipped
#      (exit 77) if a tmpfs cannot be mounted.
#------------------------------------------------------------------------------
. "$PNEUBEND_DIR/tests/cases/coupled_functions"
top=$(pwd)
kills=${PNEUBEND_RESTART_KILLS:-24}
failures=0
pass() { echo "ok   $1"; }
fail() { echo "FAIL $1"; failures=$((failures + 1)); }

mkdir template
(
    cd template || exit 1
    coupledCase 0.006 1
    foamDictionary -entry writeControl -set timeStep system/controlDict > /dev/null
    foamDictionary -entry writeInterval -set 1 system/controlDict > /dev/null
    foamDictionary -entry checkInterval -set 5 constant/cloudProperties > /dev/null
) || exit 1

# The straight run, 0 -> 0.006 s
cp -r template straight
(cd straight && pneuBendFoam > log.pneuBendFoam 2>&1) || { tail -30 straight/log.pneuBendFoam; exit 1; }

# 1. Deleted and mismatched state files, restarting from 0.002
restartCase()
{
    rm -rf "$1"
    mkdir "$1"
    cp -r template/0 template/constant template/system "$1/"
    cp -r straight/0.0018 straight/0.002 "$1/"
    foamDictionary -entry endTime -set 0.0024 "$1/system/controlDict" > /dev/null
}
expectStop()
{
    local name=$1 pattern=$2
    if (cd "$name" && pneuBendFoam > log.pneuBendFoam 2>&1); then
        fail "$name: restarted (rc 0): $(grep -m1 'restart from' "$name/log.pneuBendFoam")"
    elif grep -qE "$pattern" "$name/log.pneuBendFoam"; then
        pass "$name: stopped: $(grep -m1 -E "$pattern" "$name/log.pneuBendFoam" | cut -c1-160)"
    else
        fail "$name: stopped without '$pattern':"
        grep -A6 FATAL "$name/log.pneuBendFoam" | head -8
    fi
}
n0002=$(awk '/^particles /{print $2}' straight/0.002/uniform/demState)
echo "restart time 0.002 s: $n0002 particles"
[ "$n0002" -gt 0 ] || fail "no particles at 0.002 s"
for file in uniform/demState uniform/demCloudState; do
    name=deleted.$(basename "$file")
    restartCase "$name"
    rm "$name/0.002/$file"
    expectStop "$name" "Restart from time 0.002: the cloud state .*$(basename "$file") is missing.*|restartParticles none"
done
# (the positions: a restart reads the barycentric coordinates, or the legacy
# positions the cloud writes beside them, cloudIO.C: only both missing stop it)
for field in coordinates origId U d omega; do
    name=deleted.lagrangian.$field
    restartCase "$name"
    rm "$name/0.002/lagrangian/demCloud/$field"
    [ "$field" = coordinates ] && rm -f "$name/0.002/lagrangian/demCloud/positions"
    expectStop "$name" "lagrangian field .*0.002/lagrangian/demCloud/$field\"? is missing"
done
restartCase deleted.lagrangian
rm -r deleted.lagrangian/0.002/lagrangian
expectStop deleted.lagrangian "lagrangian field .*0.002/lagrangian/demCloud/coordinates\"? is missing"
restartCase mismatched.demCloudState
cp straight/0.0018/uniform/demCloudState mismatched.demCloudState/0.002/uniform/
expectStop mismatched.demCloudState "demCloudState\"? \([0-9]+ particle ids\) does not match .*demState"
restartCase mismatched.lagrangian
rm -r mismatched.lagrangian/0.002/lagrangian
cp -r straight/0.0018/lagrangian mismatched.lagrangian/0.002/
expectStop mismatched.lagrangian "lagrangian fields .* do not match .*demState"
restartCase deleted.gasField
rm deleted.gasField/0.002/U
expectStop deleted.gasField "cannot find file.*0.002/U"

# A deliberate gas-only restart
restartCase restartNone
rm restartNone/0.002/uniform/demState
foamDictionary -entry restartParticles -add none restartNone/constant/cloudProperties > /dev/null
if (cd restartNone && pneuBendFoam > log.pneuBendFoam 2>&1) \
   && grep -q "restartParticles none (.*cloudProperties\"\?): the cloud starts empty at t = 0.002" restartNone/log.pneuBendFoam \
   && grep -q "particles: 1 injected, 1 in domain" restartNone/log.pneuBendFoam \
   && grep -q "left unused: uniform/demCloudState lagrangian/demCloud" restartNone/log.pneuBendFoam; then
    pass "restartNone: $(grep -m1 'restartParticles none' restartNone/log.pneuBendFoam | cut -c1-150)"
else
    fail "restartNone: $(grep -A4 -E 'FATAL|restartParticles' restartNone/log.pneuBendFoam | head -6)"
fi

# 2. SIGKILL during the writes, in a loop
cp -r template killed
cd killed || exit 1
"$PNEUBEND_PYTHON" - "$kills" > log.kills <<'PYEOF'
import os, random, re, signal, subprocess, sys, time
kills = int(sys.argv[1])
random.seed(14)
timeName = re.compile(r'^(\.writing\.)?[0-9][0-9.e-]*$')

def folders():
    return set(n for n in os.listdir('.') if timeName.match(n))

done = 0
for k in range(1, 4*kills + 1):
    if done >= kills:
        break
    log = open('log.run%02d' % k, 'w')
    before = folders()
    p = subprocess.Popen(['pneuBendFoam'], stdout=log, stderr=subprocess.STDOUT)
    # Kill 0-5 ms (or, one time in four, 5-30 ms: after the write) after
    # the n-th new time folder appears, n = 1 or 2
    wanted = random.randint(1, 2)
    delay = random.uniform(0, 0.005) if random.random() < 0.75 else random.uniform(0.005, 0.03)
    seen = folders()
    appeared = 0
    killed = False
    while p.poll() is None:
        now = folders()
        appeared += len([n for n in now - seen if not n.startswith('.')])
        if appeared >= wanted:
            time.sleep(delay)
            p.send_signal(signal.SIGKILL)
            p.wait()
            killed = True
            break
        seen = now
        time.sleep(0.0005)
    log.close()
    state = []
    for n in sorted(folders(), key=lambda n: float(n.replace('.writing.', ''))):
        marked = os.path.exists(os.path.join(n, 'uniform', 'writeInProgress'))
        if n.startswith('.writing.') or marked:
            state.append(n + (' (marked)' if marked else ''))
    print('run %02d: %s, rc %s; incomplete after it: %s'
          % (k, 'killed' if killed else 'ended', p.returncode, ', '.join(state) or 'none'))
    if killed:
        done += 1
    else:
        break
PYEOF
cat log.kills
nKilled=$(grep -c ': killed' log.kills || true)
nIncomplete=$(grep ': killed' log.kills | grep -vc 'incomplete after it: none$' || true)
echo "$nKilled kills, $nIncomplete of them left an incomplete folder"
[ "$nKilled" -ge 10 ] || fail "only $nKilled kills (the run ended first)"
[ "$nIncomplete" -ge 1 ] || fail "no kill hit a write: the test did not test"
# Every start after the first continued from a complete time: a restart
# line with particles, a warning for each incomplete folder, no error
for log in log.run*; do
    [ "$log" = log.run01 ] && continue
    if grep -q 'FOAM FATAL' "$log"; then
        fail "$log: $(grep -A4 'FOAM FATAL' "$log" | head -5 | tr '\n' ' ')"
    elif ! grep -q 'demCloud demCloud: restart from' "$log" && grep -q '^Time = ' "$log" \
         && [ "$(grep -m1 '^Time = ' "$log")" != "Time = 0.0002" ]; then
        fail "$log: restarted without the particles"
    fi
done
nMoved=$(cat log.run* | grep -c 'is incomplete: its write was interrupted' || true)
echo "incomplete folders moved aside at start-up: $nMoved"
[ "$nMoved" -ge 1 ] || fail "no incomplete folder moved aside"
pneuBendFoam > log.final 2>&1 || { fail "final run: $(tail -5 log.final)"; }
grep -m1 'is incomplete' log.final || true
cd "$top" || exit 1
"$PNEUBEND_PYTHON" - straight killed <<'PYEOF' || failures=$((failures + 1))
import os, sys
sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
from caseChecks import compareStates
aA, aB, ok, dx, dv, n = compareStates(sys.argv[1] + '/0.006/uniform/demState',
                                      sys.argv[2] + '/0.006/uniform/demState')
if ok:
    ok = dx < 1e-9 and dv < 1e-9
    print('%s killed chain vs straight run at 0.006 s: %d particles, max |dx| %.2e m, |dv| %.2e m/s; accounts %s'
          % ('ok  ' if ok else 'FAIL', n, dx, dv, 'equal' if aA == aB else 'differ'))
else:
    print('FAIL killed chain vs straight run: particle sets or accounts differ:\n  %s\n  %s' % (aA, aB))
sys.exit(0 if ok else 1)
PYEOF

# 3. A full disk
disk=$top/disk
mkdir "$disk"
if ! mount -t tmpfs -o size=4m tmpfs "$disk" 2> /dev/null; then
    echo "cannot mount a tmpfs: the full-disk part is skipped"
    [ "$failures" -eq 0 ] || { echo "$failures failed"; exit 1; }
    exit 77
fi
trap 'umount "$disk" 2> /dev/null' EXIT
cp -r template/0 template/constant template/system "$disk/"
used=$(du -sk "$disk" | cut -f1)
umount "$disk"
# room for two and a half time folders: the third write fails
perTime=$(du -sk straight/0.002 | cut -f1)
mount -t tmpfs -o size=$((used + 5*perTime/2))k tmpfs "$disk" || exit 77
cp -r template/0 template/constant template/system "$disk/"
rc=0
(cd "$disk" && pneuBendFoam > "$top/log.full" 2>&1) || rc=$?
marked=$(ls -d "$disk"/[0-9]*/uniform/writeInProgress 2> /dev/null | wc -l)
if [ "$rc" -ne 0 ] && grep -q "No space left on device" log.full && [ "$marked" -eq 1 ]; then
    pass "full disk: rc $rc, $(grep -m1 'No space left' log.full | cut -c1-150); folder marked: $(ls -d "$disk"/[0-9]*/uniform/writeInProgress)"
else
    fail "full disk: rc $rc, marked folders $marked: $(grep -A4 FATAL log.full | head -5)"
fi
cp -r "$disk" full
umount "$disk"
trap - EXIT
complete=$(cd full && for t in [0-9]*; do [ -f "$t/uniform/writeInProgress" ] || echo "$t"; done | sort -g | tail -n 1 || true)
foamDictionary -entry endTime -set 0.0024 full/system/controlDict > /dev/null
if (cd full && pneuBendFoam > log.restart 2>&1) && grep -q 'is incomplete: its write was interrupted' full/log.restart \
   && grep -q "restart from .*/$complete/uniform/demState" full/log.restart; then
    pass "full disk, restart: from the last complete time $complete: $(grep -m1 'restart from' full/log.restart | cut -c1-150)"
else
    fail "full disk, restart: $(grep -A4 -E 'FATAL|restart' full/log.restart | head -6)"
fi

[ "$failures" -eq 0 ] && echo PASS || { echo "$failures failed"; exit 1; }
