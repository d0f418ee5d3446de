#!/usr/bin/env bash
# Pause, step and stop, progress and output defaults, as a user meets them (docs/live.md, "Pause,
# step and stop"), one CTest entry per case:
#   run_control_test.sh CASE
# with TEMPUS, GMR27, TOOL (check_tool), XCLOSE (x_close), SOURCE and WORK (emptied first) in the
# environment. The window cases run under their own Xvfb and press real keys with xdotool; every
# wait is for a status line the program prints or for its exit, never for a time. Cases:
#   pause_step       --paused, N three times: three boxes on the device and in the frames, the
#                    status lines; Space completes the frame, whose trace and picture are whole
#   stop_escape      Escape during a paced render (--pace 1): exit 130, the stop line, no files
#   stop_close       the same by closing the window (WM_DELETE_WINDOW)
#   stop_sigint      the same by SIGINT (130), paused
#   stop_sigterm     the same by SIGTERM (143), in a paced wait
#   reproduce_stop   tempus reproduce stopped between figures (Escape) and inside one (SIGINT):
#                    the finished figures kept, nothing else
#   replay_step      gmr27 replay --window --paused: Shift+Right and N step, Escape stops, 130
#   replay_signals   gmr27 replay --window stopped by SIGINT while paused (130) and by SIGTERM in
#                    a paced wait (143): the stop line, nothing written
#   title            the window's title follows the gate: "NAME - paused" while paused (from the
#                    start and after Space), "NAME - box b/M" on resume, "NAME - done" at the end,
#                    in tempus render and gmr27 replay
#   gif_stop         SIGINT, and Escape in the window, while the GIF is being encoded after the
#                    last box: exit 130, the stop line, no file at all
#   progress         on a terminal (script): the live line with elapsed and remaining time and
#                    the final line; off a terminal only the final line; --quiet nothing
#   replay_progress  the same for gmr27 replay
#   reproduce_progress  the same for tempus reproduce: a live line per figure, the final line
#   output_defaults  render without -o writes <scene>.png and says so; with --window nothing;
#                    gmr27 run and replay with nothing to do exit 2; --check and --strict run
# Exit 0 when every check holds, 77 (skipped) without xvfb-run or xdotool, 1 otherwise.
set -uo pipefail
CASE=$1
needs_window() { case $CASE in pause_step|stop_*|reproduce_stop|replay_step|replay_signals|title|gif_stop) return 0;; esac; return 1; }
if needs_window && [ -z "${RUN_CONTROL_INNER:-}" ]; then
  command -v xvfb-run > /dev/null || { echo "xvfb-run is not installed: skipped"; exit 77; }
  command -v xdotool > /dev/null || { echo "xdotool is not installed: skipped"; exit 77; }
  exec xvfb-run -a -s "-screen 0 1280x1024x24" env RUN_CONTROL_INNER=1 bash "$0" "$@"
