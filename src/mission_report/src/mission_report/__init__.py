"""mission_report: the mission report's ground-truth part, kept out of Node A (see report_truth)."""
