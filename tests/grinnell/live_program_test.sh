#!/usr/bin/env bash
# The live programs as a user runs them (docs/live.md), one CTest entry per case:
#   live_program_test.sh CASE
# with GMR27, TOOL (gmr27_test_tool), SOURCE (the source tree), WORK (emptied first) and, for the
# cases that render, TEMPUS in the environment. Cases:
#   serve_clients   a server, two gmr27 send clients in turn (the second reads back the first's
#                   picture), tempus render --device unix:PATH, SIGTERM: -o written, socket gone,
#                   the server's picture the same as a local render's
#   serve_busy      a busy device (--no-wait), a waiting client, a missing socket, a second server
#   serve_events    raw words sent to a server with --events, its summary when stopped
#   serve_guards    -o checked at the start, bad --mode and --group, the socket 0600 under umask
#                   000, and SIGTERM executing every word a queued raw client had sent
#   window_replay   (Xvfb) gmr27 replay --window --screenshot equals its -o picture, at scale 1
#                   and 2; with no display the message and the file
#   window_serve    (Xvfb) gmr27 serve --window with a client, stopped by SIGTERM
#   window_render   (Xvfb) a scene rendered to a trace, replayed in a window: the screenshot
#                   (SHOT_OUT, default WORK/window.png; scripts/window-screenshot writes the docs'
#                   one) equals the render's picture; tempus render --window itself
#   window_pick     (Xvfb, xdotool) real clicks and keys in tempus render --window --inspect:
#                   a click and Return print what tempus inspect prints for that pixel (a lit, a
#                   penumbra and an umbra cell of fig07), at scale 1 and 2, after a zoom, a pan
#                   and a resize; the title and WM_CLASS; --scale 2's size
#   window_snapshot (Xvfb, xdotool) S during a paced render writes fig07-001.png: the device's
#                   video output, equal to a replay of the render's trace cut at the words the
#                   snapshot names; the same in gmr27 replay (gmr27-001.png), its title and WM_CLASS
#   window_snapshot_paused  (Xvfb, xdotool) S while tempus render --window --paused is paused at
#                   box 3 (after three N): fig07-001.png equals the render's trace replayed up to
#                   its box mark 3; the same in gmr27 replay --window --paused at box 2
#   window_golden   (Xvfb, xdotool) Figure 7's regions view with its legend and box outlines, a
#                   penumbra cell clicked and picked, kept by S: equal to docs/images/window-pick.png (with
#                   TEMPUS_UPDATE_GOLDEN=1 the file is written there instead), its record equal
#                   to docs/images/window-pick.txt
# Exit 0 when every check holds, 77 (skipped) when a window case finds no xvfb-run, 1 otherwise.
set -uo pipefail
CASE=$1
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
SOCK=$WORK/s.sock
# Whatever way the case ends, the server and clients it started in the background end with it.
trap 'kill $(jobs -p) 2> /dev/null' EXIT
fail() { echo "FAIL: $*" >&2; [ -f serve.log ] && { echo "--- serve.log" >&2; cat serve.log >&2; }; exit 1; }
# expect CODE REGEX CMD...: runs CMD, checks its exit code and that stdout+stderr match REGEX.
expect() {
  local code=$1 re=$2; shift 2
  "$@" > out.txt 2>&1
  local rc=$?
  [ "$rc" = "$code" ] || { cat out.txt >&2; fail "'$*' exited $rc, expected $code"; }
  [ -z "$re" ] || grep -Eq -- "$re" out.txt || { cat out.txt >&2; fail "'$*' output does not match '$re'"; }
}
wait_log() {  # wait_log TEXT: until serve.log has a line with TEXT (at most 20 s)
  for _ in $(seq 1 1000); do grep -qF -- "$1" serve.log 2>/dev/null && return 0; sleep 0.02; done
  fail "the server never logged '$1'"
}
start_server() {
  "$GMR27" serve --socket "$SOCK" "$@" 2> serve.log &
  SERVER=$!
  wait_log "listening at"
}
stop_server() {
  kill -TERM "$SERVER"
  wait "$SERVER"
  local rc=$?
  [ "$rc" = 0 ] || fail "the server exited $rc after SIGTERM"
  grep -q "stopped by SIGTERM" serve.log || fail "no 'stopped by SIGTERM' in the log"
  [ ! -e "$SOCK" ] || fail "the socket $SOCK is still there"
}
XVFB=(xvfb-run -a -s "-screen 0 1280x1024x24")
need_xvfb() { command -v xvfb-run > /dev/null || { echo "xvfb-run is not installed: skipped"; exit 77; }; }
need_xdotool() {
  command -v xdotool > /dev/null || { echo "xdotool is not installed (scripts/deps.sh installs it): skipped"; exit 77; }
  [ -n "${TEMPUS:-}" ] || { echo "no tempus program: skipped"; exit 77; }
}
# The functions the window cases run inside xvfb-run: each action waits for the console lines
# it prints (never for a time).
cat > x_helpers.sh <<'HELPERS'
fail() { echo "FAIL: $*" >&2; exit 1; }
lines() { wc -l < console.txt; }
# upto N: until console.txt has N lines (at most 20 s, then fail).
upto() {
  for _ in $(seq 1 1000); do [ "$(lines)" -ge "$1" ] && return 0; sleep 0.02; done
  cat console.txt >&2
  fail "the console never reached $1 lines"
}
# act N XDOTOOL-ARGS...: one real X action, then its N console lines.
act() {
  local n=$1; shift
  local before; before=$(lines)
  xdotool "$@" || fail "xdotool $*"
  upto $((before + n))
}
HELPERS