fi
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
trap 'kill $(jobs -p) 2> /dev/null' EXIT
ROOM=$SOURCE/tests/programs/scenes/colour_room.surf  # 160 x 120 in 64 x 64 boxes: 6 boxes
fail() { echo "FAIL: $*" >&2; for f in err.txt out.txt; do [ -f $f ] && { echo "--- $f" >&2; cat $f >&2; }; done; exit 1; }
# wait_line FILE TEXT: until FILE has a line with TEXT (the program's status line).
wait_line() {
  for _ in $(seq 1 1500); do grep -qF -- "$2" "$1" 2>/dev/null && return 0; kill -0 "$PROG" 2>/dev/null || break; sleep 0.02; done
  grep -qF -- "$2" "$1" 2>/dev/null || fail "no line '$2' in $1"
}
# wait_count FILE TEXT N: until FILE has N lines with TEXT.
wait_count() {
  for _ in $(seq 1 1500); do [ "$(grep -cF -- "$2" "$1" 2>/dev/null)" -ge "$3" ] && return 0; kill -0 "$PROG" 2>/dev/null || break; sleep 0.02; done
  [ "$(grep -cF -- "$2" "$1" 2>/dev/null)" -ge "$3" ] || fail "fewer than $3 lines '$2' in $1"
}
# finish: waits for the program started in the background (at most 10 s) and sets RC.
finish() {
  for _ in $(seq 1 500); do kill -0 "$PROG" 2>/dev/null || break; sleep 0.02; done
  kill -0 "$PROG" 2>/dev/null && fail "still running 10 s after the stop"
  wait "$PROG"
  RC=$?
}
window() {  # window TITLE-REGEX: the window's id, focused for the keys
  WIN=$(xdotool search --sync --onlyvisible --name "$1" | head -1)
  [ -n "$WIN" ] || fail "no window '$1'"
  xdotool windowfocus --sync "$WIN" || fail "cannot focus the window"
}
key() { xdotool key --clearmodifiers "$@"; }
# wait_title TEXT: until the focused window's title is TEXT (the program sets it before the status
# line it prints; the X server may show it a moment later).
wait_title() {
  for _ in $(seq 1 500); do [ "$(xdotool getwindowname "$WIN")" = "$1" ] && return 0; sleep 0.02; done
  fail "the title is '$(xdotool getwindowname "$WIN")', expected '$1'"
}
# on_tty CMD...: CMD in the background with its stderr on a terminal (script), its pid in PROG
# (the program itself, not script's) and what the terminal showed in tty.txt.
on_tty() {
  local line; printf -v line '%q ' "$@"
  rm -f pid
  script -q -e -c "echo \$\$ > pid; exec $line" /dev/null > tty.txt 2>&1 < /dev/null &
  SCRIPT=$!
  for _ in $(seq 1 500); do [ -s pid ] && break; sleep 0.02; done
  [ -s pid ] || fail "the program under script did not start"
  PROG=$(cat pid)
}
# finish_tty: waits for script (at most 10 s after the program's stop) and sets RC to its exit.
finish_tty() {
  for _ in $(seq 1 500); do kill -0 "$SCRIPT" 2>/dev/null || break; sleep 0.02; done
  kill -0 "$SCRIPT" 2>/dev/null && fail "still running 10 s after the stop"
  wait "$SCRIPT"
  RC=$?
}
boxes_in_trace() { "$GMR27" disasm "$1" | grep -c '^; box' ; }
expect_rc() { [ "$RC" = "$1" ] || fail "exit $RC, expected $1"; }
absent() { for f in "$@"; do [ ! -e "$f" ] || fail "$f was written"; done; }
# The window's title names the scene and its state (fig07 - box 3/6).
TITLE='^colour_room'

# A paced render stopped after its first box: started paused, stepped once, resumed, then $1.
paced_stop() {
  "$TEMPUS" render "$ROOM" --window --paused --pace 1 --trace t.gmr -o out.png > out.txt 2> err.txt &
  PROG=$!
  wait_line err.txt "paused at box 0 of 6"
  window "$TITLE"
  key n
  wait_line err.txt "step: box 1 of 6"
  if [ "$1" != sigint ]; then
    key space
    wait_line err.txt "resumed at box 1 of 6"
  fi
  case $1 in
    escape) key Escape ;;
    close) "$XCLOSE" "colour_room" || fail "x_close" ;;
    sigint) kill -INT "$PROG" ;;
    sigterm) kill -TERM "$PROG" ;;
  esac
  finish
  grep -Eq "tempus: stopped at box [12] of 6 of colour_room; nothing written" err.txt || fail "no stop line"
  absent out.png t.gmr
}

case $CASE in
pause_step)
  "$TEMPUS" render "$ROOM" --window --paused --pace 0 --frames fr --trace t.gmr -o out.png > out.txt 2> err.txt &
  PROG=$!
  wait_line err.txt "paused at box 0 of 6"
  window "$TITLE"
  [ -z "$(ls fr)" ] || fail "a box arrived before the first key"
  for k in 1 2 3; do
    key n
    wait_line err.txt "step: box $k of 6"
    n=$(ls fr | grep -c '^frame-')
    [ "$n" = "$k" ] || fail "after $k steps the device has had $n boxes"
  done
  [ "$(grep -c 'step: box' err.txt)" = 3 ] || fail "not one line per step"
  key space
  wait_line err.txt "resumed at box 3 of 6"
  wait_line err.txt "colour_room complete: Escape or close the window to quit"
  wait_title "colour_room - done"
  key Escape
  finish
  expect_rc 0
  [ "$(ls fr | grep -c '^frame-')" = 6 ] || fail "not six frames"
  [ "$(boxes_in_trace t.gmr)" = 6 ] || fail "the trace has $(boxes_in_trace t.gmr) boxes"
  "$TEMPUS" render "$ROOM" --quiet -o plain.png || fail "plain render"
  "$TOOL" same out.png plain.png || fail "the paused and stepped render differs"
  ;;
