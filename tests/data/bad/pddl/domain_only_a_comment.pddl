; a domain was meant to be here
