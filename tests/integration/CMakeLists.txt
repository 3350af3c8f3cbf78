# process-level tests