"$GMR27" asm "$SOURCE/tests/grinnell/programs/boxes.gws" --trace --size 128x64 -o boxes.gmr || fail "asm"

case $CASE in
serve_clients)
  start_server -o served.png --size 160x120
  expect 0 '^0 0$' "$GMR27" send boxes.gmr --device "unix:$SOCK"
  wait_log "client 1: done; 8337 words, 2 box marks, 2 readback words"
  # The second client sees the first's picture: red 0377 up to element 63, green 0200 from 64.
  "$GMR27" send "$SOURCE/tests/grinnell/programs/link_readback.gws" --device "unix:$SOCK" > read.txt 2> err.txt \
    || fail "send link_readback.gws: $(cat err.txt)"
  [ "$(cat read.txt)" = $'0377 0377 0 0\n0 0 0200 0200' ] || fail "readback over the link: $(cat read.txt)"
  if [ -n "${TEMPUS:-}" ]; then
    room=$SOURCE/tests/programs/scenes/colour_room.surf
    expect 0 "" "$TEMPUS" render "$room" --quiet --device "unix:$SOCK" -o remote.png
    expect 0 "" "$TEMPUS" render "$room" --quiet -o local.png
    expect 2 "the server's device is 'default', the words are for 'maryland'" \
      "$TEMPUS" render "$room" --quiet --config maryland --device "unix:$SOCK" -o m.png
  fi
  stop_server
  grep -q "wrote served.png" serve.log || fail "served.png not reported"
  if [ -n "${TEMPUS:-}" ]; then
    "$TOOL" inset served.png local.png 1 || fail "the server's picture differs from a local render's"
    "$TOOL" inset remote.png local.png 1 || fail "tempus --device wrote another picture"
  else
    "$GMR27" replay boxes.gmr -o replayed.png || fail "replay"
    "$TOOL" inset served.png replayed.png 1 || fail "the server's picture differs from the replay's"
  fi
  ;;
