"""JSON Schemas of wbm-gen files, shipped as package data."""
