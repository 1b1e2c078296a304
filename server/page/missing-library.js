// Embedded instead of a vendored library that was not installed when cslrun was built.
document.addEventListener("DOMContentLoaded", () => {
  const note = document.createElement("p");
  note.className = "fatal";
  note.textContent = "This cslrun was built without the page's JavaScript libraries: run " +
    "scripts/setup.sh (or `npm ci` in server/page), then configure and build again.";
  document.body.prepend(note);
});
