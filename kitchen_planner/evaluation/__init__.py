"""Accuracy against gold annotations: gold -> scoring (with diagnosis) -> report.
"""
