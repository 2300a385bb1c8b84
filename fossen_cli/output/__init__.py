"""Output: terminal tables, JSON documents, CSV files and figures."""
