#!/bin/sh
# make demo: the simulated tower against a private local broker, printing
# each CamEvent as it arrives, until Ctrl-C. Everything stays on 127.0.0.1.
set -eu

BUILD_DIR=${1:-build}
BIN="$BUILD_DIR/bin"
WORK=$(mktemp -d /tmp/firegimbal-demo.XXXXXX)

# A free loopback port for the broker, starting at 18830.
port=18830
while ss -Hltn "sport = :$port" | grep -q .; do port=$((port + 1)); done

cat >"$WORK/mosquitto.conf" <<CONF
listener $port 127.0.0.1
allow_anonymous true
persistence false
CONF

pids=""
cleanup() {
    trap - INT TERM EXIT
    for p in $pids; do kill "$p" 2>/dev/null || true; done
    wait 2>/dev/null || true
    echo
    echo "demo: images kept in $WORK/images"
}
trap cleanup INT TERM EXIT

mosquitto -c "$WORK/mosquitto.conf" >"$WORK/mosquitto.log" 2>&1 &
pids="$pids $!"
i=0
until ss -Hltn "sport = :$port" | grep -q .; do
    i=$((i + 1))
    [ $i -lt 100 ] || { echo "demo: mosquitto did not start, see $WORK/mosquitto.log" >&2; exit 1; }
    sleep 0.05
done

"$BIN/firegimbal" --sim \
    --set "mqtt.uri=tcp://127.0.0.1:$port" \
    --set "storage.root=$WORK/images" \
    --set capture.interval_s=0 \
    >"$WORK/firegimbal.log" 2>&1 &
pids="$pids $!"

echo "demo: broker tcp://127.0.0.1:$port, daemon log $WORK/firegimbal.log"
echo "demo: try '$BIN/firegimbalctl -b tcp://127.0.0.1:$port point 123.4' in another terminal"
echo "demo: CamEvents as they arrive (Ctrl-C to stop):"
"$BIN/firegimbalctl" -b "tcp://127.0.0.1:$port" events &
pids="$pids $!"
wait