serve_busy)
  start_server
  # The holder sends box 0 and would wait a minute before box 1: it holds the device until it
  # is killed below, so nothing here depends on how fast the programs start.
  "$GMR27" send boxes.gmr --device "unix:$SOCK" --pace 60 > holder.txt 2>&1 &
  HOLDER=$!
  wait_log "client 1: served"
  expect 1 "gmr27: device busy: the server at '$SOCK' is serving client 1 \(this client asked not to wait\)" \
    "$GMR27" send boxes.gmr --device "unix:$SOCK" --no-wait
  "$GMR27" send "$SOURCE/tests/grinnell/programs/link_readback.gws" --device "unix:$SOCK" > waiter.txt 2>&1 &
  WAITER=$!
  wait_log "client 3: waiting (position 1)"
  kill "$HOLDER"
  wait "$WAITER" || fail "the waiting client failed: $(cat waiter.txt)"
  wait_log "client 1: done; 4169 words, 1 box mark, 0 readback words"
  grep -q "gmr27 send: waiting: client 3 waits behind client 1 (position 1)" waiter.txt || fail "no waiting note"
  # It sees box 0 of the killed holder's picture (red), and no box 1 (green).
  grep -q "^0377 0377 0 0$" waiter.txt || fail "the waiting client did not see the first's picture"
  grep -q "^0 0 0 0$" waiter.txt || fail "the waiting client saw a box the holder never sent"
  expect 1 "a device server already listens at '$SOCK'" "$GMR27" serve --socket "$SOCK"
  expect 1 "gmr27: no device server at '$WORK/none.sock': the socket does not exist" \
    "$GMR27" send boxes.gmr --device "unix:$WORK/none.sock"
  expect 2 "'tcp:x' is not a device address" "$GMR27" send boxes.gmr --device tcp:x
  stop_server
  expect 1 "no device server at '$SOCK'" "$GMR27" send boxes.gmr --device "unix:$SOCK"
  ;;
window_replay)
  need_xvfb
  expect 0 "press H or \? for the keys" "${XVFB[@]}" "$GMR27" replay boxes.gmr --window --pace 0.02 --hold 0 \
    --screenshot shot.png -o out.png
  "$TOOL" inset shot.png out.png 1 || fail "the window's pixels differ from the picture"
  expect 0 "" "${XVFB[@]}" "$GMR27" replay boxes.gmr --window --scale 2 --hold 0 --screenshot shot2.png
  "$TOOL" inset shot2.png out.png 2 || fail "the x2 window is not the picture enlarged"
  expect 0 "gmr27: no display .*; replaying without a window" env -u DISPLAY "$GMR27" replay boxes.gmr --window -o nd.png
  "$TOOL" inset nd.png out.png 1 || fail "without a display the file differs"
  expect 1 "needs the window" env -u DISPLAY "$GMR27" replay boxes.gmr --window --screenshot x.png -o nd2.png
  [ -f nd2.png ] || fail "-o not written without a display"
  ;;
window_serve)
  need_xvfb
  cat > serve_run.sh <<INNER
"$GMR27" serve --socket "$SOCK" --window -o served.png --size 128x64 2> serve.log > console.txt &
S=\$!
for _ in \$(seq 1 1000); do grep -q "listening at" serve.log && break; sleep 0.02; done
"$GMR27" send boxes.gmr --device "unix:$SOCK" > /dev/null || exit 3
kill -TERM \$S
wait \$S
INNER
  expect 0 "" "${XVFB[@]}" bash serve_run.sh
  grep -q "The window shows the device" console.txt || fail "no window: $(cat serve.log)"
  [ ! -e "$SOCK" ] || fail "the socket is still there"
  "$GMR27" replay boxes.gmr -o replayed.png || fail "replay"
  "$TOOL" inset served.png replayed.png 1 || fail "the served picture differs"
  ;;
window_render)
  need_xvfb
  [ -n "${TEMPUS:-}" ] || { echo "no tempus program: skipped"; exit 77; }
  expect 0 "" "$TEMPUS" render "$SOURCE/scenes/fig05.surf" --quiet --trace fig05.gmr -o fig05.png
  expect 0 "" "${XVFB[@]}" "$GMR27" replay fig05.gmr --window --pace 0.005 --hold 0 --screenshot window.png
  "$TOOL" inset window.png fig05.png 1 || fail "the window differs from the render"
  [ -z "${SHOT_OUT:-}" ] || cp window.png "$SHOT_OUT" || fail "cannot write $SHOT_OUT"
  expect 0 "" "${XVFB[@]}" "$TEMPUS" render "$SOURCE/tests/programs/scenes/colour_room.surf" --quiet --window \
    --hold 0 -o live.png
  ! grep -q "without a window" out.txt || fail "tempus render --window opened no window: $(cat out.txt)"
  expect 0 "" "$TEMPUS" render "$SOURCE/tests/programs/scenes/colour_room.surf" --quiet -o plain.png
  "$TOOL" inset live.png plain.png 1 || fail "tempus render --window wrote another picture"
  ;;
