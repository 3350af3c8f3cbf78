# Filled in by the component that owns this folder.
