#!/usr/bin/env bash
# The version line is taken at build time by core/git_version.cmake with `git describe --always --dirty`, and an
# uncommitted edit changes it, each different edit differently (issue 9, finding 6). Runs the generator on a scratch
# git repository.
# usage: version.sh TRACKDYN SOURCE_DIR
td=$1; src=$2
source "$(dirname "$0")/common.sh"
command -v git > /dev/null || { echo "SKIP: no git"; exit 77; }
mkdir repo
git -C repo init -q
git -C repo -c user.email=t@t -c user.name=t commit -q --allow-empty -m empty
echo one > repo/file.txt
git -C repo add file.txt
git -C repo -c user.email=t@t -c user.name=t commit -q -m one
printf 'hash=@TRACKDYN_GIT_HASH@ version=@PROJECT_VERSION@\n' > in.txt
gen() {
  cmake -DSOURCE_DIR="$work/repo" -DIN="$work/in.txt" -DOUT="$work/out.txt" -DPROJECT_VERSION=9.9.9 \
        -P "$src/core/git_version.cmake"
  cat out.txt
}
clean=$(gen)
head=$(git -C repo rev-parse --short HEAD)
[ "$clean" = "hash=$head version=9.9.9" ] || fail "clean tree: '$clean', expected hash=$head"
echo two > repo/file.txt
edit1=$(gen)
[[ $edit1 =~ ^hash=$head-dirty\.[0-9a-f]{8}\ version=9\.9\.9$ ]] || fail "edited tree: '$edit1'"
[ "$(gen)" = "$edit1" ] || fail "the same edit must give the same version"

echo three > repo/file.txt
edit2=$(gen)
[[ $edit2 =~ ^hash=$head-dirty\. ]] && [ "$edit2" != "$edit1" ] || fail "a second edit must change the version: '$edit2'"
git -C repo -c user.email=t@t -c user.name=t commit -q -am three
[ "$(gen)" = "hash=$(git -C repo rev-parse --short HEAD) version=9.9.9" ] || fail "after commit: '$(cat out.txt)'"
# The build runs it (target trackdyn_version): the binary's version line carries a describe-style hash.
"$td" --version | grep -Eq '^trackdyn [0-9.]+ \(([0-9a-f]{7,}|unknown|.+-g[0-9a-f]+)(-dirty\.[0-9a-f]{8})?\)$' ||
  fail "--version: '$("$td" --version)'"
echo "robust_version: ok"