window_pick)
  need_xvfb
  need_xdotool
  FIG=fig07
  cp "$SOURCE/scenes/$FIG.surf" . && cp -r "$SOURCE/scenes/figures" . || fail "copy the scene"
  # A lit cell, an umbra cell under the block and a penumbra cell at its shadow's edge (image
  # pixels of the 256 x 256 picture, y from the top), and what tempus inspect prints for each.
  set -- L 40 200 U 80 152 P 70 140
  while [ $# -gt 0 ]; do
    "$TEMPUS" inspect $FIG.surf "$2" "$3" --size 256x256 > "want_$1.txt" || fail "inspect $1"
    eval "$1X=$2 $1Y=$3"
    shift 3
  done
  grep -q "object: 0 'floor'" want_L.txt && grep -q "Sf list: NIL" want_L.txt || fail "L is not lit floor: $(cat want_L.txt)"
  grep -q "object: 0 'floor'" want_U.txt && grep -q "darkness level 10 of n = 10" want_U.txt ||
    fail "U is not in the umbra: $(cat want_U.txt)"
  grep -q "object: 0 'floor'" want_P.txt && grep -q "darkness level [1-9] of n = 10" want_P.txt ||
    fail "P is not in the penumbra: $(cat want_P.txt)"
  cat > pick_run.sh <<INNER
. ./x_helpers.sh
# The picture's pixel (x, y) is device element x, line 255 - y: frame row 256 + y.
"$TEMPUS" render $FIG.surf --size 256x256 --quiet -o pick.png --window --inspect --scale \$SCALE > console.txt 2> err.txt &
P=\$!
upto 1
W=\$(xdotool search --sync --name "^$FIG - done\$" | head -1)
xprop -id "\$W" WM_CLASS | grep -q '"tempus", "tempus"' || fail "WM_CLASS: \$(xprop -id "\$W" WM_CLASS)"
xdotool getwindowgeometry "\$W" | grep -q "Geometry: \$((512 * SCALE))x\$((512 * SCALE))" ||
  fail "the window is not \$((512 * SCALE)) square: \$(xdotool getwindowgeometry "\$W")"
s=\$SCALE
pick() {  # pick NAME WINDOW_X WINDOW_Y [SUFFIX]: a click there, then Return, and the record kept
  local n; n=\$(wc -l < "want_\$1.txt")
  act 1 mousemove --window "\$W" "\$2" "\$3" click 1
  act \$((n + 1)) key Return
  tail -n "\$n" console.txt > "got_\$1_\$SCALE\$4.txt"
}
pick L \$((s * $LX + s / 2)) \$((s * (256 + $LY) + s / 2))
pick U \$((s * $UX + s / 2)) \$((s * (256 + $UY) + s / 2))
pick P \$((s * $PX + s / 2)) \$((s * (256 + $PY) + s / 2))
if [ "\$SCALE" = 1 ]; then
  # Cursor 1 stands at P: the first zoom (x2) centres on it, so the frame's middle shows P, and
  # a pixel d away in memory is 2d away on the screen.
  # (Frame row 255 is displayed line 256, the middle; memory lines grow upwards, image rows down.)
  act 1 key plus
  pick P 257 255 _zoom
  pick U \$((256 + 2 * ($UX - $PX) + 1)) \$((255 + 2 * ($UY - $PY))) _zoom
  # A pan right moves the point 32 / 2 = 16 elements: the same pixel is 32 screen pixels left.
  act 1 key Right
  pick L \$((256 + 2 * ($LX - $PX - 16) + 1)) \$((255 + 2 * ($LY - $PY))) _pan
else
  # Resized to 1100 x 700: x1 fits, the frame centred at (294, 94).
  xdotool windowsize "\$W" 1100 700
  pick U \$((294 + $UX)) \$((94 + 256 + $UY)) _resized
fi
xdotool key Escape
wait \$P || fail "tempus render exited \$?: \$(cat err.txt)"
INNER
  for SCALE in 1 2; do
    expect 0 "" env SCALE=$SCALE "${XVFB[@]}" bash pick_run.sh
    cp console.txt "console_$SCALE.txt"
  done
  grep -q "^keys: click or J L I K cursor 1, Return ENTER" console_1.txt || fail "no line of keys: $(head -3 console_1.txt)"
  for got in got_*.txt; do
    name=${got#got_}
    want=want_${name%%_*}.txt
    diff -u "$want" "$got" || fail "$got differs from tempus inspect's record"
  done
  [ "$(ls got_*.txt | wc -l)" = 10 ] || fail "not every pick was made: $(ls got_*.txt)"
  "$TEMPUS" render $FIG.surf --size 256x256 --quiet -o plain.png || fail "plain render"
  "$TOOL" inset pick.png plain.png 1 || fail "the window's render wrote another picture"
  ;;
window_snapshot)
  need_xvfb
  need_xdotool
  cat > snap_run.sh <<INNER
. ./x_helpers.sh
"$TEMPUS" render "$SOURCE/scenes/fig07.surf" --size 256x256 --quiet -o snap.png --trace snap.gmr --window \
  --pace 0.3 --outlines --hold 0 > console.txt 2> err.txt &
P=\$!
upto 1
W=\$(xdotool search --sync --name "^fig07 - box ([4-9]|1[0-5])/16\$" | head -1)
[ -n "\$W" ] || fail "no window titled 'fig07 - box K/16'"
act 1 mousemove --window "\$W" 100 100 key s
wait \$P || fail "tempus render exited \$?: \$(cat err.txt)"
INNER
  expect 0 "" "${XVFB[@]}" bash snap_run.sh
  line=$(grep "^snapshot: " console.txt) || fail "no snapshot line: $(cat console.txt)"
  [[ $line =~ ^snapshot:\ wrote\ fig07-001.png\ \(512\ x\ 512\),\ after\ ([0-9]+)\ host\ words\ \(box\ [0-9]+/16\)$ ]] ||
    fail "the snapshot line: $line"
  "$TOOL" videocut snap.gmr "${BASH_REMATCH[1]}" cut.png || fail "videocut"
  "$TOOL" inset fig07-001.png cut.png 1 || fail "the snapshot is not the replay cut at ${BASH_REMATCH[1]} words"
  # gmr27 replay: the title names the trace, WM_CLASS the program, S writes gmr27-001.png.
  cat > replay_run.sh <<INNER
. ./x_helpers.sh
"$GMR27" replay snap.gmr --window --pace 0.3 --hold 0 > console.txt 2> err.txt &
P=\$!
upto 1
W=\$(xdotool search --sync --name "^gmr27 replay snap.gmr - box ([4-9]|1[0-5])/16\$" | head -1)
[ -n "\$W" ] || fail "no window titled 'gmr27 replay snap.gmr - box K/16'"
xprop -id "\$W" WM_CLASS | grep -q '"gmr27", "gmr27"' || fail "WM_CLASS: \$(xprop -id "\$W" WM_CLASS)"
act 1 mousemove --window "\$W" 100 100 key s
wait \$P || fail "gmr27 replay exited \$?: \$(cat err.txt)"
INNER
  expect 0 "" "${XVFB[@]}" bash replay_run.sh
  line=$(grep "^snapshot: " console.txt) || fail "no snapshot line: $(cat console.txt)"
  [[ $line =~ ^snapshot:\ wrote\ gmr27-001.png\ \(512\ x\ 512\),\ after\ ([0-9]+)\ host\ words\ \(box\ [0-9]+/16\)$ ]] ||
    fail "the replay's snapshot line: $line"
  "$TOOL" videocut snap.gmr "${BASH_REMATCH[1]}" cut2.png || fail "videocut"
  "$TOOL" inset gmr27-001.png cut2.png 1 || fail "the replay's snapshot is not the trace cut at ${BASH_REMATCH[1]} words"
  ;;
window_snapshot_paused)
  need_xvfb
  need_xdotool
  cat > paused_run.sh <<INNER
