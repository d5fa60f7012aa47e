#!/usr/bin/env bash
# Output files of solve/render/sense/info (io::Outputs): a symlink is followed, not replaced; a
# FIFO or device is written in place; '-' is standard output; a full device is a one-line error
# with status 2 and nothing else of the run is left behind; --frames appears only on success;
# file names and NAME= values that are not UTF-8 still give valid plans (\xNN escapes).
set -u
BIN="$1"; MAP="$2"  # MAP: a small map with cities (tests/bad_inputs/three_cities.txt)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
fail=0
bad() { echo "FAIL: $*"; fail=1; }
# Nothing but the listed names may be in the current folder (no temporaries, no partial files).
only() {
  local got want
  got=$(ls -A | sort | tr '\n' ' ')
  want=$(printf '%s\n' "$@" | sed '/^$/d' | sort | tr '\n' ' ')
  [[ "$got" == "$want" ]] || bad "$CASE: folder holds '$got', expected '$want'"
}
solve() { "$BIN" solve "$MAP" -k 2 --no-time -q "$@"; }

CASE="symlink"
echo old > real.json; ln -s real.json link.json
solve --out link.json || bad "$CASE: exit $?"
[[ -L link.json && $(readlink link.json) == real.json ]] || bad "$CASE: the symlink was replaced"
"$BIN" render "$MAP" --plan real.json --svg pic.svg || bad "$CASE: the plan written through the symlink does not render"
only link.json real.json pic.svg
rm -f ./*

CASE="dangling symlink"
mkdir sub; ln -s sub/new.json dangling.json
solve --out dangling.json || bad "$CASE: exit $?"
[[ -L dangling.json && -s sub/new.json ]] || bad "$CASE: the symlink's target was not created"
rm -rf ./*

CASE="fifo"
mkfifo pipe
cat pipe > received.json &
reader=$!
solve --out pipe || bad "$CASE: exit $?"
wait $reader
[[ -p pipe ]] || bad "$CASE: the FIFO was replaced"
"$BIN" render "$MAP" --plan received.json --svg pic.svg || bad "$CASE: what came through the FIFO is not a plan"
only pipe received.json pic.svg
rm -f ./*

CASE="stdout"
solve --out - > plan.json 2> err.txt || bad "$CASE: exit $?"
"$BIN" render "$MAP" --plan plan.json --svg pic.svg || bad "$CASE: standard output is not a plan"
"$BIN" solve "$MAP" -k 2 --solver som-cc --out - > plan2.json 2> err.txt || bad "$CASE: exit $?"
grep -q "^three_cities som-cc k=2" err.txt || bad "$CASE: the summary did not go to stderr"
"$BIN" render "$MAP" --plan plan.json --png - > pic.png || bad "$CASE: render --png - exit $?"
[[ $(head -c 4 pic.png | od -An -c | tr -d ' ') == '211PNG' ]] || bad "$CASE: render --png - did not write a PNG"
solve --out /dev/stdout | cat > piped.json || bad "$CASE: --out /dev/stdout into a pipe: exit $?"
"$BIN" render "$MAP" --plan piped.json --svg pic.svg || bad "$CASE: --out /dev/stdout into a pipe is not a plan"
solve --out /dev/stdout > redirected.json || bad "$CASE: --out /dev/stdout into a file: exit $?"
"$BIN" render "$MAP" --plan redirected.json --svg pic.svg || bad "$CASE: --out /dev/stdout into a file is not a plan"
rm -f ./*

CASE="same file twice"
msg=$(solve --out a.json --svg ./a.json 2>&1); rc=$?
[[ $rc -eq 2 && "$msg" == "polymtsp: error: --svg ./a.json: same file as --out a.json" ]] || bad "$CASE: $rc '$msg'"
ln -s a.json b.json
msg=$(solve --out a.json --png b.json 2>&1); rc=$?
[[ $rc -eq 2 && "$msg" == "polymtsp: error: --png b.json: same file as --out a.json" ]] || bad "$CASE (symlink): $rc '$msg'"
only b.json
rm -f ./*

if [[ -c /dev/full ]]; then
  CASE="full device"
  msg=$(solve --solver som-cc --out plan.json --png plan.png --svg /dev/full --frames frames 2>&1); rc=$?
  [[ $rc -eq 2 && "$msg" == "polymtsp: error: --svg /dev/full: cannot write (No space left on device)" ]] || bad "$CASE: $rc '$msg'"
  [[ -c /dev/full ]] || bad "$CASE: /dev/full is no longer a device"
  only  # no plan.json, plan.png, frames or temporaries
  CASE="full standard output"
  msg=$("$BIN" info "$MAP" 2>&1 > /dev/full); rc=$?
  [[ $rc -eq 2 && "$msg" == "polymtsp: error: cannot write to standard output (No space left on device)" ]] || bad "$CASE: $rc '$msg'"
  msg=$(solve --out - 2>&1 > /dev/full); rc=$?
  [[ $rc -eq 2 && "$msg" == "polymtsp: error: standard output: cannot write (No space left on device)" ]] || bad "$CASE (--out -): $rc '$msg'"
else
  echo "note: /dev/full is not a character device here; full-device cases not run"
fi

CASE="frames"
solve --solver som-cc --frames frames --epochs 3 || bad "$CASE: exit $?"
[[ $(ls frames) == $'epoch_001.png\nepoch_002.png\nepoch_003.png\nframes.json' ]] || bad "$CASE: frames holds '$(ls -A frames)'"
touch frames/keep.txt
solve --solver som-cc --frames frames --epochs 2 || bad "$CASE (existing folder): exit $?"
[[ $(ls -A frames) == $'epoch_001.png\nepoch_002.png\nepoch_003.png\nframes.json\nkeep.txt' ]] || bad "$CASE (existing folder): frames holds '$(ls -A frames)'"
[[ $(grep -o '"epoch":' frames/frames.json | wc -l) == 2 ]] || bad "$CASE (existing folder): frames.json is not the 2 epochs of the new run"
msg=$(solve --solver som-cc --frames new_frames --out plan.json --svg nodir/x.svg 2>&1); rc=$?
[[ $rc -eq 2 && "$msg" == "polymtsp: error: --svg nodir/x.svg: directory nodir does not exist" ]] || bad "$CASE (bad --svg): $rc '$msg'"
only frames
rm -rf ./*

CASE="not UTF-8"
name=$'caf\xe9'
{ printf '[INFO]\nFORMAT=MAP_POINTS_CITY_POINTS\nNAME=%s\n' "$name"; printf '[MAP_POINTS]\n1 0 0\n2 10 0\n3 10 10\n4 0 10\n'
  printf '[MAP_BORDER]\n1\n2\n3\n4\n[CITY_POINTS]\n1 1 1\n2 2 2\n3 3 1\n'; } > "$name.txt"
"$BIN" solve "$name.txt" -k 2 -q --out plan.json --svg pic.svg || bad "$CASE: solve exit $?"
grep -q '"problem": "caf\\\\xE9"' plan.json || bad "$CASE: the NAME is not escaped in plan.json: $(grep problem plan.json)"
"$BIN" render "$name.txt" --plan plan.json --png pic.png || bad "$CASE: render exit $?"
out=$("$BIN" info "$name.txt" --json) || bad "$CASE: info --json exit $?"
[[ "$out" == *'"file":"caf\\xE9.txt",'* ]] || bad "$CASE: info --json gave '$out'"
"$BIN" sense "$name.txt" --range 5 --out "sensed_$name.txt" > /dev/null || bad "$CASE: sense exit $?"
"$BIN" solve "sensed_$name.txt" -k 2 -q --out plan2.json || bad "$CASE: solve of the sensed problem exit $?"
grep -q '"problem": "caf\\\\xE9_d5"' plan2.json || bad "$CASE: sensed NAME not escaped: $(grep problem plan2.json)"

CASE="progress lines"  # SOM: one line per epoch; hgs: its best so far, never a SOM gain or error
rm -f ./*.json ./*.txt ./*.svg ./*.png
solve --solver hgs --iterations 50 --progress --out p.json 2> err.txt || bad "$CASE: hgs exit $?"
grep -q '^iteration  *[0-9]*  best = ' err.txt || bad "$CASE: no hgs best line: $(head -c 300 err.txt)"
grep -q 'G = ' err.txt && bad "$CASE: hgs printed a SOM line: $(grep -m1 'G = ' err.txt)"
awk '/^iteration/ { b = $5 + 0; if (seen && b > last) exit 1; last = b; seen = 1 }' err.txt ||
  bad "$CASE: hgs best went up: $(grep '^iteration' err.txt | tr '\n' '|')"
solve --solver som-cc --progress --out p.json 2> err.txt || bad "$CASE: som-cc exit $?"
grep -q '^epoch  *1  G = ' err.txt || bad "$CASE: no SOM epoch line: $(head -c 300 err.txt)"

CASE="output is an input"  # refused with exit 2, the input left as it was (hostile-input sweep: all exited 0)
rm -rf ./*
cp "$MAP" m.txt; ln -s m.txt m_link.txt; ln m.txt m_hard.txt
solve --out p.json || bad "$CASE: solve exit $?"
cp p.json p_copy.json
expect_refused() {  # expect_refused WHAT-IS-NAMED COMMAND...: exit 2 and "is WHAT-IS-NAMED (" in the message
  local named="$1"; shift
  "$BIN" "$@" > out.txt 2> err.txt; local rc=$?
  [[ $rc -eq 2 ]] || bad "$CASE: '$*' exit $rc"
  grep -q "is $named (.*) of this command: writing it would replace it" err.txt || bad "$CASE: '$*': $(cat err.txt)"
}
expect_refused "the problem" solve m.txt -k 2 -q --out m.txt
expect_refused "the problem" solve m.txt -k 2 -q --svg m_link.txt
expect_refused "the problem" solve m.txt -k 2 -q --png m_hard.txt
expect_refused "the map" render m.txt --plan p.json --svg m.txt
expect_refused "--plan" render m.txt --plan p.json --svg p.json
expect_refused "the plan" view p.json --map m.txt --out p.json
expect_refused "--map" view p.json --map m.txt --out m_link.txt
expect_refused "the map" sense m.txt --range 3 -q --out m_hard.txt
# A ROS map's image and a frames folder's frames.json are inputs too.
cp "$(dirname "$MAP")/grid_small.yaml" "$(dirname "$MAP")/grid_small.pgm" .
cp grid_small.pgm pgm_copy
expect_refused "the map's image" render grid_small.yaml --svg grid_small.pgm
expect_refused "the map's image" import-grid grid_small.yaml --out g.txt --png grid_small.pgm
cmp -s grid_small.pgm pgm_copy || bad "$CASE: the map's image was changed"
solve --solver som-cc --frames fr --out pf.json || bad "$CASE: solve --frames exit $?"
cp fr/frames.json frames_copy
expect_refused "--frames" view pf.json --frames fr --out fr/frames.json
cmp -s fr/frames.json frames_copy || bad "$CASE: frames.json was changed"
cmp -s "$MAP" m.txt || bad "$CASE: the map was changed"
cmp -s p.json p_copy.json || bad "$CASE: the plan was changed"
rm -rf ./*

[[ $fail -eq 0 ]] && echo "outputs ok"
exit $fail
