# Sourced by scripts/test.sh: a private, throw-away PostgreSQL server for the PostgreSQL tests.
#   vol_pg_start  initdb into a temp dir, start the server on a free private port (55432 and up,
#                 127.0.0.1 only, its unix socket in the temp dir), create the role and database
#                 "voltest" with a random password, load tests/robustness/postgres_fixture.sql, and
#                 export VOL_TEST_PG_URL=postgresql://voltest:PASSWORD@127.0.0.1:PORT/voltest.
#                 As root (initdb refuses root) the server runs as the "postgres" system user.
#   vol_pg_stop   stop it and remove the temp dir (test.sh calls it from an EXIT trap).
# The tests fail, not skip, when VOL_TEST_PG_URL is missing or the server is unreachable.

vol_pg_bindir() {
  if [ -n "${VOL_PG_BINDIR:-}" ]; then echo "$VOL_PG_BINDIR"; return; fi
  local d
  d=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1)
  if [ -z "$d" ] && command -v pg_config >/dev/null; then d=$(pg_config --bindir); fi
  echo "$d"
}

vol_pg_start() {
  local bindir repo
  bindir=$(vol_pg_bindir)
  repo=$(pwd)
  if [ ! -x "$bindir/initdb" ] || [ ! -x "$bindir/pg_ctl" ]; then
    echo "test_postgres: no PostgreSQL server binaries (initdb, pg_ctl) found; install the postgresql package" >&2
    return 1
  fi
  VOL_PG_DIR=$(mktemp -d /tmp/vol-pg.XXXXXX)
  VOL_PG_AS=()
  if [ "$(id -u)" -eq 0 ]; then
    if ! id postgres >/dev/null 2>&1; then
      echo "test_postgres: running as root, and there is no postgres user to run the server as" >&2
      return 1
    fi
    chown postgres: "$VOL_PG_DIR"
    VOL_PG_AS=(runuser -u postgres --)
  fi
  chmod 700 "$VOL_PG_DIR"
  if ! "${VOL_PG_AS[@]}" "$bindir/initdb" -D "$VOL_PG_DIR/data" -U postgres -E UTF8 --locale=C \
        --auth-local=trust --auth-host=scram-sha-256 --no-instructions >"$VOL_PG_DIR/initdb.log" 2>&1; then
    echo "test_postgres: initdb failed:" >&2; cat "$VOL_PG_DIR/initdb.log" >&2
    return 1
  fi
  local port started=0
  for port in $(seq 55432 55471); do
    # skip a port something already listens on (another test run, a real server)
    if (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then continue; fi
    if "${VOL_PG_AS[@]}" "$bindir/pg_ctl" -D "$VOL_PG_DIR/data" -l "$VOL_PG_DIR/server.log" -w -t 60 \
         -o "-p $port -k $VOL_PG_DIR -c listen_addresses=127.0.0.1 -c fsync=off -c synchronous_commit=off -c full_page_writes=off" \
         start >/dev/null 2>&1; then
      started=1; break
    fi
  done
  if [ "$started" -ne 1 ]; then
    echo "test_postgres: the server did not start; its log:" >&2; cat "$VOL_PG_DIR/server.log" >&2 2>/dev/null
    return 1
  fi
  VOL_PG_PORT=$port
  local pw
  pw="vt$(od -An -N12 -tx1 /dev/urandom | tr -d ' \n')"
  local psql=("${VOL_PG_AS[@]}" "$bindir/psql" -X -q -v ON_ERROR_STOP=1 -h "$VOL_PG_DIR" -p "$port")
  if ! "${psql[@]}" -U postgres -d postgres -v pw="$pw" >"$VOL_PG_DIR/setup.log" 2>&1 <<'SQL'
CREATE ROLE voltest LOGIN PASSWORD :'pw';
CREATE DATABASE voltest OWNER voltest;
SQL
  then
    echo "test_postgres: creating the test role failed:" >&2; cat "$VOL_PG_DIR/setup.log" >&2
    return 1
  fi
  # The fixture is read by this shell (the postgres user may not be able to read the checkout).
  if ! "${psql[@]}" -U voltest -d voltest <"$repo/tests/robustness/postgres_fixture.sql" >>"$VOL_PG_DIR/setup.log" 2>&1; then
    echo "test_postgres: loading the fixture failed:" >&2; cat "$VOL_PG_DIR/setup.log" >&2
    return 1
  fi
  export VOL_TEST_PG_URL="postgresql://voltest:$pw@127.0.0.1:$port/voltest"
  echo "test_postgres: private PostgreSQL server on 127.0.0.1:$port (data in $VOL_PG_DIR)" >&2
}

vol_pg_stop() {
  [ -n "${VOL_PG_DIR:-}" ] || return 0
  if [ -f "$VOL_PG_DIR/data/postmaster.pid" ]; then
    "${VOL_PG_AS[@]}" "$(vol_pg_bindir)/pg_ctl" -D "$VOL_PG_DIR/data" -m immediate -w stop >/dev/null 2>&1 || true
  fi
  rm -rf "$VOL_PG_DIR"
  VOL_PG_DIR=
}