. ./x_helpers.sh
# waits_for FILE TEXT: until FILE has a line with TEXT (at most 20 s).
waits_for() {
  for _ in \$(seq 1 1000); do grep -qF -- "\$2" "\$1" && return 0; sleep 0.02; done
  cat "\$1" >&2
  fail "no line '\$2' in \$1"
}
"$TEMPUS" render "$SOURCE/scenes/fig07.surf" --size 256x256 --quiet -o snap.png --trace snap.gmr --window \
  --paused --pace 0 --outlines > console.txt 2> err.txt &
P=\$!
waits_for err.txt "paused at box 0 of 16 of fig07"
W=\$(xdotool search --sync --name "^fig07 - paused\$" | head -1)
[ -n "\$W" ] || fail "no window titled 'fig07 - paused'"
xdotool windowfocus --sync "\$W" || fail "focus"
for k in 1 2 3; do xdotool key n; waits_for err.txt "step: box \$k of 16"; done
act 1 key s
xdotool key space
waits_for err.txt "fig07 complete: Escape or close the window to quit"
xdotool key Escape
wait \$P || fail "tempus render exited \$?: \$(cat err.txt)"
# gmr27 replay of the same trace, paused at box 2.
"$GMR27" replay snap.gmr --window --paused > console2.txt 2> err2.txt &
P=\$!
waits_for err2.txt "paused at box 0 of 16 of snap.gmr"
W=\$(xdotool search --sync --name "^gmr27 replay snap.gmr - paused\$" | head -1)
[ -n "\$W" ] || fail "no window titled 'gmr27 replay snap.gmr - paused'"
xdotool windowfocus --sync "\$W" || fail "focus"
for k in 1 2; do xdotool key n; waits_for err2.txt "step: box \$k of 16"; done
before=\$(wc -l < console2.txt)
xdotool key s
for _ in \$(seq 1 1000); do grep -q "^snapshot: " console2.txt && break; sleep 0.02; done
xdotool key Escape
wait \$P
[ \$? = 130 ] || fail "gmr27 replay stopped by Escape did not exit 130: \$(cat err2.txt)"
INNER
  expect 0 "" "${XVFB[@]}" bash paused_run.sh
  grep -q "^snapshot: wrote fig07-001.png (512 x 512), after [0-9]* host words (box 3/16)$" console.txt ||
    fail "the snapshot line: $(grep snapshot console.txt)"
  "$TOOL" boxcut snap.gmr 3 cut3.png || fail "boxcut 3"
  "$TOOL" inset fig07-001.png cut3.png 1 || fail "the snapshot paused at box 3 is not the trace cut at box 3"
  grep -q "^snapshot: wrote gmr27-001.png (512 x 512), after [0-9]* host words (box 2/16)$" console2.txt ||
    fail "the replay's snapshot line: $(grep snapshot console2.txt)"
  "$TOOL" boxcut snap.gmr 2 cut2.png || fail "boxcut 2"
  "$TOOL" inset gmr27-001.png cut2.png 1 || fail "the replay's snapshot paused at box 2 is not the trace cut at box 2"
  # The cuts differ: each snapshot shows its own box count, not just the picture so far.
  ! "$TOOL" inset cut3.png cut2.png 1 2> /dev/null || fail "the cuts at boxes 2 and 3 are the same picture"
  ;;
