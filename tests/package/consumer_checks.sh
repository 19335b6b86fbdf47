# Sourced by tests/package/consumer.sh and deb.sh: what examples/consumer/ must print against a daemon.
#   check_consumer_output OUTPUT SOURCE_DIR   returns 1 when a line is missing
check_consumer_output() {
  local output=$1 src=$2 version
  version=$(sed -n 's/^project(contimo VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
  grep -q '^ik actuation 0\.3' <<<"$output" &&
    grep -Eq '^plan samples [1-9][0-9]* duration ' <<<"$output" &&
    grep -q "^status version $version robots 2$" <<<"$output"
}
