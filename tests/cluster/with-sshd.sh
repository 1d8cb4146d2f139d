#!/usr/bin/env bash
# Runs a command while COUNT sshds of our own listen on 127.0.0.1, each a GNU
# parallel "host": free ports, host and client keys made in DIR, an
# sshd_config and ssh_config of our own in DIR (no system file is written,
# nor read for these settings), logins as the user running this.
#
#   tests/cluster/with-sshd.sh DIR COUNT -- COMMAND...
#
# DIR/sshloginfile names the hosts for `parallel --sshloginfile` (one job
# slot each). The sshds stop when COMMAND ends, however it ends. Exit 77,
# with a line starting "SKIPPED:" on stderr, when no sshd can start here.
set -euo pipefail
[ $# -ge 4 ] && [ "$3" = -- ] || { echo "usage: with-sshd.sh DIR COUNT -- COMMAND..." >&2; exit 2; }
dir=$(cd "$1" && pwd) count=$2
shift 3
skip() { echo "SKIPPED: $*" >&2; exit 77; }
[ -x /usr/sbin/sshd ] || skip "no /usr/sbin/sshd (Debian package openssh-server)"
command -v ssh > /dev/null && command -v ssh-keygen > /dev/null || skip "no ssh client (Debian package openssh-client)"

pids=()
stop() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2> /dev/null || true; done
}
trap stop EXIT

ssh-keygen -q -t ed25519 -N '' -C host -f "$dir/host_key"
ssh-keygen -q -t ed25519 -N '' -C client -f "$dir/client_key"
cp "$dir/client_key.pub" "$dir/authorized_keys"
cat > "$dir/ssh_config" <<EOF
IdentityFile $dir/client_key
IdentitiesOnly yes
UserKnownHostsFile $dir/known_hosts
GlobalKnownHostsFile none
StrictHostKeyChecking yes
BatchMode yes
ConnectTimeout 5
EOF
: > "$dir/known_hosts"
: > "$dir/sshloginfile"

# As root, sshd wants its privilege-separation folder /run/sshd. Where the
# system has none, sshd gets a /run of its own, a tmpfs in a private mount
# namespace: the system's /run stays as it is.
launch=()
if [ "$(id -u)" = 0 ] && [ ! -d /run/sshd ]; then
  unshare --mount --propagation private true 2> /dev/null ||
    skip "sshd needs /run/sshd, which is missing, and no mount namespace can be made to give it one"
  launch=(unshare --mount --propagation private
          sh -c 'mount -t tmpfs -o mode=0755 sshd-run /run && mkdir /run/sshd && exec "$@"' sh)
fi

. "$(dirname "$0")/free-port.sh"

ports=()
for i in $(seq 1 "$count"); do
  port=$(free_port)
  cat > "$dir/sshd_config_$i" <<EOF
Port $port
ListenAddress 127.0.0.1
HostKey $dir/host_key
AuthorizedKeysFile $dir/authorized_keys
PidFile $dir/sshd_$i.pid
StrictModes no
UsePAM no
PasswordAuthentication no
KbdInteractiveAuthentication no
PermitRootLogin prohibit-password
AllowUsers $(id -un)
LogLevel ERROR
EOF
  "${launch[@]}" /usr/sbin/sshd -D -e -f "$dir/sshd_config_$i" 2> "$dir/sshd_$i.log" &
  pids+=($!)
  ports+=("$port")
  echo "[127.0.0.1]:$port $(cut -d' ' -f1,2 "$dir/host_key.pub")" >> "$dir/known_hosts"
  echo "1/ssh -F $dir/ssh_config -p $port 127.0.0.1" >> "$dir/sshloginfile"
done

# Ready when each one runs a command (10 s at most).
for i in $(seq 1 "$count"); do
  for _ in $(seq 1 50); do
    ssh -n -F "$dir/ssh_config" -p "${ports[i - 1]}" 127.0.0.1 true 2> "$dir/ssh_$i.log" && continue 2
    kill -0 "${pids[i - 1]}" 2> /dev/null || break
    sleep 0.2
  done
  skip "sshd $i did not answer on port ${ports[i - 1]}: $(tail -n 1 "$dir/sshd_$i.log" "$dir/ssh_$i.log" | tr '\n' ' ')"
done
"$@"