window_golden)
  need_xvfb
  need_xdotool
  GOLDEN=$SOURCE/docs/images/window-pick.png
  RECORD=$SOURCE/docs/images/window-pick.txt
  "$TEMPUS" inspect "$SOURCE/scenes/fig07.surf" 140 280 > want.txt || fail "inspect"
  cat > golden_run.sh <<INNER
. ./x_helpers.sh
"$TEMPUS" render "$SOURCE/scenes/fig07.surf" --quiet -o golden.png --view regions --outlines --window --inspect \
  > console.txt 2> err.txt &
P=\$!
upto 1
W=\$(xdotool search --sync --name "^fig07 - done\$" | head -1)
# Image pixel (140, 280) of the 512 x 512 picture is window pixel (140, 280) at scale 1.
act 1 mousemove --window "\$W" 140 280 click 1
act \$((\$(wc -l < want.txt) + 1)) key Return
act 1 key s
xdotool key Escape
wait \$P || fail "tempus render exited \$?: \$(cat err.txt)"
INNER
  expect 0 "" "${XVFB[@]}" bash golden_run.sh
  grep -q "^snapshot: wrote fig07-001.png (512 x 512)" console.txt || fail "no snapshot: $(cat console.txt)"
  grep -A "$(($(wc -l < want.txt) - 1))" "^cell (140, 280)" console.txt > got.txt
  diff -u want.txt got.txt || fail "the picked record differs from tempus inspect's"
  if [ "${TEMPUS_UPDATE_GOLDEN:-}" = 1 ]; then
    cp fig07-001.png "$GOLDEN" && cp got.txt "$RECORD" || fail "cannot write $GOLDEN"
    echo "wrote $GOLDEN and $RECORD"
  else
    [ -f "$GOLDEN" ] || fail "the golden picture $GOLDEN is missing; make it with TEMPUS_UPDATE_GOLDEN=1"
    "$TOOL" inset fig07-001.png "$GOLDEN" 1 ||
      fail "the window differs from $GOLDEN (after a deliberate change, update it with TEMPUS_UPDATE_GOLDEN=1 and look at it)"
    diff -u "$RECORD" got.txt || fail "the record differs from $RECORD"
  fi
  ;;
