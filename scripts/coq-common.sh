# Shell functions shared by scripts/check-coq.sh and the Coq tests (source this file).
# ALLOWLIST: the axioms Print Assumptions may list (proofs/assumptions-allowlist.txt).
ALLOWLIST=${ALLOWLIST:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/proofs/assumptions-allowlist.txt}

# Names of the declarations of a file (comments removed, nested ones included).
declared_names() {  # file
  perl -0777 -ne '1 while s/\(\*(?:(?!\(\*|\*\)).)*\*\)//gs;
    print "$2\n" while /(?:^|[\s.])(Theorem|Lemma|Corollary|Proposition|Fact|Remark|Example|Definition|Fixpoint|CoFixpoint|Let|Instance|Function|Record|Structure|Inductive|CoInductive|Variant)\s+([A-Za-z_][A-Za-z0-9_'"'"']*)/g' "$1"
}

# Names printed by Print Assumptions (lines at column 0 other than the headers) must match the allowlist.
check_assumptions() {  # coqc-output-file what
  local bad=0 name
  while read -r name; do
    local ok=0 pat
    while read -r pat; do
      [[ -z $pat || $pat == \#* ]] && continue
      # shellcheck disable=SC2053
      [[ $name == $pat ]] && ok=1 && break
    done <"$ALLOWLIST"
    ((ok)) || { echo "check-coq: $2 rests on an axiom outside the allowlist: $name" >&2; bad=1; }
  done < <(grep -E '^[A-Za-z]' "$1" | grep -v '^Axioms:' | grep -v '^Closed under the global context' | sed 's/ .*//' | sort -u)
  return $bad
}

