# physics: see docs/architecture.md
