# capabilities: see docs/architecture.md
