# trady CLI