stop_escape) paced_stop escape; expect_rc 130 ;;
stop_close) paced_stop close; expect_rc 130 ;;
stop_sigint) paced_stop sigint; expect_rc 130 ;;
stop_sigterm) paced_stop sigterm; expect_rc 143 ;;
reproduce_stop)
  mkdir scenes && cp "$ROOM" scenes/fig01.surf && cp "$ROOM" scenes/fig02.surf
  for how in between inside; do
    rm -rf figs
    "$TEMPUS" reproduce --scenes scenes --out figs --paused --hold 0 > out.txt 2> err.txt &
    PROG=$!
    wait_line err.txt "paused at box 0 of 6 of fig01"
    window '^fig01'
    for k in 1 2 3 4 5 6; do key n; wait_line err.txt "step: box $k of 6"; done
    wait_line out.txt "wrote figs/fig01.png"
    wait_line err.txt "paused at box 0 of 6 of fig02"
    if [ $how = between ]; then
      key Escape
      finish
      expect_rc 130
      grep -q "tempus: stopped at box 0 of 6 of fig02; it is not written; no contact sheet" err.txt || fail "no stop line"
    else
      key n
      wait_count err.txt "step: box 1 of 6" 2  # fig01's first step, then fig02's
      kill -INT "$PROG"
      finish
      expect_rc 130
      grep -q "tempus: stopped at box 1 of 6 of fig02; it is not written; no contact sheet" err.txt || fail "no stop line"
    fi
    [ -f figs/fig01.png ] || fail "the finished figure was not kept ($how)"
    absent figs/fig02.png figs/contact-sheet.png
  done
  ;;
replay_step)
  "$TEMPUS" render "$ROOM" --quiet --trace room.gmr -o room.png || fail "render"
  "$GMR27" replay room.gmr --window --paused -o out.png > out.txt 2> err.txt &
  PROG=$!
  wait_line err.txt "paused at box 0 of 6"
  window '^gmr27 replay room.gmr'
  key shift+Right
  wait_line err.txt "step: box 1 of 6"
  key n
  wait_line err.txt "step: box 2 of 6"
  key Escape
  finish
  expect_rc 130
  grep -q "gmr27: stopped at box 2 of 6 of room.gmr; nothing written" err.txt || fail "no stop line"
  absent out.png
  ;;
replay_signals)
  "$TEMPUS" render "$ROOM" --quiet --trace room.gmr -o room.png || fail "render"
  # SIGINT while paused after one box.
  "$GMR27" replay room.gmr --window --paused -o out.png > out.txt 2> err.txt &
  PROG=$!
  wait_line err.txt "paused at box 0 of 6"
  window '^gmr27 replay room.gmr'
  key n
  wait_line err.txt "step: box 1 of 6"
  kill -INT "$PROG"
  finish
  expect_rc 130
  grep -q "gmr27: stopped at box 1 of 6 of room.gmr; nothing written" err.txt || fail "no stop line (SIGINT)"
  absent out.png
  # SIGTERM in the paced wait after the first box (an hour a box: it is there when the signal
  # comes).
  "$GMR27" replay room.gmr --window --paused --pace 3600 -o out.png > out.txt 2> err.txt &
  PROG=$!
  wait_line err.txt "paused at box 0 of 6"
  window '^gmr27 replay room.gmr'
  key n
  wait_line err.txt "step: box 1 of 6"
  key space
  wait_line err.txt "resumed at box 1 of 6"
  kill -TERM "$PROG"
  finish
  expect_rc 143
  grep -q "gmr27: stopped at box 1 of 6 of room.gmr; nothing written" err.txt || fail "no stop line (SIGTERM)"
  absent out.png
  ;;
