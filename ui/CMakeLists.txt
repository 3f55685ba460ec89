# Widgets: filled by the GUI issue.
