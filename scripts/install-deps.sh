#!/bin/sh
# Installs the Debian 12 packages firegimbal needs to build, test and run its
# demo, but only those that are missing, so a prepared machine pays nothing.
# Runs as root, non-interactively (CI has no stdin).
set -eu

PACKAGES="
build-essential cmake pkg-config clang clang-format
libboost-dev libboost-program-options-dev libboost-system-dev
libpaho-mqttpp-dev libpaho-mqtt-dev libssl-dev
libjxl-dev libjxl-tools
libaravis-dev aravis-tools libusb-1.0-0-dev
libinih-dev nlohmann-json3-dev libspdlog-dev libsystemd-dev
libgtest-dev libgmock-dev libbenchmark-dev libjpeg62-turbo-dev libpng-dev
systemd lintian dpkg-dev groff-base
mosquitto mosquitto-clients
iproute2 procps util-linux mount e2fsprogs openssl
libopencv-core-dev libopencv-imgproc-dev libopencv-highgui-dev libx11-dev xvfb x11-apps x11-utils
faketime prometheus
"

missing=""
for p in $PACKAGES; do
    status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
    case "$status" in
        *"install ok installed"*) ;;
        *) missing="$missing $p" ;;
    esac
done

if [ -z "$missing" ]; then
    exit 0
fi

if [ "$(id -u)" != 0 ]; then
    echo "install-deps: missing Debian packages:$missing" >&2
    echo "install-deps: run 'sudo scripts/install-deps.sh' (or make as root)" >&2
    exit 1
fi

echo "install-deps: installing$missing"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
# shellcheck disable=SC2086
apt-get install -y -q --no-install-recommends $missing

# e2fsprogs and mount: the read-only filesystem test (tests/support/loop_ext4) makes an ext4
# image and loop-mounts it.
# prometheus is here only for /usr/bin/promtool (tests/e2e/reload_metrics_e2e_test).
# On a machine running systemd its package enables and starts a server on :9090;
# when this script installed it, stop and disable that server again.
case "$missing" in
    *" prometheus"*)
        if [ -d /run/systemd/system ]; then
            systemctl disable --now prometheus.service >/dev/null 2>&1 || true
        fi
        ;;
esac