title)
  # An hour a box once resumed: the title stays at the box the run resumed from.
  "$TEMPUS" render "$ROOM" --window --paused --pace 3600 -o out.png > out.txt 2> err.txt &
  PROG=$!
  wait_line err.txt "paused at box 0 of 6"
  window "$TITLE"
  wait_title "colour_room - paused"
  key n
  wait_line err.txt "step: box 1 of 6"
  key n
  wait_line err.txt "step: box 2 of 6"
  wait_title "colour_room - paused"
  key space
  wait_line err.txt "resumed at box 2 of 6"
  wait_title "colour_room - box 2/6"
  key space
  wait_line err.txt "paused at box 2 of 6"
  wait_title "colour_room - paused"
  key space
  wait_count err.txt "resumed at box 2 of 6" 2
  wait_title "colour_room - box 2/6"
  key Escape
  finish
  expect_rc 130
  # gmr27 replay: the title names the trace, counts its boxes, and says when it is paused and done.
  "$TEMPUS" render "$ROOM" --quiet --trace room.gmr -o room.png || fail "render"
  "$GMR27" replay room.gmr --window --paused -o out.png > out.txt 2> err.txt &
  PROG=$!
  wait_line err.txt "paused at box 0 of 6"
  window '^gmr27 replay room.gmr'
  wait_title "gmr27 replay room.gmr - paused"
  key n
  wait_line err.txt "step: box 1 of 6"
  wait_title "gmr27 replay room.gmr - paused"
  key space
  wait_line err.txt "room.gmr complete: Escape or close the window to quit"
  wait_title "gmr27 replay room.gmr - done"
  key Escape
  finish
  expect_rc 0
  "$TOOL" same out.png room.png || fail "the replay differs from the render"
  ;;
gif_stop)
  command -v script > /dev/null || { echo "script is not installed: skipped"; exit 77; }
  FIG=$SOURCE/scenes/fig07.surf  # 64 boxes: 64 frames and the finished picture held, 512 x 512
  # SIGINT at the first frame the encoder reports (the live line on the terminal).
  on_tty "$TEMPUS" render "$FIG" --pace 0 --gif arrival.gif -o out.png
  wait_line tty.txt "fig07 GIF: frame"
  kill -INT "$PROG"
  finish_tty
  expect_rc 130
  grep -q "tempus: stopped at box 64 of 64 of fig07 while its files were being made; nothing written" tty.txt ||
    fail "no stop line (SIGINT): $(cat -v tty.txt)"
  absent out.png arrival.gif
  [ -z "$(ls -A | grep -v -e '^tty.txt$' -e '^pid$')" ] || fail "files were left: $(ls -A)"
  # Escape in the window: started paused so that the window is found before the frames come.
  on_tty "$TEMPUS" render "$FIG" --window --paused --pace 0 --gif arrival.gif -o out.png
  wait_line tty.txt "paused at box 0 of 64 of fig07"
  window '^fig07'
  key space
  wait_line tty.txt "fig07 GIF: frame"
  key Escape
  finish_tty
  expect_rc 130
  grep -q "tempus: stopped at box 64 of 64 of fig07 while its files were being made; nothing written" tty.txt ||
    fail "no stop line (Escape): $(cat -v tty.txt)"
  absent out.png arrival.gif
  ;;
progress)
  command -v script > /dev/null || { echo "script is not installed: skipped"; exit 77; }
  script -q -e -c "'$TEMPUS' render '$ROOM' -o tty.png" /dev/null > tty.txt 2>&1 || fail "render on a terminal: $(cat tty.txt)"
  grep -Eq "tempus: colour_room: box [0-9]/6, 0:[0-9]{2} elapsed, (about 0:[0-9]{2} left|estimating)" tty.txt \
    || fail "no live progress on a terminal: $(cat -v tty.txt)"
  grep -q "tempus: wrote tty.png (6 boxes) in [0-9.]* s" tty.txt || fail "no final line on a terminal"
  "$TEMPUS" render "$ROOM" -o pipe.png > out.txt 2> err.txt || fail "render"
  grep -Eq "^tempus: wrote pipe.png \(6 boxes\) in [0-9.]+ s$" err.txt || fail "no final line off a terminal"
  [ "$(wc -l < err.txt)" = 1 ] && ! grep -q $'\r' err.txt || fail "more than the final line off a terminal"
  script -q -e -c "'$TEMPUS' render '$ROOM' --quiet -o quiet.png" /dev/null > quiet.txt 2>&1 || fail "quiet render"
  [ ! -s quiet.txt ] || fail "--quiet printed: $(cat -v quiet.txt)"
  ;;
