#!/usr/bin/env bash
# Static checks of the project's C++ sources (the files git tracks under codec/, format/,
# tools/ and tests/):
#   1. clang-format --dry-run --Werror (style: .clang-format);
#   2. cppcheck --enable=warning,performance,portability (suppress a finding in place with
#      `// cppcheck-suppress <id>` on the line before);
#   3. with --tidy BUILD_DIR: clang-tidy (.clang-tidy) over the files that BUILD_DIR's
#      compile_commands.json compiles. Slow (it re-compiles), hence optional.
# Usage: tools/lint.sh [--tidy BUILD_DIR] [--jobs N] [--all] [FILE...]
#   --all   also lint files git does not track yet; FILE... lints just those files.
# Exit status: 0 clean, 1 findings (every step still runs), 2 usage or missing tool.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

tidy_build="" jobs="$(nproc)" all=0 files=()
while (($#)); do
  case "$1" in
    --tidy) tidy_build="${2:?--tidy needs a build directory}"; shift 2 ;;
    --jobs) jobs="${2:?--jobs needs a number}"; shift 2 ;;
    --all) all=1; shift ;;
    -h|--help) sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "lint: unknown option $1" >&2; exit 2 ;;
    *) files+=("$1"); shift ;;
  esac
done

for tool in clang-format cppcheck; do
  command -v "$tool" >/dev/null || { echo "lint: $tool is not installed" >&2; exit 2; }
done
if ((${#files[@]} == 0)); then
  list=(git ls-files)
  ((all)) && list=(git ls-files --cached --others --exclude-standard)
  mapfile -t files < <("${list[@]}" -- 'codec/*' 'format/*' 'tools/*' 'tests/*' |
                       grep -E '\.(c|cc|cpp|h|hpp)$' | sort -u)
fi
((${#files[@]})) || { echo "lint: no files" >&2; exit 2; }
sources=()
for f in "${files[@]}"; do [[ "$f" =~ \.(c|cc|cpp)$ ]] && sources+=("$f"); done

status=0
step() { echo "lint: $*" >&2; }

step "clang-format on ${#files[@]} files"
clang-format --dry-run --Werror "${files[@]}" || status=1

step "cppcheck on ${#sources[@]} sources"
cppcheck --enable=warning,performance,portability --error-exitcode=1 --inline-suppr \
  --std=c++17 --language=c++ -I "$root" --suppress=missingIncludeSystem \
  --library="$root/tools/cppcheck-catch2.cfg" --suppress=unmatchedSuppression --quiet -j "$jobs" "${sources[@]}" || status=1

if [ -n "$tidy_build" ]; then
  db="$tidy_build/compile_commands.json"
  [ -f "$db" ] || { echo "lint: no $db (configure that build first)" >&2; exit 2; }
  command -v clang-tidy >/dev/null || { echo "lint: clang-tidy is not installed" >&2; exit 2; }
  tidy=()
  for f in "${sources[@]}"; do grep -qF "\"file\": \"$root/$f\"" "$db" && tidy+=("$f"); done
  step "clang-tidy on ${#tidy[@]} sources compiled in $tidy_build"
  # The database is GCC's: clang must not stop at GCC-only flags.
  printf '%s\n' "${tidy[@]}" | xargs -P "$jobs" -n 1 clang-tidy -p "$tidy_build" --quiet \
    --extra-arg=-Wno-unknown-warning-option --extra-arg=-Wno-ignored-optimization-argument \
    --extra-arg=-Wno-unused-command-line-argument \
    2> >(grep -v 'warnings\? generated\.$' >&2) || status=1
fi

((status == 0)) && step "clean" || step "findings above"
exit "$status"
