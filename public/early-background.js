// Runs before the first paint (index.html): with ?bg=transparent the page starts transparent.
if (/[?&]bg=transparent(&|$)/i.test(location.search)) document.documentElement.classList.add('transparent');