serve_events)
  # Raw words sent to a server with --events: the summary when it stops names each kind, its
  # count and its first word (strict_event.gws: the WGD with bits 9-8 set is word 2).
  "$GMR27" asm "$SOURCE/tests/grinnell/programs/strict_event.gws" -o event.words || fail "asm strict_event.gws"
  start_server --events
  expect 0 "" "$GMR27" send event.words --device "unix:$SOCK"
  wait_log "client 1: done"
  stop_server
  grep -qF "gmr27 serve: the device: events: reserved-bits (error): 1, the first at word 2" serve.log \
    || fail "no event summary in the log"
  ;;
serve_guards)
  # -o is checked when the server starts: nothing is served, no socket is made.
  expect 1 "gmr27: cannot write '$WORK/none/x.png': .*; the server did not start" \
    "$GMR27" serve --socket "$SOCK" -o "$WORK/none/x.png"
  [ ! -e "$SOCK" ] || fail "a server that did not start made its socket"
  expect 1 "the server did not start" "$GMR27" serve --socket "$SOCK" -o "$WORK/x.nosuchformat"
  [ -z "$(ls -A "$WORK" | grep -v -e '^boxes.gmr$' -e '^out.txt$' -e '^x_helpers.sh$')" ] || fail "the -o check left a file: $(ls -A)"
  expect 2 "--mode '0755' is not a socket mode" "$GMR27" serve --socket "$SOCK" --mode 0755
  expect 2 "--mode '0400' is not a socket mode" "$GMR27" serve --socket "$SOCK" --mode 0400
  expect 2 "--group 'no-such-group-here' names no group" "$GMR27" serve --socket "$SOCK" --group no-such-group-here
  # Whatever the umask, the socket is its owner's alone.
  umask 000
  start_server -o drained.png --size 128x64
  umask 022
  [ "$(stat -c %a "$SOCK")" = 600 ] || fail "the socket's mode is $(stat -c %a "$SOCK") under umask 000"
  # The holder sends box 0 and would wait a minute before box 1. A raw client, queued behind it,
  # sends all its words without waiting for READY and holds the connection open. SIGTERM comes
  # once every send() has returned: the picture written has every word of the queued client.
  "$GMR27" send boxes.gmr --device "unix:$SOCK" --pace 60 > holder.txt 2>&1 &
  HOLDER=$!
  wait_log "client 1: served"
  "$GMR27" asm "$SOURCE/tests/grinnell/programs/boxes.gws" -o boxes.words || fail "asm boxes.gws"
  "$TOOL" hold-send "$SOCK" boxes.words > hold.txt 2>&1 &
  HOLD=$!
  wait_log "client 2: waiting (position 1)"
  for _ in $(seq 1 1000); do grep -q "^sent$" hold.txt && break; sleep 0.02; done
  grep -q "^sent$" hold.txt || fail "the raw client did not send its words: $(cat hold.txt)"
  stop_server
  wait "$HOLD" || fail "the raw client failed: $(cat hold.txt)"
  kill "$HOLDER" 2> /dev/null
  grep -q "client 1: the server stops; everything it sent was executed" serve.log || fail "the holder was not drained"
  grep -q "client 2: served" serve.log || fail "the queued client was not served when the server stopped"
  grep -q "client 2: the server stops; everything it sent was executed" serve.log || fail "no drain in the log"
  "$GMR27" run boxes.words -o local.png --size 128x64 || fail "run boxes.words"
  "$TOOL" inset drained.png local.png 1 || fail "words sent before SIGTERM are missing from the picture"
  ;;
*)
  fail "unknown case '$CASE'"
  ;;
esac
echo "$CASE: ok"
