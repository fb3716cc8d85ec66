# organization: see docs/architecture.md
