#!/usr/bin/env bash
# Installs what a fresh machine lacks for building and testing bemrom. Idempotent.
set -euo pipefail
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  rustup target add wasm32-unknown-unknown
fi
