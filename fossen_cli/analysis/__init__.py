"""Analyses: functions of a model that return small frozen result objects."""
