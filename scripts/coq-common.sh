# Shell functions shared by scripts/check-coq.sh and the Coq tests (source this file).
# ALLOWLIST: what coqchk may list as assumed, by section (proofs/assumptions-allowlist.txt).
ALLOWLIST=${ALLOWLIST:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/proofs/assumptions-allowlist.txt}

# The exact names listed under the given [SECTION]s of the allowlist, one a line.
allowlist_names() {  # section...
  awk -v want=" $* " '/^\[/ { sec = substr($0, 2, index($0, "]") - 2); next }
    /^[ \t]*(#|$)/ { next } index(want, " " sec " ") { print $1 }' "$ALLOWLIST"
}

# check_context OUTPUT WHAT SECTION...: OUTPUT is what `coqchk -o` printed (stdout and stderr).
# Its context summary must list as axioms only names of the allowlist's SECTIONs (exact,
# fully qualified), and nothing relying on type-in-type, unsafe (co)fixpoints or assumed
# positivity. Coq's own output is never read: only the kernel checker's summary.
check_context() {
  local out=$1 what=$2 bad=0 line
  shift 2
  if ! grep -q '^CONTEXT SUMMARY' "$out"; then
    echo "check-coq: $what: coqchk printed no context summary" >&2; sed 's/^/  /' "$out" | tail -20 >&2; return 1
  fi
  # "* Header:" lines, each followed by its items indented by four spaces (or "<none>" on the header line).
  while IFS=$'\t' read -r section line; do
    case $section in
      Axioms:) allowlist_names "$@" | grep -qxF "$line" ||
        { echo "check-coq: $what rests on an axiom outside the allowlist: $line" >&2; bad=1; } ;;
      *) echo "check-coq: $what: coqchk lists under '$section': $line" >&2; bad=1 ;;
    esac
  done < <(awk '/^CONTEXT SUMMARY/ { on = 1 } !on { next }
    /^\* / { sec = $0; sub(/^\* /, "", sec); item = sec; sub(/: *<none>$/, "", item)
             if (sec ~ /^Theory: /) { if (sec != "Theory: Set is predicative") print "Theory\t" sec }
             else if (item == sec && sec !~ /:$/) print "?\t" sec
             next }
    /^    [^ ]/ { n = $0; sub(/^ +/, "", n); s = sec; sub(/ *$/, "", s); print s "\t" n }' "$out")
  return $bad
}