output_defaults)
  cp "$ROOM" room.surf
  "$TEMPUS" render room.surf > out.txt 2> err.txt || fail "render without -o"
  [ -f room.png ] || fail "no room.png"
  grep -q "tempus: wrote room.png (6 boxes)" err.txt || fail "the default output is not named"
  rm room.png
  if command -v xvfb-run > /dev/null; then
    xvfb-run -a -s "-screen 0 1280x1024x24" "$TEMPUS" render room.surf --window --hold 0 > out.txt 2> err.txt \
      || fail "render --window"
    absent room.png
    grep -q "nothing written (no -o)" err.txt || fail "not said that nothing was written"
  fi
  script=$SOURCE/tests/grinnell/programs/boxes.gws
  "$GMR27" run "$script" > out.txt 2> err.txt
  RC=$?
  expect_rc 2
  grep -q "gmr27: nothing to do: add -o FILE or --check" err.txt || fail "gmr27 run: no message"
  "$GMR27" run "$script" --strict 2> err.txt || fail "gmr27 run --strict without -o"
  "$GMR27" asm "$script" --trace -o boxes.gmr || fail "asm"
  "$GMR27" replay boxes.gmr > out.txt 2> err.txt
  RC=$?
  expect_rc 2
  grep -q "gmr27: nothing to do: add -o FILE or --check" err.txt || fail "gmr27 replay: no message"
  "$GMR27" replay boxes.gmr --events 2> err.txt || fail "gmr27 replay --events without -o"
  ;;
replay_progress)
  command -v script > /dev/null || { echo "script is not installed: skipped"; exit 77; }
  "$TEMPUS" render "$ROOM" --quiet --trace room.gmr -o room.png || fail "render"
  script -q -e -c "'$GMR27' replay room.gmr -o tty.png" /dev/null > tty.txt 2>&1 || fail "replay on a terminal: $(cat tty.txt)"
  grep -Eq "gmr27: room.gmr: box [0-9]/6, 0:[0-9]{2} elapsed, (about 0:[0-9]{2} left|estimating)" tty.txt \
    || fail "no live progress on a terminal: $(cat -v tty.txt)"
  grep -q "gmr27: wrote tty.png (6 boxes) in [0-9.]* s" tty.txt || fail "no final line on a terminal: $(cat -v tty.txt)"
  "$GMR27" replay room.gmr -o pipe.png > out.txt 2> err.txt || fail "replay"
  grep -Eq "^gmr27: wrote pipe.png \(6 boxes\) in [0-9.]+ s$" err.txt || fail "no final line off a terminal"
  [ "$(wc -l < err.txt)" = 1 ] && ! grep -q $'\r' err.txt || fail "more than the final line off a terminal"
  "$GMR27" replay room.gmr --strict > out.txt 2> err.txt || fail "replay --strict"
  grep -Eq "^gmr27: replayed room.gmr \(6 boxes\); nothing written \(no -o\) in [0-9.]+ s$" err.txt ||
    fail "no final line for a check: $(cat err.txt)"
  script -q -e -c "'$GMR27' replay room.gmr --quiet -o quiet.png" /dev/null > quiet.txt 2>&1 || fail "quiet replay"
  [ ! -s quiet.txt ] || fail "--quiet printed: $(cat -v quiet.txt)"
  "$TOOL" same tty.png room.png && "$TOOL" same quiet.png room.png || fail "the replays differ from the render"
  ;;
reproduce_progress)
  command -v script > /dev/null || { echo "script is not installed: skipped"; exit 77; }
  mkdir scenes && cp "$ROOM" scenes/fig01.surf && cp "$ROOM" scenes/fig02.surf
  script -q -e -c "'$TEMPUS' reproduce --scenes scenes --out tty --no-window" /dev/null > tty.txt 2>&1 ||
    fail "reproduce on a terminal: $(cat tty.txt)"
  for k in 1 2; do
    grep -Eq "tempus: fig0$k \(figure $k of 2\): box [0-9]/6, 0:[0-9]{2} elapsed, (about 0:[0-9]{2} left|estimating)" tty.txt \
      || fail "no live progress for fig0$k on a terminal: $(cat -v tty.txt)"
  done
  grep -q "tempus: wrote 2 figures and the contact sheet in 'tty' in [0-9.]* s" tty.txt || fail "no final line on a terminal"
  "$TEMPUS" reproduce --scenes scenes --out pipe --no-window > out.txt 2> err.txt || fail "reproduce"
  grep -Eq "^tempus: wrote 2 figures and the contact sheet in 'pipe' in [0-9.]+ s$" err.txt || fail "no final line off a terminal"
  [ "$(wc -l < err.txt)" = 1 ] && ! grep -q $'\r' err.txt || fail "more than the final line off a terminal"
  script -q -e -c "'$TEMPUS' reproduce --scenes scenes --out quiet --no-window --quiet" /dev/null > quiet.txt 2>&1 ||
    fail "quiet reproduce"
  ! grep -q "^tempus: " quiet.txt || fail "--quiet printed on stderr: $(cat -v quiet.txt)"
  ;;
*) fail "unknown case '$CASE'" ;;
esac
echo "$CASE: ok"
