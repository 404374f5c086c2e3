#!/usr/bin/env bash
# Integration (docs/inspection.md, "tshark"): captures RTPS on lo while fleetmap_test_publisher and
# `fleetmap echo` talk over the UDP-only loopback profile, then checks that tshark decodes the
# topic and type names from discovery and the region samples by topic, and that every captured
# packet is 127.0.0.1 to 127.0.0.1 or to the multicast group. Exit 77 (CTest: skipped) when
# tshark cannot capture here.
# Usage: tshark_topics_check.sh PUBLISHER FLEETMAP OUT_DIR
set -u
publisher=${1:?publisher} fleetmap=${2:?fleetmap} out=${3:?out dir}
mkdir -p "$out"
pcap="$out/rtps_lo.pcapng" log="$out/tshark.log"
profile=fleetmap_loopback_udp_only

# One capture of one publisher/echo exchange on a fresh domain; returns 0, or 2 when tshark ended
# before it was stopped (seen once on CI: 0 packets, no log kept), so the caller can try once more.
capture_exchange() {
  domain=$((227 + RANDOM % 5))   # 227..231, this script's range in tests/test_domains.hpp
  local base=$((7400 + 250 * domain))   # Fast DDS / RTPS port mapping: every port of this domain
  local top=$((base + 249))
  tshark -i lo -f "udp portrange $base-$top" -w "$pcap" -a duration:30 >"$log" 2>&1 &
  local tshark_pid=$!
  for _ in $(seq 1 100); do
    grep -q "Capturing on" "$log" && break
    kill -0 "$tshark_pid" 2>/dev/null || break
    sleep 0.1
  done
  if ! grep -q "Capturing on" "$log"; then
    echo "tshark cannot capture on lo here: skipped"; cat "$log"
    kill "$tshark_pid" 2>/dev/null; exit 77
  fi
  "$publisher" --domain "$domain" --regions 2 --participant-profile "$profile" --wait-for region \
    --timeout 20 --linger 0.3 &
  local publisher_pid=$!
  "$fleetmap" --log-level warn echo region --domain "$domain" --count 2 --timeout 20 \
    --participant-profile "$profile" >"$out/echo.jsonl"
  echo_status=$?
  wait "$publisher_pid"; publisher_status=$?
  sleep 0.5
  if ! kill -INT "$tshark_pid" 2>/dev/null; then
    wait "$tshark_pid"
    echo "tshark ended on its own before the exchange was over (exit $?); its log:"; cat "$log"
    return 2
  fi
  wait "$tshark_pid" || true   # its own exit status after SIGINT is not the exchange's
}

capture_exchange || { echo "capturing once more"; capture_exchange; } || {
  echo "FAIL: tshark ended on its own twice"; exit 1; }

status=0
fail() { echo "FAIL: $*"; status=1; }
[[ $echo_status -eq 0 ]] || fail "fleetmap echo exited $echo_status"
[[ $publisher_status -eq 0 ]] || fail "publisher exited $publisher_status"
# One pass over the capture: source, destination, topic and type names, summary line.
fields=$(tshark -r "$pcap" -T fields -E separator='|' -e ip.src -e ip.dst -e rtps.param.topicName \
           -e rtps.param.typeName -e _ws.col.Info 2>/dev/null)
topics=$(cut -d'|' -f3,4 <<<"$fields" | tr ',|' '\n\n' | grep . | sort -u)
echo "names seen in discovery:"; echo "$topics"
grep -qx "fleetmap/robot/region" <<<"$topics" || fail "topic name fleetmap/robot/region not seen"
grep -qx "fleetmap::VisibilityRegion" <<<"$topics" || fail "type name not seen"
samples=$(grep -o "DATA -> fleetmap/robot/region" <<<"$fields" | wc -l)
echo "region DATA submessages: $samples"
[[ $samples -ge 2 ]] || fail "fewer than 2 region samples decoded by topic"
others=$(cut -d'|' -f1,2 <<<"$fields" | grep -Ev '^127\.0\.0\.1\|(127\.0\.0\.1|239\.255\.0\.1)$' | sort -u)
[[ -z "$others" ]] || fail "packets off loopback: $others"
echo "packets captured: $(grep -c . <<<"$fields") (domain $domain, $pcap)"
exit $status
