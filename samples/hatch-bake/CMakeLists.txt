# added later
