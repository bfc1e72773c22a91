# A security file that is tampered with (one byte), expired, missing, of the
# wrong CA, or of another role stops the service at start, before it creates
# a participant, with a message naming the file. Every program of the system
# is checked on the tampered permissions.
source "$(dirname "$0")/common.sh"
base="$scratch/cred"
credentials "$base"
experiment=config/experiments/sine.yaml

# expect_refusal CASE FILE PATTERN PROGRAM ARGS...: PROGRAM exits non-zero
# within 30 s, names FILE with a reason matching PATTERN, and made no participant.
expect_refusal() {
  local case=$1 file=$2 pattern=$3 program=$4 out code
  shift 4
  set +e
  out=$(timeout 30 "$SERVO_BIN/$program" "$@" 2>&1)
  code=$?
  set -e
  [ $code -ne 0 ] && [ $code -ne 124 ] || { echo "$out"; fail "$case: $program exit $code"; }
  echo "$out" | grep -q "DDS Security file '$file' refused: .*$pattern" ||
    { echo "$out"; fail "$case: $program does not name $file with '$pattern'"; }
  echo "$out" | grep -q "DDS participant '" && { echo "$out"; fail "$case: $program created a participant"; }
  echo "$case: $program refused: $(echo "$out" | grep -o "DDS Security file .*" | head -n 1)"
}

# case_dir NAME: a fresh copy of the credentials and a system file using it.
case_dir() {
  cp -r "$base" "$scratch/$1"
  secure_system config/system/sim_lockstep.yaml "$scratch/$1.yaml" "$scratch/$1" encrypt
}

# flip_byte FILE TEXT: the last byte of TEXT's first occurrence in FILE
# changed, nothing else (sed would also add a final newline).
flip_byte() {
  python3 - "$1" "$2" <<'FLIP'
import sys
path, text = sys.argv[1], sys.argv[2].encode()
data = bytearray(open(path, "rb").read())
data[data.index(text) + len(text) - 1] ^= 0x01
open(path, "wb").write(bytes(data))
FLIP
}

# One byte of the signed permissions text changed.
case_dir tampered
flip_byte "$scratch/tampered/rig/permissions.p7s" "servo/rig/state"
{ cmp -l "$base/rig/permissions.p7s" "$scratch/tampered/rig/permissions.p7s" || true; } | wc -l | grep -qx 1 ||
  fail "the tampered copy differs by more than one byte"
expect_refusal tampered "$scratch/tampered/rig/permissions.p7s" "signature does not verify" \
  servo-rig-sim --system "$scratch/tampered.yaml" --experiment "$experiment"
for role_program in observer:servo-observer controller:servo-controller supervisor:servo-supervisor \
  recorder:servo-recorder launch:servo-launch operator:servoctl; do
  role=${role_program%%:*}
  program=${role_program#*:}
  flip_byte "$scratch/tampered/$role/permissions.p7s" "<topic>servo"
  { cmp -l "$base/$role/permissions.p7s" "$scratch/tampered/$role/permissions.p7s" || true; } | wc -l | grep -qx 1 ||
    fail "the tampered $role copy differs by more than one byte"
  case $program in
    servoctl) args=(--system "$scratch/tampered.yaml" status) ;;
    servo-recorder) args=(--system "$scratch/tampered.yaml" --experiment "$experiment" --out "$scratch/rec.mcap") ;;
    servo-launch) args=(--system "$scratch/tampered.yaml" --experiment "$experiment" --out "$scratch/launch") ;;
    *) args=(--system "$scratch/tampered.yaml" --experiment "$experiment" --id dsc) ;;
  esac
  expect_refusal tampered "$scratch/tampered/$role/permissions.p7s" "signature does not verify" \
    "$program" "${args[@]}"
done

# An expired certificate, issued by the right CA.
case_dir expired
"$SERVO_SOURCE/deploy/security/make_credentials.sh" "$scratch/expired" --role rig \
  --not-before 200101000000Z --not-after 210101000000Z > /dev/null
expect_refusal expired "$scratch/expired/rig/cert.pem" "certificate expired on Jan  1 00:00:00 2021" \
  servo-rig-sim --system "$scratch/expired.yaml" --experiment "$experiment"

# A missing private key.
case_dir missing
rm "$scratch/missing/supervisor/key.pem"
expect_refusal missing "$scratch/missing/supervisor/key.pem" "cannot be read" \
  servo-supervisor --system "$scratch/missing.yaml" --experiment "$experiment" --id dsc

# Governance signed by another permissions CA.
"$SERVO_SOURCE/deploy/security/make_credentials.sh" "$scratch/other" > /dev/null
case_dir foreign
cp "$scratch/other/governance_encrypt.p7s" "$scratch/foreign/governance_encrypt.p7s"
expect_refusal foreign "$scratch/foreign/governance_encrypt.p7s" "signature does not verify" \
  servo-observer --system "$scratch/foreign.yaml" --experiment "$experiment"

# A certificate of another identity CA.
case_dir stranger
cp "$scratch/other/rig/cert.pem" "$scratch/other/rig/key.pem" "$scratch/stranger/rig/"
expect_refusal stranger "$scratch/stranger/rig/cert.pem" "not a valid certificate of the CA" \
  servo-rig-sim --system "$scratch/stranger.yaml" --experiment "$experiment"

# Another role's key, and another role's permissions.
case_dir swapped
cp "$scratch/swapped/observer/key.pem" "$scratch/swapped/rig/key.pem"
cp "$scratch/swapped/monitor/permissions.p7s" "$scratch/swapped/controller/permissions.p7s"
expect_refusal swapped "$scratch/swapped/rig/key.pem" "does not match the certificate" \
  servo-rig-sim --system "$scratch/swapped.yaml" --experiment "$experiment"
expect_refusal swapped "$scratch/swapped/controller/permissions.p7s" "no grant for subject '.*CN=controller" \
  servo-controller --system "$scratch/swapped.yaml" --experiment "$experiment" --id dsc

# Not a signed document at all.
case_dir garbage
echo "not S/MIME" > "$scratch/garbage/governance_encrypt.p7s"
expect_refusal garbage "$scratch/garbage/governance_encrypt.p7s" "not an S/MIME signed document" \
  servo-rig-sim --system "$scratch/garbage.yaml" --experiment "$experiment"
echo "PASS"
